"""The tables of the experience store, as the code reads and writes them.

The migrations in ``en_behavior/migrations/versions`` create exactly these tables (a test
compares the migrated database with this metadata); change both together, with a new
revision. Two groups:

* ``experiences``: one row per recovery attempt (thesis 4.4), with the ``robot`` that
  wrote it so that several robots can share one database;
* the perception dataset of thesis figure 7.2: an ``observations`` row (one snapshot of a
  failure situation or of a training scene) has one or more ``feature_sets`` (the output
  of one feature extraction, e.g. the 28-value surface features of 7.4.2 or the 450-value
  histograms of chapter 5), each with one ``feature_vectors`` row per segment or image
  region. An observation may belong to an experience (the attempt it was taken for).
"""

from __future__ import annotations

import sqlalchemy as sa

metadata = sa.MetaData()

experiences = sa.Table(
    "experiences",
    metadata,
    sa.Column(
        "id",
        sa.Integer,
        primary_key=True,
        autoincrement=True,
        comment="Insertion order: oldest first.",
    ),
    sa.Column("robot", sa.String(64), nullable=False, comment="Which robot wrote the row."),
    sa.Column("attempt", sa.Integer, nullable=False),
    sa.Column("behaviour", sa.String(128), nullable=False),
    sa.Column("parameters", sa.Text, nullable=False, comment="JSON object."),
    sa.Column("observation", sa.Text, nullable=False),
    sa.Column("state", sa.Text, nullable=False),
    sa.Column("solution", sa.String(64), nullable=False),
    sa.Column("technique", sa.String(64), nullable=False),
    sa.Column("success", sa.Boolean, nullable=False),
    sa.Column("duration", sa.Float, nullable=False),
    sa.Column("d_o", sa.Float, nullable=False),
    sa.Column("d_a", sa.Float, nullable=False),
    sa.Column("reward", sa.Float, nullable=False),
    sa.Column("stamp", sa.Float, nullable=False),
    sa.Column(
        "advised",
        sa.Boolean,
        nullable=False,
        server_default=sa.false(),
        comment="The solution was a person's advice (a heard command).",
    ),
    sa.Index("ix_experiences_robot_attempt", "robot", "attempt"),
    sa.Index("ix_experiences_behaviour", "behaviour"),
)

observations = sa.Table(
    "observations",
    metadata,
    sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
    sa.Column("robot", sa.String(64), nullable=False),
    sa.Column(
        "experience_id",
        sa.Integer,
        sa.ForeignKey("experiences.id", ondelete="CASCADE"),
        nullable=True,
        comment="The attempt this snapshot was taken for; NULL for training scenes.",
    ),
    sa.Column("stamp", sa.Float, nullable=False),
    sa.Column(
        "label",
        sa.Text,
        nullable=False,
        comment="Annotation, e.g. 'distant-green-left-ball'; '' if none.",
    ),
    sa.Index("ix_observations_experience", "experience_id"),
)

feature_sets = sa.Table(
    "feature_sets",
    metadata,
    sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
    sa.Column(
        "observation_id",
        sa.Integer,
        sa.ForeignKey("observations.id", ondelete="CASCADE"),
        nullable=False,
    ),
    sa.Column("position", sa.Integer, nullable=False),
    sa.Column("kind", sa.String(64), nullable=False, comment="Which feature extraction."),
    sa.Column("dimension", sa.Integer, nullable=False, comment="Values per vector."),
    sa.UniqueConstraint("observation_id", "position", name="uq_feature_sets_position"),
)

feature_vectors = sa.Table(
    "feature_vectors",
    metadata,
    sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
    sa.Column(
        "feature_set_id",
        sa.Integer,
        sa.ForeignKey("feature_sets.id", ondelete="CASCADE"),
        nullable=False,
    ),
    sa.Column("position", sa.Integer, nullable=False),
    sa.Column("label", sa.Text, nullable=False, comment="Annotation of the segment; '' if none."),
    sa.Column(
        "vector", sa.LargeBinary, nullable=False, comment="dimension float32 values, little-endian."
    ),
    sa.UniqueConstraint("feature_set_id", "position", name="uq_feature_vectors_position"),
)

TABLES = tuple(metadata.sorted_tables)
"""Every table of the store, parents before children."""
