"""The robot's objects learner: the experiments' decisions, its explanations, its restart."""

import numpy as np
import pytest
from views_doubles import reward_of

from rs_behavior_recovery import registry
from rs_behavior_recovery.methods import method_config
from rs_behavior_recovery.non_symbolic.config import load_non_symbolic_config
from rs_behavior_recovery.non_symbolic.experiments import batch_learner
from rs_behavior_recovery.non_symbolic.objects import ObjectsConfig
from rs_behavior_recovery.non_symbolic.recoverer import NonSymbolicRecoverer
from rs_behavior_recovery.recoverer import FailureContext, choice_generator
from rs_behavior_recovery.solutions import SOLUTIONS

OPTIONS = tuple(solution.value for solution in SOLUTIONS)


def object_situations(per_state=30, seed=0):
    """Four states, each a segment of its own hue in front of the doorway, with up to two
    distractors of any hue beside it; sizes and places jittered. Segment vectors as
    ``objects.py`` writes them: present, hue shares, width, height, sqrt area, fill,
    offset along the wall, distance out from it."""
    config = ObjectsConfig()
    h, size = config.hue_bins, config.slot_size
    rng = np.random.default_rng(seed)
    state = np.repeat(np.arange(4), per_state)
    features = np.zeros((state.size, config.n_features))

    def segment(hue, lateral):
        slot = np.zeros(size)
        slot[0] = 1.0
        slot[1 + hue] = 1.0
        slot[h + 1 : h + 3] = 0.5 + 0.05 * rng.random(2)
        slot[h + 3] = 0.5
        slot[h + 4] = 0.8
        slot[h + 5], slot[h + 6] = lateral, 1.5 + 0.1 * rng.random()
        return slot

    for i, s in enumerate(state):
        slots = [segment(2 * s, 0.05 * rng.standard_normal())]
        for _ in range(rng.integers(0, 3)):
            slots.append(segment(int(rng.integers(0, h)), rng.choice([-1.0, 1.0]) * 0.9))
        for k, slot in enumerate(slots):
            features[i, k * size : (k + 1) * size] = slot
    return features.astype(np.float32).astype(np.float64), state


def objects_config(**overrides):
    return load_non_symbolic_config({**method_config("non_symbolic/objects"), **overrides})


@pytest.mark.parametrize("state_rule", ["evidence", "radius"])
def test_the_robot_and_the_experiments_decide_alike_for_one_seed(state_rule):
    features, state = object_situations(seed=1)
    rng = np.random.default_rng(2)
    best = np.array([1, 2, 0, 3])
    config = objects_config(state_rule=state_rule)
    batch = batch_learner(config, 1, 7, features)
    robot = NonSymbolicRecoverer(config, random_state=7)
    deciding, right = set(), []
    for attempt, situation in enumerate(rng.integers(0, len(features), 150)):
        batch.rng_ = choice_generator(7, attempt)  # the robot's generator per attempt
        action = int(batch.choose(None, np.array([situation]))[0])
        context = FailureContext("enter_room", OPTIONS, observation=features[situation])
        decision = robot.choose(context)
        assert decision.solution == OPTIONS[action], f"attempt {attempt}"
        deciding.add(decision.state.split()[0])
        right.append(action == best[state[situation]])
        reward = reward_of(action, best[state[situation]], rng)
        batch.learn(None, np.array([situation]), np.array([action]), np.array([reward]))
        robot.learn(context, decision, reward)
    np.testing.assert_array_equal(robot.views_.scores_.loss_, batch.loss_)
    for learner, view_batch in zip(robot.views_.learners_, batch.batches_, strict=True):
        assert learner.n_states_ == view_batch.n_states_[0]
    assert np.mean(right[-40:]) > 0.6  # it learns: chance is one in four
    assert deciding <= {"scene", "front", "front_shape"}


def test_the_explanation_names_the_view_its_state_and_the_evidence():
    features, state = object_situations(seed=3)
    robot = registry.create("non_symbolic", method_config("non_symbolic/objects"), random_state=4)
    rng = np.random.default_rng(5)
    first = robot.choose(FailureContext("enter_room", OPTIONS, observation=features[0]))
    assert "a new state 0 (no state I remember has enough evidence near it)" in (first.explanation)
    known = []
    for situation in rng.integers(0, len(features), 80):
        context = FailureContext("enter_room", OPTIONS, observation=features[situation])
        decision = robot.choose(context)
        look = robot._look[1]
        view = robot.views_.views[look.view].value
        assert decision.state == f"{view} state {int(look.states[look.view])}"
        assert f"in view {view} this looks like" in decision.explanation
        if not look.new[look.view]:
            known.append(decision.explanation)
        action = OPTIONS.index(decision.solution)
        robot.learn(context, decision, reward_of(action, state[situation], rng))
    assert any("nearest remembered snapshot" in text and "worked" in text for text in known)


def test_a_restarted_robot_replays_its_experience_into_the_same_choices():
    features, _ = object_situations(seed=6)
    preset = method_config("non_symbolic/objects")
    robot = registry.create("non_symbolic", preset, random_state=5)
    again = registry.create("non_symbolic", preset, random_state=5)
    rng = np.random.default_rng(7)
    for situation in rng.integers(0, len(features), 60):
        context = FailureContext("enter_room", OPTIONS, observation=features[situation])
        decision = robot.choose(context)
        reward = 0.1 * float(rng.random() < 0.5)
        robot.learn(context, decision, reward)
        stored = robot.remembered(context)  # what the store keeps of the snapshot
        replayed = FailureContext("enter_room", (decision.solution,), observation=(stored,))
        again.learn(replayed, decision, reward)  # the store's replay: learn only
    np.testing.assert_array_equal(robot.views_.scores_.loss_, again.views_.scores_.loss_)
    for situation in range(0, len(features), 10):
        probe = FailureContext("enter_room", OPTIONS, observation=features[situation])
        assert robot.choose(probe) == again.choose(probe)


def test_a_camera_snapshot_and_a_new_solution_name_work_on_the_robot():
    colour = np.full((96, 128, 3), 150, dtype=np.uint8)
    colour[30:80, 50:80] = (210, 30, 30)
    depth = np.full((96, 128), 3.5, dtype=np.float32)
    depth[30:80, 50:80] = 1.6
    robot = registry.create("non_symbolic", method_config("non_symbolic/objects"), random_state=1)
    options = (*OPTIONS, "wait")
    context = FailureContext("enter_room", options, observation={"colour": colour, "depth": depth})
    decision = robot.choose(context)
    assert decision.solution in options and "a new state 0" in decision.explanation
    robot.learn(context, decision, 0.1)
    robot.learn(context, type(decision)(solution="wait"), 0.2)
    assert robot.views_.scores_.counts_[0].tries_.shape[2] == len(options)
    assert {row[1] for row in robot.statistics()} == {decision.solution, "wait"}
