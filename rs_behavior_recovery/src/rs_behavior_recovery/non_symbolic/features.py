"""The low-level feature vector of a failure snapshot (thesis 5.1, SPEC 6).

Three feature sets (``features.kind``): ``grid450``, the thesis's grid histograms described
here; ``hue_depth``, the heading-invariant hue x depth histogram of what is near
(:mod:`.hue_depth`); and ``hue_depth_doorway``, that histogram followed by the same of
what stands in front of the doorway (:mod:`.doorway`). All take the same snapshot and
refuse the same bad input.

The colour image (``H x W x 3`` ``uint8`` RGB) and the depth image (``H x W`` float,
metres) are split into a 3 x 3 grid of equal areas (figure 5.1): pixel row ``y``
belongs to area row ``3 y // H``, column ``x`` to area column ``3 x // W``, so with
sizes not divisible by 3 the areas differ by at most one pixel row or column. Per
area, in row-major order (top-left first):

- a 20-bin depth histogram over ``[0, 5)`` m, bins 0.25 m wide; a finite depth of 5 m or
  more falls in the last bin ("5 m or farther", beyond the Kinect's range);
- a 10-bin histogram of each of the R, G and B channels over ``0..255`` (bin
  ``value * 10 // 256``).

Each histogram is normalised to sum to 1 over the area's pixels, so every value lies in
``[0, 1]`` and the vector holds 9 x (20 + 3 x 10) = 450 values: area ``a`` occupies
``[50 a, 50 a + 50)``, its depth bins first, then R, G, B (:func:`feature_slices`).

Depth pixels that are NaN or infinite carry no reading (ROS depth images mark missing
returns with NaN) and are left out of their area's depth histogram. An area without a
single valid depth pixel (an open doorway beyond the sensor's range) gets an all-zero
depth histogram: "no reading here" is a feature of its own (``empty_area=raise`` refuses
such snapshots instead). A depth image without one valid pixel (a dead sensor), a negative
finite depth, a wrong dtype, shape or channel count raise :class:`SnapshotError`.
"""

from __future__ import annotations

import dataclasses
import enum
import functools

import numpy as np

from rs_behavior_recovery.non_symbolic.doorway import DoorwayConfig
from rs_behavior_recovery.non_symbolic.errors import SnapshotError
from rs_behavior_recovery.non_symbolic.hue_depth import (
    HueDepthConfig,
    hue_depth_doorway_features,
    hue_depth_features,
)
from rs_behavior_recovery.non_symbolic.objects import ObjectsConfig, object_features


class FeatureSet(enum.Enum):
    """Which feature vector describes a snapshot."""

    GRID450 = "grid450"
    """Thesis 5.1, SPEC 6: 3 x 3 areas x (depth + R, G, B histograms), 450 values."""
    HUE_DEPTH = "hue_depth"
    """Hue x depth of the pixels nearer than 3 m, wherever they are (40 values)."""
    HUE_DEPTH_DOORWAY = "hue_depth_doorway"
    """``hue_depth``, then the same of the near pixels in front of the doorway (80 values)."""
    OBJECTS = "objects"
    """The snapshot's segments, each described alone (:mod:`.objects`, 60 values)."""


class EmptyArea(enum.Enum):
    """What an area without one valid depth pixel becomes."""

    ZEROS = "zeros"
    """An all-zero depth histogram: "no reading here" is a feature of its own (default)."""
    RAISE = "raise"
    """Raise :class:`SnapshotError`: the snapshot cannot be described."""


@dataclasses.dataclass(frozen=True)
class FeatureConfig:
    """The feature set and its layout; the defaults give the 450 values of SPEC 6 (5.1)."""

    kind: FeatureSet = FeatureSet.GRID450
    """grid450 (thesis 5.1) or hue_depth (heading-invariant, :mod:`.hue_depth`)."""
    grid: int = 3
    """Areas per image side (3 x 3 = 9 areas, figure 5.1)."""
    depth_bins: int = 20
    colour_bins: int = 10
    depth_min: float = 0.0
    """Lower edge of the first depth bin, metres."""
    depth_max: float = 5.0
    """Upper edge of the last depth bin, metres; farther finite depths join the last bin."""
    empty_area: EmptyArea = EmptyArea.ZEROS
    hue_depth: HueDepthConfig = dataclasses.field(default_factory=HueDepthConfig)
    """The layout of ``kind: hue_depth`` (and of each half of ``hue_depth_doorway``)."""
    doorway: DoorwayConfig = dataclasses.field(default_factory=DoorwayConfig)
    """How ``kind: hue_depth_doorway`` finds the doorway and what stands in front of it."""
    objects: ObjectsConfig = dataclasses.field(default_factory=ObjectsConfig)
    """How ``kind: objects`` segments the snapshot and describes its segments."""

    def __post_init__(self) -> None:
        if self.grid < 1 or self.depth_bins < 1 or not 1 <= self.colour_bins <= 256:
            raise ValueError("need grid >= 1, depth_bins >= 1 and 1 <= colour_bins <= 256")
        if not 0.0 <= self.depth_min < self.depth_max:
            raise ValueError(
                f"need 0 <= depth_min < depth_max, got {self.depth_min}, {self.depth_max}"
            )
        object.__setattr__(self, "empty_area", EmptyArea(self.empty_area))
        object.__setattr__(self, "kind", FeatureSet(self.kind))

    @property
    def area_size(self) -> int:
        """Values per area: the depth histogram and one colour histogram per channel."""
        return self.depth_bins + 3 * self.colour_bins

    @property
    def hue_depth_blocks(self) -> int:
        """Hue x depth vectors one after the other in the features (the views' input)."""
        return 2 if self.kind is FeatureSet.HUE_DEPTH_DOORWAY else 1

    @property
    def n_features(self) -> int:
        if self.kind is FeatureSet.HUE_DEPTH:
            return self.hue_depth.n_features
        if self.kind is FeatureSet.HUE_DEPTH_DOORWAY:
            return 2 * self.hue_depth.n_features
        if self.kind is FeatureSet.OBJECTS:
            return self.objects.n_features
        return self.grid * self.grid * self.area_size


N_FEATURES = FeatureConfig().n_features
"""450: the length of the thesis's feature vector."""


def snapshot_features(
    colour: np.ndarray, depth: np.ndarray, config: FeatureConfig = FeatureConfig()
) -> np.ndarray:
    """The ``float64`` feature vector of one colour and depth snapshot (``config.kind``)."""
    colour, depth = _validated(colour, depth, config)
    if config.kind is FeatureSet.HUE_DEPTH:
        return hue_depth_features(colour, depth, config.hue_depth)
    if config.kind is FeatureSet.HUE_DEPTH_DOORWAY:
        return hue_depth_doorway_features(colour, depth, config.hue_depth, config.doorway)
    if config.kind is FeatureSet.OBJECTS:
        return object_features(colour, depth, config.objects, config.doorway)
    height, width = depth.shape
    n_areas, c = config.grid**2, config.colour_bins
    area = _area_map(height, width, config.grid)

    # Colour: one bincount over (area, channel, bin) for all three channels at once.
    bins = (colour.astype(np.uint16) * c) >> 8
    keys = (area[:, :, None] * 3 + np.arange(3)) * c + bins
    colour_counts = np.bincount(keys.ravel(), minlength=n_areas * 3 * c)
    colour_hist = colour_counts.reshape(n_areas, 3 * c) / np.bincount(area.ravel())[:, None]

    # Depth: only finite pixels count; far ones join the last bin.
    valid = np.isfinite(depth)
    span = config.depth_max - config.depth_min
    scaled = (depth[valid] - config.depth_min) * (config.depth_bins / span)
    # Clipped before the cast: a depth of 1e30 m would overflow int64 (and bin nowhere).
    depth_bin = np.clip(scaled, 0, config.depth_bins - 1).astype(np.int64)
    depth_counts = np.bincount(
        area[valid] * config.depth_bins + depth_bin, minlength=n_areas * config.depth_bins
    )
    depth_counts = depth_counts.reshape(n_areas, config.depth_bins).astype(np.float64)
    per_area = depth_counts.sum(axis=1)
    if not per_area.any():
        raise SnapshotError(
            "the depth image has no finite depth pixel (is the sensor working?)",
            "depth",
            depth.shape,
            depth.dtype,
        )
    if (per_area == 0).any() and config.empty_area is EmptyArea.RAISE:
        empty = [int(a) for a in np.flatnonzero(per_area == 0)]
        raise SnapshotError(
            f"areas {empty} (row-major, 0 = top-left) have no finite depth "
            "pixel; set empty_area=zeros to describe them as empty",
            "depth",
            depth.shape,
            depth.dtype,
        )
    depth_hist = depth_counts / np.maximum(per_area, 1.0)[:, None]
    return np.concatenate([depth_hist, colour_hist], axis=1).ravel()


def feature_slices(config: FeatureConfig = FeatureConfig()) -> dict[tuple[int, str], slice]:
    """Where each histogram sits: ``(area, "depth" | "red" | "green" | "blue") -> slice``."""
    out = {}
    for a in range(config.grid**2):
        start = a * config.area_size
        out[a, "depth"] = slice(start, start + config.depth_bins)
        for i, channel in enumerate(("red", "green", "blue")):
            first = start + config.depth_bins + i * config.colour_bins
            out[a, channel] = slice(first, first + config.colour_bins)
    return out


def as_feature_vector(observation: object, config: FeatureConfig = FeatureConfig()) -> np.ndarray:
    """A feature vector from a ready vector, a ``(colour, depth)`` pair or a mapping.

    A mapping needs the keys ``colour`` (or ``color``) and ``depth``.
    """
    if isinstance(observation, dict):
        colour = observation.get("colour", observation.get("color"))
        if colour is None or "depth" not in observation:
            raise SnapshotError(
                "a snapshot mapping needs the keys 'colour' and 'depth'", "features"
            )
        return snapshot_features(colour, observation["depth"], config)
    if isinstance(observation, (tuple, list)) and len(observation) == 2:
        return snapshot_features(observation[0], observation[1], config)
    vector = np.asarray(observation)
    if vector.shape != (config.n_features,) or vector.dtype.kind not in "fiu":
        raise SnapshotError(
            f"expected a feature vector of {config.n_features} numbers or a "
            "(colour, depth) snapshot",
            "features",
            vector.shape,
            vector.dtype,
        )
    vector = vector.astype(np.float64)
    if not np.isfinite(vector).all():
        raise SnapshotError(
            "the feature vector holds NaN or infinite values",
            "features",
            vector.shape,
            vector.dtype,
        )
    return vector


# -- validation ----------------------------------------------------------------------------
def _validated(
    colour: np.ndarray, depth: np.ndarray, config: FeatureConfig
) -> tuple[np.ndarray, np.ndarray]:
    colour, depth = np.asarray(colour), np.asarray(depth)
    if colour.dtype != np.uint8:
        raise SnapshotError(
            "the colour image must be uint8 RGB", "colour", colour.shape, colour.dtype
        )
    if colour.ndim != 3 or colour.shape[2] != 3:
        raise SnapshotError(
            "the colour image must have shape (H, W, 3): three channels, RGB",
            "colour",
            colour.shape,
            colour.dtype,
        )
    if depth.dtype not in (np.float32, np.float64):
        raise SnapshotError(
            "the depth image must be float32 (or float64) metres; convert uint16 millimetres first",
            "depth",
            depth.shape,
            depth.dtype,
        )
    if depth.ndim != 2:
        raise SnapshotError(
            "the depth image must have shape (H, W)", "depth", depth.shape, depth.dtype
        )
    if depth.shape != colour.shape[:2]:
        raise SnapshotError(
            f"the depth image must have the colour image's size {colour.shape[:2]}",
            "depth",
            depth.shape,
            depth.dtype,
        )
    if config.kind is FeatureSet.GRID450 and min(depth.shape) < config.grid:
        raise SnapshotError(
            f"the images must be at least {config.grid} x {config.grid} pixels, one per area",
            "depth",
            depth.shape,
            depth.dtype,
        )
    with np.errstate(invalid="ignore"):
        if ((depth < 0) & np.isfinite(depth)).any():
            raise SnapshotError(
                "the depth image holds negative depths", "depth", depth.shape, depth.dtype
            )
    if config.kind is not FeatureSet.GRID450 and not np.isfinite(depth).any():
        raise SnapshotError(
            "the depth image has no finite depth pixel (is the sensor working?)",
            "depth",
            depth.shape,
            depth.dtype,
        )
    return colour, depth


@functools.lru_cache(maxsize=8)
def _area_map(height: int, width: int, grid: int) -> np.ndarray:
    """Area index (row-major) of every pixel; cached per image size."""
    rows = np.arange(height) * grid // height
    cols = np.arange(width) * grid // width
    area = rows[:, None] * grid + cols[None, :]
    area.setflags(write=False)
    return area
