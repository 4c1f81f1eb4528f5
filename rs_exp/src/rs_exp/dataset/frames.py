"""Where a sample was seen from, as the tf tree a robot would have had (no ROS master).

A recording of RITA holds ``/tf``: ``odom -> base_link`` (its localised pose),
``base_link -> <camera optical frame>`` (the mounting) and, in this stack, ``odom ->
entrance``: the stand frame of the entrance the robot tries to enter (`Layout.stand_pose`;
x forward into the room, y left), the frame the ground truth's left, middle and right,
nearby and distant are positions in. For the empty training place it is the origin. The
dataset bags keep the poses in the ground truth; the replay publishes them as this tree,
so that symbol perception looks up what it would look up on the robot.
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING

from geometry_msgs.msg import TransformStamped
from tf2_msgs.msg import TFMessage

from en_sim import Entrance, Layout, Pose2D
from en_sim.config import SimConfig
from en_sim.frames import ENTRANCE_FRAME, ROBOT_FRAME, WORLD_FRAME, on_floor, stand_frame

from .plan import ENTRANCES, Place
from .truth import GroundTruth, Pose3D

if TYPE_CHECKING:
    import genpy

__all__ = [
    "ENTRANCE_FRAME",
    "ROBOT_FRAME",
    "WORLD_FRAME",
    "entrance_pose",
    "place_frame",
    "sample_transforms",
]


def place_frame(place: str, layout: Layout | None = None) -> Pose2D:
    """The stand frame of a sample's place in the world: an entrance's stand pose, or the
    origin for the empty place."""
    entrance = None if Place(place) is Place.EMPTY else Entrance(ENTRANCES.index(Place(place)))
    return stand_frame(entrance, layout or _layout())


def entrance_pose(place: str, layout: Layout | None = None) -> Pose3D:
    """`place_frame` as the pose of the ``entrance`` frame in ``odom``: on the floor, turned
    about z."""
    return Pose3D(*on_floor(place_frame(place, layout)))


def sample_transforms(truth: GroundTruth, stamp: genpy.Time) -> TFMessage:
    """The three transforms of a sample at ``stamp`` (a genpy/rospy Time)."""
    entrance = entrance_pose(truth.place)
    return TFMessage(
        transforms=[
            _stamped(WORLD_FRAME, ROBOT_FRAME, truth.robot_pose, stamp),
            _stamped(ROBOT_FRAME, truth.frame_id, truth.camera_pose, stamp),
            _stamped(WORLD_FRAME, ENTRANCE_FRAME, entrance, stamp),
        ]
    )


def _stamped(parent: str, child: str, pose: Pose3D, stamp: genpy.Time) -> TransformStamped:
    message = TransformStamped(child_frame_id=child)
    message.header.frame_id, message.header.stamp = parent, stamp
    t, r = message.transform.translation, message.transform.rotation
    t.x, t.y, t.z = (float(v) for v in pose.position)
    r.x, r.y, r.z, r.w = (float(v) for v in pose.orientation)
    return message


@functools.cache
def _layout() -> Layout:
    config = SimConfig()
    return Layout(config.arena, config.layout)
