"""The tidy table of a sweep, ``curves.csv``: one row per cell (curve).

Columns: the cell's key, scenario, the grid's method, a column per swept parameter (empty
where a method does not sweep it), seed, runs, attempts, the method with its overrides,
then the final mean (last 20 attempts, SPEC 4) and the area under the curve (mean over all
attempts), each with the bounds of its 95% confidence interval over runs.
"""

from __future__ import annotations

import csv
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from rs_exp.curve import Curve
from rs_util.stats import mean_ci

from .cells import Cell
from .grid import Grid, format_value

TABLE_NAME = "curves.csv"
MEASURES = (
    "final_mean",
    "final_ci_low",
    "final_ci_high",
    "auc",
    "auc_ci_low",
    "auc_ci_high",
)


def columns(grid: Grid) -> list[str]:
    return [
        "cell",
        "scenario",
        "method",
        *grid.swept,
        "seed",
        "runs",
        "attempts",
        "curve_method",
        *MEASURES,
    ]


def row(grid: Grid, cell: Cell, performance: np.ndarray) -> dict[str, str]:
    """The table row of a finished cell."""
    curve = Curve(cell.scenario, cell.method, performance)
    final = mean_ci(curve.final_means)
    auc = mean_ci(performance.mean(axis=1))
    setting = dict(cell.setting)
    values = [float(v) for v in (final.mean, final.low, final.high, auc.mean, auc.low, auc.high)]
    return {
        "cell": cell.key,
        "scenario": Path(cell.scenario).stem,
        "method": cell.base_method,
        **{key: format_value(setting[key]) if key in setting else "" for key in grid.swept},
        "seed": str(cell.seed),
        "runs": str(curve.runs),
        "attempts": str(curve.attempts),
        "curve_method": cell.method,
        **{name: f"{value:.6f}" for name, value in zip(MEASURES, values, strict=True)},
    }


def write_table(path: Path, grid: Grid, rows: Sequence[dict[str, str]]) -> None:
    """``curves.csv`` with ``rows`` (in grid order), written whole."""
    temporary = path.with_name(f".{path.name}.partial")
    with open(temporary, "w", newline="", encoding="utf-8") as stream:
        writer = csv.DictWriter(stream, fieldnames=columns(grid))
        writer.writeheader()
        writer.writerows(rows)
    temporary.replace(path)
