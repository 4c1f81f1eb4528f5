"""An experience as a table row and back.

``parameters`` is kept as a JSON object (keys sorted), so a mapping of numbers, strings,
booleans, lists and nested mappings comes back equal; a tuple comes back as a list.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Mapping
from typing import Any

from en_behavior.experience import Experience
from rs_util.input_files import parse_json

FIELDS = tuple(field.name for field in dataclasses.fields(Experience))
"""The experience's fields in declaration order (the columns after ``robot``)."""


@dataclasses.dataclass(frozen=True)
class Record:
    """A stored experience with what the store knows beyond it."""

    robot: str
    """The robot that wrote it."""
    experience: Experience
    id: int | None = None
    """Its place in the store's order (None before it is stored)."""


def encode_parameters(parameters: Mapping[str, Any]) -> str:
    try:
        return json.dumps(dict(parameters), sort_keys=True, separators=(",", ":"))
    except TypeError as error:
        raise ValueError(f"experience parameters must be JSON values: {error}") from None


def decode_parameters(text: str) -> dict[str, Any]:
    value = parse_json(text, "parameters")
    if not isinstance(value, dict):
        raise ValueError(f"experience parameters must be a JSON object, got {text!r}")
    return value


def to_row(experience: Experience, robot: str) -> dict[str, Any]:
    row = {name: getattr(experience, name) for name in FIELDS}
    row["parameters"] = encode_parameters(experience.parameters)
    row["robot"] = robot
    row["success"] = bool(experience.success)
    row["attempt"] = int(experience.attempt)
    for name in ("duration", "d_o", "d_a", "reward", "stamp"):
        row[name] = float(row[name])
    return row


def from_row(row: Mapping[str, Any]) -> Experience:
    values = {name: row[name] for name in FIELDS}
    values["parameters"] = decode_parameters(row["parameters"])
    values["success"] = bool(row["success"])
    values["advised"] = bool(row["advised"])
    return Experience(**values)
