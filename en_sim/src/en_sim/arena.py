"""The worlds the robot stands in: the three-entrance arena and the empty training place.

The arena (figures 3.3, 3.5) is a square room with walls all round; the west, south and
east walls each have a door opening (`Entrance`), the north wall has none. A large floor
extends outside the room, where the robot starts. The empty place (thesis 7.1) has no
floor or walls to see; an invisible ground plane still carries the robot and the objects.
"""

from __future__ import annotations

import math

import pybullet as pb

from .config import ArenaConfig
from .layout import Entrance, Layout
from .types import ArenaMode, Pose2D

INVISIBLE = (1.0, 1.0, 1.0, 0.0)
"""The renderer skips fully transparent visuals: the empty place's ground plane."""


def build_world(client: int, mode: ArenaMode, layout: Layout) -> dict[int, str]:
    """Create the ground and, in the arena, the room; returns what each body id is:
    "floor", "wall" (with the lintels over the doors) or, in the empty place, "ground"."""
    arena = layout.arena
    if mode is ArenaMode.EMPTY:
        return {_ground(client, arena, INVISIBLE): "ground"}
    bodies = {_ground(client, arena, arena.floor_rgba): "floor"}
    half = arena.room_size / 2.0
    room_floor = _box(
        client, (half, half, 0.0005), (0.0, 0.0, 0.0005), arena.room_floor_rgba, collide=False
    )
    bodies[room_floor] = "floor"
    north = Pose2D(0.0, half + arena.wall_thickness, -math.pi / 2.0)  # framed like an entrance
    walls = [(layout.entrance_frame(entrance), True) for entrance in Entrance] + [(north, False)]
    for frame, door in walls:
        bodies.update(dict.fromkeys(_wall(client, arena, frame, door), "wall"))
    return bodies


def _ground(client: int, arena: ArenaConfig, rgba: tuple[float, ...]) -> int:
    half = arena.floor_size / 2.0
    collision = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=client)
    visual = pb.createVisualShape(
        pb.GEOM_BOX,
        halfExtents=(half, half, 0.001),
        visualFramePosition=(0, 0, -0.001),
        rgbaColor=rgba,
        physicsClientId=client,
    )
    body = pb.createMultiBody(0.0, collision, visual, physicsClientId=client)
    pb.changeDynamics(body, -1, lateralFriction=0.8, physicsClientId=client)
    return body


def _wall(client: int, arena: ArenaConfig, frame: Pose2D, door: bool) -> list[int]:
    """A wall whose outside face is at `frame` (x into the room), with an optional door.

    Walls run `wall_thickness` past the room on both ends, so that the corners close.
    """
    t, height = arena.wall_thickness, arena.wall_height
    half_length = arena.room_size / 2.0 + t
    pieces = []  # (centre in the frame: along x, along y, z; half extents: x, y, z)
    if not door:
        pieces.append(((t / 2, 0.0, height / 2), (t / 2, half_length, height / 2), arena.wall_rgba))
    else:
        side = (half_length - arena.door_width / 2.0) / 2.0
        for sign in (1.0, -1.0):
            centre_y = sign * (arena.door_width / 2.0 + side)
            centre, half = (t / 2, centre_y, height / 2), (t / 2, side, height / 2)
            pieces.append((centre, half, arena.wall_rgba))
        lintel = (height - arena.door_height) / 2.0
        pieces.append(
            (
                (t / 2, 0.0, arena.door_height + lintel),
                (t / 2, arena.door_width / 2.0, lintel),
                arena.lintel_rgba,
            )
        )
    bodies = []
    for (cx, cy, cz), half_extents, rgba in pieces:
        world = frame.compose(Pose2D(cx, cy, 0.0))
        bodies.append(_box(client, half_extents, (world.x, world.y, cz), rgba, yaw=frame.yaw))
    return bodies


def _box(
    client: int,
    half_extents: tuple[float, float, float],
    position: tuple[float, float, float],
    rgba: tuple[float, ...],
    yaw: float = 0.0,
    collide: bool = True,
) -> int:
    visual = pb.createVisualShape(
        pb.GEOM_BOX, halfExtents=half_extents, rgbaColor=rgba, physicsClientId=client
    )
    collision = (
        pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half_extents, physicsClientId=client)
        if collide
        else -1
    )
    return pb.createMultiBody(
        0.0,
        collision,
        visual,
        basePosition=position,
        baseOrientation=pb.getQuaternionFromEuler((0.0, 0.0, yaw)),
        physicsClientId=client,
    )
