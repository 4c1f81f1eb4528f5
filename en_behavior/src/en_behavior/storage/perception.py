"""The perception dataset of thesis figure 7.2: observation -> feature sets -> feature vectors.

A vector is kept as a BLOB of little-endian float32 values: the 28 surface features of
7.4.2 take 112 bytes, a 450-value histogram 1800, both round-trip bit for bit as float32
on SQLite and PostgreSQL alike, and a whole feature set loads into one numpy matrix
without parsing text. (A JSON array would be readable by eye but four times larger and
slow to parse; the features are computed in float32 precision anyway.)

The functions take an open SQLAlchemy connection inside a transaction; the store decides
where transactions begin and end.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np
import sqlalchemy as sa

from en_behavior.storage.schema import feature_sets, feature_vectors, observations

VECTOR_DTYPE = np.dtype("<f4")
"""How vector values are stored: float32, little-endian."""

# Values go as parameters: each statement is compiled once and cached.
_INSERT_OBSERVATION = observations.insert()
_INSERT_FEATURE_SET = feature_sets.insert()
_INSERT_FEATURE_VECTOR = feature_vectors.insert()


@dataclasses.dataclass(frozen=True)
class FeatureSet:
    """The output of one feature extraction on an observation: one vector per segment."""

    kind: str
    """Which extraction, e.g. ``surface`` (7.4.2, 28 values) or ``histogram`` (5, 450)."""
    vectors: np.ndarray
    """``(n, dimension)`` float32 values, one row per segment or image region."""
    labels: tuple[str, ...] = ()
    """Annotation per row (e.g. the concept a training surface shows); empty if none."""

    def __post_init__(self) -> None:
        vectors = np.atleast_2d(np.asarray(self.vectors, dtype=VECTOR_DTYPE))
        if vectors.ndim != 2:
            raise ValueError(f"feature vectors must be a matrix, got shape {vectors.shape}")
        labels = tuple(self.labels) or ("",) * len(vectors)
        if len(labels) != len(vectors):
            raise ValueError(f"{len(labels)} labels for {len(vectors)} feature vectors")
        object.__setattr__(self, "vectors", vectors)
        object.__setattr__(self, "labels", labels)

    @property
    def dimension(self) -> int:
        return int(self.vectors.shape[1])

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, FeatureSet)
            and self.kind == other.kind
            and self.labels == other.labels
            and np.array_equal(self.vectors, other.vectors)
        )

    __hash__ = None  # type: ignore[assignment]  # mutable array inside


@dataclasses.dataclass(frozen=True)
class Observation:
    """One snapshot of a failure situation or a training scene (figure 7.2)."""

    stamp: float
    feature_sets: tuple[FeatureSet, ...]
    label: str = ""
    """Annotation of the whole scene, e.g. ``distant-green-left-ball``; empty if none."""


@dataclasses.dataclass(frozen=True)
class StoredObservation:
    """An observation as read back, with where it came from."""

    id: int
    robot: str
    experience_id: int | None
    observation: Observation


def encode_vector(values: np.ndarray) -> bytes:
    return np.ascontiguousarray(values, dtype=VECTOR_DTYPE).tobytes()


def decode_vectors(blobs: Sequence[bytes], dimension: int) -> np.ndarray:
    """``(len(blobs), dimension)`` float32; a blob of the wrong size is an error."""
    matrix = np.empty((len(blobs), dimension), dtype=VECTOR_DTYPE)
    for row, blob in enumerate(blobs):
        values = np.frombuffer(blob, dtype=VECTOR_DTYPE)
        if values.size != dimension:
            raise ValueError(
                f"a stored feature vector has {values.size} values, "
                f"its feature set says {dimension}"
            )
        matrix[row] = values
    return matrix


def insert_observation(
    connection: sa.engine.Connection,
    observation: Observation,
    robot: str,
    experience_id: int | None = None,
) -> int:
    """Write ``observation`` with its feature sets and vectors; returns its id."""
    result = connection.execute(
        _INSERT_OBSERVATION,
        {
            "robot": robot,
            "experience_id": experience_id,
            "stamp": float(observation.stamp),
            "label": observation.label,
        },
    )
    observation_id = int(result.inserted_primary_key[0])
    for position, feature_set in enumerate(observation.feature_sets):
        result = connection.execute(
            _INSERT_FEATURE_SET,
            {
                "observation_id": observation_id,
                "position": position,
                "kind": feature_set.kind,
                "dimension": feature_set.dimension,
            },
        )
        set_id = int(result.inserted_primary_key[0])
        rows = [
            {
                "feature_set_id": set_id,
                "position": i,
                "label": label,
                "vector": encode_vector(vector),
            }
            for i, (vector, label) in enumerate(
                zip(feature_set.vectors, feature_set.labels, strict=True)
            )
        ]
        if rows:
            connection.execute(_INSERT_FEATURE_VECTOR, rows)
    return observation_id


def select_observations(
    connection: sa.engine.Connection, where: sa.sql.ColumnElement | None = None
) -> list[StoredObservation]:
    """The observations matching ``where`` (all if None), oldest first, with their children."""
    chosen = sa.select(observations.c.id)
    if where is not None:
        chosen = chosen.where(where)
    heads = connection.execute(
        sa.select(observations)
        .where(observations.c.id.in_(chosen.scalar_subquery()))
        .order_by(observations.c.id)
    ).all()
    if not heads:
        return []
    sets = connection.execute(
        sa.select(feature_sets)
        .where(feature_sets.c.observation_id.in_(chosen.scalar_subquery()))
        .order_by(feature_sets.c.observation_id, feature_sets.c.position)
    ).all()
    members: dict[int, list] = {row.id: [] for row in sets}
    for row in connection.execute(
        sa.select(
            feature_vectors.c.feature_set_id, feature_vectors.c.label, feature_vectors.c.vector
        )
        .join(feature_sets, feature_sets.c.id == feature_vectors.c.feature_set_id)
        .where(feature_sets.c.observation_id.in_(chosen.scalar_subquery()))
        .order_by(feature_vectors.c.feature_set_id, feature_vectors.c.position)
    ):
        members[row.feature_set_id].append(row)
    children: dict[int, list[FeatureSet]] = {head.id: [] for head in heads}
    for row in sets:
        rows = members[row.id]
        matrix = decode_vectors([member.vector for member in rows], row.dimension)
        children[row.observation_id].append(
            FeatureSet(row.kind, matrix, tuple(member.label for member in rows))
        )
    return [
        StoredObservation(
            head.id,
            head.robot,
            head.experience_id,
            Observation(head.stamp, tuple(children[head.id]), head.label),
        )
        for head in heads
    ]
