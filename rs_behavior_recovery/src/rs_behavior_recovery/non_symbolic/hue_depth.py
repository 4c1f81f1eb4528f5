"""A heading-invariant feature vector of a failure snapshot: hue x depth of what is near.

The grid histograms of 5.1 (SPEC 6) tie every value to an image area, so a turn of the
robot's heading moves the blocking concept from one area to another. These features
count pixels wherever they are in the image:

- each pixel nearer than ``near_max`` metres (finite depth) gets a colour class, one of
  ``hue_bins`` equal hue sectors (HSV hue, red at 0) or, when its saturation is below
  ``grey_saturation``, one of two grey classes (dark: value <= 0.5, light); the class is
  read from a table of the 32768 colours of 5 bits per channel (each at its centre);
- and one of ``depth_bins`` equal depth bins over ``[0, near_max)``;
- the vector is the square root of each (colour class, depth bin) count divided by the
  pixels looked at: ``(hue_bins + 2) x depth_bins`` values, 40 by default, colour class
  major (class ``c``, depth bin ``d`` at ``c * depth_bins + d``).

The square root (the Hellinger embedding of a histogram) makes Euclidean distance
compare small counts, such as a distant ball's pixels, on the scale of large ones. The
share is of all pixels, so the size of what is near counts. ``stride`` looks at every
``stride``-th pixel row and column only (2: a quarter of the pixels, the same
histogram up to sampling). Input errors are those of :func:`features.validated`.

:func:`hue_depth_doorway_features` (``features.kind: hue_depth_doorway``) appends a
second such vector of only the near pixels that stand in front of the doorway
(:mod:`.doorway`): the distractors beside it, as near as the blocking concept, drop out.
"""

from __future__ import annotations

import dataclasses
import functools

import numpy as np

from rs_behavior_recovery.non_symbolic.doorway import DoorwayConfig, find_doorway, in_front_mask


@dataclasses.dataclass(frozen=True)
class HueDepthConfig:
    """The layout of the hue x depth features; the defaults give 40 values."""

    hue_bins: int = 8
    """Equal hue sectors of the saturated pixels."""
    depth_bins: int = 4
    """Equal depth bins over ``[0, near_max)``."""
    near_max: float = 3.0
    """Metres: only pixels nearer than this count (the blocking position is at 1.8 m)."""
    grey_saturation: float = 0.25
    """Pixels with an HSV saturation below this are grey (dark or light), not a hue."""
    stride: int = 2
    """Look at every ``stride``-th row and column (1: every pixel)."""

    def __post_init__(self) -> None:
        if self.hue_bins < 1 or self.depth_bins < 1 or self.stride < 1:
            raise ValueError("need hue_bins >= 1, depth_bins >= 1 and stride >= 1")
        if not self.near_max > 0.0:
            raise ValueError(f"near_max must be positive, got {self.near_max}")
        if not 0.0 <= self.grey_saturation <= 1.0:
            raise ValueError(f"grey_saturation must lie in [0, 1], got {self.grey_saturation}")

    @property
    def n_classes(self) -> int:
        """Colour classes: the hue sectors and the two greys."""
        return self.hue_bins + 2

    @property
    def n_features(self) -> int:
        return self.n_classes * self.depth_bins


def hue_depth_features(
    colour: np.ndarray, depth: np.ndarray, config: HueDepthConfig = HueDepthConfig()
) -> np.ndarray:
    """The ``float64`` hue x depth vector of an already validated snapshot."""
    step = config.stride
    depth = depth[::step, ::step]
    with np.errstate(invalid="ignore"):
        near = np.isfinite(depth) & (depth < config.near_max)
    return _histogram(colour[::step, ::step], depth, near, config)


def hue_depth_doorway_features(
    colour: np.ndarray,
    depth: np.ndarray,
    config: HueDepthConfig = HueDepthConfig(),
    doorway: DoorwayConfig | None = None,
) -> np.ndarray:
    """Two hue x depth vectors of an already validated snapshot, one after the other: of
    every near pixel (:func:`hue_depth_features`) and of the near pixels that stand in
    front of the doorway (:func:`.doorway.in_front_mask`; all zero when none is found)."""
    step = config.stride
    depth = depth[::step, ::step]
    colour = colour[::step, ::step]
    with np.errstate(invalid="ignore"):
        near = np.isfinite(depth) & (depth < config.near_max)
    doorway = doorway or DoorwayConfig()
    in_front = in_front_mask(depth, near, find_doorway(depth, doorway), doorway)
    return np.concatenate(
        [_histogram(colour, depth, near, config), _histogram(colour, depth, in_front, config)]
    )


def _histogram(
    colour: np.ndarray, depth: np.ndarray, mask: np.ndarray, config: HueDepthConfig
) -> np.ndarray:
    """The square-rooted share of the ``mask`` pixels in each (colour class, depth bin)."""
    rgb = colour[mask]  # (P, 3) of the masked pixels only
    # The colour class from a table over 5 bits per channel (32768 colours).
    code = (rgb[:, 0] >> 3).astype(np.int32) << 10
    code |= (rgb[:, 1] >> 3).astype(np.int32) << 5
    code |= rgb[:, 2] >> 3
    cls = _class_table(config.hue_bins, config.grey_saturation)[code]
    scaled = depth[mask] * (config.depth_bins / config.near_max)
    depth_bin = np.minimum(scaled.astype(np.int32), config.depth_bins - 1)
    counts = np.bincount(cls * config.depth_bins + depth_bin, minlength=config.n_features)
    return np.sqrt(counts / depth.size)


@functools.lru_cache(maxsize=4)
def _class_table(hue_bins: int, grey_saturation: float) -> np.ndarray:
    """The colour class of every 15-bit colour (5 bits per channel, the bin's centre)."""
    levels = (np.arange(32) * 8 + 4).astype(np.float64)
    red, green, blue = (a.ravel() for a in np.meshgrid(levels, levels, levels, indexing="ij"))
    rgb = np.stack([red, green, blue], axis=1)
    top, chroma = rgb.max(axis=1), rgb.max(axis=1) - rgb.min(axis=1)
    safe = np.maximum(chroma, 1e-9)
    sixths = np.where(
        top == red,
        np.mod((green - blue) / safe, 6.0),
        np.where(top == green, (blue - red) / safe + 2.0, (red - green) / safe + 4.0),
    )
    hue = np.minimum((sixths * (hue_bins / 6.0)).astype(np.int32), hue_bins - 1)
    grey = chroma < grey_saturation * top
    table = np.where(grey, hue_bins + (top > 127.5), hue).astype(np.int32)
    table.setflags(write=False)
    return table
