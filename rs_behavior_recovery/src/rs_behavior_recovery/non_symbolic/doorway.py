"""Where the doorway is in a depth image, and which near pixels stand in front of it.

A failure snapshot looks at an entrance: a wall a few metres away with a door opening in
it, through which the room's far side lies beyond the sensor's range (no reading). Within
a band of image rows above the floor and below the door's top (``band_top`` to
``band_bottom``, fractions of the height; only a person reaches that high), a column is,
by the distance along each pixel's ray (the depth and the camera's field of view),

- **hole** where most of its band pixels have no reading or lie ``hole_depth`` or
  farther;
- **wall** where most lie between ``wall_min`` and ``hole_depth``; a wall column nearer
  than ``edge_max`` beside an opening is a door **edge** (a farther one is where the wall
  passes out of the sensor's range, and the sky beside the wall's end has none);
- **near** otherwise: something stands in front of the wall.

The opening is the run of non-wall columns next to at least one edge that sees through
most (else the widest: a person may hide all of it), cut to its first and last hole
column. Seen from above, in the camera's frame (x right, z ahead), two edges in view give
the door's centre and the wall's direction; one edge gives the centre half a
``door_width`` from it along the wall (the direction fitted through every edge-like wall
column); none (both hidden by what stands in front) gives the point where the opening's
middle ray meets that wall line. :func:`in_front_mask` keeps the near pixels whose offset
along the wall from the door's centre is at most ``half_width``: the robot's heading and
position do not move them, the distractors beside the door (0.7 m out) mostly drop out. No
opening found: nothing stands in front of one.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np


@dataclasses.dataclass(frozen=True)
class DoorwayConfig:
    """How the doorway is found and how far beside its centre a pixel still counts."""

    band_top: float = 0.05
    """The first image row looked at for the wall and the opening, a fraction of the height."""
    band_bottom: float = 0.35
    """The end of the rows looked at (exclusive), a fraction of the height."""
    wall_min: float = 3.35
    """Metres along the pixel's ray: band pixels nearer than this stand in front of the wall."""
    hole_depth: float = 4.45
    """Metres along the ray: band pixels this far or farther (or without a reading) see
    through (the sensor's range ends at 4.5 m of depth)."""
    edge_max: float = 4.25
    """Metres: a wall column this near next to an opening is the door's edge (a farther
    one is where the wall passes out of the sensor's range)."""
    door_width: float = 1.0
    """Metres: the opening's width, to place its centre when only one edge is in view."""
    fit_columns: int = 40
    """Wall columns beside a lone edge that give the wall's direction."""
    half_width: float = 0.35
    """Metres along the wall either side of the door's centre that count as in front: the
    blocking concept stands within 0.25 m of it, a distractor beside it 0.45-0.95 m out
    (0.35 measured best against 0.25 and 0.5)."""
    horizontal_fov: float = 58.6
    """Degrees: the camera's horizontal field of view (a pixel column's bearing)."""

    def __post_init__(self) -> None:
        if not 0.0 <= self.band_top < self.band_bottom <= 1.0:
            raise ValueError(
                "need fractions 0 <= band_top < band_bottom <= 1, "
                f"got {self.band_top}, {self.band_bottom}"
            )
        if not 0.0 < self.wall_min < self.hole_depth:
            raise ValueError(
                f"need 0 < wall_min < hole_depth, got {self.wall_min}, {self.hole_depth}"
            )
        if not self.half_width > 0.0:
            raise ValueError(f"half_width must be positive, got {self.half_width}")
        if not self.door_width > 0.0 or self.fit_columns < 1:
            raise ValueError("need door_width > 0 and fit_columns >= 1")
        if not 0.0 < self.horizontal_fov < 180.0:
            raise ValueError(f"horizontal_fov must lie in (0, 180), got {self.horizontal_fov}")


@dataclasses.dataclass(frozen=True)
class Doorway:
    """A found doorway in the camera's frame seen from above: x right, z ahead (metres)."""

    centre: np.ndarray
    """(x, z) of the door's centre."""
    along: np.ndarray
    """Unit (x, z) along the wall, left to right in the image."""
    columns: tuple[int, int]
    """The first and last column of the opening."""


def column_focal(width: int, config: DoorwayConfig) -> float:
    """Pixels per unit of tan(bearing) for an image ``width`` columns wide."""
    return (width / 2.0) / math.tan(math.radians(config.horizontal_fov) / 2.0)


def find_doorway(depth: np.ndarray, config: DoorwayConfig = DoorwayConfig()) -> Doorway | None:
    """The doorway of a (validated, possibly strided) depth image, or None."""
    height, width = depth.shape
    top = min(height - 1, int(config.band_top * height))
    bottom = max(top + 1, int(config.band_bottom * height))
    focal = column_focal(width, config)
    x_per_z = (np.arange(width) - (width - 1) / 2.0) / focal
    y_per_z = (np.arange(top, bottom) - (height - 1) / 2.0) / focal
    # The distance along each pixel's ray (square pixels), not the depth along the axis:
    # the wall's near side comes closer in depth as the robot turns, not in range.
    band_z = depth[top:bottom]
    band = band_z * np.sqrt(1.0 + x_per_z[None, :] ** 2 + y_per_z[:, None] ** 2)
    with np.errstate(invalid="ignore"):
        hole = ~(band < config.hole_depth)  # NaN or far
        near = band < config.wall_min
    rows = band.shape[0]
    n_hole, n_near = hole.sum(axis=0), near.sum(axis=0)
    n_wall = rows - n_hole - n_near
    is_wall = (n_wall >= n_hole) & (n_wall >= n_near)
    is_hole = ~is_wall & (n_hole >= n_near)
    wall_pixels = ~(hole | near)
    with np.errstate(invalid="ignore", divide="ignore"):
        column_range = np.where(wall_pixels, band, 0.0).sum(axis=0) / n_wall  # NaN: no wall
        z = np.where(wall_pixels, band_z, 0.0).sum(axis=0) / n_wall
    is_edge = is_wall & (column_range < config.edge_max)
    opening = _opening(is_wall, is_hole, is_edge)
    if opening is None:
        return None
    start, stop = opening
    # (x, z) of each column's wall, seen from above.
    points = np.stack([z * x_per_z, z], axis=1)
    left, right = start > 0 and is_edge[start - 1], stop < width and is_edge[stop]
    columns = (start, stop - 1)
    if left and right:
        along = points[stop] - points[start - 1]
        norm = float(np.hypot(*along))
        if norm < 1e-6:
            return None
        return Doorway((points[stop] + points[start - 1]) / 2.0, along / norm, columns)
    walls = points[is_edge]
    along = _wall_direction(walls)
    half = config.door_width / 2.0
    if left:  # one edge in view: the centre half a door's width from it, into the opening
        return Doorway(points[start - 1] + half * along, along, columns)
    if right:
        return Doorway(points[stop] - half * along, along, columns)
    # Both edges hidden (by what stands in front): the opening's middle ray meets the wall.
    ray = np.array([x_per_z[(start + stop - 1) // 2], 1.0])
    base = walls.mean(axis=0)
    matrix = np.stack([ray, -along], axis=1)
    if abs(float(np.linalg.det(matrix))) < 1e-6:
        return None
    distance = np.linalg.solve(matrix, base)[0]
    return Doorway(distance * ray, along, columns)


def _opening(
    is_wall: np.ndarray, is_hole: np.ndarray, is_edge: np.ndarray
) -> tuple[int, int] | None:
    """The [start, stop) columns of the opening: among the runs of non-wall columns next
    to a door edge, the one that sees through most (else the widest: a person hides the
    whole opening), cut to its first and last seeing-through column."""
    width = is_wall.size
    best, best_key = None, (0, 0, 0, 0)
    for start, stop in _runs(~is_wall):
        edges = int(start > 0 and is_edge[start - 1]) + int(stop < width and is_edge[stop])
        holes = np.flatnonzero(is_hole[start:stop])
        key = (int(holes.size > 0), edges, holes.size, stop - start)
        if edges and key > best_key:
            best_key = key
            best = (start + holes[0], start + holes[-1] + 1) if holes.size else (start, stop)
    return best


def _wall_direction(points: np.ndarray) -> np.ndarray:
    """The unit (x, z) direction of a least-squares line through wall points, x growing."""
    if points.shape[0] < 2 or np.ptp(points[:, 0]) < 1e-6:
        return np.array([1.0, 0.0])
    slope = np.polyfit(points[:, 0], points[:, 1], 1)[0]
    return np.array([1.0, slope]) / math.hypot(1.0, slope)


def in_front_mask(
    depth: np.ndarray, near: np.ndarray, doorway: Doorway | None, config: DoorwayConfig
) -> np.ndarray:
    """The ``near`` pixels whose lateral offset from the door's centre is within reach."""
    if doorway is None:
        return np.zeros_like(near)
    height, width = depth.shape
    focal = column_focal(width, config)
    x_per_z = (np.arange(width) - (width - 1) / 2.0) / focal
    z = np.where(near, depth, 0.0)
    x = z * x_per_z[None, :]
    lateral = (x - doorway.centre[0]) * doorway.along[0] + (z - doorway.centre[1]) * doorway.along[
        1
    ]
    return near & (np.abs(lateral) <= config.half_width)


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """The [start, stop) runs of True in a 1-D mask."""
    padded = np.concatenate([[False], mask, [False]]).astype(np.int8)
    change = np.flatnonzero(np.diff(padded))
    return list(zip(change[0::2].tolist(), change[1::2].tolist(), strict=True))
