"""Two snapshots compared as sets of segments: an optimal matching of their objects.

A snapshot's segment vector (:mod:`.objects`) holds up to ``S`` segments. Each segment is
weighted into one point (:func:`segment_points`): its colour distribution times
``colour``, its width, height and size times ``size``, its fill times ``shape`` and its
offsets from the doorway times ``position``. Two snapshots' distance is the least total
cost of matching their segments one to one (:func:`set_distance_rows`):

- a matched pair costs the Euclidean distance of their points, at most ``2 * missing``
  (a pair that far apart is better left unmatched);
- a segment left unmatched costs ``missing``.

With ``S`` slots on each side, absent slots count as dummies, so the least cost over the
``S!`` pairings of the slots is the optimal assignment (what ``scipy.optimize.
linear_sum_assignment`` finds on the padded cost matrix), computed for every stored
snapshot at once. A distractor on the side is one segment among the others: it adds at
most ``missing`` when unmatched, and nothing where both snapshots hold it.

A view (:class:`ObjectView`) may keep only the segments in front of the doorway (their
offset along the wall at most ``door_half_width``); the others are left out of both sets.
"""

from __future__ import annotations

import dataclasses
import enum
import itertools

import numpy as np

from rs_behavior_recovery.non_symbolic.errors import SnapshotError
from rs_behavior_recovery.non_symbolic.objects import ObjectsConfig


class ObjectView(enum.Enum):
    """Which segments of a snapshot a view compares."""

    SCENE = "scene"
    """Every segment."""
    DOOR = "door"
    """The segments in front of the doorway (``door_half_width``)."""


@dataclasses.dataclass(frozen=True)
class SetWeights:
    """How a segment's descriptor counts in the matching, and what a missing one costs."""

    colour: float = 1.0
    """Per unit of the square-rooted hue distribution (two hues apart: sqrt(2))."""
    size: float = 1.0
    """Per metre of width and height, and per square-rooted m^2 of area."""
    shape: float = 1.0
    """Per unit of the bounding box's fill."""
    position: float = 1.0
    """Per metre of offset along the wall and out from it."""
    missing: float = 0.8
    """The cost of a segment the other snapshot has no match for."""
    door_half_width: float = 0.45
    """Metres along the wall from the door's centre: ``door`` keeps these segments."""


def segment_points(
    features: np.ndarray, config: ObjectsConfig, weights: SetWeights, view: ObjectView
) -> tuple[np.ndarray, np.ndarray]:
    """Each snapshot's weighted segment points ``(n, S, D)`` and which are kept ``(n, S)``."""
    features = np.asarray(features, dtype=np.float64)
    if features.ndim != 2 or features.shape[1] != config.n_features:
        raise SnapshotError(
            f"expected segment vectors (n, {config.n_features})",
            "features",
            features.shape,
            features.dtype,
        )
    slots = features.reshape(features.shape[0], config.max_segments, config.slot_size)
    h = config.hue_bins
    present = slots[:, :, 0] > 0.5
    lateral = slots[:, :, h + 5]
    if view is ObjectView.DOOR:
        present &= np.abs(lateral) <= weights.door_half_width
    scale = np.concatenate(
        [
            np.full(h, weights.colour),
            np.full(3, weights.size),
            [weights.shape],
            np.full(2, weights.position),
        ]
    )
    points = slots[:, :, 1:] * scale
    return np.where(present[:, :, None], points, 0.0), present


def set_distance_rows(
    query: np.ndarray,
    query_present: np.ndarray,
    points: np.ndarray,
    present: np.ndarray,
    missing: float,
) -> np.ndarray:
    """The matching distance from each of ``q`` query sets to each of ``n`` sets, (q, n).

    ``query`` (q, S, D), ``query_present`` (q, S); ``points`` (n, S, D), ``present`` (n, S).
    """
    slots = points.shape[1]
    # Pair costs (q, n, S, S): matched, capped at leaving both unmatched; one absent: the
    # present one unmatched; both absent: nothing.
    diff = query[:, None, :, None, :] - points[None, :, None, :, :]
    matched = np.minimum(np.sqrt(np.einsum("qnijd,qnijd->qnij", diff, diff)), 2.0 * missing)
    a = query_present[:, None, :, None]
    b = present[None, :, None, :]
    cost = np.where(a & b, matched, np.where(a | b, missing, 0.0))
    best = np.full(cost.shape[:2], np.inf)
    rows = np.arange(slots)
    for pairing in itertools.permutations(range(slots)):
        best = np.minimum(best, cost[:, :, rows, list(pairing)].sum(axis=2))
    return best


class SetDistances:
    """Matching distances between the dataset situations' segment sets, row by row on
    first use and shared by every run of a process (as :class:`.situations.
    SituationDistances`)."""

    def __init__(
        self,
        features: np.ndarray,
        config: ObjectsConfig,
        weights: SetWeights,
        view: ObjectView,
    ) -> None:
        if not np.isfinite(np.asarray(features, dtype=np.float64)).all():
            raise SnapshotError(
                "the feature matrix holds NaN or infinite values",
                "features",
                np.shape(features),
                np.asarray(features).dtype,
            )
        self.points_, self.present_ = segment_points(features, config, weights, view)
        self.missing = weights.missing
        n = self.points_.shape[0]
        self.table_ = np.zeros((n, n))
        self.known_ = np.zeros(n, dtype=bool)

    @property
    def n_situations(self) -> int:
        return self.points_.shape[0]

    def rows(self, situations: np.ndarray) -> np.ndarray:
        """Distances from each of ``situations`` to every situation, (len, n_situations)."""
        situations = np.asarray(situations, dtype=np.int64)
        missing = np.unique(situations[~self.known_[situations]])
        for chunk in np.array_split(missing, max(1, missing.size // 8)):
            if chunk.size:
                self.table_[chunk] = set_distance_rows(
                    self.points_[chunk],
                    self.present_[chunk],
                    self.points_,
                    self.present_,
                    self.missing,
                )
                self.table_[chunk, chunk] = 0.0
                self.known_[chunk] = True
        return self.table_[situations]
