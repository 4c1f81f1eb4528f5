"""The experiment path: learning curves from a per-situation feature matrix (5.5, 3.7).

The input is a feature matrix with one row per dataset situation, ``(n_situations,
450)`` (features of each recorded snapshot, 5.1), and the failures of a scenario: for
each run and attempt the situation met and its designated best solution (for instance
``rs_exp``'s ``Scenario.draw_runs``). :func:`run_batch` plays them against fresh
learners with the simulated rewards of 3.8.1; :func:`batch_learner` builds the learner
the experiment runner drives itself.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from rs_behavior_recovery.ground_truth.exploration import make_exploration
from rs_behavior_recovery.non_symbolic.batch import NonSymbolicBatch
from rs_behavior_recovery.non_symbolic.config import NonSymbolicConfig
from rs_behavior_recovery.non_symbolic.situations import (
    SituationDistances,
    load_situation_distances,
)


@dataclasses.dataclass(frozen=True)
class BatchResult:
    """What ``R`` runs of ``T`` attempts did: arrays (R, T)."""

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


def batch_learner(
    config: NonSymbolicConfig,
    n_runs: int,
    random_state: Any = None,
    distances: SituationDistances | np.ndarray | None = None,
) -> NonSymbolicBatch:
    """A batch learner; without ``distances``, from ``config.situation_features``."""
    if distances is None:
        distances = load_situation_distances(config.situation_features)
    elif not isinstance(distances, SituationDistances):
        distances = SituationDistances(distances, config.features.n_features)
    return NonSymbolicBatch(
        distances,
        config.selector(),
        make_exploration(config.exploration),
        n_runs=n_runs,
        random_state=random_state,
    )


def run_batch(
    features: SituationDistances | np.ndarray,
    situation: np.ndarray,
    best: np.ndarray,
    state: np.ndarray | None = None,
    config: NonSymbolicConfig | None = None,
    seed: Any = 0,
    reward_model: Any = None,
) -> BatchResult:
    """Play ``(R, T)`` failures (``situation`` and ``best`` indices) against fresh learners.

    ``state`` (R, T), the ground-truth state of each failure, is only used to measure the
    own share of the selections. ``reward_model`` has ``sample(chosen, best, rng) ->
    (success, duration)``; default: ``rs_exp.reward``'s table of 3.8.1. One generator
    seeded by ``seed`` draws every choice and reward.
    """
    config = config if config is not None else NonSymbolicConfig()
    situation, best = np.asarray(situation), np.asarray(best)
    if situation.shape != best.shape or situation.ndim != 2:
        raise ValueError(f"situation {situation.shape} and best {best.shape} must be (R, T)")
    if reward_model is None:
        from rs_exp.reward import RewardModel

        reward_model = RewardModel.from_file()
    n_runs, n_attempts = best.shape
    learner = batch_learner(config, n_runs, seed, features)
    rng = learner.rng_
    out = {
        name: np.zeros((n_runs, n_attempts), dtype=np.int64)
        for name in ("performance", "k", "own_selected", "own_stored")
    }
    for t in range(n_attempts):
        states = None if state is None else state[:, t]
        choice = learner.decide(situation[:, t], states)
        action = choice.selection.action
        success, duration = reward_model.sample(action, best[:, t], rng)
        learner.learn(states, situation[:, t], action, np.where(success, 1.0 / duration, 0.0))
        out["performance"][:, t] = action == best[:, t]
        out["k"][:, t] = choice.cutoffs.k
        out["own_selected"][:, t] = choice.own_selected
        out["own_stored"][:, t] = choice.own_stored
    return BatchResult(
        out["performance"].astype(bool), out["k"], out["own_selected"], out["own_stored"]
    )
