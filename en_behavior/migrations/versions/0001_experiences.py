"""Experiences of thesis 4.4, one row per recovery attempt, with the robot that wrote it.

Revision ID: 0001_experiences
Revises:
Create Date: 2026-12-14
"""

import sqlalchemy as sa
from alembic import op

revision = "0001_experiences"
down_revision = None
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "experiences",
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
    )
    op.create_index("ix_experiences_robot_attempt", "experiences", ["robot", "attempt"])
    op.create_index("ix_experiences_behaviour", "experiences", ["behaviour"])


def downgrade() -> None:
    op.drop_table("experiences")
