"""Paths through the arena: into the room through an entrance, and around it to another.

The room is a square with entrances in its west, south and east walls (docs/simulator.md).
`enter_path` leads onto an entrance's axis at its stand pose (when not on it already) and
`inside` metres into the room. `detour_path` leaves the axis backwards to the stand pose,
passes the room's southern corners `margin` outside the walls (and the south stand
pose on the way from west to east), and enters by the other
entrance: the route of `alternative_route` (thesis 3.6.1, 4.).
"""

from __future__ import annotations

import math

from en_sim import Entrance, Layout, Pose2D

Point = tuple[float, float]

# The corners between neighbouring entrances, as signs of (x, y): all lie south.
_CORNERS: dict[tuple[Entrance, Entrance], list[tuple[int, int] | None]] = {
    (Entrance.WEST, Entrance.SOUTH): [(-1, -1)],
    (Entrance.SOUTH, Entrance.EAST): [(1, -1)],
    (Entrance.WEST, Entrance.EAST): [(-1, -1), None, (1, -1)],
}
"""`None`: the south entrance's stand pose, so that the route passes behind whatever
blocks the south entrance rather than through it."""


def entrance_axis(layout: Layout, entrance: Entrance, pose: Pose2D) -> tuple[float, float]:
    """`pose`'s position in the stand frame of `entrance`: (ahead, left)."""
    stand = layout.stand_pose(entrance)
    dx, dy = pose.x - stand.x, pose.y - stand.y
    c, s = math.cos(stand.yaw), math.sin(stand.yaw)
    return c * dx + s * dy, -s * dx + c * dy


def inside_point(layout: Layout, entrance: Entrance, inside: float) -> Point:
    goal = layout.entrance_frame(entrance).compose(Pose2D(inside, 0.0))
    return goal.x, goal.y


def enter_path(layout: Layout, entrance: Entrance, pose: Pose2D, inside: float) -> list[Point]:
    """From `pose` into the room through `entrance`, the last leg on its axis."""
    ahead, left = entrance_axis(layout, entrance, pose)
    stand = layout.stand_pose(entrance)
    path = [(pose.x, pose.y)]
    if ahead < 0.2 or abs(left) > 0.15:  # not yet on the axis: go to the stand pose first
        path.append((stand.x, stand.y))
    path.append(inside_point(layout, entrance, inside))
    return path


def detour_path(
    layout: Layout, here: Entrance, there: Entrance, pose: Pose2D, margin: float, inside: float
) -> list[Point]:
    """From `pose` in front of `here`, around the room, into it through `there`."""
    if here == there:
        raise ValueError("an alternative route needs another entrance")
    reach = layout.arena.room_size / 2.0 + layout.arena.wall_thickness + margin
    first, second = sorted((Entrance(here), Entrance(there)))
    key = (first, second)
    south = layout.stand_pose(Entrance.SOUTH)
    corners = [
        (south.x, south.y) if corner is None else (corner[0] * reach, corner[1] * reach)
        for corner in _CORNERS[key]
    ]
    if Entrance(here) > Entrance(there):
        corners.reverse()
    start, goal = layout.stand_pose(here), layout.stand_pose(there)
    return [
        (pose.x, pose.y),
        (start.x, start.y),
        *corners,
        (goal.x, goal.y),
        inside_point(layout, there, inside),
    ]
