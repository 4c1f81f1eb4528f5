"""Writing result tables that several jobs add to: rows are merged by their key columns.

A merge holds a lock on the table while it reads and rewrites it, and replaces the file
whole (`rs_util.atomic_files`): two jobs adding rows at once keep both, and a job killed
while writing leaves the table as it was."""

from __future__ import annotations

import csv
import os
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

from rs_util.atomic_files import atomic_output, exclusive

SUMMARY_COLUMNS = ("figure", "scenario", "method", "final_mean", "auc", "runs", "attempts")
METRICS_COLUMNS = ("name", "value", "unit")


def merge_rows(
    path: str | os.PathLike, columns: Sequence[str], rows: Iterable[Mapping], key: Sequence[str]
) -> list[dict[str, str]]:
    """Write ``rows`` into the CSV at ``path``, replacing existing rows with the same key."""
    path = Path(path)
    new = [{column: str(row[column]) for column in columns} for row in rows]
    keys = {tuple(row[k] for k in key) for row in new}
    with exclusive(path):
        existing = read_rows(path)
        merged = [row for row in existing if tuple(row.get(k, "") for k in key) not in keys]
        merged += new
        with atomic_output(path, newline="", encoding="utf-8") as stream:
            writer = csv.DictWriter(stream, fieldnames=list(columns), extrasaction="ignore")
            writer.writeheader()
            writer.writerows(merged)
    return merged


def update_metrics(path: str | os.PathLike, metrics: Iterable[tuple[str, object, str]]) -> None:
    """Set ``(name, value, unit)`` rows of ``metrics.csv``, keeping the other names."""
    rows = [{"name": name, "value": value, "unit": unit} for name, value, unit in metrics]
    merge_rows(path, METRICS_COLUMNS, rows, key=("name",))


def read_rows(path: str | os.PathLike) -> list[dict[str, str]]:
    """All rows of a CSV file ([] if it does not exist)."""
    path = Path(path)
    if not path.is_file():
        return []
    with open(path, newline="", encoding="utf-8") as stream:
        return list(csv.DictReader(stream))
