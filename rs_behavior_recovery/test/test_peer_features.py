"""The raw-feature peer: Vowpal Wabbit's contextual bandit given each situation's feature
vector, through its plug-in's batch factory."""

import numpy as np
import pytest

from rs_behavior_recovery.peer.plugin import RAW_FEATURES, RAW_PLUGIN, VWConfig
from rs_behavior_recovery.peer.vw import feature_tokens
from rs_behavior_recovery.plugins import BatchInputs, Need


def test_a_feature_vector_is_its_non_zero_values_by_index():
    assert feature_tokens(np.array([0.0, 0.5, 0.0, -2.0])) == ["f1:0.5", "f3:-2"]
    assert feature_tokens(np.zeros(6)) == ["empty"]
    with pytest.raises(ValueError, match="NaN or infinite"):
        feature_tokens(np.array([1.0, np.nan]))


def test_the_peer_learns_which_solution_each_kind_of_snapshot_needs(tmp_path):
    """Two kinds of snapshot (a feature on one side or the other, with noise), each with
    its own best solution: over 100 attempts the peer picks it in most of the last 20
    (chance: one in four; 240 choices, so 0.6 is far above it)."""
    rng = np.random.default_rng(0)
    n_situations, n_runs = 40, 12
    kind = np.arange(n_situations) % 2
    features = rng.normal(0.0, 0.05, (n_situations, 8))
    features[np.arange(n_situations), kind] += 1.0
    path = tmp_path / "features.npy"
    np.save(path, features)
    asked = []

    def situation_features(name):
        asked.append(name)
        return str(path)

    assert Need.FEATURES in RAW_PLUGIN.needs
    inputs = BatchInputs(situation_features=situation_features)
    learner = RAW_PLUGIN.make_batch(VWConfig(), n_runs, 0, inputs)
    assert asked == [RAW_FEATURES]
    best = np.array([0, 2])
    right = []
    for _ in range(100):
        situations = rng.integers(0, n_situations, n_runs)
        actions = learner.choose(None, situations)
        rewards = np.where(actions == best[kind[situations]], 1.0, 0.1)
        learner.learn(None, situations, actions, rewards)
        right.append(actions == best[kind[situations]])
    assert np.mean(right[-20:]) >= 0.6, np.mean(right[-20:])
    assert np.mean(right[:10]) < np.mean(right[-20:])


def test_without_the_feature_file_the_peer_says_what_it_needs():
    with pytest.raises(ValueError, match="peer_raw recoverer's batch learner needs"):
        RAW_PLUGIN.make_batch(VWConfig(), 2, 0, BatchInputs())
