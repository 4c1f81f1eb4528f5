"""The Interval Estimation exploration scheme (thesis 4.3.3, SPEC 5)."""

from __future__ import annotations

import enum

import numpy as np
from scipy import stats

from rs_behavior_recovery.ground_truth.action_values import ArmStatistics
from rs_behavior_recovery.ground_truth.exploration.base import (
    Exploration,
    ExplorationScheme,
    Reason,
    Selection,
    all_available,
    code,
    greedy,
    take,
)


class Quantile(enum.Enum):
    """Which quantile scales the standard error in the upper bound."""

    T = "t"
    """Student's t(1 - alpha/2, n - 1): the interval of a mean with unknown variance."""
    Z = "z"
    """The normal quantile (1.96 for alpha = 0.05), as the BORG code used."""


class IntervalEstimation(Exploration):
    """Pick the highest upper bound ``mean + q * s / sqrt(n)`` of the 100(1 - alpha)% interval.

    An action tried fewer than two times has no spread estimate and an infinite bound
    (Kaelbling's form), so each action is tried twice first; ties break at random.
    """

    scheme = ExplorationScheme.INTERVAL_ESTIMATION

    def __init__(self, alpha: float = 0.05, quantile: Quantile = Quantile.T) -> None:
        if not 0.0 < alpha < 1.0:
            raise ValueError(f"alpha must lie in (0, 1), got {alpha}")
        self.alpha = alpha
        self.quantile = Quantile(quantile)
        self._table = np.zeros(0)

    def quantiles(self, max_count: int) -> np.ndarray:
        """``q[n]`` for ``n = 0 .. max_count`` (infinite for n < 2); grown by doubling.

        Computed with scipy once, so that selection itself is pure numpy.
        """
        if max_count >= self._table.size:
            size = max(2 * max_count, 256)
            n = np.arange(size)
            level = 1.0 - self.alpha / 2.0
            if self.quantile is Quantile.T:
                q = stats.t.ppf(level, np.maximum(n - 1, 1))
            else:
                q = np.full(size, stats.norm.ppf(level))
            q[:2] = np.inf
            self._table = q
        return self._table

    def upper_bounds(self, arms: ArmStatistics) -> np.ndarray:
        """Upper confidence bounds of the mean reward, (R, A)."""
        n = arms.count
        q = self.quantiles(int(n.max(initial=0)))[n]
        with np.errstate(invalid="ignore"):
            bound = arms.mean + q * arms.std / np.sqrt(np.maximum(n, 1))
        return np.where(n < 2, np.inf, bound)

    def select(
        self,
        arms: ArmStatistics,
        attempt: np.ndarray,
        rng: np.random.Generator,
        available: np.ndarray | None = None,
    ) -> Selection:
        available = all_available(arms, available)
        upper = self.upper_bounds(arms)
        action = greedy(upper, available, rng)
        reason = np.full(action.shape, code(Reason.UPPER_BOUND))
        return Selection(action, reason, take(upper, action))
