"""From a planned failure situation (`rs_exp.situations`) to a scene the simulator builds.

A situation gives every pose in the robot's nominal frame at an entrance (x ahead, y left,
the robot's own noise as an offset from the origin). Here that frame is put at the stand
pose of an entrance, or at the origin of the empty place. A concept's yaw is its noise
about facing the robot, so a person with yaw 0 looks at the robot.

Duck-typed (`SituationLike`), so the simulator does not depend on the planner's module.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Protocol

from rs_util.concepts import Concept

from .layout import Entrance, Layout
from .types import ArenaMode, Pose2D, Scene, SceneObject


# Read-only members, so that frozen dataclasses (rs_exp.situations) are of these kinds.
class PoseLike(Protocol):
    @property
    def x(self) -> float: ...

    @property
    def y(self) -> float: ...

    @property
    def yaw(self) -> float: ...


class PlacedLike(Protocol):
    @property
    def concept(self) -> Concept: ...

    @property
    def pose(self) -> PoseLike: ...


class SituationLike(Protocol):
    @property
    def placed(self) -> Sequence[PlacedLike]: ...

    @property
    def robot(self) -> PoseLike: ...


def scene_from_situation(
    situation: SituationLike,
    layout: Layout,
    entrance: Entrance | int = Entrance.WEST,
    mode: ArenaMode = ArenaMode.ARENA,
) -> Scene:
    """The scene of `situation` in front of `entrance` (ignored in the empty place)."""
    mode = ArenaMode(mode)
    stand = layout.stand_pose(entrance) if mode is ArenaMode.ARENA else Pose2D(0.0, 0.0, 0.0)
    objects = []
    for placed in situation.placed:
        local = Pose2D(placed.pose.x, placed.pose.y, placed.pose.yaw + math.pi)
        objects.append(SceneObject(placed.concept, stand.compose(local)))
    robot = stand.compose(Pose2D(situation.robot.x, situation.robot.y, situation.robot.yaw))
    return Scene(tuple(objects), robot, mode)
