"""The 2340 failure situations of the dataset (thesis 3.8, SPEC 9) as a seeded plan.

Each situation is the ground truth of one failure in front of an entrance: the concepts
present (`rs_util.concepts.Concept`), each placed at its noisy pose, and the robot's noisy
pose. The
plan is deterministic for its seed, plain data and cheap to build, so that a simulator
can render exactly these scenes and the experiments can use their labels directly.

Split (SPEC 9): 13 configurations of the blocking position (nothing, or one of 3 types x
4 colours at nearby-middle), each with 60 situations without distractors (780) and 120
with distractors (1560). A configuration's distractor scenes are 60 draws, uniform with
replacement, from all its valid distractor sets (one to all of the other concept types,
at most one concept per type, at distinct non-blocking positions, any colours), each
recorded twice with its own pose noise.

Why 60 x 2: the thesis counts 741 = 13 x 57 full-scene states (4.5). 60 uniform draws
from the 360 distractor sets of a blocking concept give about 55 distinct scenes, so
13 x (1 + ~56) is what such a recording yields; 120 independent draws per configuration
would give about 1130 states instead. The split is configurable through the constants
below.
"""

from __future__ import annotations

import dataclasses
import functools
import itertools

import numpy as np

from rs_util.concepts import (
    BLOCKING_POSITION,
    POSITIONS,
    Colour,
    Concept,
    ConceptType,
    Distance,
    Location,
    label_of,
)

SITUATION_SEED = 38
"""Seed of the plan (thesis section 3.8)."""
BLOCKING_ONLY_PER_CONFIGURATION = 60
DISTRACTOR_SCENES_PER_CONFIGURATION = 60
RECORDINGS_PER_DISTRACTOR_SCENE = 2
"""60 distractor scenes x 2 recordings = 120 situations with distractors per configuration."""
POSITION_NOISE = 0.25
"""Half width in metres of the uniform position noise, per axis (thesis 3.8)."""
ORIENTATION_NOISE = 0.5
"""Half width in radians of the uniform orientation noise (thesis 3.8)."""


@dataclasses.dataclass(frozen=True)
class Layout:
    """Nominal concept positions in the robot's nominal frame (x ahead, y left), metres.

    The same numbers as the simulator's ``layout`` block (``en_sim/config/simulator.yaml``).
    """

    nearby: float = 1.8
    distant: float = 3.0
    nearby_offset: float = 0.7
    distant_offset: float = 1.1

    def nominal(self, distance: Distance, location: Location) -> tuple[float, float]:
        ahead = self.nearby if distance is Distance.NEARBY else self.distant
        offset = self.nearby_offset if distance is Distance.NEARBY else self.distant_offset
        side = {Location.LEFT: 1.0, Location.MIDDLE: 0.0, Location.RIGHT: -1.0}[location]
        return ahead, side * offset


@dataclasses.dataclass(frozen=True)
class Pose2D:
    """A planar pose: metres and radians."""

    x: float
    y: float
    yaw: float


@dataclasses.dataclass(frozen=True)
class PoseNoise:
    """Half widths of the uniform noise on the poses of a situation (thesis 3.8, SPEC 3).

    The defaults are the thesis's, on the concepts and on the robot alike. Every pose draws
    its noise whatever the widths (a width of 0 draws and scales by 0), so the plan of one
    seed keeps every other pose when one width changes: ``robot_yaw=0`` gives the same
    scenes, seen by a robot that faces the entrance.
    """

    robot_position: float = POSITION_NOISE
    """Metres, per axis, on the robot's position."""
    robot_yaw: float = ORIENTATION_NOISE
    """Radians, on the robot's heading."""
    concept_position: float = POSITION_NOISE
    """Metres, per axis, on each concept's position."""
    concept_yaw: float = ORIENTATION_NOISE
    """Radians, on each concept's orientation."""

    def __post_init__(self) -> None:
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if (
                isinstance(value, bool)
                or not isinstance(value, (int, float))
                or not 0.0 <= value < float("inf")
            ):
                raise ValueError(
                    f"pose noise {field.name} must be a finite width >= 0, got {value!r}"
                )
            object.__setattr__(self, field.name, float(value))

    @classmethod
    def from_settings(cls, settings: dict[str, float]) -> PoseNoise:
        """The defaults with ``settings`` (field name -> width) changed."""
        known = {field.name for field in dataclasses.fields(cls)}
        unknown = sorted(set(settings) - known)
        if unknown:
            raise ValueError(
                f"unknown pose noise {', '.join(unknown)} (known: {', '.join(sorted(known))})"
            )
        return cls(**settings)

    def to_dict(self) -> dict[str, float]:
        return dataclasses.asdict(self)

    def robot(self, rng: np.random.Generator) -> Pose2D:
        """The robot's noisy pose about its nominal one (the origin)."""
        return _noisy(0.0, 0.0, self.robot_position, self.robot_yaw, rng)

    def concept(self, x: float, y: float, rng: np.random.Generator) -> Pose2D:
        """A concept's noisy pose about its nominal position ``(x, y)``."""
        return _noisy(x, y, self.concept_position, self.concept_yaw, rng)


THESIS_NOISE = PoseNoise()
"""The pose noise of thesis 3.8 and SPEC 3: 0.25 m and 0.5 rad, robot and concepts."""


@dataclasses.dataclass(frozen=True)
class PlacedConcept:
    """One observable concept of a situation at its exact (noisy) pose."""

    concept: Concept
    pose: Pose2D


@dataclasses.dataclass(frozen=True)
class Situation:
    """One failure situation: its placed concepts and the robot pose."""

    index: int
    placed: tuple[PlacedConcept, ...]
    robot: Pose2D

    @property
    def concepts(self) -> tuple[Concept, ...]:
        """What is there, without the poses."""
        return tuple(placed.concept for placed in self.placed)

    @property
    def blocking(self) -> Concept | None:
        """The concept at the blocking position, if any."""
        return next((concept for concept in self.concepts if concept.blocks), None)

    @property
    def has_distractors(self) -> bool:
        return any(not concept.blocks for concept in self.concepts)

    @property
    def label(self) -> str:
        """The ground-truth label: the sorted labels of the full scene's concepts, or
        ``nothing`` (`rs_util.concepts.label_of`)."""
        return label_of(self.concepts)


def configurations() -> list[tuple[ConceptType, Colour] | None]:
    """The 13 blocking configurations: nothing, then every (type, colour)."""
    return [None] + [(kind, colour) for kind in ConceptType for colour in Colour]


@functools.lru_cache(maxsize=4)
def build_situations(
    seed: int = SITUATION_SEED, layout: Layout = Layout(), noise: PoseNoise = THESIS_NOISE
) -> tuple[Situation, ...]:
    """The 2340 situations: per configuration 60 without, then 120 with distractors.

    ``noise`` changes only the poses: the scenes, their order and labels are the same.
    """
    rng = np.random.default_rng(seed)
    situations: list[Situation] = []
    for configuration in configurations():
        blocking = [] if configuration is None else [(*configuration, BLOCKING_POSITION)]
        scenes = [blocking] * BLOCKING_ONLY_PER_CONFIGURATION
        choices = distractor_sets(None if configuration is None else configuration[0])
        for pick in rng.integers(0, len(choices), size=DISTRACTOR_SCENES_PER_CONFIGURATION):
            scenes += [blocking + list(choices[pick])] * RECORDINGS_PER_DISTRACTOR_SCENE
        for placed in scenes:
            # Every recording has its own noise on the concepts' and the robot's poses.
            concepts = tuple(
                _placed(Concept(kind, colour, location, distance), layout, noise, rng)
                for kind, colour, (distance, location) in placed
            )
            situations.append(Situation(len(situations), concepts, noise.robot(rng)))
    return tuple(situations)


def redraw_poses(
    situation: Situation,
    rng: np.random.Generator,
    layout: Layout = Layout(),
    noise: PoseNoise = THESIS_NOISE,
) -> Situation:
    """The same scene with the pose noise drawn again: each concept about its nominal
    position, the robot about the origin, in the order of `build_situations`."""
    placed = tuple(_placed(p.concept, layout, noise, rng) for p in situation.placed)
    return dataclasses.replace(situation, placed=placed, robot=noise.robot(rng))


Placement = tuple[ConceptType, Colour, tuple[Distance, Location]]


@functools.cache
def distractor_sets(blocking: ConceptType | None) -> tuple[tuple[Placement, ...], ...]:
    """Every valid set of distractors beside a blocking concept of type ``blocking``.

    One to all of the other types (at most one concept per type), each at its own
    non-blocking position, in any colour: 360 sets beside a concept, 4860 beside nothing.
    """
    free = [kind for kind in ConceptType if kind != blocking]
    others = [position for position in POSITIONS if position != BLOCKING_POSITION]
    palette = [c for c in Colour]  # (listed: mypy 1.0 reads a StrEnum class iterated as str)
    sets = []
    for k in range(1, len(free) + 1):
        for kinds in itertools.combinations(free, k):
            for positions in itertools.permutations(others, k):
                for colours in itertools.product(palette, repeat=k):
                    sets.append(tuple(zip(kinds, colours, positions, strict=True)))
    return tuple(sets)


def _placed(
    concept: Concept, layout: Layout, noise: PoseNoise, rng: np.random.Generator
) -> PlacedConcept:
    """``concept`` about the nominal position of its location and distance."""
    assert concept.distance is not None and concept.location is not None  # placed by both
    nominal = layout.nominal(concept.distance, concept.location)
    return PlacedConcept(concept, noise.concept(*nominal, rng))


def _noisy(x: float, y: float, position: float, yaw: float, rng: np.random.Generator) -> Pose2D:
    """Uniform noise: two draws for the position, then one for the orientation."""
    dx, dy = rng.uniform(-position, position, size=2)
    return Pose2D(x + dx, y + dy, float(rng.uniform(-yaw, yaw)))
