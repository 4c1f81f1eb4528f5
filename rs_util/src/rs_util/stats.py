"""Statistics of learning curves: confidence interval of a mean, Welch's t-test (3.7, 8.1)."""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy import stats


@dataclasses.dataclass(frozen=True)
class MeanInterval:
    """A mean with the bounds of its confidence interval (arrays or scalars)."""

    mean: np.ndarray
    low: np.ndarray
    high: np.ndarray


def mean_ci(samples: np.ndarray, confidence: float = 0.95, axis: int = 0) -> MeanInterval:
    """The mean of ``samples`` along ``axis`` and its Student-t confidence interval.

    With fewer than two samples the interval is the mean itself (no spread is known).
    """
    samples = np.asarray(samples, dtype=float)
    n = samples.shape[axis]
    mean = samples.mean(axis=axis)
    if n < 2:
        return MeanInterval(mean, mean.copy(), mean.copy())
    sem = samples.std(axis=axis, ddof=1) / np.sqrt(n)
    half = stats.t.ppf(0.5 + confidence / 2.0, n - 1) * sem
    return MeanInterval(mean, mean - half, mean + half)


@dataclasses.dataclass(frozen=True)
class WelchResult:
    """Welch's unequal-variance t-test of two samples."""

    statistic: float
    p_value: float
    mean_a: float
    mean_b: float


def welch_t_test(a: np.ndarray, b: np.ndarray) -> WelchResult:
    """Welch's t-test, two-sided, of the means of ``a`` and ``b`` (thesis 8.1)."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    result = stats.ttest_ind(a, b, equal_var=False)
    return WelchResult(
        float(result.statistic), float(result.pvalue), float(a.mean()), float(b.mean())
    )
