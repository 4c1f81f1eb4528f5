"""Equations 6.2-6.8 on a hand-computed example, and their edge cases."""

import numpy as np
import pytest

from rs_behavior_recovery.symbolic import bayes

# One solution tried 6 times: 4 successes, 2 failures, so p(s) = 2/3 and p(u) = 1/3 (6.6,
# 6.7). Per symbol: (successes with it, failures with it) and p(s|o) by hand (6.3-6.5, 6.8):
#   x (3, 1): p(o|s) = 3/6, p(o|u) = 1/6, p* = 1/3 -> (2/9) / (2/9 + 1/18) = 4/5
#   y (2, 1): p(o|s) = 2/6, p(o|u) = 1/6, p* = 1/6 -> (1/9) / (1/9 + 1/18) = 2/3
#   z (1, 2): p* = [0, 1/6 - 2/6, 1] = 0            -> 0 / (0 + 2/6 * 1/3) = 0
#   v (2, 0): p(o|u) = 0                            -> 1
#   w (0, 0): no evidence                           -> neutral 1/2
N_SUCCESS, N_FAILURE = np.array([4]), np.array([2])
COUNTS = {"x": (3, 1), "y": (2, 1), "z": (1, 2), "v": (2, 0), "w": (0, 0)}
BY_HAND = {"x": 4 / 5, "y": 2 / 3, "z": 0.0, "v": 1.0, "w": 0.5}


def posterior(symbol):
    o_success, o_failure = COUNTS[symbol]
    return float(
        bayes.symbol_posterior(np.array([o_success]), np.array([o_failure]), N_SUCCESS, N_FAILURE)[
            0
        ]
    )


def score(*symbols):
    """p(s|O) for O = symbols (6.2), through the same path the learner takes."""
    o_success = np.array([[COUNTS[o][0]] for o in symbols])
    o_failure = np.array([[COUNTS[o][1]] for o in symbols])
    return float(bayes.score(o_success, o_failure, N_SUCCESS[None], N_FAILURE[None])[0])


def test_the_prior_is_the_share_of_successful_tries():
    p_s, p_u = bayes.prior(N_SUCCESS, N_FAILURE)
    assert p_s[0] == pytest.approx(2 / 3) and p_u[0] == pytest.approx(1 / 3)


def test_the_corrected_likelihood_subtracts_the_failures_and_is_clamped():
    p_os, p_ou, p_star = bayes.likelihoods(np.array([3, 1]), np.array([1, 2]), N_SUCCESS, N_FAILURE)
    assert p_os == pytest.approx([3 / 6, 1 / 6])
    assert p_ou == pytest.approx([1 / 6, 2 / 6])
    assert p_star == pytest.approx([1 / 3, 0.0])


@pytest.mark.parametrize("symbol", sorted(COUNTS))
def test_the_posterior_of_one_symbol_matches_the_hand_computation(symbol):
    assert posterior(symbol) == pytest.approx(BY_HAND[symbol])


def test_the_posterior_of_a_set_of_symbols_matches_the_hand_computation():
    # 6.2: (4/5 * 2/3) / (4/5 * 2/3 + 1/5 * 1/3) = 8/9.
    assert score("x", "y") == pytest.approx(8 / 9)
    assert score("x") == pytest.approx(4 / 5)


def test_a_symbol_without_evidence_is_neutral():
    assert score("x", "y", "w") == pytest.approx(score("x", "y"))
    assert score("w") == 0.5


def test_a_symbol_seen_only_with_failures_rules_the_solution_out():
    assert score("x", "z") == 0.0


def test_certain_evidence_both_ways_cancels_to_one_half():
    assert score("v", "z") == 0.5


def test_an_empty_set_of_symbols_scores_one_half():
    empty = np.zeros((0, 1), dtype=int)
    assert float(bayes.score(empty, empty, N_SUCCESS[None], N_FAILURE[None])[0]) == 0.5


def test_a_solution_never_tried_scores_one_half_whatever_it_sees():
    zeros = np.zeros((1, 2), dtype=int)
    scores = bayes.score(
        np.array([[3, 0]]), np.array([[1, 0]]), np.array([[4, 0]]), np.array([[2, 0]])
    )
    assert scores[1] == 0.5 and scores[0] == pytest.approx(4 / 5)
    assert np.all(bayes.score(zeros, zeros, zeros, zeros) == 0.5)


def test_padding_entries_are_ignored():
    o_success = np.array([[3], [2], [7]])
    o_failure = np.array([[1], [1], [0]])
    present = np.array([[True], [True], [False]])
    got = bayes.score(o_success, o_failure, N_SUCCESS[None], N_FAILURE[None], present)
    assert float(got[0]) == pytest.approx(8 / 9)
