"""States discovered from snapshots: assignment, both paths alike, learning (seeded)."""

import numpy as np
import pytest

from rs_behavior_recovery import registry
from rs_behavior_recovery.methods import method_config
from rs_behavior_recovery.non_symbolic.config import load_non_symbolic_config
from rs_behavior_recovery.non_symbolic.discovery import discovered_states
from rs_behavior_recovery.non_symbolic.experiments import batch_learner
from rs_behavior_recovery.non_symbolic.recoverer import NonSymbolicRecoverer
from rs_behavior_recovery.recoverer import FailureContext, choice_generator
from rs_behavior_recovery.solutions import SOLUTIONS, Solution

OPTIONS = tuple(solution.value for solution in SOLUTIONS)
SAFE = SOLUTIONS.index(Solution.ALTERNATIVE_ROUTE)
CONFIG = load_non_symbolic_config(method_config("non_symbolic/discovery"))


def reward_of(action, best, rng):
    """SPEC 2 in a few lines: the best succeeds with 0.9, the safe option with 0.5."""
    p = 0.9 if action == best else 0.5 if action == SAFE else 0.0
    duration = (7.0, 10.0, 10.0, 15.0)[action] + rng.uniform(-2.5, 2.5)
    return 1.0 / duration if rng.random() < p else 0.0


def situations(n_states=4, per_state=30, seed=0, spread=0.005):
    """Stand-in features (40 values) of ``n_states`` states: tight clusters 0.5 apart."""
    rng = np.random.default_rng(seed)
    centres = 0.5 * np.eye(n_states, 40)
    state = np.repeat(np.arange(n_states), per_state)
    return centres[state] + spread * rng.standard_normal((state.size, 40)), state


def test_the_nearest_snapshot_within_the_radius_gives_the_state():
    distance = np.array([[0.3, 0.05, 0.2], [0.3, 0.5, 0.2]])
    states = np.array([[0, 1, 2], [0, 1, 2]])
    state, new = discovered_states(distance, states, np.array([3, 3]), radius=0.1)
    assert state.tolist() == [1, 3] and new.tolist() == [False, True]
    first, new = discovered_states(np.empty((2, 0)), np.empty((2, 0), int), np.zeros(2, int), 0.1)
    assert first.tolist() == [0, 0] and new.all()


def test_the_robot_and_the_experiments_decide_alike_for_one_seed():
    features, state = situations(seed=1)
    rng = np.random.default_rng(2)
    order = rng.integers(0, len(features), 150)
    best = np.array([1, 2, 0, 3])
    batch = batch_learner(CONFIG, 1, 7, features)
    robot = NonSymbolicRecoverer(CONFIG, random_state=7)
    for attempt, situation in enumerate(order):
        batch.rng_ = choice_generator(7, attempt)  # the robot's generator per attempt
        action = int(batch.choose(None, np.array([situation]))[0])
        context = FailureContext("enter_room", OPTIONS, observation=features[situation])
        decision = robot.choose(context)
        assert decision.solution == OPTIONS[action], f"attempt {attempt}"
        reward = reward_of(action, best[state[situation]], rng)
        batch.learn(None, np.array([situation]), np.array([action]), np.array([reward]))
        robot.learn(context, decision, reward)
    assert robot.discovery_.n_states_ == batch.n_states_[0] == 4


def test_a_restarted_robot_replays_its_experience_into_the_same_states():
    features, state = situations(seed=3)
    robot = registry.create("non_symbolic", method_config("non_symbolic/discovery"), random_state=5)
    again = registry.create("non_symbolic", method_config("non_symbolic/discovery"), random_state=5)
    rng = np.random.default_rng(4)
    for situation in rng.integers(0, len(features), 40):
        context = FailureContext("enter_room", OPTIONS, observation=features[situation])
        decision = robot.choose(context)
        robot.learn(context, decision, 0.1)
        again.learn(
            FailureContext("enter_room", OPTIONS, observation=features[situation]), decision, 0.1
        )
    probe = FailureContext("enter_room", OPTIONS, observation=features[0])
    assert robot.choose(probe) == again.choose(probe)
    assert "kind" in robot.choose(probe).state


def test_discovered_states_learn_each_state_s_best_solution():
    # 200 seeded runs of 120 attempts over four states: late decisions pick the best.
    features, state = situations(seed=5)
    runs, attempts = 200, 120
    rng = np.random.default_rng(6)
    best = rng.integers(0, 4, (runs, 4))
    batch = batch_learner(CONFIG, runs, 8, features)
    hits = []
    for _ in range(attempts):
        situation = rng.integers(0, len(features), runs)
        truth = best[np.arange(runs), state[situation]]
        action = batch.choose(None, situation)
        hits.append(action == truth)
        rewards = np.array([reward_of(a, b, rng) for a, b in zip(action, truth, strict=True)])
        batch.learn(None, situation, action, rewards)
    late = np.mean(hits[-20:])
    assert late > 0.75, late
    assert np.median(batch.n_states_) == 4


def test_bad_discovery_settings_are_refused():
    with pytest.raises(ValueError, match="radius"):
        load_non_symbolic_config({"rule": "discovered_states", "radius": 0.0})
    with pytest.raises(ValueError, match="pool_k"):
        load_non_symbolic_config({"pool_k": -1})
