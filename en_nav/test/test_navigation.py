"""The controller and the blocked rule, on a kinematic differential base stepped at 10 Hz."""

import math

import pytest

from en_nav import NavConfig, Navigation, Outcome, Pose, corridor_distance, load_config

PERIOD = 0.1


def drive(navigation, pose, ahead=lambda pose, t: math.inf, seconds=60.0):
    """Step `navigation` on a unicycle until it ends; (outcome, pose, time, steps)."""
    t, steps = 0.0, []
    while t < seconds:
        step = navigation.step(pose, ahead(pose, t), t)
        steps.append(step)
        if step.outcome is not Outcome.DRIVING:
            return step, pose, t, steps
        yaw = pose.yaw + step.angular * PERIOD
        mid = pose.yaw + step.angular * PERIOD / 2.0
        pose = Pose(
            pose.x + step.linear * PERIOD * math.cos(mid),
            pose.y + step.linear * PERIOD * math.sin(mid),
            math.atan2(math.sin(yaw), math.cos(yaw)),
        )
        t = round(t + PERIOD, 9)
    raise AssertionError(f"still driving after {seconds} s at {pose}")


def wall_at(x_wall):
    """What the laser sees ahead of a robot heading +x towards a wall at x = x_wall."""
    return lambda pose, t: x_wall - pose.x if abs(pose.yaw) < 0.3 else math.inf


def test_the_robot_arrives_at_a_pose_ahead_within_the_tolerances():
    config = NavConfig()
    step, pose, t, _ = drive(Navigation(Pose(4.0, 0.5, 0.3), config), Pose(0.0, 0.0, 0.0))
    assert step.outcome is Outcome.ARRIVED and step.reason == ""
    assert math.hypot(pose.x - 4.0, pose.y - 0.5) <= config.goal.xy_tolerance
    assert abs(pose.yaw - 0.3) <= config.goal.yaw_tolerance
    assert t < 4.1 / 0.6 + 5.0  # about the straight line at cruise speed
    assert (step.linear, step.angular) == (0.0, 0.0)


def test_a_goal_behind_is_reached_by_turning_on_the_spot_first():
    navigation = Navigation(Pose(-2.0, 0.0, math.pi), NavConfig())
    step, pose, _, steps = drive(navigation, Pose(0.0, 0.0, 0.0))
    assert step.outcome is Outcome.ARRIVED
    assert steps[0].linear == 0.0 and steps[0].angular > 0.0  # on the spot, the short way
    assert abs(math.atan2(math.sin(pose.yaw - math.pi), math.cos(pose.yaw - math.pi))) <= 0.1


def test_no_command_exceeds_the_speed_limits():
    config = load_config({"drive": {"cruise_speed": 0.4, "turn_speed": 0.8}})
    *_, steps = drive(Navigation(Pose(3.0, -3.0, 2.0), config), Pose(0.0, 0.0, 0.0))
    assert max(s.linear for s in steps) <= 0.4 + 1e-12
    assert max(abs(s.angular) for s in steps) <= 0.8 + 1e-12


def test_a_way_blocked_for_the_patience_aborts_the_goal_with_the_reason():
    config = NavConfig()
    step, pose, t, steps = drive(
        Navigation(Pose(5.0, 0.0, 0.0), config), Pose(0.0, 0.0, 0.0), wall_at(3.0)
    )
    assert step.outcome is Outcome.BLOCKED
    assert step.reason.startswith("blocked: ") and "in the way" in step.reason
    assert 3.0 - pose.x <= config.blocked.stop_distance  # it stopped in front of the wall
    first_stop = next(i for i, s in enumerate(steps) if s.linear == 0.0 and s.angular == 0.0)
    assert t - first_stop * PERIOD == pytest.approx(config.blocked.patience)


def test_the_patience_is_a_parameter():
    config = load_config({"blocked.patience": 4.0})
    step, _, t, steps = drive(
        Navigation(Pose(5.0, 0.0, 0.0), config), Pose(0.0, 0.0, 0.0), wall_at(3.0)
    )
    first_stop = next(i for i, s in enumerate(steps) if s.linear == 0.0 and s.angular == 0.0)
    assert step.outcome is Outcome.BLOCKED and t - first_stop * PERIOD == pytest.approx(4.0)


def test_something_that_moves_away_within_the_patience_lets_the_robot_go_on():
    def passer_by(pose, t):
        return 2.0 - pose.x if t < 2.5 else math.inf  # walks on after 2.5 s

    step, pose, _, steps = drive(
        Navigation(Pose(5.0, 0.0, 0.0), NavConfig()), Pose(0.0, 0.0, 0.0), passer_by
    )
    assert step.outcome is Outcome.ARRIVED and pose.x == pytest.approx(5.0, abs=0.1)
    assert any(s.linear == 0.0 and s.angular == 0.0 for s in steps[:-1])  # it waited


def test_an_obstacle_beyond_the_goal_does_not_block_it():
    step, *_ = drive(
        Navigation(Pose(2.5, 0.0, 0.0), NavConfig()), Pose(0.0, 0.0, 0.0), wall_at(3.0)
    )
    assert step.outcome is Outcome.ARRIVED


def test_what_is_ahead_while_turning_on_the_spot_is_not_the_way():
    navigation = Navigation(Pose(0.0, 3.0, math.pi / 2), load_config({"blocked.patience": 0.5}))
    step, *_ = drive(
        navigation, Pose(0.0, 0.0, 0.0), lambda pose, t: 0.3 if abs(pose.yaw) < 0.61 else math.inf
    )
    assert step.outcome is Outcome.ARRIVED


def test_the_corridor_distance_is_the_nearest_return_inside_the_corridor():
    angles = [-0.5, -0.1, 0.0, 0.1, 0.5]
    ranges = [0.4, 2.0, float("inf"), 1.5, float("nan")]
    ahead = corridor_distance(ranges, angles[0], 0.1 * 0 + (angles[1] - angles[0]), 0.32)
    # -0.5 rad at 0.4 m: y = -0.19, inside; the others are further.
    assert ahead == pytest.approx(0.4 * math.cos(0.5))
    assert corridor_distance([float("inf")] * 3, -0.1, 0.1, 0.32) == math.inf
    assert corridor_distance([1.0], math.pi / 2, 0.1, 0.32) == math.inf  # beside, not ahead


@pytest.mark.parametrize(
    ("values", "key"),
    [
        ({"blocked": {"patience": -1.0}}, "blocked.patience"),
        ({"goal.xy_tolerance": 0.0}, "goal.xy_tolerance"),
        ({"rate": float("inf")}, "rate"),
        ({"drive": {"cruise_speed": "fast"}}, "drive.cruise_speed"),
        ({"frame": ""}, "frame"),
        ({"blocked.patiense": 1.0}, "blocked.patiense"),
    ],
)
def test_a_bad_parameter_is_refused_naming_its_key(values, key):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        load_config(values)


def test_driving_that_gets_no_closer_is_aborted_as_stalled():
    """Wheels spinning against something beside the corridor: the pose does not change."""
    config = NavConfig()
    navigation, stuck, t = Navigation(Pose(5.0, 0.0, 0.0), config), Pose(1.0, 0.0, 0.0), 0.0
    while (step := navigation.step(stuck, math.inf, t)).outcome is Outcome.DRIVING:
        assert step.linear > 0.0
        t = round(t + PERIOD, 9)
        assert t < 10.0, "never gave up"
    assert step.outcome is Outcome.STALLED and step.reason.startswith("stalled: ")
    assert t == pytest.approx(config.progress.stall_time)


def test_waiting_in_front_of_an_obstacle_is_not_a_stall():
    config = load_config({"blocked.patience": 10.0})
    step, *_ = drive(Navigation(Pose(5.0, 0.0, 0.0), config), Pose(0.0, 0.0, 0.0), wall_at(3.0))
    assert step.outcome is Outcome.BLOCKED  # after 10 s of waiting, not a stall after 4
