"""The cells of a sweep: one learning curve each, named by a hash of its full spec, stored
one file per cell as it finishes.

A cell's key hashes everything its curve depends on: the scenario (and the bytes of its
file), the method with its overrides, runs, attempts, seed, the reward table's bytes and
the runner's block size. A finished cell is ``cells/<key>.npz`` (the 0/1 performance,
bit-packed, and the spec as JSON), written to a temporary name and renamed, so that a
sweep killed at any moment leaves only whole cells, and a rerun runs the others.
"""

from __future__ import annotations

import dataclasses
import hashlib
import io
import json
import os
import zipfile
from pathlib import Path
from typing import Any

import numpy as np

from rs_exp.methods import Method
from rs_exp.runner import BLOCK_RUNS, CurveSpec, run_curves
from rs_exp.scenario import SCENARIO_DIR

from .grid import Grid

CELLS_DIR = "cells"


@dataclasses.dataclass(frozen=True)
class Cell:
    """One curve of a sweep and the grid values that made it."""

    scenario: str
    method: str
    """The method name with the swept overrides appended."""
    base_method: str
    """The grid's method name."""
    setting: tuple[tuple[str, Any], ...]
    """The swept parameters' values, ``(key, value)``."""
    seed: int
    runs: int
    attempts: int | None
    rewards: str | None = None

    @property
    def spec(self) -> CurveSpec:
        return CurveSpec(
            self.scenario, Method.parse(self.method), self.runs, self.attempts, self.seed
        )

    def description(self) -> dict[str, Any]:
        """Everything the curve depends on, as JSON values."""
        return {
            "scenario": self.scenario,
            "scenario_sha256": _file_hash(_scenario_path(self.scenario)),
            "method": self.method,
            "seed": self.seed,
            "runs": self.runs,
            "attempts": self.attempts,
            "rewards": self.rewards,
            "rewards_sha256": None if self.rewards is None else _file_hash(Path(self.rewards)),
            "block_runs": BLOCK_RUNS,
        }

    @property
    def key(self) -> str:
        text = json.dumps(self.description(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode("utf-8")).hexdigest()[:20]


def grid_cells(grid: Grid) -> list[Cell]:
    """Every cell of ``grid``: methods (with their values) x scenarios x seeds."""
    return [
        Cell(
            scenario,
            method,
            axis.method,
            tuple(setting.items()),
            seed,
            grid.runs,
            grid.attempts,
            grid.rewards,
        )
        for axis in grid.methods
        for method, setting in axis.variants()
        for scenario in grid.scenarios
        for seed in grid.seeds
    ]


def run_cell(cell: Cell) -> np.ndarray:
    """The performance ``(runs, attempts)`` of one cell: its curve in this process, one job
    (the runner's seeding makes it the same on any machine and in any order)."""
    curve = run_curves([cell.spec], jobs=1, progress=False, rewards=cell.rewards)[0]
    return curve.performance


def cell_path(folder: Path, cell: Cell) -> Path:
    return folder / CELLS_DIR / f"{cell.key}.npz"


def save_cell(folder: Path, cell: Cell, performance: np.ndarray) -> Path:
    """Store a finished cell atomically (temporary file, fsync, rename)."""
    path = cell_path(folder, cell)
    path.parent.mkdir(parents=True, exist_ok=True)
    buffer = io.BytesIO()
    np.savez_compressed(
        buffer,
        bits=np.packbits(performance.astype(bool), axis=None),
        shape=np.array(performance.shape, dtype=np.int64),
        spec=np.array(json.dumps(cell.description(), sort_keys=True)),
    )
    temporary = path.with_name(f".{path.name}.{os.getpid()}.partial")
    with open(temporary, "wb") as stream:
        stream.write(buffer.getvalue())
        stream.flush()
        os.fsync(stream.fileno())
    os.replace(temporary, path)
    return path


def load_cell(folder: Path, cell: Cell) -> np.ndarray | None:
    """A stored cell's performance, or None when it is not stored (or not whole)."""
    path = cell_path(folder, cell)
    try:
        with np.load(path) as stored:
            shape = tuple(int(n) for n in stored["shape"])
            bits = stored["bits"]
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile):
        return None
    return np.unpackbits(bits, count=int(np.prod(shape))).reshape(shape).astype(bool)


def _scenario_path(scenario: str) -> Path:
    path = Path(scenario)
    return path if path.suffix in (".yaml", ".yml") else SCENARIO_DIR / f"{scenario}.yaml"


def _file_hash(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()
