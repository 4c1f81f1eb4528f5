"""The robot's views learner: the experiments' decisions, its explanations, its restart."""

import pathlib
import re

import numpy as np
import pytest
import yaml
from views_doubles import reward_of, situations

from rs_behavior_recovery import registry
from rs_behavior_recovery.methods import method_config
from rs_behavior_recovery.non_symbolic.config import load_non_symbolic_config
from rs_behavior_recovery.non_symbolic.experiments import batch_learner
from rs_behavior_recovery.non_symbolic.recoverer import NonSymbolicRecoverer
from rs_behavior_recovery.recoverer import FailureContext, choice_generator
from rs_behavior_recovery.solutions import SOLUTIONS
from rs_util.config import dotted_keys

OPTIONS = tuple(solution.value for solution in SOLUTIONS)
CONFIG_FILE = pathlib.Path(__file__).resolve().parents[1] / "config" / "views.yaml"
EXPLANATION = re.compile(
    r"I will (?P<solution>[a-z ]+?)(, because| to explore, a random choice:) in view "
    r"(?P<view>\w+) this looks like (a new )?state (?P<state>\d+) \((nearest remembered "
    r"snapshot (?P<distance>[\d.]+) away|nothing I remember within [\d.]+)\), where "
    r"(it worked (?P<successes>\d+) of (?P<tries>\d+) times|I have not tried it yet)"
)


def config_of(views):
    return load_non_symbolic_config({**method_config("non_symbolic/views"), "views": views})


@pytest.mark.parametrize("views", ["hue+near_hue", "near_hue+hue", "joint+depth+hue"])
def test_the_robot_and_the_experiments_decide_alike_for_one_seed(views):
    features, state = situations(seed=1)
    rng = np.random.default_rng(2)
    best = np.array([1, 2, 0, 3])
    config = config_of(views)
    batch = batch_learner(config, 1, 7, features)
    robot = NonSymbolicRecoverer(config, random_state=7)
    deciding = set()
    for attempt, situation in enumerate(rng.integers(0, len(features), 150)):
        batch.rng_ = choice_generator(7, attempt)  # the robot's generator per attempt
        action = int(batch.choose(None, np.array([situation]))[0])
        context = FailureContext("enter_room", OPTIONS, observation=features[situation])
        decision = robot.choose(context)
        assert decision.solution == OPTIONS[action], f"attempt {attempt}"
        deciding.add(decision.state.split()[0])
        reward = reward_of(action, best[state[situation]], rng)
        batch.learn(None, np.array([situation]), np.array([action]), np.array([reward]))
        robot.learn(context, decision, reward)
    np.testing.assert_array_equal(robot.views_.scores_.loss_, batch.loss_)
    for learner, view_batch in zip(robot.views_.learners_, batch.batches_, strict=True):
        assert learner.n_states_ == view_batch.n_states_[0]
    if views == "near_hue+hue":  # near_hue decides first, then hue predicts better
        assert deciding == {"near_hue", "hue"}


def test_the_explanation_names_the_view_its_state_and_the_counts_that_decided():
    features, state = situations(seed=3)
    robot = registry.create("non_symbolic", method_config("non_symbolic/views"), random_state=4)
    rng = np.random.default_rng(5)
    seen = set()
    for situation in rng.integers(0, len(features), 120):
        context = FailureContext("enter_room", OPTIONS, observation=features[situation])
        decision = robot.choose(context)
        match = EXPLANATION.fullmatch(decision.explanation.rstrip("."))
        if match is None:  # a greedy choice ends with its mean reward
            match = EXPLANATION.match(decision.explanation)
        assert match, decision.explanation
        look = robot._look[1]
        view = robot.views_.views[look.view].value
        assert match["solution"] == decision.solution.replace("_", " ")
        assert match["view"] == view and decision.state == f"{view} state {match['state']}"
        assert int(match["state"]) == look.states[look.view]
        action = OPTIONS.index(decision.solution)
        arms = robot.views_.arms(look)
        tries = int(match["tries"] or 0)
        assert tries == arms.count[0, action]
        if tries:
            assert int(match["successes"]) == round(arms.total[0, action] / 0.1)
        if match["distance"]:
            assert float(match["distance"]) == pytest.approx(look.distance[look.view], abs=5e-4)
        seen.add(("random" in decision.explanation, tries > 0, "new" in decision.explanation))
        robot.learn(context, decision, reward_of(action, state[situation] % 4, rng))
    assert (False, True, False) in seen and (False, False, True) in seen


def test_a_restarted_robot_replays_its_experience_into_the_same_choices():
    features, _ = situations(seed=6)
    robot = registry.create("non_symbolic", method_config("non_symbolic/views"), random_state=5)
    again = registry.create("non_symbolic", method_config("non_symbolic/views"), random_state=5)
    rng = np.random.default_rng(7)
    for situation in rng.integers(0, len(features), 60):
        context = FailureContext("enter_room", OPTIONS, observation=features[situation])
        decision = robot.choose(context)
        reward = 0.1 * float(rng.random() < 0.5)
        robot.learn(context, decision, reward)
        replayed = FailureContext(
            "enter_room", (decision.solution,), observation=features[situation]
        )
        again.learn(replayed, decision, reward)  # the store's replay: learn only
    np.testing.assert_array_equal(robot.views_.scores_.loss_, again.views_.scores_.loss_)
    for situation in range(0, len(features), 10):
        probe = FailureContext("enter_room", OPTIONS, observation=features[situation])
        assert robot.choose(probe) == again.choose(probe)


def test_a_snapshot_and_a_new_solution_name_work_on_the_robot():
    colour = np.zeros((48, 64, 3), dtype=np.uint8)
    colour[..., 0] = 200
    depth = np.full((48, 64), 1.5, dtype=np.float32)
    robot = registry.create("non_symbolic", method_config("non_symbolic/views"), random_state=1)
    options = (*OPTIONS, "wait")
    context = FailureContext("enter_room", options, observation={"colour": colour, "depth": depth})
    decision = robot.choose(context)
    assert decision.solution in options and "a new state 0" in decision.explanation
    robot.learn(context, decision, 0.1)
    robot.learn(context, type(decision)(solution="wait"), 0.2)
    assert robot.views_.scores_.counts_[0].tries_.shape[2] == len(options)
    assert {row[1] for row in robot.statistics()} == {decision.solution, "wait"}


def test_views_yaml_holds_the_tuned_preset():
    preset = method_config("non_symbolic/views")
    written = dotted_keys(yaml.safe_load(CONFIG_FILE.read_text()))
    assert {key: written.get(key) for key in preset} == preset
    assert load_non_symbolic_config(CONFIG_FILE) == load_non_symbolic_config(preset)
