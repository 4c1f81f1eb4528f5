"""The vocabulary of failure situations: concept types and their properties (thesis 3.6).

Values are lower-case strings (``str`` enums), so ``ConceptType.BALL == "ball"`` and the
names read the same in scenario files, labels and the simulator's scene description.
"""

from __future__ import annotations

import enum


class ConceptType(enum.StrEnum):
    """What may stand in front of an entrance."""

    BOX = "box"
    """A heavy box."""
    BALL = "ball"
    """A light ball."""
    PERSON = "person"
    """A person."""


class Colour(enum.StrEnum):
    """The colour of a concept (thesis 3.6.3)."""

    RED = "red"
    """Red."""
    GREEN = "green"
    """Green."""
    BLUE = "blue"
    """Blue."""
    YELLOW = "yellow"
    """Yellow."""


class Location(enum.StrEnum):
    """Lateral position as the robot faces the entrance (figure 3.5)."""

    LEFT = "left"
    """Left of the line from the robot through the entrance."""
    MIDDLE = "middle"
    """On that line."""
    RIGHT = "right"
    """Right of it."""


class Distance(enum.StrEnum):
    """Row of the position, seen from the robot (figure 3.5)."""

    NEARBY = "nearby"
    """The row close to the robot."""
    DISTANT = "distant"
    """The row close to the entrance."""


NOTHING = "nothing"
"""The label of an empty scene, and the blocking 'type' when nothing blocks."""

BLOCKING_POSITION = (Distance.NEARBY, Location.MIDDLE)
"""The only position that blocks the entrance (the red cross of figure 3.5)."""

POSITIONS: tuple[tuple[Distance, Location], ...] = tuple(
    (distance, location) for distance in Distance for location in Location
)
"""The six concept positions of figure 3.5."""
