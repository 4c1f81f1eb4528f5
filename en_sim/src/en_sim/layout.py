"""Where things stand: the entrances of the arena and the concept positions of figure 3.5.

Pure geometry, no pybullet. The world frame has its origin at the centre of the square
room, +z up. Each entrance has a frame at the outside face of its wall, in the middle of
the door opening, with +x pointing into the room. The robot's start position for an
entrance lies `stand_distance` in front of it, looking in (+x). The six concept positions
are given in that stand frame, as the robot sees them: `nearby` and `distant` rows ahead,
`left` at +y and `right` at -y (ROS's x forward, y left). Nearby-middle is the blocking
position (the cross of figure 3.5).
"""

from __future__ import annotations

import enum
import math

from .config import ArenaConfig, LayoutConfig
from .types import Distance, Location, Pose2D


class Entrance(enum.IntEnum):
    """The three entrances, each in its own wall of the room (figure 3.3)."""

    WEST = 0
    """In the west wall (-x); the robot enters heading +x."""
    SOUTH = 1
    """In the south wall (-y); the robot enters heading +y."""
    EAST = 2
    """In the east wall (+x); the robot enters heading -x."""


# The wall each entrance is in, as (unit outward normal x, y); the entrance frame looks the
# other way, into the room.
_OUTWARD = {Entrance.WEST: (-1.0, 0.0), Entrance.SOUTH: (0.0, -1.0), Entrance.EAST: (1.0, 0.0)}


class Layout:
    """The arena's geometry and the concept positions of figure 3.5."""

    def __init__(self, arena: ArenaConfig, layout: LayoutConfig) -> None:
        self.arena = arena
        self.layout = layout

    def entrance_frame(self, entrance: Entrance | int) -> Pose2D:
        """Outside face of the wall at the middle of the door, +x into the room."""
        nx, ny = _OUTWARD[Entrance(entrance)]
        reach = self.arena.room_size / 2.0 + self.arena.wall_thickness
        return Pose2D(nx * reach, ny * reach, math.atan2(-ny, -nx))

    def stand_pose(self, entrance: Entrance | int) -> Pose2D:
        """The robot's pose when it looks at the entrance (before noise)."""
        return self.entrance_frame(entrance).compose(Pose2D(-self.layout.stand_distance, 0.0))

    def concept_offset(self, location: Location, distance: Distance) -> Pose2D:
        """A concept position in the robot's stand frame, facing the robot."""
        ahead, lateral = {
            Distance.NEARBY: (self.layout.nearby, self.layout.nearby_offset),
            Distance.DISTANT: (self.layout.distant, self.layout.distant_offset),
        }[Distance(distance)]
        side = {Location.LEFT: 1.0, Location.MIDDLE: 0.0, Location.RIGHT: -1.0}[Location(location)]
        return Pose2D(ahead, side * lateral, math.pi)

    def concept_position(
        self, location: Location, distance: Distance, stand: Pose2D | None = None
    ) -> Pose2D:
        """A concept position in the world, relative to `stand` (the empty place's origin
        when None)."""
        return (stand or Pose2D(0.0, 0.0, 0.0)).compose(self.concept_offset(location, distance))

    def blocking_position(self, entrance: Entrance | int) -> Pose2D:
        """Nearby-middle in front of `entrance`: the position that blocks it."""
        return self.concept_position(Location.MIDDLE, Distance.NEARBY, self.stand_pose(entrance))
