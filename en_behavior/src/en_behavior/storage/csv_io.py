"""Experiences as CSV: one row per attempt, the robot first, then the fields of 4.4.

Floats are written with ``repr`` (they read back exactly), ``success`` as ``true`` or
``false``, ``parameters`` as a JSON object. A file written by :func:`write_csv` reads
back with :func:`read_csv` into equal records.
"""

from __future__ import annotations

import csv
import math
import os
from collections.abc import Iterable
from typing import IO, Any

from en_behavior.experience import Experience
from en_behavior.storage.records import FIELDS, Record, decode_parameters, encode_parameters

COLUMNS = ("robot", *FIELDS)
OPTIONAL = ("advised",)
"""Columns a file of an older store may lack (read as false)."""
_FLOATS = ("duration", "d_o", "d_a", "reward", "stamp")
_NOT_NEGATIVE = ("duration", "d_o", "d_a", "stamp")
LENGTHS = {"robot": 64, "behaviour": 128, "solution": 64, "technique": 64}
"""The longest text of a column the store keeps (its schema's)."""
MAX_ATTEMPT = 2**31 - 1
_BOOLEANS = {"true": True, "false": False, "1": True, "0": False}


def write_csv(stream: IO[str], records: Iterable[Record]) -> int:
    """Write ``records`` with a header; returns how many rows."""
    writer = csv.writer(stream, lineterminator="\n")
    writer.writerow(COLUMNS)
    count = 0
    for record in records:
        experience = record.experience
        row = {name: getattr(experience, name) for name in FIELDS}
        row["parameters"] = encode_parameters(experience.parameters)
        row["success"] = "true" if experience.success else "false"
        row["advised"] = "true" if experience.advised else "false"
        for name in _FLOATS:
            row[name] = repr(float(row[name]))
        writer.writerow([record.robot, *(row[name] for name in FIELDS)])
        count += 1
    return count


def read_csv(stream: IO[str], where: str | os.PathLike = "<csv>") -> list[Record]:
    """The records of a CSV file written by :func:`write_csv`, every row checked before
    any is returned (a store gets all of them or none); ``ValueError`` names the line and
    the column of a bad row."""
    reader = csv.DictReader(stream)
    records = []
    try:
        missing = [
            name
            for name in COLUMNS
            if name not in (reader.fieldnames or ()) and name not in OPTIONAL
        ]
        if missing:
            raise ValueError(
                f"{where}: not an experience CSV (missing columns: {', '.join(missing)})"
            )
        for row in reader:
            try:
                records.append(_record(row))
            except (KeyError, TypeError, ValueError) as error:
                raise ValueError(f"{where}, line {reader.line_num}: {error}") from None
    except csv.Error as error:
        raise ValueError(f"{where}, line {reader.line_num}: not CSV: {error}") from None
    except UnicodeDecodeError as error:
        raise ValueError(f"{where}: not UTF-8 text (byte {error.start})") from None
    return records


def _record(row: dict[str | Any, str | Any]) -> Record:
    # csv.DictReader's row: the cells of a row longer than the header are a list under None.
    if None in row:
        raise ValueError(f"{len(COLUMNS) + len(row[None])} columns, expected {len(COLUMNS)}")
    short = [name for name in COLUMNS if row.get(name) is None and name not in OPTIONAL]
    if short:
        raise ValueError(f"column '{short[0]}' is missing (the row is too short)")
    for name, longest in LENGTHS.items():
        if not 1 <= len(row[name]) <= longest:
            raise ValueError(
                f"column '{name}' must have 1 to {longest} characters, got {len(row[name])}"
            )
    if not row["robot"].isprintable():
        raise ValueError(f"column 'robot' must be printable text, got {row['robot']!r}")
    experience = _experience(row)
    if not 1 <= experience.attempt <= MAX_ATTEMPT:
        raise ValueError(f"column 'attempt' must be 1 to {MAX_ATTEMPT}, got {experience.attempt}")
    for name in _FLOATS:
        value = getattr(experience, name)
        if not math.isfinite(value):
            raise ValueError(f"column '{name}' must be a finite number, got {row[name]!r}")
        if name in _NOT_NEGATIVE and value < 0:
            raise ValueError(f"column '{name}' must not be negative, got {row[name]!r}")
    return Record(row["robot"], experience)


def _experience(row: dict[str, str]) -> Experience:
    success = row["success"].strip().lower()
    if success not in _BOOLEANS:
        raise ValueError(f"column 'success' must be true or false, got {row['success']!r}")
    advised = (row.get("advised") or "false").strip().lower()
    if advised not in _BOOLEANS:
        raise ValueError(f"column 'advised' must be true or false, got {row['advised']!r}")
    numbers = {}
    for name in ("attempt", *_FLOATS):
        try:
            numbers[name] = int(row[name]) if name == "attempt" else float(row[name])
        except ValueError:
            kind = "an integer" if name == "attempt" else "a number"
            raise ValueError(f"column '{name}' must be {kind}, got {row[name]!r}") from None
    try:
        parameters = decode_parameters(row["parameters"])
    except ValueError as error:
        raise ValueError(f"column 'parameters': {error}") from None
    return Experience(
        attempt=int(numbers["attempt"]),
        behaviour=row["behaviour"],
        parameters=parameters,
        observation=row["observation"],
        state=row["state"],
        solution=row["solution"],
        technique=row["technique"],
        success=_BOOLEANS[success],
        **{name: numbers[name] for name in _FLOATS},
        advised=_BOOLEANS[advised],
    )
