"""The Naive exploration scheme (thesis 4.3.1, SPEC 5)."""

from __future__ import annotations

import numpy as np

from rs_behavior_recovery.ground_truth.action_values import ArmStatistics
from rs_behavior_recovery.ground_truth.exploration.base import (
    Exploration,
    ExplorationScheme,
    Reason,
    Selection,
    all_available,
    code,
    greedy,
    random_choice,
    take,
)


class Naive(Exploration):
    """Uniformly random for the first ``n`` attempts of a run, then greedy.

    Greedy scores an action by its mean reward, an action never tried scoring 0. After
    the ``n`` training attempts there is no exploration (SPEC 5), but by default the
    means of the exploited actions keep being updated from their rewards, as every
    learner here does ("all methods still use the original rewards for learning", 3.7):
    a greedy choice that keeps failing loses its mean, which can let another one take
    over, yet a run can still settle on a suboptimal solution (the weakness of 4.5).
    ``keep_learning=False`` freezes the means after training, the strictest reading of
    "exploit what training learned".
    """

    scheme = ExplorationScheme.NAIVE

    def __init__(self, n: int = 25, keep_learning: bool = True) -> None:
        if n < 0:
            raise ValueError(f"n must be >= 0, got {n}")
        self.n = n
        self.keep_learning = keep_learning

    def select(
        self,
        arms: ArmStatistics,
        attempt: np.ndarray,
        rng: np.random.Generator,
        available: np.ndarray | None = None,
    ) -> Selection:
        available = all_available(arms, available)
        training = np.asarray(attempt) < self.n
        explored = random_choice(available, rng)
        exploited = greedy(arms.mean, available, rng)
        action = np.where(training, explored, exploited)
        reason = np.where(training, code(Reason.RANDOM), code(Reason.GREEDY))
        score = np.where(training, np.nan, take(arms.mean, exploited))
        return Selection(action, reason, score)

    def learns(self, attempt: np.ndarray) -> np.ndarray:
        if self.keep_learning:
            return np.ones(np.shape(attempt), dtype=bool)
        return np.asarray(attempt) < self.n
