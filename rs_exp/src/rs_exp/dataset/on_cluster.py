"""Render the dataset's bags on Dask workers (``generate_dataset --scheduler ADDRESS``).

A worker renders a whole bag into a temporary folder of its own machine and returns the
bag's bytes with its index entries; this process writes each bag into the dataset folder
atomically as it arrives. So the workers need no shared file system, and the bags are the
same, byte for byte, as a local run's: a sample renders from its own seeds alone
(`rs_exp.dataset.generate`). A worker keeps one simulator for all the bags it renders.
"""

from __future__ import annotations

import dataclasses
import os
import tempfile
import threading
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from rs_exp.cluster import LOCAL, engine_of, run_tasks
from rs_exp.situations import PoseNoise

from .bag_writer import partial_path
from .index import BagEntry, IndexEntry
from .plan import BagPlan, Visibility

if TYPE_CHECKING:
    from .generate import GenerationOptions, Progress

_render_lock = threading.Lock()
"""One simulator per worker process: its threads render one after another."""


@dataclasses.dataclass(frozen=True)
class BagTask:
    """What a worker needs to render one bag."""

    plan: BagPlan
    overrides: dict
    noise: PoseNoise
    visibility: Visibility


def render_bag(task: BagTask) -> tuple[bytes, list[IndexEntry]]:
    """On a worker: the bytes of the bag of ``task.plan`` and its samples' entries."""
    from . import generate

    with _render_lock, tempfile.TemporaryDirectory(prefix="rs_dataset_") as folder:
        generate._start_worker(task.overrides, None)
        _bag, entries = generate._write_bag(task.plan, Path(folder), task.noise, task.visibility)
        return (Path(folder) / task.plan.name).read_bytes(), entries


def render_on_cluster(
    plans: Sequence[BagPlan],
    out: Path,
    options: GenerationOptions,
    progress: Progress | None = None,
) -> list[tuple[BagEntry, list[IndexEntry]]]:
    """Every bag of ``plans`` rendered on the cluster of ``options.scheduler`` (``local``: a
    local cluster of ``options.jobs`` workers) and written into ``out`` as it arrives."""
    tasks = [BagTask(plan, options.overrides, options.noise, options.visibility) for plan in plans]
    record = _task_prefix(out)
    results = []
    for index, (data, entries) in run_tasks(
        render_bag,
        tasks,
        [f"dataset-bag-{record}-{plan.name}" for plan in plans],
        engine_of(options.scheduler),
        None if options.scheduler == LOCAL else options.scheduler,
        options.jobs,
    ):
        path = out / plans[index].name
        _write_atomically(path, data)
        results.append((BagEntry(path.name, len(data), len(entries)), entries))
        if progress is not None:
            progress(len(entries))
    return results


def _task_prefix(out: Path) -> str:
    """Keys of this run's tasks: unique per run, so that another run's bags of the same name
    on a shared scheduler are not taken for these."""
    return f"{os.getpid()}-{abs(hash(os.fspath(out.resolve())))}-{os.urandom(4).hex()}"


def _write_atomically(path: Path, data: bytes) -> None:
    temporary = partial_path(path)
    with open(temporary, "wb") as stream:
        stream.write(data)
        stream.flush()
        os.fsync(stream.fileno())
    os.replace(temporary, path)
