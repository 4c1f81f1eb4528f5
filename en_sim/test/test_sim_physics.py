"""Physics that the recovery solutions rely on: driving, pushing, asking, lifting."""

import math
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # without devel/setup.bash

from en_sim import ArenaMode, Concept, Entrance, Pose2D, Scene, SceneObject, Simulator  # noqa: E402


def moved(before: Pose2D, after: Pose2D) -> float:
    return math.hypot(after.x - before.x, after.y - before.y)


def push(kind: str) -> tuple[float, float]:
    """Drive 2 m at 0.4 m/s into an object 1 m ahead; (object's, robot's) displacement."""
    scene = Scene(
        (SceneObject(Concept(kind, "red"), Pose2D(1.0, 0.0)),),
        Pose2D(0.0, 0.0, 0.0),
        ArenaMode.EMPTY,
    )
    with Simulator() as sim:
        sim.build(scene)
        sim.run(0.5)  # settle on the floor
        start, robot_start = sim.object_poses()[kind], sim.robot_pose()
        sim.drive(0.4, 0.0, duration=5.0)
        sim.run(1.0)
        return moved(start, sim.object_poses()[kind]), moved(robot_start, sim.robot_pose())


def test_a_pushed_ball_rolls_away():
    ball, robot = push("ball")
    assert ball > 1.0
    assert robot > 1.8


def test_a_pushed_box_does_not_move_and_stops_the_robot():
    box, robot = push("box")
    assert box < 0.05
    assert robot < 0.6  # it drove up to the box (0.47 m of free space) and no further


def test_a_person_stands_still_until_asked_and_then_steps_out_of_the_passage():
    with Simulator() as sim:
        stand = sim.layout.stand_pose(Entrance.SOUTH)
        block = sim.layout.blocking_position(Entrance.SOUTH)
        sim.build(Scene((SceneObject(Concept("person", "blue"), block),), stand))
        sim.run(2.0)
        waited = sim.object_poses()["person"]
        assert moved(block, waited) < 0.01
        sim.step_aside("person")
        sim.run(3.0)
        aside = sim.object_poses()["person"]
    # Sideways from the robot's line of sight, well clear of the robot's 0.56 m width.
    heading = (math.cos(stand.yaw), math.sin(stand.yaw))
    lateral = heading[0] * (aside.y - stand.y) - heading[1] * (aside.x - stand.x)
    assert abs(lateral) > 1.0
    assert aside.yaw == pytest.approx(block.yaw, abs=0.05)  # upright, facing as before


def test_asking_anything_but_a_person_to_step_aside_is_an_error():
    with Simulator() as sim:
        sim.build(Scene((SceneObject(Concept("box", "red"), Pose2D(2.0, 0.0)),), mode="empty"))
        with pytest.raises(KeyError, match="box"):
            sim.step_aside("box")


def test_driving_follows_the_velocity_command_and_odometry_agrees():
    with Simulator() as sim:
        sim.build(Scene(mode="empty", robot=Pose2D(1.0, 2.0, 0.5)))
        sim.drive(0.5, 0.0, duration=2.0)
        sim.run(0.5)
        straight = sim.robot_pose()
        assert moved(Pose2D(1.0, 2.0), straight) == pytest.approx(1.0, abs=0.1)
        assert straight.yaw == pytest.approx(0.5, abs=0.05)
        sim.drive(0.0, 1.0, duration=math.pi / 2)
        sim.run(0.5)
        turned, odometry = sim.robot_pose(), sim.odometry()
    assert turned.yaw == pytest.approx(0.5 + math.pi / 2, abs=0.15)
    assert moved(turned, odometry) < 0.03
    assert odometry.yaw == pytest.approx(turned.yaw, abs=0.03)


def test_the_table_top_with_the_cameras_moves_up_and_down():
    with Simulator() as sim:
        sim.build(Scene(mode="empty"))
        low = sim.render().position[2]
        sim.set_lift(0.1)
        sim.run(3.0)
        high = sim.render().position[2]
        with pytest.raises(ValueError, match="lift"):
            sim.set_lift(1.0)
    assert high - low == pytest.approx(0.1, abs=0.005)


def test_the_laser_sees_a_box_straight_ahead_at_its_distance():
    with Simulator() as sim:
        sim.build(Scene((SceneObject(Concept("box", "red"), Pose2D(2.25, 0.0)),), mode="empty"))
        scan = sim.laser_scan()
    ahead = scan.ranges[len(scan.ranges) // 2]
    assert ahead == pytest.approx(2.0 - 0.24, abs=0.01)  # box face minus the laser's offset
    assert len(scan.ranges) == 683 and math.isinf(scan.ranges[0])


def test_joint_states_report_the_wheels_turning_and_the_lift_position():
    with Simulator() as sim:
        sim.build(Scene(mode="empty"))
        sim.drive(0.4, 0.0, duration=1.0)
        states = sim.joint_states()
        camera, _ = sim.link_pose("top_camera_rgb_optical_frame")
    assert set(states) == {"left_wheel_joint", "right_wheel_joint", "lift_joint"}
    wheel_turn = 0.4 * 1.0 / 0.08  # rad: distance over the wheel radius
    assert states["left_wheel_joint"][0] == pytest.approx(wheel_turn, rel=0.1)
    assert states["lift_joint"][0] == pytest.approx(0.0, abs=1e-3)
    assert camera[2] == pytest.approx(1.19, abs=0.01)


def test_the_same_commands_give_the_same_trajectory_bit_for_bit():
    poses = []
    for _ in range(2):
        with Simulator() as sim:
            sim.build(Scene((SceneObject(Concept("ball", "red"), Pose2D(1.0, 0.1)),), mode="empty"))
            sim.drive(0.5, 0.2, duration=3.0)
            poses.append((sim.robot_pose(), sim.object_poses()["ball"], sim.odometry()))
    assert poses[0] == poses[1]
