"""Object-level raw features of a failure snapshot: its segments, each described alone.

The hue x depth histograms (:mod:`.hue_depth`) ignore where a pixel is, so a ball on the
side of the doorway looks like a ball in it, and an object's pixels mix with every other
object's. Here the snapshot is split into segments, and each segment is described on its
own, so that two snapshots are compared object by object (:mod:`.object_sets`):

1. **Foreground.** A pixel (every ``stride``-th row and column) is a candidate when it
   has a reading nearer than ``near_max`` and a saturated colour (HSV saturation at least
   ``min_saturation``): the walls, floor and the room behind the door are grey.
2. **Segments.** Candidate pixels are cut where the depth jumps by more than
   ``depth_step`` between neighbours (one object in front of another of the same colour)
   and labelled into 4-connected components (``scipy.ndimage.label``); components of
   fewer than ``min_pixels`` looked-at pixels are dropped.
3. **Descriptor** of each segment, from its pixels and their points (the camera's
   pinhole model, ``doorway.horizontal_fov``): its colour distribution (the square root
   of its share in each of ``hue_bins`` hue sectors), its size (width and height in
   metres, 5th to 95th percentile of its points; the square root of its area in m^2),
   its shape (the share of its bounding box it fills: a ball about pi/4, a box near 1),
   and its position relative to the doorway found in the same frame (:mod:`.doorway`):
   its offset along the wall from the door's centre and its distance out from the wall,
   in metres (no doorway found: the image's centre ray at the segment's depth).
4. **Vector.** The ``max_segments`` largest segments, largest first, each as
   ``1 + hue_bins + 6`` values (a presence flag, then the descriptor); absent slots are
   zero. The layout is :data:`SLOT_FIELDS`.

No symbol templates, symbols or ground truth are used: only the colour and depth images.
Input errors are those of :func:`.features.snapshot_features`.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
from scipy import ndimage

from rs_behavior_recovery.non_symbolic.doorway import (
    Doorway,
    DoorwayConfig,
    column_focal,
    find_doorway,
)
from rs_behavior_recovery.non_symbolic.hue_depth import _class_table

SLOT_FIELDS = ("present", "hue", "width", "height", "size", "fill", "lateral", "out")
"""The fields of a segment's slot, in order (``hue`` is ``hue_bins`` values)."""


@dataclasses.dataclass(frozen=True)
class ObjectsConfig:
    """How the snapshot is segmented and its segments described."""

    stride: int = 2
    """Look at every ``stride``-th row and column (2: 320 x 240 of a 640 x 480 image)."""
    near_max: float = 4.0
    """Metres of depth: farther pixels are the wall or beyond."""
    min_saturation: float = 0.3
    """HSV saturation of an object's pixel; the scene's walls and floor are grey."""
    depth_step: float = 0.12
    """Metres: a depth jump between neighbours larger than this separates two segments."""
    min_pixels: int = 40
    """Looked-at pixels of the smallest segment (a distant ball shows about 500)."""
    max_segments: int = 4
    """Segments kept, the largest first."""
    hue_bins: int = 8
    """Equal hue sectors of a segment's colour distribution."""

    def __post_init__(self) -> None:
        if self.stride < 1 or self.min_pixels < 1 or self.max_segments < 1 or self.hue_bins < 1:
            raise ValueError("need stride, min_pixels, max_segments and hue_bins >= 1")
        if not self.near_max > 0.0 or not self.depth_step > 0.0:
            raise ValueError("need near_max > 0 and depth_step > 0")
        if not 0.0 <= self.min_saturation <= 1.0:
            raise ValueError(f"min_saturation must lie in [0, 1], got {self.min_saturation}")

    @property
    def slot_size(self) -> int:
        """Values per segment: the flag, ``hue_bins`` colour values and 6 of size, shape and
        position."""
        return 1 + self.hue_bins + 6

    @property
    def n_features(self) -> int:
        return self.max_segments * self.slot_size


def object_features(
    colour: np.ndarray,
    depth: np.ndarray,
    config: ObjectsConfig = ObjectsConfig(),
    doorway: DoorwayConfig | None = None,
) -> np.ndarray:
    """The ``float64`` segment vector of an already validated snapshot (steps 1-4)."""
    doorway = doorway or DoorwayConfig()
    step = config.stride
    depth = depth[::step, ::step]
    colour = colour[::step, ::step]
    # 1. Foreground: a near reading with a saturated colour (a table over 15-bit colours).
    code = (colour[..., 0] >> 3).astype(np.int32) << 10
    code |= (colour[..., 1] >> 3).astype(np.int32) << 5
    code |= colour[..., 2] >> 3
    hue = colour_table(config.hue_bins, config.min_saturation)[code]
    with np.errstate(invalid="ignore"):
        candidate = (depth < config.near_max) & (hue >= 0)
    # 2. Segments: cut at depth jumps, then connected components.
    filled = np.where(np.isfinite(depth), depth, np.inf)
    with np.errstate(invalid="ignore"):
        jump = np.zeros_like(candidate)
        jump[:, 1:] |= np.abs(np.diff(filled, axis=1)) > config.depth_step
        jump[1:, :] |= np.abs(np.diff(filled, axis=0)) > config.depth_step
    labels, n = ndimage.label(candidate & ~jump)
    out = np.zeros(config.n_features)
    if n == 0:
        return out
    sizes = np.bincount(labels.ravel(), minlength=n + 1)[1:]
    order = np.argsort(-sizes, kind="stable")
    kept = [int(i) + 1 for i in order[: config.max_segments] if sizes[i] >= config.min_pixels]
    if not kept:
        return out
    height, width = depth.shape
    focal = column_focal(width, doorway)
    door = find_doorway(depth, doorway)
    rows, cols = np.nonzero(labels)
    which = labels[rows, cols]
    for slot, label in enumerate(kept):
        mine = which == label
        out[slot * config.slot_size : (slot + 1) * config.slot_size] = _describe(
            rows[mine], cols[mine], depth, hue, (height, width), focal, door, config
        )
    return out


def colour_table(hue_bins: int, min_saturation: float) -> np.ndarray:
    """The hue sector of every 15-bit colour (5 bits per channel, the bin's centre), or -1
    where it is grey (saturation below ``min_saturation``)."""
    return _colour_table(hue_bins, float(min_saturation))


@functools.lru_cache(maxsize=4)
def _colour_table(hue_bins: int, min_saturation: float) -> np.ndarray:
    # The hue x depth features' classes (the same sectors), their two greys as -1.
    classes = _class_table(hue_bins, min_saturation)
    table = np.where(classes < hue_bins, classes, -1).astype(np.int8)
    table.setflags(write=False)
    return table


def _describe(
    rows: np.ndarray,
    cols: np.ndarray,
    depth: np.ndarray,
    hue: np.ndarray,
    shape: tuple[int, int],
    focal: float,
    door: Doorway | None,
    config: ObjectsConfig,
) -> np.ndarray:
    """One segment's slot (step 3): flag, colour, width, height, size, fill, position."""
    height, width = shape
    z = depth[rows, cols]
    x = (cols - (width - 1) / 2.0) / focal * z
    y = (rows - (height - 1) / 2.0) / focal * z
    lo_x, hi_x = _spread(x)
    lo_y, hi_y = _spread(y)
    extent_x, extent_y = float(hi_x - lo_x), float(hi_y - lo_y)
    # Each looked-at pixel covers (z / focal)^2 m^2 of the object's surface.
    area = float(np.sum((z / focal) ** 2))
    box = (np.ptp(rows) + 1) * (np.ptp(cols) + 1)
    fill = rows.size / box
    colours = np.sqrt(np.bincount(hue[rows, cols], minlength=config.hue_bins) / rows.size)
    centre = np.array([float(np.median(x)), float(np.median(z))])
    lateral, out = _offset(centre, door)
    return np.concatenate(
        [[1.0], colours, [extent_x, extent_y, math.sqrt(area), fill, lateral, out]]
    )


def _spread(values: np.ndarray) -> tuple[float, float]:
    """The 5th and 95th percentile of ``values`` (the nearest ranks)."""
    n = values.size
    low, high = int(0.05 * (n - 1)), int(round(0.95 * (n - 1)))
    part = np.partition(values, (low, high))
    return float(part[low]), float(part[high])


def _offset(point: np.ndarray, door: Doorway | None) -> tuple[float, float]:
    """The point's (x, z) offset along the wall from the door's centre, and out from it
    (towards the camera); without a doorway, from the centre ray at 3.5 m."""
    if door is None:
        return float(point[0]), float(3.5 - point[1])
    delta = point - door.centre
    along = door.along
    normal = np.array([along[1], -along[0]])  # towards the camera (z decreasing)
    return float(delta @ along), float(delta @ normal)
