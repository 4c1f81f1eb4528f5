"""The learning claims of thesis figure 4.1 hold, statistically, at reduced runs.

400 runs per curve: the standard error of a final mean is below 0.02, and the tolerances
below leave at least two of them on the safe side of each bound.
"""

import pytest

from rs_exp.methods import Method
from rs_exp.runner import CurveSpec, run_curves

RUNS = 400


@pytest.fixture(scope="module")
def final_means():
    presets = ("naive25", "naive25,keep_learning=false", "naive100", "egreedy", "ie")
    specs = [CurveSpec("scenario1", Method("ground_truth", p), runs=RUNS, seed=11) for p in presets]
    specs += [CurveSpec("scenario3", Method("ground_truth", "egreedy"), runs=RUNS, seed=11)]
    curves = run_curves(specs, progress=False)
    return {(c.scenario, c.method.split("/")[1]): c.final_mean for c in curves}


def test_interval_estimation_reaches_one_in_scenario1(final_means):
    assert final_means["scenario1", "ie"] >= 0.97


def test_naive100_ends_above_097_in_scenario1(final_means):
    assert final_means["scenario1", "naive100"] >= 0.97


def test_epsilon_greedy_ends_above_09_but_below_one_in_scenario1(final_means):
    assert 0.9 <= final_means["scenario1", "egreedy"] <= 0.97


def test_naive25_ends_above_08_but_below_naive100_in_scenario1(final_means):
    assert 0.8 <= final_means["scenario1", "naive25"] < final_means["scenario1", "naive100"]


def test_naive25_frozen_after_training_settles_on_what_25_random_attempts_taught_it(final_means):
    # Without learning after training, the best solution stays untried in about one
    # state in five: about 0.77.
    assert 0.70 <= final_means["scenario1", "naive25,keep_learning=false"] <= 0.84


def test_epsilon_greedy_stays_low_in_scenario3_as_in_the_thesis(final_means):
    assert 0.2 <= final_means["scenario3", "egreedy"] <= 0.45
