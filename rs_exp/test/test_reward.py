"""The simulated rewards follow thesis 3.8.1 and SPEC 2 (statistical checks, seeded)."""

import numpy as np
import pytest

from rs_behavior_recovery.solutions import SOLUTIONS, Solution
from rs_exp.reward import RewardModel, RewardModelError

N = 200_000
CONTINUE, PUSH, ASK, ALTERNATIVE = (SOLUTIONS.index(s) for s in Solution)


@pytest.fixture(scope="module")
def model():
    return RewardModel.from_file()


def sample(model, chosen, best, seed=0):
    rng = np.random.default_rng(seed)
    success, duration = model.sample(np.full(N, chosen), np.full(N, best), rng)
    return success, duration, model.reward(success, duration)


def test_the_designated_solution_succeeds_with_its_probability(model):
    for solution, p in ((CONTINUE, 0.9), (PUSH, 0.9), (ASK, 0.9), (ALTERNATIVE, 0.5)):
        success, _, _ = sample(model, solution, solution)
        assert success.mean() == pytest.approx(p, abs=0.005)  # sd <= 0.0011


def test_the_alternative_route_succeeds_half_the_time_in_every_state(model):
    for best in (CONTINUE, PUSH, ASK):
        success, _, _ = sample(model, ALTERNATIVE, best)
        assert success.mean() == pytest.approx(0.5, abs=0.005)


def test_every_other_solution_fails(model):
    for best in (PUSH, ASK, ALTERNATIVE):
        success, _, reward = sample(model, CONTINUE, best)
        assert not success.any()
        assert (reward == 0).all()


def test_durations_are_uniform_around_d_within_alpha(model):
    for solution, d, alpha in ((CONTINUE, 7, 2.5), (ALTERNATIVE, 15, 5)):
        _, duration, _ = sample(model, solution, solution)
        assert duration.min() >= d - alpha and duration.max() <= d + alpha
        assert duration.mean() == pytest.approx(d, abs=0.02)


def test_the_mean_reward_matches_the_closed_form_and_the_best_solution_earns_most(model):
    for solution in range(len(SOLUTIONS)):
        _, _, reward = sample(model, solution, solution)
        expected = model.expected_reward(np.array([solution]), np.array([solution]))[0]
        assert reward.mean() == pytest.approx(expected, rel=0.01)
    for best in range(len(SOLUTIONS)):
        means = model.expected_reward(np.arange(4), np.full(4, best))
        assert means.argmax() == best


def test_sampling_is_vectorised_over_any_shape(model):
    chosen = np.zeros((3, 5), dtype=int)
    success, duration = model.sample(chosen, chosen, np.random.default_rng(0))
    assert success.shape == duration.shape == (3, 5)


def test_a_malformed_reward_file_names_the_file_and_field(tmp_path):
    path = tmp_path / "rewards.yaml"
    path.write_text(
        "safe_option: alternative_route\nsolutions:\n  continue: {d: 7, alpha: 2.5, p: 0.9}\n"
    )
    with pytest.raises(RewardModelError, match=r"rewards\.yaml.*solutions\.push"):
        RewardModel.from_file(path)
