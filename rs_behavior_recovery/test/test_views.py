"""Views of the hue x depth features, each with its own states; the best predictor decides."""

import numpy as np
import pytest
from views_doubles import reward_of, situations

from rs_behavior_recovery.methods import method_config
from rs_behavior_recovery.non_symbolic.config import load_non_symbolic_config
from rs_behavior_recovery.non_symbolic.experiments import batch_learner
from rs_behavior_recovery.non_symbolic.views import View, ViewsBatch, view_features


def test_a_view_sums_shares_of_the_hue_x_depth_grid():
    shares = np.arange(40, dtype=float).reshape(1, 10, 4) / 1000.0
    features = np.sqrt(shares).reshape(1, 40)
    assert np.allclose(view_features(features, View.JOINT, 4), features)
    assert np.allclose(view_features(features, View.DEPTH, 4) ** 2, shares.sum(axis=1))
    assert np.allclose(view_features(features, View.HUE, 4) ** 2, shares.sum(axis=2))
    near = view_features(features, View.NEAR, 4)
    assert near.shape == (1, 30) and np.allclose(near**2, shares[:, :, :3].reshape(1, 30))
    assert np.allclose(view_features(features, View.NEAR_HUE, 4) ** 2, shares[:, :, :3].sum(2))
    with pytest.raises(ValueError, match="hue x depth"):
        view_features(np.zeros((2, 41)), View.HUE, 4)


def test_the_door_views_read_the_second_half_of_the_doorway_features():
    whole = np.sqrt(np.arange(40, dtype=float).reshape(1, 10, 4) / 1000.0).reshape(1, 40)
    door = np.sqrt(np.arange(40, 0, -1, dtype=float).reshape(1, 10, 4) / 1000.0).reshape(1, 40)
    features = np.concatenate([whole, door], axis=1)
    for name in ("joint", "depth", "hue", "near", "near_hue"):
        view = View(name)
        assert np.allclose(
            view_features(features, view, 4, blocks=2), view_features(whole, view, 4)
        )
        door_view = View("door" if name == "joint" else f"door_{name}")
        assert np.allclose(
            view_features(features, door_view, 4, blocks=2), view_features(door, view, 4)
        )
    with pytest.raises(ValueError, match="hue_depth_doorway"):
        view_features(whole, View.DOOR_HUE, 4)


def late_hits(config, runs=200, attempts=120, seed=5):
    features, state = situations(seed=seed, jitter=0.001)
    rng = np.random.default_rng(seed + 1)
    best = rng.integers(0, 4, (runs, 4))
    batch = batch_learner(config, runs, seed + 2, features)
    hits = []
    for _ in range(attempts):
        situation = rng.integers(0, len(features), runs)
        truth = best[np.arange(runs), state[situation]]
        action = batch.choose(None, situation)
        hits.append(action == truth)
        rewards = np.array([reward_of(a, b, rng) for a, b in zip(action, truth, strict=True)])
        batch.learn(None, situation, action, rewards)
    return float(np.mean(hits[-20:])), batch


def test_the_coarser_view_wins_where_depth_only_fragments_the_states():
    # 200 seeded runs of 120 attempts: the joint view opens up to 16 states for the 4,
    # the hue view 4; the views learner decides by the hue view and learns faster.
    joint, _ = late_hits(
        load_non_symbolic_config({**method_config("non_symbolic/views"), "views": "joint"})
    )
    views, batch = late_hits(
        load_non_symbolic_config({**method_config("non_symbolic/views"), "views": "joint+hue"})
    )
    assert isinstance(batch, ViewsBatch)
    assert views > 0.8 and views > joint + 0.03, (views, joint)
    assert (batch.loss_[:, 1] < batch.loss_[:, 0]).mean() > 0.9


def test_bad_views_are_refused_in_one_line():
    with pytest.raises(ValueError, match="unknown view 'colour'"):
        load_non_symbolic_config({"rule": "views", "views": "hue+colour"})
    with pytest.raises(ValueError, match="radius of 'hue'"):
        load_non_symbolic_config({"rule": "views", "views": "hue:x"})
