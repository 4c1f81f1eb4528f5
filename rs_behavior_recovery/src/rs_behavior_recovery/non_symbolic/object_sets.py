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
pairings of the slots (a dynamic programme over subsets) is the optimal assignment (what
``scipy.optimize.linear_sum_assignment`` finds on the padded cost matrix), computed for
every stored snapshot at once. A distractor on the side is one segment among the others: it adds at
most ``missing`` when unmatched, and nothing where both snapshots hold it.

A view (:class:`ObjectView`) may keep only the segments in front of the doorway (their
offset along the wall at most ``door_half_width``), or only the one of them nearest the
robot; the others are left out of both sets.
"""

from __future__ import annotations

import dataclasses
import enum

import numpy as np

from rs_behavior_recovery.non_symbolic.errors import SnapshotError
from rs_behavior_recovery.non_symbolic.objects import ObjectsConfig


class ObjectView(enum.Enum):
    """Which segments of a snapshot a view compares."""

    SCENE = "scene"
    """Every segment."""
    DOOR = "door"
    """The segments in front of the doorway (``door_half_width``)."""
    FRONT = "front"
    """The segment in front of the doorway nearest the robot (what blocks it, else what
    stands behind it), by its colour, size, shape and distance out from the wall (not its
    offset along it)."""
    FRONT_SHAPE = "front_shape"
    """``front`` without its colour."""


@dataclasses.dataclass(frozen=True)
class SetWeights:
    """How a segment's descriptor counts in the matching, and what a missing one costs."""

    colour: float = 1.0
    """Per unit of the square-rooted hue distribution (two hues apart: sqrt(2))."""
    size: float = 2.0
    """Per metre of width and height, and per square-rooted m^2 of area."""
    shape: float = 2.0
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
    if view is not ObjectView.SCENE:
        present &= np.abs(lateral) <= weights.door_half_width
    front = view in (ObjectView.FRONT, ObjectView.FRONT_SHAPE)
    if front:  # the one nearest the robot: the largest distance out from the wall
        out = np.where(present, slots[:, :, h + 6], -np.inf)
        nearest = np.argmax(out, axis=1)
        present &= np.arange(config.max_segments)[None, :] == nearest[:, None]
    scale = np.concatenate(
        [
            np.full(h, 0.0 if view is ObjectView.FRONT_SHAPE else weights.colour),
            np.full(3, weights.size),
            [weights.shape],
            [0.0 if front else weights.position, weights.position],
        ]
    )
    points = slots[:, :, 1:] * scale
    return np.where(present[:, :, None], points, 0.0), present


class StoredSets:
    """Stored segment sets, ``points`` (n, S, D) and ``present`` (n, S), laid out once for
    every query's matching.

    A matching does not depend on the order of a set's slots, so each set's segments are
    moved to its first slots and the sets sorted by how many they hold: stored slot ``j``
    then holds a segment in exactly the first ``count_j`` sets, and a query's pair costs
    with it are one product over those sets alone (absent slots cost nothing to compare).
    The slots' squared norms are kept, and, where every set holds at most one segment,
    each set's one point. A decision compares one failure with every stored snapshot:
    this leaves it the products over the segments that exist and the matching's
    arithmetic.
    """

    def __init__(self, points: np.ndarray, present: np.ndarray) -> None:
        self.points = points
        self.present = present
        n, slots, dims = points.shape
        counts = present.sum(axis=1)
        # Present slots first within a set (stable), sets by count, most first.
        within = np.argsort(~present, axis=1, kind="stable")
        packed = np.take_along_axis(points, within[:, :, None], axis=1)
        self.order = np.argsort(-counts, kind="stable")
        self.rank = np.empty(n, dtype=np.int64)
        self.rank[self.order] = np.arange(n)
        packed = packed[self.order]
        sorted_counts = counts[self.order]
        self.counts = [int((sorted_counts > j).sum()) for j in range(slots)]
        """How many of the sorted sets hold a segment in slot ``j``: the first ones."""
        self.blocks = [np.ascontiguousarray(packed[: self.counts[j], j]) for j in range(slots)]
        self.norms = [np.einsum("md,md->m", block, block) for block in self.blocks]
        self.single = bool(counts.max(initial=0) <= 1)
        if self.single:
            # Absent slots are all zero, so a set's one point is the sum of its slots.
            self.sums = points.sum(axis=1)
            self.sum_norms = np.einsum("nd,nd->n", self.sums, self.sums)
            self.has = present.any(axis=1)

    def __len__(self) -> int:
        return int(self.points.shape[0])

    def distances(self, query: np.ndarray, query_present: np.ndarray, missing: float) -> np.ndarray:
        """The matching distance from each of ``q`` query sets, ``query`` (q, S, D) and
        ``query_present`` (q, S), to each stored set, (q, n)."""
        if self.single and query_present.sum(axis=1).max(initial=0) <= 1:
            return self._single(query, query_present, missing)
        q, slots, dims = query.shape
        n = len(self)
        flat = query.reshape(q * slots, dims)
        query_norms = np.einsum("md,md->m", flat, flat)[:, None]
        absent = missing * query_present.astype(float)  # (q, S): a query segment unmatched
        # Pair costs (q, S query, S stored, n sorted sets): where both hold a segment,
        # their distance capped at leaving both unmatched; one absent: the present one
        # unmatched; both absent: nothing.
        cost = np.empty((q, slots, slots, n))
        for j, (block, norms) in enumerate(zip(self.blocks, self.norms, strict=True)):
            held = block.shape[0]
            squared = flat @ block.T  # (q*S, held)
            squared *= -2.0
            squared += query_norms
            squared += norms[None, :]
            np.maximum(squared, 0.0, out=squared)
            np.sqrt(squared, out=squared)
            np.minimum(squared, 2.0 * missing, out=squared)
            matched = squared.reshape(q, slots, held)
            cost[:, :, j, :held] = np.where(query_present[:, :, None], matched, missing)
            cost[:, :, j, held:] = absent[:, :, None]
        # The least-cost pairing of the slots: a dynamic programme over the stored slots
        # already taken (the query's slots in order), 2^S subsets instead of S! pairings.
        best: dict[int, np.ndarray] = {0: np.zeros((q, n))}
        for i in range(slots):
            step: dict[int, np.ndarray] = {}
            for taken, total in best.items():
                for j in range(slots):
                    if taken >> j & 1:
                        continue
                    value = total + cost[:, i, j]
                    key = taken | 1 << j
                    if key in step:
                        np.minimum(step[key], value, out=step[key])
                    else:
                        step[key] = value
            best = step
        return best[(1 << slots) - 1][:, self.rank]

    def _single(self, query: np.ndarray, query_present: np.ndarray, missing: float) -> np.ndarray:
        """:meth:`distances` where every set holds at most one segment (a ``front`` view):
        the pair's distance capped at ``2 * missing``, ``missing`` when one is absent."""
        a = query.sum(axis=1)
        has_a, has_b = query_present.any(axis=1)[:, None], self.has[None, :]
        squared = (
            np.einsum("qd,qd->q", a, a)[:, None] + self.sum_norms[None, :] - 2.0 * a @ self.sums.T
        )
        matched = np.minimum(np.sqrt(np.maximum(squared, 0.0)), 2.0 * missing)
        return np.where(has_a & has_b, matched, missing * (has_a ^ has_b))


def set_distance_rows(
    query: np.ndarray,
    query_present: np.ndarray,
    points: np.ndarray,
    present: np.ndarray,
    missing: float,
) -> np.ndarray:
    """The matching distance from each of ``q`` query sets to each of ``n`` sets, (q, n).

    ``query`` (q, S, D), ``query_present`` (q, S); ``points`` (n, S, D), ``present`` (n, S).
    Comparing many queries with the same sets: make their :class:`StoredSets` once.
    """
    return StoredSets(points, present).distances(query, query_present, missing)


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
        self.stored_ = StoredSets(self.points_, self.present_)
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
                self.table_[chunk] = self.stored_.distances(
                    self.points_[chunk], self.present_[chunk], self.missing
                )
                self.table_[chunk, chunk] = 0.0
                self.known_[chunk] = True
        return self.table_[situations]
