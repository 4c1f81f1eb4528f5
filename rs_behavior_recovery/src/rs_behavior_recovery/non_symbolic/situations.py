"""Dissimilarities between the dataset's failure situations, for the experiments (5.2).

In the experiments every failure is one of the dataset's recorded situations (3.8), so
its feature vector (5.1) is known in advance: a feature matrix with one row per
situation, ``(n_situations, 450)``. Distances between situations are computed once per
row, when a situation is first met as a failure, and shared by all runs of a process.
"""

from __future__ import annotations

import functools
import os
from collections.abc import Iterable

import numpy as np

from rs_behavior_recovery.non_symbolic.errors import SnapshotError
from rs_behavior_recovery.non_symbolic.features import (
    N_FEATURES,
    FeatureConfig,
    snapshot_features,
)


def feature_matrix(
    snapshots: Iterable[tuple[np.ndarray, np.ndarray]], config: FeatureConfig | None = None
) -> np.ndarray:
    """One feature vector per ``(colour, depth)`` snapshot, in order: ``(n, 450)``.

    Feed it the dataset's snapshots in situation order and ``np.save`` the result as the
    experiments' ``situation_features``.
    """
    config = config if config is not None else FeatureConfig()
    rows = [snapshot_features(colour, depth, config) for colour, depth in snapshots]
    return np.stack(rows) if rows else np.empty((0, config.n_features))


class SituationDistances:
    """Euclidean distances between the rows of a per-situation feature matrix."""

    def __init__(self, features: np.ndarray, n_features: int = N_FEATURES) -> None:
        features = np.asarray(features)
        if (
            features.ndim != 2
            or features.shape[1] != n_features
            or features.dtype.kind not in "fiu"
        ):
            raise SnapshotError(
                f"expected a feature matrix (n_situations, {n_features})",
                "features",
                features.shape,
                features.dtype,
            )
        if not np.isfinite(features).all():
            raise SnapshotError(
                "the feature matrix holds NaN or infinite values",
                "features",
                features.shape,
                features.dtype,
            )
        self.features = features.astype(np.float64)
        self.sq_norm_ = np.einsum("ij,ij->i", self.features, self.features)
        n = features.shape[0]
        self.table_ = np.zeros((n, n))
        self.known_ = np.zeros(n, dtype=bool)

    @property
    def n_situations(self) -> int:
        return self.features.shape[0]

    def check(self, situations: np.ndarray) -> None:
        """`SnapshotError` unless every situation has a row: the feature matrix must pair
        with the dataset it is used with, one row per situation."""
        outside = situations[(situations < 0) | (situations >= self.n_situations)]
        if outside.size:
            raise SnapshotError(
                f"situation {int(outside[0])} has no row: the feature matrix has "
                f"{self.n_situations} rows, one per situation of the dataset it was made for",
                "situation_features",
                self.features.shape,
                self.features.dtype,
            )

    def rows(self, situations: np.ndarray) -> np.ndarray:
        """Distances from each of ``situations`` to every situation, (len, n_situations)."""
        situations = np.asarray(situations, dtype=np.int64)
        self.check(situations)
        missing = np.unique(situations[~self.known_[situations]])
        if missing.size:
            x = self.features[missing]
            squared = self.sq_norm_[missing, None] - 2.0 * x @ self.features.T + self.sq_norm_
            distance = np.sqrt(np.maximum(squared, 0.0))
            distance[np.arange(missing.size), missing] = 0.0  # a situation is itself
            self.table_[missing] = distance
            self.known_[missing] = True
        return self.table_[situations]


@functools.lru_cache(maxsize=4)
def load_situation_distances(path: str, n_features: int = N_FEATURES) -> SituationDistances:
    """The distances of the feature matrix in the ``.npy`` file ``path`` (cached per process)."""
    if not path:
        raise FileNotFoundError(
            "the non-symbolic recoverer needs one feature vector per dataset situation: "
            f"set 'situation_features' to a .npy file of shape (n_situations, {n_features}), the "
            "features of every recorded snapshot (features.snapshot_features)"
        )
    path = os.path.expanduser(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"situation_features: no such file {path!r}")
    try:
        features = np.load(path)
    except (ValueError, OSError, EOFError) as error:
        raise ValueError(
            f"situation_features: {path!r} is not a .npy feature matrix ({error})"
        ) from None
    return SituationDistances(features, n_features)
