"""The exploration schemes of thesis 4.3 behave as SPEC 5 describes (seeded, with tolerances)."""

import numpy as np
import pytest

from rs_behavior_recovery.ground_truth import GroundTruthBatch
from rs_behavior_recovery.ground_truth.action_values import ActionValueTable, ArmStatistics
from rs_behavior_recovery.ground_truth.exploration import (
    EpsilonGreedy,
    ExplorationConfig,
    ExplorationScheme,
    IntervalEstimation,
    Naive,
    Quantile,
    Reason,
    greedy,
    make_exploration,
)

# A bandit of four arms: arm 2 pays most on average, arm 3 is the safe 50% option.
P = np.array([0.0, 0.0, 0.9, 0.5])
VALUE = np.array([0.1, 0.1, 0.1, 1 / 15])


def play(scheme, runs=400, attempts=200, seed=0):
    """Run ``runs`` one-state bandits; returns the (runs, attempts) chosen arms."""
    rng = np.random.default_rng(seed + 1)
    batch = GroundTruthBatch(scheme, n_runs=runs, random_state=seed)
    states = np.zeros(runs, dtype=int)
    chosen = np.empty((runs, attempts), dtype=int)
    for t in range(attempts):
        action = batch.choose(states).action
        reward = np.where(rng.random(runs) < P[action], VALUE[action], 0.0)
        batch.learn(states, action, reward)
        chosen[:, t] = action
    return chosen


def arms(count, mean):
    count = np.asarray(count, dtype=float)
    total = count * np.asarray(mean, dtype=float)
    return ArmStatistics(np.asarray(count, dtype=int), total, total * np.asarray(mean))


def test_interval_estimation_settles_on_the_best_arm():
    chosen = play(IntervalEstimation(alpha=0.05))
    assert (chosen[:, -20:] == 2).mean() >= 0.97


def test_interval_estimation_with_the_normal_quantile_settles_on_the_best_arm_too():
    chosen = play(IntervalEstimation(alpha=0.05, quantile=Quantile.Z))
    assert (chosen[:, -20:] == 2).mean() >= 0.95


def test_interval_estimation_gives_arms_tried_fewer_than_twice_an_infinite_bound():
    scheme = IntervalEstimation()
    upper = scheme.upper_bounds(arms([[0, 1, 2, 5]], [[0.0, 0.3, 0.1, 0.1]]))
    assert np.isinf(upper[0, :2]).all()
    assert np.isfinite(upper[0, 2:]).all()


def test_interval_estimation_uses_students_t_with_n_minus_one_degrees_of_freedom():
    from scipy import stats

    rewards = np.array([0.1, 0.0, 0.1, 0.1, 0.0])
    table = ActionValueTable(1, 1, 1)
    for r in rewards:
        table.update(np.array([0]), np.array([0]), np.array([r]))
    upper = IntervalEstimation(alpha=0.05).upper_bounds(table.arms(np.array([0])))[0, 0]
    expected = rewards.mean() + stats.t.ppf(0.975, 4) * rewards.std(ddof=1) / np.sqrt(5)
    assert upper == pytest.approx(expected)


def test_naive_explores_exactly_n_attempts_then_stays_greedy():
    runs, n = 300, 25
    chosen = play(Naive(n=n, keep_learning=False), runs=runs, attempts=120)
    # During training every arm is drawn about equally often ...
    frequencies = np.bincount(chosen[:, :n].ravel(), minlength=4) / (runs * n)
    assert np.allclose(frequencies, 0.25, atol=0.02)
    # ... afterwards each run repeats one arm, since it no longer learns.
    assert (chosen[:, n:] == chosen[:, [n]]).mean() > 0.99


def test_naive_never_explores_after_training_even_while_it_keeps_learning():
    runs, n = 300, 25
    chosen = play(Naive(n=n), runs=runs, attempts=120)
    # A greedy arm only changes when its mean falls below another tried arm's: rare,
    # and never towards an arm that was not tried in training.
    changes = (np.diff(chosen[:, n:], axis=1) != 0).mean()
    assert changes < 0.05


def test_naive_keeps_learning_after_training_unless_told_to_freeze():
    attempts = np.array([0, 24, 25, 99])
    assert Naive(n=25).learns(attempts).all()
    assert Naive(n=25, keep_learning=False).learns(attempts).tolist() == [True, True, False, False]


def test_naive_scores_an_untried_arm_zero_when_exploiting():
    rng = np.random.default_rng(0)
    selection = Naive(n=0).select(
        arms([[0, 3, 0, 0]] * 50, [[0, 0.05, 0, 0]] * 50), np.zeros(50, int), rng
    )
    assert (selection.action == 1).all()
    assert selection.reason_of(0) is Reason.GREEDY


def test_epsilon_greedy_tries_every_untried_action_first():
    chosen = play(EpsilonGreedy(epsilon=0.0), runs=200, attempts=4)
    assert all(sorted(row) == [0, 1, 2, 3] for row in chosen)


def test_epsilon_greedy_explores_at_rate_epsilon():
    epsilon, runs, attempts = 0.2, 2000, 50
    scheme = EpsilonGreedy(epsilon=epsilon)
    rng = np.random.default_rng(7)
    stats = arms([[5, 5, 5, 5]] * runs, [[0.0, 0.0, 0.1, 0.0]] * runs)
    random_picks = sum(
        (
            scheme.select(stats, np.zeros(runs, int), rng).reason
            == list(Reason).index(Reason.RANDOM)
        ).sum()
        for _ in range(attempts)
    )
    rate = random_picks / (runs * attempts)
    assert rate == pytest.approx(epsilon, abs=0.01)  # sd of the rate is 0.0018
    # A random pick lands on the greedy arm a quarter of the time: P(not greedy) = 0.75 epsilon.
    chosen = np.concatenate(
        [scheme.select(stats, np.zeros(runs, int), rng).action for _ in range(attempts)]
    )
    assert (chosen != 2).mean() == pytest.approx(0.75 * epsilon, abs=0.01)


def test_epsilon_greedy_ends_near_one_minus_three_quarters_epsilon():
    chosen = play(EpsilonGreedy(epsilon=0.05))
    assert (chosen[:, -20:] == 2).mean() == pytest.approx(1 - 0.75 * 0.05, abs=0.02)


def test_greedy_breaks_ties_uniformly_at_random():
    rng = np.random.default_rng(11)
    scores = np.tile([0.1, 0.3, 0.3, 0.3], (30000, 1))
    chosen = greedy(scores, np.ones(scores.shape, bool), rng)
    frequencies = np.bincount(chosen, minlength=4) / len(chosen)
    assert frequencies[0] == 0
    assert np.allclose(frequencies[1:], 1 / 3, atol=0.01)  # sd 0.0027


def test_unavailable_actions_are_never_chosen():
    rng = np.random.default_rng(0)
    available = np.tile([True, False, True, False], (500, 1))
    stats = arms([[0, 0, 0, 0]] * 500, [[0, 0, 0, 0]] * 500)
    for scheme in (Naive(10), EpsilonGreedy(1.0), IntervalEstimation()):
        action = scheme.select(stats, np.zeros(500, int), rng, available).action
        assert set(action.tolist()) == {0, 2}


def test_the_config_names_the_scheme_and_its_thesis_defaults():
    config = ExplorationConfig()
    assert config.scheme is ExplorationScheme.EGREEDY
    assert (config.epsilon, config.n, config.alpha) == (0.05, 25, 0.05)
    assert isinstance(make_exploration(ExplorationConfig(scheme=ExplorationScheme.NAIVE)), Naive)


def test_bad_hyperparameters_are_rejected():
    with pytest.raises(ValueError):
        ExplorationConfig(epsilon=1.5)
    with pytest.raises(ValueError):
        ExplorationConfig(scheme=ExplorationScheme.INTERVAL_ESTIMATION, alpha=0.0)


def test_naive_reasons_switch_from_random_to_greedy_exactly_at_attempt_n():
    batch = GroundTruthBatch(Naive(n=7, keep_learning=False), n_runs=3, random_state=0)
    states = np.zeros(3, dtype=int)
    reasons = []
    for _ in range(12):
        selection = batch.choose(states)
        reasons.append({selection.reason_of(r) for r in range(3)})
        batch.learn(states, selection.action, np.full(3, 0.1))
    assert reasons == [{Reason.RANDOM}] * 7 + [{Reason.GREEDY}] * 5
    assert batch.table_.count().sum() == 3 * 7  # nothing learned after training
