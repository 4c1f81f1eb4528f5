"""Small pybullet helpers shared by the robot, the obstacles and the arena.

pybullet reports and resets a body's base at its centre of mass; URDF files describe it at
the link origin. These helpers speak in link origins, so that a body whose URDF origin is on
the floor can be placed at z = 0 and its pose read back the same way.
"""

from __future__ import annotations

import math

import pybullet as pb

from .types import Pose2D

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]

WHITE = (1.0, 1.0, 1.0)
"""URDF visuals in this colour take the colour of the concept (see the object URDFs)."""


def base_link_pose(client: int, body: int) -> tuple[Vec3, Quat]:
    """World pose of the base link's origin (not of its centre of mass)."""
    com_pos, com_orn = pb.getBasePositionAndOrientation(body, physicsClientId=client)
    inertial_pos, inertial_orn = pb.getDynamicsInfo(body, -1, physicsClientId=client)[3:5]
    inv_pos, inv_orn = pb.invertTransform(inertial_pos, inertial_orn)
    return pb.multiplyTransforms(com_pos, com_orn, inv_pos, inv_orn)


def reset_base_link_pose(client: int, body: int, position: Vec3, orientation: Quat) -> None:
    """Teleport a body so that its base link's origin is at `position`, at rest."""
    inertial_pos, inertial_orn = pb.getDynamicsInfo(body, -1, physicsClientId=client)[3:5]
    com_pos, com_orn = pb.multiplyTransforms(position, orientation, inertial_pos, inertial_orn)
    pb.resetBasePositionAndOrientation(body, com_pos, com_orn, physicsClientId=client)
    pb.resetBaseVelocity(body, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), physicsClientId=client)


def planar_pose(client: int, body: int) -> Pose2D:
    """The base link's x, y and yaw."""
    (x, y, _), orientation = base_link_pose(client, body)
    return Pose2D(x, y, yaw_of(orientation))


def place_on_floor(client: int, body: int, pose: Pose2D) -> None:
    """Put a body whose URDF origin is on its underside at `pose`, standing on z = 0."""
    reset_base_link_pose(client, body, (pose.x, pose.y, 0.0), quat_from_yaw(pose.yaw))


def quat_from_yaw(yaw: float) -> Quat:
    return (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))


def yaw_of(orientation: Quat) -> float:
    x, y, z, w = orientation
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def link_indices(client: int, body: int) -> dict[str, int]:
    """Link name to pybullet link index; the base link is -1."""
    names = {pb.getBodyInfo(body, physicsClientId=client)[0].decode(): -1}
    for joint in range(pb.getNumJoints(body, physicsClientId=client)):
        info = pb.getJointInfo(body, joint, physicsClientId=client)
        names[info[12].decode()] = joint
    return names


def joint_indices(client: int, body: int) -> dict[str, int]:
    """Joint name to pybullet joint index."""
    return {
        pb.getJointInfo(body, j, physicsClientId=client)[1].decode(): j
        for j in range(pb.getNumJoints(body, physicsClientId=client))
    }


def paint(client: int, body: int, rgb: tuple[float, float, float]) -> None:
    """Give every link whose URDF visuals are white the colour `rgb`."""
    painted = set()
    for shape in pb.getVisualShapeData(body, physicsClientId=client):
        link, rgba = shape[1], shape[7]
        if link not in painted and all(
            abs(c - w) < 1e-6 for c, w in zip(rgba[:3], WHITE, strict=True)
        ):
            pb.changeVisualShape(body, link, rgbaColor=(*rgb, 1.0), physicsClientId=client)
            painted.add(link)
