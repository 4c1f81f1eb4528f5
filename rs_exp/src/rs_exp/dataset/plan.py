"""What the dataset holds, sample by sample, before anything is rendered (thesis 3.8, 7.1).

Two kinds of samples (SPEC 8, 9):

- **failures**: the 2340 planned failure situations of `rs_exp.situations`, each in front
  of one of the three entrances (situation ``i`` at entrance ``i mod 3``), the robot at its
  noisy pose looking at it;
- **training**: 720 samples of one concept each in the empty place of thesis 7.1,
  3 types x 4 colours x 3 locations x 2 distances x 10, with the same pose noise as the
  situations (SPEC 3: +-0.25 m, +-0.5 rad, on the concept and on the robot).

The pose noise is a `PoseNoise` (the thesis's by default); with other widths every sample
keeps its scene, stamp and sensor-noise seed, and only the poses scale. `Visibility` says
when a rendered sample shows its concepts; the renderer draws the noise of one that does
not again (`rs_exp.dataset.render.render_visible`).

Every sample has its own time stamp (one second apart, failures from 1 s, training from
10001 s), so that a bag reads like a recording and a sample is found by its stamp, and its
own sensor-noise seed, so that it renders the same in any order and any worker.
Plain data: nothing here needs pybullet or ROS.
"""

from __future__ import annotations

import dataclasses
import enum
import itertools
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from rs_exp.situations import (
    SITUATION_SEED,
    THESIS_NOISE,
    Layout,
    PlacedConcept,
    PoseNoise,
    Situation,
    build_situations,
)
from rs_util.concepts import Colour, Concept, ConceptType, Distance, Location

if TYPE_CHECKING:
    from .truth import GroundTruth

TRAINING_REPETITIONS = 10
"""Samples per (type, colour, location, distance) in the training place (SPEC 8)."""
FAILURE_STAMP_START = 1.0
TRAINING_STAMP_START = 10001.0
STAMP_PERIOD = 1.0
"""Seconds between two samples' stamps."""
SAMPLES_PER_BAG = 180
"""A bag holds at most this many samples: 13 failure bags (one per blocking configuration
of `rs_exp.situations`) and 4 training bags, about 50 MB each."""


class SampleKind(enum.StrEnum):
    """The two parts of the dataset."""

    FAILURE = "failure"
    """A failure situation in front of an entrance (thesis 3.8)."""
    TRAINING = "training"
    """One concept in the empty training place, told what it is (thesis 7.1)."""


class Place(enum.StrEnum):
    """Where a sample is rendered: an entrance of the arena, or the empty place."""

    WEST = "west"
    """The entrance in the west wall."""
    SOUTH = "south"
    """The entrance in the south wall."""
    EAST = "east"
    """The entrance in the east wall."""
    EMPTY = "empty"
    """The training place without floor or walls."""


ENTRANCES = (Place.WEST, Place.SOUTH, Place.EAST)
"""In the order of `en_sim.Entrance`."""


@dataclasses.dataclass(frozen=True)
class Visibility:
    """When a rendered sample shows the concepts its ground truth lists."""

    min_pixels: int = 400
    """Pixels each concept must cover: about a sixth of a ball at the distant position
    (2,000-3,000 pixels in view), a 20 x 20 patch. 0 keeps every first draw."""
    max_redraws: int = 100
    """Draws of the pose noise after the first; then the draw whose least visible concept
    shows most is kept."""

    def __post_init__(self) -> None:
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 0:
                raise ValueError(f"visibility {field.name} must be an integer >= 0, got {value!r}")

    def to_dict(self) -> dict[str, int]:
        return dataclasses.asdict(self)

    def least_shown(self, truth: GroundTruth) -> int:
        """Pixels of the concept of ``truth`` (a `GroundTruth`) that shows least; no
        concepts: no limit."""
        return min((c.pixels for c in truth.placed), default=np.iinfo(np.int64).max)

    def shows(self, truth: GroundTruth) -> bool:
        return self.least_shown(truth) >= self.min_pixels


DEFAULT_VISIBILITY = Visibility()


@dataclasses.dataclass(frozen=True)
class PlannedSample:
    """One sample to render: the situation, where, its stamp and its sensor-noise seed."""

    kind: SampleKind
    situation: Situation
    place: Place
    stamp: float
    """Seconds; the stamp of all of the sample's messages."""
    noise_seed: int

    @property
    def index(self) -> int:
        """The situation index (failures) or the training sample number."""
        return self.situation.index


@dataclasses.dataclass(frozen=True)
class BagPlan:
    """The samples of one bag file, which one worker renders and writes on its own."""

    name: str
    """File name, e.g. ``failures_003.bag``."""
    samples: tuple[PlannedSample, ...]


def failure_samples(
    seed: int = SITUATION_SEED,
    noise: PoseNoise = THESIS_NOISE,
    entrances: Sequence[Place | str] = ENTRANCES,
) -> tuple[PlannedSample, ...]:
    """The 2340 failure situations, situation ``i`` at entrance ``i mod 3`` (or at
    ``entrances[i mod len(entrances)]``)."""
    places = tuple(Place(place) for place in entrances)
    if not places or Place.EMPTY in places:
        raise ValueError(f"failures need one or more entrances of {[p.value for p in ENTRANCES]}")
    return tuple(
        PlannedSample(
            SampleKind.FAILURE,
            situation,
            places[situation.index % len(places)],
            FAILURE_STAMP_START + situation.index * STAMP_PERIOD,
            _noise_seed(seed, SampleKind.FAILURE, situation.index),
        )
        for situation in build_situations(seed, noise=noise)
    )


def training_samples(
    seed: int = SITUATION_SEED, layout: Layout | None = None, noise: PoseNoise = THESIS_NOISE
) -> tuple[PlannedSample, ...]:
    """The 720 training samples: one concept each, in the order type, colour, location,
    distance, repetition; noisy poses drawn from a generator of their own."""
    layout = layout or Layout()
    rng = np.random.default_rng([seed, 7, 1])  # thesis 7.1: independent of the situations
    samples = []
    # (members listed: mypy 1.0 reads a StrEnum class iterated as str)
    grid = itertools.product(
        [t for t in ConceptType],
        [c for c in Colour],
        [loc for loc in Location],
        [d for d in Distance],
        range(TRAINING_REPETITIONS),
    )
    for number, (kind, colour, location, distance, _) in enumerate(grid):
        x, y = layout.nominal(distance, location)
        placed = PlacedConcept(Concept(kind, colour, location, distance), noise.concept(x, y, rng))
        situation = Situation(number, (placed,), noise.robot(rng))
        samples.append(
            PlannedSample(
                SampleKind.TRAINING,
                situation,
                Place.EMPTY,
                TRAINING_STAMP_START + number * STAMP_PERIOD,
                _noise_seed(seed, SampleKind.TRAINING, number),
            )
        )
    return tuple(samples)


def spread(samples: Sequence[PlannedSample], limit: int | None) -> tuple[PlannedSample, ...]:
    """At most ``limit`` samples, evenly spread over ``samples`` (all of them for None), so
    that a quick subset still has every configuration."""
    if limit is None or limit >= len(samples):
        return tuple(samples)
    if limit <= 0:
        return ()
    picks = np.unique(np.round(np.linspace(0, len(samples) - 1, limit)).astype(int))
    return tuple(samples[i] for i in picks)


def bag_plans(
    failures: Sequence[PlannedSample],
    training: Sequence[PlannedSample],
    per_bag: int = SAMPLES_PER_BAG,
) -> tuple[BagPlan, ...]:
    """Failures in ``failures_000.bag``, ... and training samples in ``training_000.bag``,
    ..., ``per_bag`` samples each, in plan order."""
    plans = []
    for prefix, samples in (("failures", failures), ("training", training)):
        for number, start in enumerate(range(0, len(samples), per_bag)):
            plans.append(
                BagPlan(f"{prefix}_{number:03d}.bag", tuple(samples[start : start + per_bag]))
            )
    return tuple(plans)


def _noise_seed(seed: int, kind: SampleKind, index: int) -> int:
    """A sample's own seed for the depth noise, from the dataset seed, its kind and index."""
    code = list(SampleKind).index(kind)
    return int(np.random.SeedSequence([seed, code, index]).generate_state(1)[0])
