"""Batches of given failures: a recoverer's ``R`` runs of ``T`` attempts, through the runner.

The main job's curves draw their failures from a scenario (`rs_exp.runner.run_curves`);
the batches here play failures the caller chose: a scenario's, redrawn ones, or made-up
observations (tests, tools/measure_non_symbolic.py). Both go through the one experiment
loop, `rs_exp.runner.play`, seeded as a curve's first block (`rs_exp.runner.run_batch`),
with the simulated rewards of 3.8.1 (SPEC 2) unless a reward model is given.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from rs_behavior_recovery.non_symbolic.batch import BatchChoice, NonSymbolicBatch
from rs_behavior_recovery.non_symbolic.config import NonSymbolicConfig
from rs_behavior_recovery.non_symbolic.experiments import batch_learner
from rs_behavior_recovery.non_symbolic.situations import SituationDistances
from rs_behavior_recovery.solutions import SOLUTIONS, Solution
from rs_behavior_recovery.symbolic.config import SymbolicConfig
from rs_behavior_recovery.symbolic.experiments import SymbolicBatchLearner
from rs_exp.reward import RewardModel
from rs_exp.runner import run_batch
from rs_exp.scenario import FailureSequence


def run_symbolic_batch(
    observations: Any,
    best: Any,
    seed: int = 0,
    *,
    scenes: Sequence[Any] | None = None,
    config: SymbolicConfig | None = None,
    reward_model: RewardModel | None = None,
) -> np.ndarray:
    """The symbolic recoverer's ``(R, T)`` performance: 1 where it chose ``best``.

    ``observations`` is either an ``(R, T)`` array of indices into ``scenes`` (each scene
    anything `to_concepts` reads, e.g. a dataset situation's concepts) or, without
    ``scenes``, ``R`` lists of ``T`` such observations. ``best`` is ``(R, T)`` solution
    indices (into ``SOLUTIONS``) or names.
    """
    config = config if config is not None else SymbolicConfig()
    best = solution_indices(best)
    if scenes is not None:
        situation = np.asarray(observations, dtype=np.int64)
    else:
        # Every observation its own scene; the learner registers equal scenes once.
        scenes, rows = [], []
        for run in observations:
            rows.append(range(len(scenes), len(scenes) + len(run)))
            scenes.extend(run)
        situation = np.array([list(row) for row in rows], dtype=np.int64)
    if situation.shape != best.shape:
        raise ValueError(f"observations {situation.shape} and best {best.shape} differ in shape")

    def fresh(random_state: np.random.SeedSequence) -> SymbolicBatchLearner:
        assert scenes is not None  # given, or made of the observations above
        return SymbolicBatchLearner(scenes, len(best), config, random_state)

    return run_batch(fresh, FailureSequence(None, best, situation, ()), seed, reward_model)


@dataclasses.dataclass(frozen=True)
class BatchResult:
    """What ``R`` runs of ``T`` attempts of the non-symbolic recoverer did: arrays (R, T)."""

    performance: np.ndarray
    """1 where the chosen solution was the designated best (3.7)."""
    k: np.ndarray
    """Experiences selected per decision."""
    own_selected: np.ndarray
    """Selected experiences of the failure's own state (given the states)."""
    own_stored: np.ndarray
    """Stored experiences of the failure's own state (given the states)."""

    @property
    def own_share(self) -> np.ndarray:
        """Share of the selection that is the failure's own state (NaN where k = 0)."""
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(self.k > 0, self.own_selected / self.k, np.nan)


def run_non_symbolic_batch(
    features: SituationDistances | np.ndarray,
    situation: np.ndarray,
    best: np.ndarray,
    state: np.ndarray | None = None,
    config: NonSymbolicConfig | None = None,
    seed: int = 0,
    reward_model: RewardModel | None = None,
) -> BatchResult:
    """The non-symbolic recoverer on ``(R, T)`` failures (``situation`` and ``best``
    indices), over a feature matrix with one row per dataset situation (5.5).

    ``state`` (R, T), the ground-truth state of each failure, is only used to measure the
    own share of the selections (-1 without it).
    """
    settings = config if config is not None else NonSymbolicConfig()
    situation, best = np.asarray(situation), np.asarray(best)
    if situation.shape != best.shape or situation.ndim != 2:
        raise ValueError(f"situation {situation.shape} and best {best.shape} must be (R, T)")
    learners: list[NonSymbolicBatch] = []

    def fresh(random_state: np.random.SeedSequence) -> NonSymbolicBatch:
        learner = batch_learner(settings, len(best), random_state, features)
        if not isinstance(learner, NonSymbolicBatch):  # no selections to measure
            raise ValueError(
                f"run_non_symbolic_batch measures the selections of rule neighbours, "
                f"not rule {settings.rule.value}"
            )
        learner.record = True  # every decision's selection, for k and the own share
        learners.append(learner)
        return learner

    failures = FailureSequence(None if state is None else np.asarray(state), best, situation, ())
    performance = run_batch(fresh, failures, seed, reward_model)
    history = learners[0].history_

    def per_attempt(value: Callable[[BatchChoice], np.ndarray]) -> np.ndarray:
        return (
            np.array([value(choice) for choice in history], dtype=np.int64)
            .reshape(len(history), len(best))
            .T
        )

    return BatchResult(
        performance,
        per_attempt(lambda choice: choice.cutoffs.k),
        per_attempt(lambda choice: choice.own_selected),
        per_attempt(lambda choice: choice.own_stored),
    )


def solution_indices(best: Any) -> np.ndarray:
    """Solution indices (into ``SOLUTIONS``) of indices or names."""
    array = np.asarray(best)
    if array.dtype.kind in "iu":
        return array.astype(np.int64)
    names = [solution.value for solution in SOLUTIONS]
    return np.vectorize(lambda name: names.index(Solution(name).value))(array).astype(np.int64)
