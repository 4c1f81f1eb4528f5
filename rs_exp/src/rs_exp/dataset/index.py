"""The index of a dataset folder (``index.json``): which sample is in which bag, at which
stamp, with its ground truth, so that experiments select samples without opening a bag.

Layout::

    {"format": "rs_exp.dataset/1", "generator": {seed, simulator overrides, ...},
     "bags": [{"name": "failures_000.bag", "size": bytes, "samples": 180}, ...],
     "samples": [{"kind", "index", "bag", "stamp_ns", "label", "sentence", "place",
                  "concepts": [{type, colour, location, distance, pose, pixels}], ...}]}

Samples are listed failures first (by situation index), then training samples.
"""

from __future__ import annotations

import dataclasses
import json
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from rs_util.input_files import InputFileError, load_json

from .errors import DatasetError
from .truth import GroundTruth

INDEX_NAME = "index.json"
FORMAT = "rs_exp.dataset/1"


@dataclasses.dataclass(frozen=True)
class BagEntry:
    """One bag file of the dataset."""

    name: str
    size: int
    """Bytes, to notice a bag replaced or cut short."""
    samples: int


@dataclasses.dataclass(frozen=True)
class IndexEntry:
    """One sample: where it is and what it shows."""

    bag: str
    stamp_ns: int
    """The stamp of its messages, nanoseconds."""
    truth: GroundTruth

    @property
    def kind(self) -> str:
        return self.truth.kind

    @property
    def index(self) -> int:
        return self.truth.index

    @property
    def label(self) -> str:
        return self.truth.label

    @property
    def sentence(self) -> str:
        return self.truth.sentence

    def to_dict(self) -> dict[str, Any]:
        return {"bag": self.bag, "stamp_ns": self.stamp_ns, **self.truth.to_dict()}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> IndexEntry:
        return cls(str(data["bag"]), int(data["stamp_ns"]), GroundTruth.from_dict(data))


@dataclasses.dataclass(frozen=True)
class DatasetIndex:
    """All of ``index.json``."""

    bags: tuple[BagEntry, ...]
    entries: tuple[IndexEntry, ...]
    generator: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    """How the dataset was made (seed, simulator overrides, encodings), for the record."""

    def write(self, folder: str | os.PathLike) -> Path:
        """Write ``folder/index.json`` atomically."""
        path = Path(folder) / INDEX_NAME
        temporary = path.with_name(f".{path.name}.partial")
        data = {
            "format": FORMAT,
            "generator": dict(self.generator),
            "bags": [dataclasses.asdict(bag) for bag in self.bags],
            "samples": [entry.to_dict() for entry in self.entries],
        }
        with open(temporary, "w", encoding="utf-8") as stream:
            json.dump(data, stream, indent=None, separators=(",", ":"))
            stream.write("\n")
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temporary, path)
        return path

    @classmethod
    def read(cls, folder: str | os.PathLike) -> DatasetIndex:
        """Read ``folder/index.json``; `DatasetError` naming the file if it is not one."""
        path, data = _load(folder)
        try:
            bags = tuple(
                BagEntry(str(b["name"]), int(b["size"]), int(b["samples"])) for b in data["bags"]
            )
            entries = tuple(IndexEntry.from_dict(sample) for sample in data["samples"])
        except (KeyError, TypeError, ValueError) as error:
            raise DatasetError(path, f"malformed index entry ({error!r})") from None
        return cls(bags, entries, data.get("generator", {}))

    @staticmethod
    def read_generator(folder: str | os.PathLike) -> Mapping[str, Any]:
        """Only the generator record of ``folder/index.json`` (no sample is built)."""
        return _load(folder)[1].get("generator", {})


def _load(folder: str | os.PathLike) -> tuple[Path, dict[str, Any]]:
    path = Path(folder) / INDEX_NAME
    if not path.is_file():
        raise DatasetError(path, "no dataset index here (generate_dataset writes it)")
    try:
        data = load_json(path)
    except (OSError, InputFileError) as error:
        raise DatasetError(path, f"unreadable index ({error})") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        found = data.get("format") if isinstance(data, dict) else type(data).__name__
        raise DatasetError(path, f"index format {found!r}, expected {FORMAT!r}")
    return path, data


def sort_entries(entries: Sequence[IndexEntry]) -> tuple[IndexEntry, ...]:
    """Failures first, then training samples, each by index."""
    order = {"failure": 0, "training": 1}
    return tuple(sorted(entries, key=lambda e: (order.get(e.kind, 2), e.index)))
