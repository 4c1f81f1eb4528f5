"""Confidence intervals and Welch's t-test."""

import numpy as np
import pytest

from rs_util.stats import mean_ci, welch_t_test


def test_the_95_percent_interval_covers_the_true_mean_about_95_percent_of_the_time():
    rng = np.random.default_rng(0)
    samples = rng.normal(1.0, 2.0, size=(30, 4000))
    interval = mean_ci(samples)
    coverage = ((interval.low <= 1.0) & (1.0 <= interval.high)).mean()
    assert coverage == pytest.approx(0.95, abs=0.015)


def test_welch_finds_a_clear_difference_and_not_a_missing_one():
    rng = np.random.default_rng(1)
    a, b = rng.normal(0, 1, 200), rng.normal(0.5, 2, 300)
    assert welch_t_test(a, b).p_value < 1e-3
    assert welch_t_test(a, rng.normal(0, 1, 200)).p_value > 1e-3
