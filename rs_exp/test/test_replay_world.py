"""The dataset world's ROS-free part: the attempts it plans and how it answers commands."""

import dataclasses
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # without devel/setup.bash

from en_sim.world_behaviours import Command as Verb  # noqa: E402
from en_sim.world_behaviours import WorldBehaviour  # noqa: E402
from rs_behavior_recovery.solutions import SOLUTIONS, Solution  # noqa: E402
from rs_exp import replay_world  # noqa: E402
from rs_exp.replay_world import (  # noqa: E402
    FAILURE_REASON,
    REASONS,
    Command,
    PlannedAttempt,
    ReplayWorld,
    ReplayWorldError,
    perception_messages,
    plan_attempts,
    truth_record,
)
from rs_exp.reward import RewardModel  # noqa: E402
from rs_exp.scenario import load_scenario  # noqa: E402


@pytest.fixture(scope="module")
def scenario():
    return load_scenario("scenario1")


def entries_of(indices, training=0):
    rows = [SimpleNamespace(kind="failure", index=i) for i in indices]
    return rows + [SimpleNamespace(kind="training", index=j) for j in range(training)]


def test_with_every_situation_the_plan_is_the_scenarios_draw(scenario):
    pool = sorted(s.index for s in scenario.pool)
    plan = plan_attempts(scenario, entries_of(range(2340)), seed=3, attempts=30)
    runs = scenario.draw_runs(1, np.random.default_rng(3), attempts=30)
    assert [a.number for a in plan] == list(range(1, 31))
    assert [a.situation for a in plan] == runs.situation[0].tolist()
    assert all(a.shown == a.situation == a.position and a.shown in pool for a in plan)
    assert [a.label for a in plan] == [runs.labels[s] for s in runs.state[0]]
    assert [SOLUTIONS.index(a.best) for a in plan] == runs.best[0].tolist()


def test_without_a_dataset_the_situations_are_told_as_their_ground_truth_symbols(scenario):
    from en_behavior.ros_perception import symbols
    from rs_exp.situations import build_situations

    plan = plan_attempts(scenario, None, seed=3, attempts=30)
    with_recordings = plan_attempts(scenario, entries_of(range(2340)), seed=3, attempts=30)
    assert plan == with_recordings
    told = perception_messages(None, plan[0], 4.0)
    concepts = build_situations()[plan[0].shown].concepts
    assert list(told) == ["symbols"] and len(symbols(told["symbols"])) == max(len(concepts), 1)


def test_a_small_dataset_replays_a_situation_of_the_same_state(scenario):
    labels = {s.index: scenario.label_of(s) for s in scenario.pool}
    one_each = {}
    for index, label in sorted(labels.items()):
        one_each.setdefault(label, []).append(index)
    held = [indices[k] for indices in one_each.values() for k in (0, 1)]
    entries = entries_of(sorted(held) + [5], training=3)  # 5: not in scenario 1's pool
    plan = plan_attempts(scenario, entries, seed=3, attempts=40)
    assert plan == plan_attempts(scenario, entries, seed=3, attempts=40)  # seeded
    for attempt in plan:
        assert attempt.shown in held and labels[attempt.shown] == attempt.label
        assert entries[attempt.position].index == attempt.shown
        assert attempt.best.value == scenario.best.solutions[attempt.label].value
    assert any(a.shown != a.situation for a in plan)


def test_a_dataset_without_a_state_of_the_scenario_is_refused(scenario):
    balls = [s.index for s in scenario.pool if scenario.label_of(s) == "ball"][:3]
    with pytest.raises(
        ReplayWorldError, match="no failure situation of state '(box|nothing|person)' of scenario1"
    ):
        plan_attempts(scenario, entries_of(balls), seed=0, attempts=50)


# -- the world ----------------------------------------------------------------------------
class Recorder:
    def __init__(self):
        self.events = []

    def perceive(self, attempt, stamp):
        self.events.append(("perceive", attempt.number, stamp))

    def failure(self, command, attempt, stamp):
        self.events.append(("failure", command.id, attempt.label, stamp))

    def status(self, command, state, stamp, reason="", label=""):
        self.events.append(("status", command.behaviour.value, state.value, stamp, reason, label))


DURATION = {
    Solution.CONTINUE: 7.0,
    Solution.PUSH: 10.0,
    Solution.ASK: 10.0,
    Solution.ALTERNATIVE_ROUTE: 15.0,
}


def certain_rewards():
    """SPEC 2's durations without noise, and success whenever it is possible at all."""
    return RewardModel(
        duration=np.array([DURATION[s] for s in SOLUTIONS]),
        noise=np.zeros(len(SOLUTIONS)),
        success=np.ones(len(SOLUTIONS)),
        safe=SOLUTIONS.index(Solution.ALTERNATIVE_ROUTE),
    )


def world_of(*bests, approach=2.0):
    plan = [
        PlannedAttempt(n + 1, 100 + n, 100 + n, n, best.value, best) for n, best in enumerate(bests)
    ]
    recorder = Recorder()
    world = ReplayWorld(
        plan, recorder, certain_rewards(), np.random.default_rng(0), approach=approach, start=0.0
    )
    return world, recorder


def run(world, seconds, step=0.5, commands=()):
    rejected = world.advance(0.0, list(commands))
    for _ in range(round(seconds / step)):
        rejected += world.advance(step)
    return rejected


def fail_once(world, recorder, enter):
    run(world, 2.0, commands=[enter])
    assert recorder.events == [
        ("perceive", 1, 1.0),
        ("failure", enter.id, "continue", 2.0),
        ("status", "enter_room", "failed", 2.0, FAILURE_REASON, "continue"),
    ]
    recorder.events.clear()


ENTER = Command.parse(1, "enter_room", "start", (("entrance", "1"),))


def test_entering_perceives_half_way_and_fails_with_the_state_label():
    world, recorder = world_of(Solution.CONTINUE)
    fail_once(world, recorder, ENTER)
    assert not world.done


def test_continue_starts_enter_room_again_and_lasts_its_drawn_duration():
    world, recorder = world_of(Solution.CONTINUE)
    fail_once(world, recorder, ENTER)
    run(world, 7.0, commands=[ENTER])
    assert recorder.events == [("status", "enter_room", "finished", 9.0, "", "")]
    assert world.done


def test_halt_and_resume_the_recovery_takes_half_the_time_the_resumed_behaviour_the_rest():
    world, recorder = world_of(Solution.CONTINUE, Solution.PUSH)
    fail_once(world, recorder, ENTER)
    run(world, 7.0, commands=[ENTER])
    recorder.events.clear()
    second = Command.parse(2, "enter_room", "start")
    run(world, 2.0, commands=[second])
    recorder.events.clear()
    push = Command.parse(3, "push", "start")
    run(world, 5.0, commands=[Command.parse(2, "enter_room", "halt"), push])
    assert recorder.events == [("status", "push", "finished", 16.0, "", "")]
    run(world, 5.0, commands=[Command.parse(2, "enter_room", "resume")])
    assert recorder.events[-1] == ("status", "enter_room", "finished", 21.0, "", "")
    assert world.done


def test_cancel_and_replace_succeeds_with_the_safe_option():
    world, recorder = world_of(Solution.CONTINUE)
    fail_once(world, recorder, ENTER)
    run(
        world,
        15.0,
        commands=[
            Command.parse(1, "enter_room", "cancel"),
            Command.parse(4, "alternative_route", "start"),
        ],
    )
    assert recorder.events == [("status", "alternative_route", "finished", 17.0, "", "")]


def test_a_solution_other_than_the_best_fails_with_its_reason_and_the_label():
    world, recorder = world_of(Solution.CONTINUE)
    fail_once(world, recorder, ENTER)
    run(
        world,
        10.0,
        commands=[Command.parse(1, "enter_room", "halt"), Command.parse(5, "ask", "start")],
    )
    assert recorder.events == [("status", "ask", "failed", 12.0, REASONS[Solution.ASK], "continue")]
    run(world, 1.0, commands=[Command.parse(6, "push", "start")])  # nothing left to recover from
    assert recorder.events[-1][1:5] == ("push", "failed", 12.0, "nothing to recover from")


def test_after_the_last_attempt_enter_room_succeeds_and_what_it_cannot_do_is_returned():
    world, recorder = world_of()
    resume = Command.parse(9, "push", "resume")
    assert run(world, 2.0, commands=[Command.parse(7, "enter_room", "start"), resume]) == [resume]
    assert recorder.events == [("status", "enter_room", "finished", 2.0, "", "")]
    assert world.done


def test_a_command_is_read_into_enums_and_unknown_text_is_refused_naming_the_known():
    command = Command.parse(4, "alternative_route", "cancel", (("entrance", "2"),))
    assert (command.behaviour, command.command) == (WorldBehaviour.ALTERNATIVE_ROUTE, Verb.CANCEL)
    assert command.behaviour.solution is Solution.ALTERNATIVE_ROUTE
    assert WorldBehaviour.ENTER_ROOM.solution is Solution.CONTINUE
    known = "enter_room, push, ask, alternative_route"
    with pytest.raises(ValueError, match=rf"^unknown behaviour 'grasp' \(known: {known}\)$"):
        Command.parse(9, "grasp", "start")
    with pytest.raises(ValueError, match=r"^unknown command 'pause' \(known: start, halt, "):
        Command.parse(9, "push", "pause")


def test_a_goal_of_enter_room_starts_continues_or_resumes_as_its_failure_stands():
    """What each move_base goal of an instance asks for (the node's action servers)."""
    world, recorder = world_of(Solution.CONTINUE, Solution.PUSH)
    entrance = (("entrance", "1"),)
    first = world.enter_command(1, entrance)
    assert first == Command(1, WorldBehaviour.ENTER_ROOM, Verb.START, entrance)
    fail_once(world, recorder, first)
    assert world.enter_command(1).command is Verb.START  # no solution yet: Continue
    run(world, 7.0, commands=[world.enter_command(1)])
    assert recorder.events == [("status", "enter_room", "finished", 9.0, "", "")]
    recorder.events.clear()
    run(world, 2.0, commands=[world.enter_command(2)])  # a new instance: the next attempt
    assert recorder.events[-1][:3] == ("status", "enter_room", "failed")
    run(world, 5.0, commands=[Command.parse(3, "push", "start")])
    assert world.enter_command(2).command is Verb.RESUME  # after the push
    assert world.enter_command(7).command is Verb.START  # not the instance that failed
    run(world, 5.0, commands=[world.enter_command(2)])
    assert recorder.events[-1] == ("status", "enter_room", "finished", 21.0, "", "")
    assert world.done


def test_outcomes_follow_the_reward_model():
    rewards = RewardModel.from_file()
    bests = [Solution.PUSH] * 300
    plan = [PlannedAttempt(n + 1, 0, 0, 0, "ball", b) for n, b in enumerate(bests)]
    recorder = Recorder()
    world = ReplayWorld(plan, recorder, rewards, np.random.default_rng(1), start=0.0)
    durations, finished = [], 0
    for n in range(300):
        run(world, 2.0, commands=[Command.parse(n, "enter_room", "start")])
        recorder.events.clear()
        start = world.now
        run(
            world,
            20.0,
            commands=[
                Command.parse(n, "enter_room", "cancel"),
                Command.parse(1000 + n, "alternative_route", "start"),
            ],
        )
        ((_, _, state, stamp, _, _),) = recorder.events
        recorder.events.clear()
        finished += state == "finished"
        durations.append(stamp - start)
    assert 10.0 <= min(durations) and max(durations) <= 20.0  # d = 15 +- 5
    assert 0.4 < finished / 300 < 0.6  # p = 0.5, 300 attempts: 4.9 standard errors


# -- what is replayed ---------------------------------------------------------------------
@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    from rs_exp.dataset import Dataset
    from rs_exp.dataset.generate import GenerationOptions, generate

    out = tmp_path_factory.mktemp("dataset")
    generate(GenerationOptions(out, jobs=1, failure_limit=3, training_limit=0, per_bag=4))
    with Dataset.open(out) as dataset:
        yield dataset


def test_the_perception_is_the_recorded_sample_and_its_symbols_at_one_stamp(dataset):
    from rs_exp.dataset.topics import ReplayTopic

    position = 1
    entry = dataset.entries[position]
    attempt = PlannedAttempt(
        1, entry.index, entry.index, position, "box", Solution.ALTERNATIVE_ROUTE
    )
    messages = perception_messages(dataset, attempt, 123.5)
    assert list(messages) == ["symbols", "/tf", *(topic.value for topic in ReplayTopic)]
    assert {m.header.stamp.to_sec() for t, m in messages.items() if t != "/tf"} == {123.5}
    assert {t.header.stamp.to_sec() for t in messages["/tf"].transforms} == {123.5}
    assert "symbols" not in perception_messages(dataset, attempt, 1.0, truth_symbols=False)
    symbols = messages["symbols"]
    assert symbols.sentence == entry.sentence == messages["ground_truth"].sentence
    assert sorted(c.type for c in symbols.concepts) == sorted(c.type for c in entry.truth.concepts)
    assert bytes(messages["camera/rgb/image_raw"].data) == dataset.sample(position).rgb.tobytes()


def test_the_replayed_tf_tree_puts_the_camera_where_the_ground_truth_saw_it(dataset):
    """base_link's concepts (ground truth) are where the entrance frame says they are: the
    planned slot of each concept, within the placement noise, in the entrance's frame."""
    from en_sim import Layout
    from en_sim.config import SimConfig
    from rs_exp.dataset.frames import sample_transforms

    config = SimConfig()
    layout = Layout(config.arena, config.layout)
    checked = 0
    for entry in dataset.entries:
        tree = {t.child_frame_id: t for t in sample_transforms(entry.truth, 0).transforms}
        assert tree["base_link"].header.frame_id == tree["entrance"].header.frame_id == "odom"
        assert tree[entry.truth.frame_id].header.frame_id == "base_link"
        world_robot, world_entrance = (
            _matrix(tree[f].transform) for f in ("base_link", "entrance")
        )
        for placed in entry.truth.placed:
            in_robot = np.array([*placed.pose.position, 1.0])
            x, y = (np.linalg.inv(world_entrance) @ world_robot @ in_robot)[:2]
            slot = layout.concept_offset(placed.concept.location, placed.concept.distance)
            assert abs(x - slot.x) <= 0.26 and abs(y - slot.y) <= 0.26
            checked += 1
    assert checked >= 2


def _matrix(transform):
    from rs_symbol_grounding.messages import transform_matrix

    return transform_matrix(transform)


def test_the_truth_names_the_best_solution_and_the_words_of_the_scene(dataset):
    position = next(i for i, e in enumerate(dataset.entries) if e.truth.concepts)
    entry = dataset.entries[position]
    attempt = PlannedAttempt(4, 7, entry.index, position, "ball", Solution.PUSH)
    record = truth_record(attempt, 9.0, entry.truth)
    assert record["best"] == "push" and record["attempt"] == 4 and record["stamp"] == 9.0
    assert (record["situation"], record["shown"]) == (7, entry.index)
    assert record["sentence"] == entry.sentence
    concept = entry.truth.concepts[0]
    assert {concept.type, concept.colour, concept.location, concept.distance} <= set(
        record["words"]
    )
    assert "thing" in record["words"]  # every type is a thing in the ontology
    assert truth_record(attempt, 9.0)["words"] == []


# -- a brain that died and restarted ------------------------------------------------------
def journaled_world(*bests):
    world, recorder = world_of(*bests)
    outcomes = []
    world.journal = outcomes.append
    return world, recorder, outcomes


def test_a_new_enter_room_instance_abandons_the_pending_failure_instead_of_continuing_it():
    world, recorder, outcomes = journaled_world(Solution.CONTINUE, Solution.PUSH)
    fail_once(world, recorder, ENTER)  # the old brain dies here, its failure pending
    reborn = Command.parse(3_000_000_001, "enter_room", "start", (("entrance", "1"),))
    run(world, 2.0, commands=[reborn])
    assert recorder.events == [
        ("perceive", 2, 3.0),
        ("failure", reborn.id, "push", 4.0),
        ("status", "enter_room", "failed", 4.0, FAILURE_REASON, "push"),
    ], "a new failure of the new instance, not the Continue of the old one"
    assert outcomes == [
        replay_world.Outcome(1, "continue", ENTER.id, 2.0, "", False, 2.0, abandoned=True)
    ]


def test_an_abandoned_recovery_never_reports_its_end_nor_ends_the_next_failure():
    world, recorder, outcomes = journaled_world(Solution.CONTINUE, Solution.PUSH)
    fail_once(world, recorder, ENTER)
    run(world, 1.0, commands=[ENTER])  # Continue chosen: it would end at 9.0
    reborn = Command.parse(3_000_000_001, "enter_room", "start")
    run(world, 3.0, commands=[reborn])  # fails at 5.0
    push = Command.parse(3_000_000_002, "push", "start")
    run(world, 10.0, commands=[Command.parse(reborn.id, "enter_room", "halt"), push])
    statuses = [e for e in recorder.events if e[0] == "status"]
    assert ("status", "enter_room", "finished", 9.0, "", "") not in statuses
    assert statuses[-1] == ("status", "push", "finished", 11.0, "", "")
    assert world.pending is not None and world.pending.enter_id == reborn.id
    assert [(o.attempt, o.solution, o.abandoned) for o in outcomes] == [(1, "continue", True)]


def test_every_reported_end_of_a_recovery_is_journaled_with_the_failures_stamp():
    world, recorder, outcomes = journaled_world(Solution.CONTINUE)
    fail_once(world, recorder, ENTER)
    run(world, 7.0, commands=[ENTER])
    assert outcomes == [replay_world.Outcome(1, "continue", ENTER.id, 2.0, "continue", True, 9.0)]


def test_a_resume_of_an_instance_that_did_not_fail_is_refused():
    world, recorder, outcomes = journaled_world(Solution.PUSH, Solution.PUSH)
    world.plan[0] = dataclasses.replace(world.plan[0], label="continue")
    fail_once(world, recorder, ENTER)
    push = Command.parse(2, "push", "start")
    run(world, 5.0, commands=[Command.parse(1, "enter_room", "halt"), push])
    assert recorder.events[-1] == ("status", "push", "finished", 7.0, "", "")
    stranger = Command.parse(3_000_000_001, "enter_room", "resume")
    assert run(world, 6.0, commands=[stranger]) == [stranger]
    assert outcomes == [] and world.pending is not None
