"""What the stored experience says per failure state and solution (``experience stats``)."""

from __future__ import annotations

import dataclasses

import sqlalchemy as sa

from en_behavior.storage.schema import experiences


@dataclasses.dataclass(frozen=True)
class SolutionStatistics:
    """Attempts of one solution in one failure state."""

    state: str
    solution: str
    count: int
    mean_reward: float
    success_rate: float


def solution_statistics(
    connection: sa.engine.Connection, behaviour: str | None = None, robot: str | None = None
) -> list[SolutionStatistics]:
    """One row per (state, solution) that was tried, sorted by state then solution."""
    table = experiences.c
    query = (
        sa.select(
            table.state,
            table.solution,
            sa.func.count().label("count"),
            sa.func.avg(table.reward).label("mean_reward"),
            sa.func.avg(sa.case((table.success, 1.0), else_=0.0)).label("success_rate"),
        )
        .group_by(table.state, table.solution)
        .order_by(table.state, table.solution)
    )
    if behaviour is not None:
        query = query.where(table.behaviour == behaviour)
    if robot is not None:
        query = query.where(table.robot == robot)
    return [
        SolutionStatistics(
            row.state, row.solution, int(row.count), float(row.mean_reward), float(row.success_rate)
        )
        for row in connection.execute(query)
    ]
