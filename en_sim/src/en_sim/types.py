"""The vocabulary of a simulated scene: object types, colours, positions and the scene itself.

A scene is plain data (no pybullet): which obstacles stand where, where the robot stands,
and whether it is the three-entrance arena or the empty training place (thesis 3.6, 7.1).
Strings are accepted wherever an enum is expected and converted once, in `__post_init__`,
so that a misspelt name fails where the scene is made, naming the culprit.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field
from typing import TypeVar

# The vocabulary is the concepts' own (rs_util.concepts); re-exported for scene descriptions.
from rs_util.concepts import Colour, ConceptType, Distance, Location  # noqa: F401


class UnknownNameError(ValueError):
    """A scene names an object type, colour or other enum value the simulator lacks."""


ObjectType = ConceptType
"""The three concepts that may block an entrance: a box is too heavy to push, a ball rolls
away when pushed, a person steps aside when asked."""


class ArenaMode(enum.StrEnum):
    """Which world the simulator builds."""

    ARENA = "arena"
    """The room with three entrances, floor and walls (figures 3.3, 3.5)."""
    EMPTY = "empty"
    """The training place of thesis 7.1: no visible floor or walls (objects still rest on an
    invisible ground plane)."""


_Enum = TypeVar("_Enum", bound=enum.Enum)


def parse_enum(kind: type[_Enum], value: object) -> _Enum:
    """`kind(value)`, or an `UnknownNameError` naming the value and the known names."""
    if isinstance(value, kind):
        return value
    try:
        return kind(str(getattr(value, "value", value)).lower())
    except ValueError:
        known = ", ".join(member.value for member in kind)
        raise UnknownNameError(f"unknown {_kind_name(kind)} {value!r} (known: {known})") from None


def _kind_name(kind: type[enum.Enum]) -> str:
    return {"ConceptType": "object type"}.get(kind.__name__, kind.__name__.lower())


@dataclass(frozen=True)
class Pose2D:
    """A planar pose: metres and radians (yaw about +z); in the world frame unless said."""

    x: float
    y: float
    yaw: float = 0.0

    def compose(self, other: Pose2D) -> Pose2D:
        """This pose followed by `other` expressed in this pose's frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return Pose2D(
            self.x + c * other.x - s * other.y,
            self.y + s * other.x + c * other.y,
            _wrap(self.yaw + other.yaw),
        )


def _wrap(angle: float) -> float:
    return math.atan2(math.sin(angle), math.cos(angle))


@dataclass(frozen=True)
class SceneObject:
    """One obstacle: its type, colour and pose (world frame, on the floor).

    `name` identifies it in the simulator (`"ball"`, `"person"`, ...); it defaults to the
    type's name, which is unique in the thesis's scenes (at most one concept per type).
    """

    type: ObjectType
    colour: Colour
    x: float
    y: float
    yaw: float = 0.0
    name: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "type", parse_enum(ObjectType, self.type))
        object.__setattr__(self, "colour", parse_enum(Colour, self.colour))
        if not self.name:
            object.__setattr__(self, "name", self.type.value)

    @property
    def pose(self) -> Pose2D:
        return Pose2D(self.x, self.y, self.yaw)


@dataclass(frozen=True)
class Scene:
    """Everything the simulator needs to build one situation."""

    objects: tuple[SceneObject, ...] = ()
    robot: Pose2D = field(default_factory=lambda: Pose2D(0.0, 0.0, 0.0))
    mode: ArenaMode = ArenaMode.ARENA

    def __post_init__(self) -> None:
        object.__setattr__(self, "objects", tuple(self.objects))
        object.__setattr__(self, "mode", parse_enum(ArenaMode, self.mode))
        names = [obj.name for obj in self.objects]
        duplicates = sorted({name for name in names if names.count(name) > 1})
        if duplicates:
            raise ValueError(f"scene object names must be unique, repeated: {duplicates}")
