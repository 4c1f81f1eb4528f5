"""The action-value table keeps per-run counts, means and sample deviations."""

import numpy as np
import pytest

from rs_behavior_recovery.ground_truth.action_values import ActionValueTable


def test_mean_and_sample_std_match_numpy_per_run_state_and_action():
    rng = np.random.default_rng(3)
    table = ActionValueTable(n_runs=2, n_actions=3)
    table.ensure_states(2)
    rewards = {}
    for _ in range(200):
        states, actions = rng.integers(0, 2, 2), rng.integers(0, 3, 2)
        values = rng.random(2)
        table.update(states, actions, values)
        for r in range(2):
            rewards.setdefault((r, states[r], actions[r]), []).append(values[r])
    for (r, s, a), values in rewards.items():
        assert table.count()[r, s, a] == len(values)
        assert table.mean()[r, s, a] == pytest.approx(np.mean(values))
        expected_std = np.std(values, ddof=1) if len(values) > 1 else 0.0
        assert table.std()[r, s, a] == pytest.approx(expected_std)


def test_an_untried_action_has_mean_zero_and_std_zero():
    table = ActionValueTable(n_runs=1, n_actions=2, n_states=1)
    table.update(np.array([0]), np.array([1]), np.array([0.5]))
    assert table.mean()[0, 0].tolist() == [0.0, 0.5]
    assert table.std()[0, 0].tolist() == [0.0, 0.0]


def test_the_table_grows_in_states_and_keeps_what_it_learned():
    table = ActionValueTable(n_runs=3, n_actions=4)
    table.ensure_states(1)
    table.update(np.zeros(3, int), np.array([0, 1, 2]), np.ones(3))
    table.ensure_states(100)
    assert table.count().shape == (3, 100, 4)
    assert table.count()[:, 0].sum() == 3
    assert table.count()[:, 1:].sum() == 0


def test_masked_runs_do_not_learn():
    table = ActionValueTable(n_runs=2, n_actions=1, n_states=1)
    table.update(np.zeros(2, int), np.zeros(2, int), np.ones(2), mask=np.array([True, False]))
    assert table.count()[:, 0, 0].tolist() == [1, 0]


def test_a_state_index_beyond_the_table_is_rejected():
    table = ActionValueTable(n_runs=1, n_actions=1, n_states=1)
    with pytest.raises(IndexError):
        table.arms(np.array([1]))
