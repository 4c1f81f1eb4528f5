"""The live ground-truth recoverer is the batch learner with one run."""

import numpy as np
import pytest
import yaml

from rs_behavior_recovery import registry
from rs_behavior_recovery.ground_truth import (
    GroundTruthBatch,
    GroundTruthConfig,
    GroundTruthRecoverer,
)
from rs_behavior_recovery.ground_truth.exploration import EpsilonGreedy, IntervalEstimation, Naive
from rs_behavior_recovery.recoverer import FailureContext, choice_generator
from rs_behavior_recovery.solutions import SOLUTIONS
from rs_util.config import ConfigError, load_config, to_dict

OPTIONS = tuple(solution.value for solution in SOLUTIONS)
LABELS = ("nothing", "ball", "box", "person")
BEST = {"nothing": "continue", "ball": "push", "box": "alternative_route", "person": "ask"}


def reward_of(label, solution, rng):
    if solution == BEST[label]:
        return 1 / 10 if rng.random() < 0.9 else 0.0
    return 1 / 15 if solution == "alternative_route" and rng.random() < 0.5 else 0.0


@pytest.mark.parametrize("scheme", ["naive", "egreedy", "ie"])
def test_the_single_robot_wrapper_equals_the_batch_core_for_the_same_seed(scheme):
    config = {"exploration": {"scheme": scheme, "n": 10}}
    robot = registry.create("ground_truth", config, random_state=5)
    exploration = {"naive": Naive(10), "egreedy": EpsilonGreedy(), "ie": IntervalEstimation()}
    core = GroundTruthBatch(exploration[scheme], n_runs=1, random_state=5)
    order = np.random.default_rng(1).integers(0, 4, 150)
    rng_robot, rng_core = np.random.default_rng(2), np.random.default_rng(2)
    for attempt, index in enumerate(order):
        # The robot numbers labels as it meets them; the core gets the same numbering,
        # and the random generator the robot draws each choice from.
        label = LABELS[index]
        context = FailureContext("enter_room", OPTIONS, label=label)
        decision = robot.choose(context)
        state = robot.states_[label]
        core.rng_ = choice_generator(5, attempt)
        action = int(core.choose(np.array([state])).action[0])
        assert decision.solution == OPTIONS[action]
        reward = reward_of(label, decision.solution, rng_robot)
        assert reward == reward_of(label, OPTIONS[action], rng_core)
        robot.learn(context, decision, reward)
        core.learn(np.array([state]), np.array([action]), np.array([reward]))


def test_push_is_learned_for_balls_and_explained_within_100_attempts():
    robot = registry.create("ground_truth", {"exploration.scheme": "ie"}, random_state=0)
    rng = np.random.default_rng(0)
    for _ in range(100):
        context = FailureContext("enter_room", OPTIONS, label="ball")
        decision = robot.choose(context)
        robot.learn(context, decision, reward_of("ball", decision.solution, rng))
    decision = robot.choose(FailureContext("enter_room", OPTIONS, label="ball"))
    assert decision.solution == "push"
    assert decision.state == "ball"
    assert "push" in decision.explanation and "'ball'" in decision.explanation
    rows = {(state, solution): n for state, solution, n, _, _ in robot.statistics()}
    assert sum(rows.values()) == 100


def test_only_the_declared_options_are_chosen_and_new_names_become_actions():
    robot = GroundTruthRecoverer(random_state=3)
    for _ in range(20):
        context = FailureContext("grasp", ("retry", "push"), label="cup")
        decision = robot.choose(context)
        assert decision.solution in ("retry", "push")
        robot.learn(context, decision, 0.1)


def test_a_context_without_a_label_is_rejected():
    with pytest.raises(ValueError):
        GroundTruthRecoverer().choose(FailureContext("enter_room", OPTIONS))


def test_the_registry_rejects_unknown_names_and_config_keys():
    with pytest.raises(ValueError, match="unknown recoverer"):
        registry.create("telepathy")
    with pytest.raises(ConfigError, match="exploration.epsilom"):
        registry.create("ground_truth", {"exploration": {"epsilom": 0.1}})
    with pytest.raises(ConfigError, match="exploration.scheme"):
        registry.create("ground_truth", {"exploration": {"scheme": "softmax"}})


def test_the_shipped_yaml_holds_the_schema_defaults():
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "config" / "ground_truth.yaml"
    assert load_config(GroundTruthConfig, path) == GroundTruthConfig()
    assert yaml.safe_load(path.read_text()) == to_dict(GroundTruthConfig())
