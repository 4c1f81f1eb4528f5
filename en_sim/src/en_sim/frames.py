"""The tf frames of RITA in the arena, as a robot would have them (no ROS master).

``odom -> base_link`` is RITA's localised pose, ``base_link -> <camera optical frame>`` the
camera's mounting, and ``odom -> entrance`` the stand frame of the entrance the robot tries
to enter (`Layout.stand_pose`; x forward into the room, y left): the frame that a scene's
left, middle and right, nearby and distant are positions in. Away from the entrances (the
empty place of the training samples) that frame is the origin.
"""

from __future__ import annotations

import math

from .layout import Entrance, Layout
from .types import Pose2D

WORLD_FRAME = "odom"
ROBOT_FRAME = "base_link"
ENTRANCE_FRAME = "entrance"

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]


def stand_frame(entrance: Entrance | None, layout: Layout) -> Pose2D:
    """The stand frame of ``entrance`` in the world, or the origin for none (the empty place)."""
    if entrance is None:
        return Pose2D(0.0, 0.0, 0.0)
    return layout.stand_pose(entrance)


def on_floor(pose: Pose2D) -> tuple[Vec3, Quat]:
    """A planar pose as a position on the floor and a quaternion (x, y, z, w) about z."""
    return (pose.x, pose.y, 0.0), (0.0, 0.0, math.sin(pose.yaw / 2.0), math.cos(pose.yaw / 2.0))
