"""RITA in pybullet: differential drive, odometry from the wheel encoders, the table lift.

The wheels are velocity-controlled joints with a torque limit, so the robot drives by
friction and can push only what its wheels can push. The wheel radius and separation are
read from the URDF, which is the only place they are written down.
"""

from __future__ import annotations

import math
from pathlib import Path

import pybullet as pb

from .bodies import (
    Quat,
    Vec3,
    base_link_pose,
    joint_indices,
    link_indices,
    planar_pose,
    quat_from_yaw,
    reset_base_link_pose,
)
from .config import RobotConfig
from .types import Pose2D


class Rita:
    """The robot body: `__init__` configures, `spawn` loads it into a connected client."""

    LEFT_WHEEL = "left_wheel_joint"
    RIGHT_WHEEL = "right_wheel_joint"
    LIFT = "lift_joint"

    def __init__(self, config: RobotConfig, data_dir: Path) -> None:
        self.config = config
        self.data_dir = data_dir
        self.client = -1
        self.body = -1
        self.wheel_radius = 0.0
        self.wheel_separation = 0.0
        self._joints: dict[str, int] = {}
        self._links: dict[str, int] = {}
        self._odometry = Pose2D(0.0, 0.0, 0.0)
        self._wheel_angles = (0.0, 0.0)

    def spawn(self, client: int, pose: Pose2D) -> int:
        """Load the URDF at `pose` (on the floor), stopped; returns the body id."""
        self.client = client
        path = self.data_dir / self.config.urdf
        # Implicit cylinders: by default pybullet turns them into polygonal hulls, which
        # would make the wheels bump along.
        self.body = pb.loadURDF(
            str(path), flags=pb.URDF_USE_IMPLICIT_CYLINDER, physicsClientId=client
        )
        self._joints = joint_indices(client, self.body)
        self._links = link_indices(client, self.body)
        left = pb.getJointInfo(self.body, self._joints[self.LEFT_WHEEL], physicsClientId=client)
        right = pb.getJointInfo(self.body, self._joints[self.RIGHT_WHEEL], physicsClientId=client)
        self.wheel_separation = abs(left[14][1] - right[14][1])
        wheel = self._joints[self.LEFT_WHEEL]
        shape = pb.getCollisionShapeData(self.body, wheel, physicsClientId=client)[0]
        if shape[2] != pb.GEOM_CYLINDER:
            raise ValueError(f"{path}: the wheels must be cylinders")
        self.wheel_radius = shape[3][1]  # cylinder dimensions: (length, radius, unused)
        self.set_lift(self.config.lift_position, instantly=True)
        self.reset(pose)
        return self.body

    def reset(self, pose: Pose2D) -> None:
        """Teleport to `pose`, stop, and restart odometry there."""
        reset_base_link_pose(self.client, self.body, (pose.x, pose.y, 0.0), quat_from_yaw(pose.yaw))
        for name in (self.LEFT_WHEEL, self.RIGHT_WHEEL):
            pb.resetJointState(self.body, self._joints[name], 0.0, 0.0, physicsClientId=self.client)
        self.command(0.0, 0.0)
        self._odometry = pose
        self._wheel_angles = (0.0, 0.0)

    def command(self, linear: float, angular: float) -> None:
        """Drive at `linear` m/s and `angular` rad/s (a cmd_vel), within the torque limit."""
        half = self.wheel_separation / 2.0
        targets = {
            self.LEFT_WHEEL: (linear - angular * half) / self.wheel_radius,
            self.RIGHT_WHEEL: (linear + angular * half) / self.wheel_radius,
        }
        for name, velocity in targets.items():
            pb.setJointMotorControl2(
                self.body,
                self._joints[name],
                pb.VELOCITY_CONTROL,
                targetVelocity=velocity,
                force=self.config.max_wheel_torque,
                physicsClientId=self.client,
            )

    def set_lift(self, position: float, instantly: bool = False) -> None:
        """Move the table top to `position` on its joint (0 = 0.75 m high)."""
        joint = self._joints[self.LIFT]
        info = pb.getJointInfo(self.body, joint, physicsClientId=self.client)
        lower, upper = info[8], info[9]
        if not lower <= position <= upper:
            raise ValueError(f"lift position {position} outside [{lower}, {upper}]")
        if instantly:
            pb.resetJointState(self.body, joint, position, physicsClientId=self.client)
        pb.setJointMotorControl2(
            self.body,
            joint,
            pb.POSITION_CONTROL,
            targetPosition=position,
            force=info[10],
            maxVelocity=info[11],
            physicsClientId=self.client,
        )

    def lift_position(self) -> float:
        return pb.getJointState(self.body, self._joints[self.LIFT], physicsClientId=self.client)[0]

    def update_odometry(self) -> None:
        """Integrate the wheel encoders since the last call (call after every step)."""
        left, right = (
            pb.getJointState(self.body, self._joints[name], physicsClientId=self.client)[0]
            for name in (self.LEFT_WHEEL, self.RIGHT_WHEEL)
        )
        d_left = (left - self._wheel_angles[0]) * self.wheel_radius
        d_right = (right - self._wheel_angles[1]) * self.wheel_radius
        self._wheel_angles = (left, right)
        distance = (d_left + d_right) / 2.0
        turn = (d_right - d_left) / self.wheel_separation
        # Midpoint integration: move along the heading halfway through the turn.
        self._odometry = self._odometry.compose(
            Pose2D(distance * math.cos(turn / 2.0), distance * math.sin(turn / 2.0), turn)
        )

    def joint_states(self) -> dict[str, tuple[float, float]]:
        """Position and velocity of each moving joint (wheels and lift), by name."""
        moving = (self.LEFT_WHEEL, self.RIGHT_WHEEL, self.LIFT)
        states = {
            name: pb.getJointState(self.body, self._joints[name], physicsClientId=self.client)
            for name in moving
        }
        return {name: (state[0], state[1]) for name, state in states.items()}

    def odometry(self) -> Pose2D:
        """The pose dead-reckoned from the wheels, starting at the last `reset` pose."""
        return self._odometry

    def pose(self) -> Pose2D:
        """The ground-truth pose of base_link."""
        return planar_pose(self.client, self.body)

    def link_pose(self, link: str) -> tuple[Vec3, Quat]:
        """World pose of a link's URDF frame (a camera or laser frame, for instance)."""
        if link not in self._links:
            raise KeyError(f"RITA has no link {link!r} (links: {', '.join(self._links)})")
        index = self._links[link]
        if index == -1:
            return base_link_pose(self.client, self.body)
        state = pb.getLinkState(
            self.body, index, computeForwardKinematics=True, physicsClientId=self.client
        )
        return state[4], state[5]
