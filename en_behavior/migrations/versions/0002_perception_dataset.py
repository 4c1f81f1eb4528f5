"""The perception dataset of thesis figure 7.2: observation -> feature sets -> feature vectors.

Revision ID: 0002_perception_dataset
Revises: 0001_experiences
Create Date: 2026-12-14
"""

import sqlalchemy as sa
from alembic import op

revision = "0002_perception_dataset"
down_revision = "0001_experiences"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "observations",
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
    )
    op.create_index("ix_observations_experience", "observations", ["experience_id"])
    op.create_table(
        "feature_sets",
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
    op.create_table(
        "feature_vectors",
        sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
        sa.Column(
            "feature_set_id",
            sa.Integer,
            sa.ForeignKey("feature_sets.id", ondelete="CASCADE"),
            nullable=False,
        ),
        sa.Column("position", sa.Integer, nullable=False),
        sa.Column(
            "label", sa.Text, nullable=False, comment="Annotation of the segment; '' if none."
        ),
        sa.Column(
            "vector",
            sa.LargeBinary,
            nullable=False,
            comment="dimension float32 values, little-endian.",
        ),
        sa.UniqueConstraint("feature_set_id", "position", name="uq_feature_vectors_position"),
    )


def downgrade() -> None:
    op.drop_table("feature_vectors")
    op.drop_table("feature_sets")
    op.drop_table("observations")
