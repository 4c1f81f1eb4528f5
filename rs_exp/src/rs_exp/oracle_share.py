"""Every learner's final mean as a share of the oracle's, per scenario (``oracle_share``).

The oracle (:data:`rs_exp.figures.ORACLE_METHOD`) is the best a learner of the scenario's
solutions can do in its attempts; a share of 1 is a learner as good as being told the
decisive state. The table and its picture are derived from ``summary.csv``, so they cover
every figure run into the results folder.
"""

from __future__ import annotations

import csv
import os
from pathlib import Path

import numpy as np

from rs_exp.figures import ORACLE_METHOD
from rs_exp.results_io import read_rows
from rs_util.atomic_files import atomic_output

SHARE_COLUMNS = ("scenario", "method", "final_mean", "oracle_final_mean", "share")
CSV_NAME = "oracle_share.csv"
PNG_NAME = "oracle_share.png"


def share_rows(summary: list[dict[str, str]]) -> list[dict[str, str]]:
    """One row per (scenario, learner) of ``summary`` whose scenario has an oracle row.

    A method shown in several figures has one curve per seed (the same in each), so the
    first row of each (scenario, method) stands for it. Rows keep the summary's order.
    """
    oracle = {
        row["scenario"]: float(row["final_mean"])
        for row in summary
        if row["method"] == ORACLE_METHOD
    }
    rows: dict[tuple[str, str], dict[str, str]] = {}
    for row in summary:
        key = (row["scenario"], row["method"])
        if row["method"] == ORACLE_METHOD or row["scenario"] not in oracle or key in rows:
            continue
        best = oracle[row["scenario"]]
        final = float(row["final_mean"])
        rows[key] = {
            "scenario": row["scenario"],
            "method": row["method"],
            "final_mean": f"{final:.4f}",
            "oracle_final_mean": f"{best:.4f}",
            "share": f"{final / best:.4f}" if best > 0 else "",
        }
    return list(rows.values())


def write_share(out: str | os.PathLike) -> list[dict[str, str]]:
    """``oracle_share.csv`` and ``oracle_share.png`` in the results folder ``out``, from
    its ``summary.csv``; returns the rows (none, and no files, without an oracle row)."""
    out = Path(out)
    rows = share_rows(read_rows(out / "summary.csv"))
    if not rows:
        return rows
    with open(out / CSV_NAME, "w", newline="", encoding="utf-8") as stream:
        writer = csv.DictWriter(stream, fieldnames=list(SHARE_COLUMNS))
        writer.writeheader()
        writer.writerows(rows)
    _plot(rows, out / PNG_NAME)
    return rows


def share_table(rows: list[dict[str, str]]) -> tuple[list[str], list[str], np.ndarray]:
    """Methods (rows), scenarios (columns) and the share matrix (NaN: not run)."""
    scenarios = list(dict.fromkeys(row["scenario"] for row in rows))
    methods = list(dict.fromkeys(row["method"] for row in rows))
    table = np.full((len(methods), len(scenarios)), np.nan)
    for row in rows:
        if row["share"]:
            table[methods.index(row["method"]), scenarios.index(row["scenario"])] = float(
                row["share"]
            )
    return methods, scenarios, table


def _plot(rows: list[dict[str, str]], path: Path) -> None:
    from rs_exp.plotting import plt

    methods, scenarios, table = share_table(rows)
    label_width = 0.075 * max(len(method) for method in methods)
    figure, axes = plt.subplots(
        figsize=(1.1 * len(scenarios) + label_width + 1.5, 0.4 * len(methods) + 1.8)
    )
    image = axes.imshow(
        np.ma.masked_invalid(table), vmin=0.0, vmax=1.0, cmap="viridis", aspect="auto"
    )
    axes.set_xticks(range(len(scenarios)), scenarios, rotation=30, ha="right")
    axes.set_yticks(range(len(methods)), methods)
    for (i, j), value in np.ndenumerate(table):
        if not np.isnan(value):
            colour = "black" if value > 0.6 else "white"
            axes.text(j, i, f"{value:.2f}", ha="center", va="center", color=colour, fontsize=8)
    axes.set_title(f"final mean as a share of the oracle's ({ORACLE_METHOD})")
    figure.colorbar(image, ax=axes, fraction=0.04)
    figure.tight_layout()
    with atomic_output(path, "wb") as stream:
        figure.savefig(stream, dpi=110, format="png")
    plt.close(figure)
