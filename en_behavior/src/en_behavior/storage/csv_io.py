"""Experiences as CSV: one row per attempt, the robot first, then the fields of 4.4.

Floats are written with ``repr`` (they read back exactly), ``success`` as ``true`` or
``false``, ``parameters`` as a JSON object. A file written by :func:`write_csv` reads
back with :func:`read_csv` into equal records.
"""

from __future__ import annotations

import csv
import os
from collections.abc import Iterable
from typing import TextIO

from en_behavior.experience import Experience
from en_behavior.storage.records import FIELDS, Record, decode_parameters, encode_parameters

COLUMNS = ("robot", *FIELDS)
_FLOATS = ("duration", "d_o", "d_a", "reward", "stamp")
_BOOLEANS = {"true": True, "false": False, "1": True, "0": False}


def write_csv(stream: TextIO, records: Iterable[Record]) -> int:
    """Write ``records`` with a header; returns how many rows."""
    writer = csv.writer(stream, lineterminator="\n")
    writer.writerow(COLUMNS)
    count = 0
    for record in records:
        experience = record.experience
        row = {name: getattr(experience, name) for name in FIELDS}
        row["parameters"] = encode_parameters(experience.parameters)
        row["success"] = "true" if experience.success else "false"
        for name in _FLOATS:
            row[name] = repr(float(row[name]))
        writer.writerow([record.robot, *(row[name] for name in FIELDS)])
        count += 1
    return count


def read_csv(stream: TextIO, where: str | os.PathLike = "<csv>") -> list[Record]:
    """The records of a CSV file written by :func:`write_csv`; ``ValueError`` names the
    line of a bad row."""
    reader = csv.DictReader(stream)
    missing = [name for name in COLUMNS if name not in (reader.fieldnames or ())]
    if missing:
        raise ValueError(f"{where}: not an experience CSV (missing columns: {', '.join(missing)})")
    records = []
    for row in reader:
        try:
            records.append(Record(row["robot"], _experience(row)))
        except (KeyError, TypeError, ValueError) as error:
            raise ValueError(f"{where}, line {reader.line_num}: {error}") from None
    return records


def _experience(row: dict[str, str]) -> Experience:
    success = row["success"].strip().lower()
    if success not in _BOOLEANS:
        raise ValueError(f"success must be true or false, got {row['success']!r}")
    return Experience(
        attempt=int(row["attempt"]),
        behaviour=row["behaviour"],
        parameters=decode_parameters(row["parameters"]),
        observation=row["observation"],
        state=row["state"],
        solution=row["solution"],
        technique=row["technique"],
        success=_BOOLEANS[success],
        **{name: float(row[name]) for name in _FLOATS},
    )
