"""The live demo's world in the physics: detection, and what each recovery does.

A scripted brain sends the commands the real one would (docs/architecture.md) straight
into `ArenaWorld`; every situation is one of scenario 1's seeded draw.
"""

import math

import pytest

from en_sim.live.config import load_config
from en_sim.live.world import ArenaWorld, FailureNotice, Report, Said
from en_sim.world_behaviours import BehaviourState, WorldBehaviour, behaviour_of, command_of

SEED = 3
FINISHED, FAILED = BehaviourState.FINISHED, BehaviourState.FAILED


def send(world, id, behaviour, command, parameters):
    """A command by its names, as a recovery goal reaches the world."""
    world.command(id, behaviour_of(behaviour), command_of(command), parameters)


def make_world(**overrides):
    values = {
        "episode.failures": "rs_exp.arena_failures:ScenarioFailures",
        "episode.seed": SEED,
        "episode.attempts": 40,
        **overrides,
    }
    return ArenaWorld(load_config(values)).setup()


def first_attempt_with(world, label):
    labels = [world.failures[attempt].label for attempt in range(len(world.failures))]
    return labels.index(label)


def run_until_ended(world, id, limit=90.0):
    """Tick until instance `id` finishes or fails; its report and everything sent."""
    began, seen = world.now, []
    while world.now - began < limit:
        world.tick()
        for item in world.take_outbox():
            seen.append(item)
            if isinstance(item, Report) and item.id == id and item.state in (FINISHED, FAILED):
                return item, seen
    raise AssertionError(f"instance {id} did not end within {limit} s")


def fail_at(world, label, entrance="2"):
    """Start the episode of the first `label` situation; returns its failure report."""
    world.next_attempt = first_attempt_with(world, label)
    send(world, 1, "enter_room", "start", {"entrance": entrance})
    report, seen = run_until_ended(world, 1)
    assert report.state is FAILED
    return report, seen


def recover(world, solution, entrance="2"):
    """What the brain does for `solution` after the failure of instance 1."""
    if solution == "continue":
        send(world, 1, "enter_room", "start", {"entrance": entrance})
        return run_until_ended(world, 1)
    if solution in ("push", "ask"):
        send(world, 1, "enter_room", "halt", {})
        send(world, 2, solution, "start", {"entrance": entrance})
        report, seen = run_until_ended(world, 2)
        if report.state is FAILED:
            return report, seen
        send(world, 1, "enter_room", "resume", {})
        resumed, more = run_until_ended(world, 1)
        return resumed, seen + more
    send(world, 1, "enter_room", "cancel", {})
    send(world, 2, "alternative_route", "start", {"entrance": entrance, "entrances": "1,2,3"})
    return run_until_ended(world, 2, limit=120.0)


@pytest.fixture
def world():
    w = make_world(**{"episode.other_entrance_blocked": 0.0})
    yield w
    w.close()


def test_enter_room_stops_in_front_of_a_ball_and_fails_with_its_label(world):
    report, seen = fail_at(world, "ball")
    assert report.label == "ball" and report.reason == "the entrance is blocked"
    notice = next(item for item in seen if isinstance(item, FailureNotice))
    assert notice.best == "push" and notice.stamp == report.stamp
    robot, ball = world.sim.robot_pose(), world.sim.object_poses()["ball"]
    gap = math.dist((robot.x, robot.y), (ball.x, ball.y))
    assert 0.9 < gap < 1.6, "stopped short of the ball, without touching it"


def test_a_pushed_ball_rolls_away_and_the_resumed_enter_room_gets_in(world):
    fail_at(world, "ball")
    before = world.sim.object_poses()["ball"]
    report, _ = recover(world, "push")
    after = world.sim.object_poses()["ball"]
    assert report.state is FINISHED and report.behaviour is WorldBehaviour.ENTER_ROOM
    assert math.dist((before.x, before.y), (after.x, after.y)) > 1.0
    assert world.episode.success is True and world.episode.chosen == "push"


def test_a_box_does_not_move_when_pushed(world):
    fail_at(world, "box")
    before = world.sim.object_poses()["box"]
    report, _ = recover(world, "push")
    after = world.sim.object_poses()["box"]
    assert report.state is FAILED and report.behaviour is WorldBehaviour.PUSH
    assert report.reason == "the obstacle did not move when pushed" and report.label == "box"
    assert math.dist((before.x, before.y), (after.x, after.y)) < 0.05


def test_a_person_asked_to_step_aside_does_and_the_way_is_free():
    world = make_world(**{"episode.person_complies": 1.0})
    fail_at(world, "person")
    before = world.sim.object_poses()["person"]
    report, seen = recover(world, "ask")
    after = world.sim.object_poses()["person"]
    said = [item.sentence for item in seen if isinstance(item, Said)]
    assert said and "step aside" in said[0]
    assert report.state is FINISHED and report.behaviour is WorldBehaviour.ENTER_ROOM
    assert math.dist((before.x, before.y), (after.x, after.y)) > 1.0


def test_an_unwilling_person_and_a_box_do_not_give_way_when_asked():
    world = make_world(**{"episode.person_complies": 0.0})
    fail_at(world, "person")
    report, _ = recover(world, "ask")
    assert report.state is FAILED and report.reason == "nobody gave way"
    fail_box = make_world()
    fail_at(fail_box, "box")
    assert recover(fail_box, "ask")[0].state is FAILED


def test_only_a_request_to_make_way_moves_a_person():
    world = make_world(**{"episode.person_complies": 1.0})
    fail_at(world, "person")
    assert world.hear("The entrance is blocked. I will ask, because I have not tried it.") == []
    assert world.hear("Please make way.") == ["person"]


def test_continue_gets_in_once_the_passer_by_has_walked_on():
    world = make_world(**{"episode.passer_by_leaves": 1.0})
    report, _ = fail_at(world, "nothing")
    assert report.label == "nothing"
    resumed, _ = recover(world, "continue")
    assert resumed.state is FINISHED


def test_continue_fails_again_in_front_of_a_box(world):
    fail_at(world, "box")
    report, _ = recover(world, "continue")
    assert report.state is FAILED and report.label == "box"


def test_the_alternative_route_enters_by_another_free_entrance(world):
    fail_at(world, "box")
    report, _ = recover(world, "alternative_route")
    assert report.state is FINISHED and world.episode.target in ("west", "east")
    inside = world.sim.robot_pose()
    assert max(abs(inside.x), abs(inside.y)) < 3.0, "ends inside the room"


def test_the_alternative_route_fails_when_the_other_entrance_is_blocked_too():
    world = make_world(**{"episode.other_entrance_blocked": 1.0})
    fail_at(world, "box")
    report, _ = recover(world, "alternative_route")
    assert report.state is FAILED and report.reason == "the other entrance is blocked too"


def test_the_same_seed_gives_the_same_physics_whatever_the_idle_time():
    poses = []
    for idle_ticks in (0, 7):
        world = make_world()
        fail_at(world, "ball")
        for _ in range(idle_ticks):  # the brain takes longer to decide: time passes...
            world.tick()
        recover(world, "push")
        poses.append((world.sim.robot_pose(), world.sim.object_poses()))  # ...physics not
        world.close()
    assert poses[0] == poses[1]


def test_bad_commands_are_refused_with_a_reason(world):
    with pytest.raises(ValueError, match="unknown behaviour"):
        send(world, 5, "dance", "start", {})
    with pytest.raises(ValueError, match="never started"):
        send(world, 6, "push", "resume", {})
    with pytest.raises(ValueError, match="unknown entrance"):
        send(world, 7, "enter_room", "start", {"entrance": "north"})
    with pytest.raises(ValueError, match="finite"):
        world.drive_manual(math.nan, 0.0)


def test_cmd_vel_drives_only_while_no_behaviour_does(world):
    start = world.sim.robot_pose()
    assert world.drive_manual(0.3, 0.0)
    for _ in range(5):
        world.tick()
    moved = world.sim.robot_pose()
    assert math.dist((start.x, start.y), (moved.x, moved.y)) > 0.05
    send(world, 1, "enter_room", "start", {"entrance": "2"})
    assert not world.drive_manual(0.3, 0.0)


def time_to_recover(label, solution):
    world = make_world(
        **{
            "episode.person_complies": 1.0,
            "episode.passer_by_leaves": 1.0,
            "episode.other_entrance_blocked": 0.0,
        }
    )
    report, _ = fail_at(world, label)
    end, _ = recover(world, solution)
    world.close()
    assert end.state is FINISHED, f"{solution} gets in past {label}"
    return end.stamp - report.stamp


@pytest.mark.parametrize(
    "label, best, slower",
    [
        ("nothing", "continue", ("push", "ask")),
        ("ball", "push", ("alternative_route",)),
        ("person", "ask", ("alternative_route",)),
    ],
)
def test_the_best_solution_is_the_quickest_way_in(label, best, slower):
    # Thesis 3.8.1's durations: continue 7 s, push and ask 10 s, the alternative 15 s+.
    quickest = time_to_recover(label, best)
    for other in slower:
        assert time_to_recover(label, other) > 1.2 * quickest


def test_the_sensor_frames_sit_where_the_urdf_puts_them(world):
    frames = world.sensor_frames(("laser_link", "top_camera_rgb_optical_frame"))
    (x, y, z), _ = frames["laser_link"]
    assert x == pytest.approx(0.24, abs=0.03) and y == pytest.approx(0, abs=1e-3)
    assert z == pytest.approx(0.28, abs=0.03)
    assert frames["top_camera_rgb_optical_frame"][0][2] == pytest.approx(1.19, abs=0.03)


def test_a_new_brains_enter_room_ends_what_a_dead_brain_left_running(world):
    fail_at(world, "box")
    send(world, 1, "enter_room", "halt", {})
    send(world, 2, "push", "start", {"entrance": "2"})  # the brain dies while it pushes
    world.tick()
    world.take_outbox()
    reborn = 3_000_000_001
    send(world, reborn, "enter_room", "start", {"entrance": "2"})
    assert set(world.instances) == {reborn}, "the push no longer drives"
    report, seen = run_until_ended(world, reborn)
    assert report.id == reborn
    assert not [item for item in seen if isinstance(item, Report) and item.id in (1, 2)]


def test_with_speech_a_person_hears_the_spoken_ask_through_the_recogniser():
    world = make_world(**{"episode.person_complies": 1.0, "recovery.speech": True})
    fail_at(world, "person")
    assert world.hear("I will push, because a box blocks the entrance.") == []
    report, _ = recover(world, "ask")
    assert report.state is FINISHED and report.behaviour is WorldBehaviour.ENTER_ROOM


def test_an_attempt_staged_for_move_base_fails_and_ends_with_its_results(world):
    """`~next_attempt` builds the failure and puts RITA at its start; move_base's abort is
    the failure (the event names the brain's instance, with the label), the first goal after
    it is the choice to continue, and that goal's end is the outcome."""
    world.next_attempt = first_attempt_with(world, "ball")
    world.stage(7, "2")
    episode = world.episode
    assert episode.entrance == "south" and episode.label == "ball" and "ball" in world.sim.obstacles
    start, stand = world.sim.robot_pose(), world.layout.stand_pose(1)
    assert math.dist((start.x, start.y), (stand.x, stand.y)) < 2.0, "near the south stand pose"
    world.navigation_ended(False, True, "blocked: something 0.81 m ahead stayed in the way")
    notice = next(item for item in world.take_outbox() if isinstance(item, FailureNotice))
    assert (notice.id, notice.label, notice.best) == (7, "ball", "push")
    assert notice.parameters == {"entrance": "2"} and episode.failed_at == world.now
    world.navigation_ended(False, True, "blocked: again")  # a second abort: no new failure
    assert not any(isinstance(item, FailureNotice) for item in world.take_outbox())
    assert episode.chosen is None and episode.success is None
    world.navigation_started()
    world.navigation_ended(True, False, "arrived")
    assert episode.chosen == "continue" and episode.success is True


def test_a_recovery_after_a_staged_failure_is_the_choice_and_a_preempted_goal_tells_nothing(world):
    world.next_attempt = first_attempt_with(world, "box")
    world.stage(7, "south")
    world.navigation_ended(False, False, "")  # preempted before the failure
    assert world.episode.failed_at is None
    world.navigation_ended(False, True, "blocked: ...")
    send(world, 100, "push", "start", {"entrance": "2"})
    assert world.episode.chosen == "push"
    send(world, 100, "push", "cancel", {})
    world.navigation_started()  # the resumed task's goal: the choice stays push
    world.navigation_ended(False, True, "blocked: ...")
    assert world.episode.chosen == "push" and world.episode.success is False
    with pytest.raises(ValueError, match="unknown entrance"):
        world.stage(8, "north")
