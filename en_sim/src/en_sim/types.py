"""A simulated scene: its obstacles, each a concept at a pose, and where the robot stands.

A scene is plain data (no pybullet): which obstacles stand where, where the robot stands,
and whether it is the three-entrance arena or the empty training place (thesis 3.6, 7.1).
An obstacle is a concept of the vocabulary (`rs_util.concepts.Concept`, which reads the
words once and names a misspelt one) plus its pose; the simulator needs its type and colour.
"""

from __future__ import annotations

import enum
import math
import typing
from dataclasses import dataclass, field

# The vocabulary is the concepts' own (rs_util.concepts); re-exported for scene descriptions.
from rs_util import concepts
from rs_util.concepts import Colour, Concept, ConceptType, Distance, Location  # noqa: F401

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
    """One obstacle: a concept and its pose (world frame, on the floor).

    The concept must have a colour (the simulator paints it); its location and distance,
    when known, say where it stands for the robot. `name` identifies it in the simulator
    (`"ball"`, `"person"`, ...); it defaults to the type's name, which is unique in the
    thesis's scenes (at most one concept per type).
    """

    concept: Concept
    pose: Pose2D
    name: str = ""

    def __post_init__(self) -> None:
        if not isinstance(self.concept, Concept):
            raise TypeError(f"a scene object is a Concept at a pose, not {self.concept!r}")
        concepts.word_of(concepts.Facet.COLOUR, self.concept.colour)  # it needs a colour
        if not self.name:
            object.__setattr__(self, "name", self.concept.type.value)

    @property
    def type(self) -> ObjectType:
        return self.concept.type

    @property
    def colour(self) -> Colour:
        return typing.cast(Colour, self.concept.colour)  # __post_init__ made sure of one


@dataclass(frozen=True)
class Scene:
    """Everything the simulator needs to build one situation."""

    objects: tuple[SceneObject, ...] = ()
    robot: Pose2D = field(default_factory=lambda: Pose2D(0.0, 0.0, 0.0))
    mode: ArenaMode = ArenaMode.ARENA

    def __post_init__(self) -> None:
        object.__setattr__(self, "objects", tuple(self.objects))
        object.__setattr__(self, "mode", _arena_mode(self.mode))
        names = [obj.name for obj in self.objects]
        duplicates = sorted({name for name in names if names.count(name) > 1})
        if duplicates:
            raise ValueError(f"scene object names must be unique, repeated: {duplicates}")


def _arena_mode(value: object) -> ArenaMode:
    try:
        return ArenaMode(str(getattr(value, "value", value)).lower())
    except ValueError:
        known = ", ".join(mode.value for mode in ArenaMode)
        raise ValueError(f"unknown arena mode {value!r} (known: {known})") from None
