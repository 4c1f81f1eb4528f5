"""Experiences remember whether their solution was a person's advice (a heard command).

Revision ID: 0003_advised
Revises: 0002_perception_dataset
Create Date: 2026-12-17
"""

import sqlalchemy as sa
from alembic import op

revision = "0003_advised"
down_revision = "0002_perception_dataset"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("experiences") as batch:
        batch.add_column(
            sa.Column(
                "advised",
                sa.Boolean,
                nullable=False,
                server_default=sa.false(),
                comment="The solution was a person's advice (a heard command).",
            )
        )


def downgrade() -> None:
    with op.batch_alter_table("experiences") as batch:
        batch.drop_column("advised")
