"""A young discovered state guided by its kin (non_symbolic/kin.py)."""

import numpy as np
import pytest

from rs_behavior_recovery.ground_truth.action_values import ArmStatistics
from rs_behavior_recovery.ground_truth.exploration import Reason, Selection
from rs_behavior_recovery.ground_truth.exploration.base import code
from rs_behavior_recovery.methods import method_config
from rs_behavior_recovery.non_symbolic.config import load_non_symbolic_config
from rs_behavior_recovery.non_symbolic.experiments import batch_learner
from rs_behavior_recovery.non_symbolic.kin import (
    kin_source,
    preferred,
    settled_best,
    success_rate,
    with_kin,
)
from rs_behavior_recovery.non_symbolic.recoverer import NonSymbolicRecoverer
from rs_behavior_recovery.recoverer import FailureContext, choice_generator
from rs_behavior_recovery.solutions import SOLUTIONS

OPTIONS = [solution.value for solution in SOLUTIONS]


def arms_of(*rows):
    """Arm statistics from rows of (successes, failures) per action, each success 0.1."""
    count = np.array([[s + f for s, f in row] for row in rows])
    total = np.array([[0.1 * s for s, _ in row] for row in rows])
    return ArmStatistics(count, total, total * 0.1)


def fragmented_situations(per_state=100, seed=0):
    """Four states, each one colour class whose pixels are shared between two depth bins
    at random: a radius of 0.06 splits each into many fragments in the joint view."""
    rng = np.random.default_rng(seed)
    state = np.repeat(np.arange(4), per_state)
    near = rng.random(state.size)
    shares = np.zeros((state.size, 10, 4))
    shares[np.arange(state.size), state, 0] = 0.2 * near
    shares[np.arange(state.size), state, 1] = 0.2 * (1 - near)
    vectors = np.sqrt(shares).reshape(state.size, 40)
    return np.concatenate([vectors, vectors], axis=1), state


def test_the_settled_best_and_the_success_rate_come_from_the_sums():
    arms = arms_of([(0, 1), (3, 1), (1, 1), (0, 0)], [(0, 1), (0, 0), (0, 0), (0, 0)])
    np.testing.assert_array_equal(settled_best(arms), [1, -1])
    np.testing.assert_array_equal(settled_best(arms, tries=5), [-1, -1])
    np.testing.assert_allclose(success_rate(arms)[0], [0.0, 0.75, 0.5, 0.0])


def test_the_kin_record_fills_the_untried_solutions_only_where_the_bests_agree():
    source = arms_of(*[[(0, 2), (9, 1), (0, 2), (3, 3)]] * 3)
    own = arms_of(
        [(0, 0), (1, 0), (0, 0), (0, 0)],  # agrees: the untried take one try each
        [(0, 0), (0, 0), (0, 0), (1, 0)],  # its best is the safe one: no
        [(0, 0), (0, 1), (0, 0), (0, 0)],  # nothing settled yet: no
    )
    out = with_kin(own, source, np.ones(3, bool), tries=3, rate=0.75)
    np.testing.assert_array_equal(out.count, [[1, 1, 1, 1], *own.count[1:]])
    np.testing.assert_allclose(out.mean[0], [0.0, 0.1, 0.0, 0.05])
    unreliable = arms_of(*[[(0, 2), (2, 2), (0, 2), (3, 3)]] * 3)  # best succeeds half
    assert (with_kin(own, unreliable, np.ones(3, bool), 3, 0.75).count == own.count).all()


def test_the_source_is_the_other_views_settled_state_else_the_parent():
    settled = arms_of([(0, 1), (0, 0), (2, 0), (0, 0)])
    young = arms_of([(0, 1), (0, 0), (0, 0), (0, 0)])
    parent = arms_of([(0, 0), (0, 0), (0, 0), (5, 0)])
    has = np.array([True])
    source, found = kin_source([young, settled], [parent, parent], [has, has], np.array([0]))
    assert found[0] and settled_best(source)[0] == 2
    source, found = kin_source([young, young], [parent, parent], [has, has], np.array([0]))
    assert found[0] and settled_best(source)[0] == 3
    _, found = kin_source([young, young], [parent, parent], [~has, ~has], np.array([0]))
    assert not found[0]


def test_the_kin_best_comes_first_among_the_untried():
    arms = arms_of([(0, 1), (0, 0), (0, 0), (0, 0)], [(0, 1), (0, 0), (0, 0), (0, 0)])
    source = arms_of(*[[(0, 1), (0, 1), (4, 0), (0, 0)]] * 2)
    untried, greedy = code(Reason.UNTRIED), code(Reason.GREEDY)
    selection = Selection(np.array([1, 1]), np.array([untried, greedy]), np.full(2, np.nan))
    out = preferred(selection, arms, source, np.ones(2, bool))
    np.testing.assert_array_equal(out.action, [2, 1])  # a greedy choice stays
    closed = np.array([[True, True, False, True]] * 2)
    assert preferred(selection, arms, source, np.ones(2, bool), closed).action[0] == 1


def test_kin_lifts_a_fragmented_view_over_many_runs():
    """The joint view alone splits each state into many fragments
    (:func:`fragmented_situations`); the nearest remembered snapshot of a new fragment is
    of its own state."""
    features, state = fragmented_situations()
    best = np.array([1, 2, 0, 1])
    finals = {}
    for kin in (False, True):
        settings = {
            **method_config("non_symbolic/views"),
            "views": "joint",
            "radius": 0.06,
            "kin": kin,
        }
        batch = batch_learner(load_non_symbolic_config(settings), 300, 3, features)
        draws = np.random.default_rng(4)
        hits = []
        for _ in range(80):
            situation = draws.integers(0, state.size, 300)
            action = batch.choose(None, situation)
            good = action == best[state[situation]]
            p = np.where(good, 0.9, np.where(action == 3, 0.5, 0.0))
            batch.learn(None, situation, action, np.where(draws.random(300) < p, 0.1, 0.0))
            hits.append(good)
        finals[kin] = float(np.mean(hits[-40:]))
    assert finals[True] > finals[False] + 0.02, finals


@pytest.mark.parametrize("views", ["joint", "joint+door_near"])
def test_the_robot_and_the_experiments_take_the_kin_alike(views):
    features, state = fragmented_situations(per_state=30, seed=2)
    best = np.array([1, 2, 0, 1])
    taken = {}
    for kin in (True, False):
        settings = {**method_config("non_symbolic/views"), "views": views, "kin": kin}
        config = load_non_symbolic_config(settings)
        batch = batch_learner(config, 1, 7, features)
        robot = NonSymbolicRecoverer(config, random_state=7)
        rng = np.random.default_rng(3)
        actions = []
        for attempt, situation in enumerate(rng.integers(0, len(features), 120)):
            batch.rng_ = choice_generator(7, attempt)  # the robot's generator per attempt
            action = int(batch.choose(None, np.array([situation]))[0])
            context = FailureContext("enter_room", OPTIONS, observation=features[situation])
            decision = robot.choose(context)
            assert decision.solution == OPTIONS[action], f"attempt {attempt}"
            good = action == best[state[situation]]
            p = 0.9 if good else 0.5 if action == 3 else 0.0
            reward = 0.1 if rng.random() < p else 0.0
            batch.learn(None, np.array([situation]), np.array([action]), np.array([reward]))
            robot.learn(context, decision, reward)
            actions.append(action)
        np.testing.assert_array_equal(robot.views_.scores_.loss_, batch.loss_)
        taken[kin] = np.array(actions)
    assert (taken[True] != taken[False]).sum() >= 5  # the kin decided some of them
