"""Batch learners for the experiments, by recoverer name.

The runner drives a learner with one failure per run per attempt: the state indices
(ground truth) and the dataset situations (for recoverers that perceive the scene
themselves). A recoverer joins the experiments with one factory in :data:`FACTORIES`.

The oracle (``oracle/<preset>``) exists only in the experiments: the ground-truth
recoverer told each failure's decisive state (the scenario's ``decisive`` labelling),
which no robot can know. It is the best a learner of the scenario's solutions can do, the
yardstick of the other recoverers.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

import numpy as np

from rs_behavior_recovery.ground_truth import GroundTruthBatch, GroundTruthConfig
from rs_behavior_recovery.ground_truth.exploration import make_exploration
from rs_behavior_recovery.registry import RecovererName
from rs_exp import workspace
from rs_exp.methods import Method
from rs_exp.perceived_scenes import read_perceived_scenes
from rs_exp.scenario import Scenario
from rs_exp.situations import build_situations
from rs_util.config import load_config


class BatchLearner(Protocol):
    """What the runner needs of a recoverer: arrays in, arrays out, one row per run."""

    def choose(self, states: np.ndarray, situations: np.ndarray) -> np.ndarray:
        """The chosen solution index per run."""

    def learn(
        self, states: np.ndarray, situations: np.ndarray, actions: np.ndarray, rewards: np.ndarray
    ) -> None:
        """Credit each run's action with its reward."""


class GroundTruthLearner:
    """:class:`GroundTruthBatch` told the scenario's state labels (thesis chapter 4)."""

    def __init__(self, batch: GroundTruthBatch, n_states: int) -> None:
        self.batch = batch
        batch.table_.ensure_states(n_states)

    def choose(self, states: np.ndarray, situations: np.ndarray) -> np.ndarray:
        return self.batch.choose(states).action

    def learn(self, states, situations, actions, rewards) -> None:
        self.batch.learn(states, actions, rewards)


def _ground_truth_batch(method: Method, n_runs: int, random_state) -> GroundTruthBatch:
    config = load_config(GroundTruthConfig, method.config())
    return GroundTruthBatch(
        make_exploration(config.exploration), n_runs=n_runs, random_state=random_state
    )


def _ground_truth(method: Method, n_runs: int, random_state, scenario: Scenario):
    return GroundTruthLearner(_ground_truth_batch(method, n_runs, random_state), scenario.n_states)


class OracleLearner(GroundTruthLearner):
    """The ground-truth recoverer told the decisive state of each failure's situation."""

    def __init__(self, batch: GroundTruthBatch, scenario: Scenario) -> None:
        super().__init__(batch, len(scenario.decisive_labels))
        self.decisive_state_ = scenario.decisive_state

    def choose(self, states: np.ndarray, situations: np.ndarray) -> np.ndarray:
        return super().choose(self.decisive_state_[situations], situations)

    def learn(self, states, situations, actions, rewards) -> None:
        super().learn(self.decisive_state_[situations], situations, actions, rewards)


def _oracle(method: Method, n_runs: int, random_state, scenario: Scenario):
    return OracleLearner(_ground_truth_batch(method, n_runs, random_state), scenario)


def _symbolic(method: Method, n_runs: int, random_state, scenario: Scenario):
    from rs_behavior_recovery.symbolic.config import load_symbolic_config
    from rs_behavior_recovery.symbolic.experiments import SymbolicBatchLearner

    # The symbolic recoverer reads each dataset situation's concepts, never its label:
    # the ground truth's, or with +sp what symbol perception found in its images.
    situations = build_situations()
    if method.perceives:
        scenes = read_perceived_scenes(workspace.perceived_path(), len(situations))
    else:
        scenes = [situation.concepts for situation in situations]
    return SymbolicBatchLearner(scenes, n_runs, load_symbolic_config(method.config()), random_state)


def _non_symbolic(method: Method, n_runs: int, random_state, scenario: Scenario):
    from rs_behavior_recovery.non_symbolic.config import load_non_symbolic_config
    from rs_behavior_recovery.non_symbolic.experiments import batch_learner

    # It compares the feature vectors of the dataset's situations (config key
    # situation_features; by default the main job's data/features/situation_features.npy,
    # or that of the dataset variant the method names, e.g. dataset=facing).
    # A feature set other than grid450 reads its own file (situation_features_hue_depth.npy).
    config = method.config()
    if not config.get("situation_features"):
        kind = load_non_symbolic_config(config).features.kind.value
        config["situation_features"] = str(workspace.situation_features_path(method.dataset, kind))
    return batch_learner(load_non_symbolic_config(config), n_runs, random_state)


FACTORIES: dict[RecovererName, Callable[..., BatchLearner]] = {
    RecovererName.GROUND_TRUTH: _ground_truth,
    RecovererName.SYMBOLIC: _symbolic,
    RecovererName.NON_SYMBOLIC: _non_symbolic,
}


ORACLE = "oracle"
"""The recoverer name of the oracle, which only the experiments have."""


def make_batch_learner(
    method: Method, n_runs: int, random_state, scenario: Scenario
) -> BatchLearner:
    """The batch learner of ``method`` for ``n_runs`` runs of ``scenario``."""
    if method.recoverer == ORACLE:
        return _oracle(method, n_runs, random_state, scenario)
    try:
        name = RecovererName(method.recoverer)
    except ValueError:
        known = ", ".join([*(name.value for name in FACTORIES), ORACLE])
        raise ValueError(f"unknown recoverer {method.recoverer!r} (known: {known})") from None
    if name not in FACTORIES:
        raise ValueError(f"recoverer {name.value!r} has no batch learner yet")
    return FACTORIES[name](method, n_runs, random_state, scenario)
