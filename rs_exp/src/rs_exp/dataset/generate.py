"""Generate the dataset: render every planned sample and write the bags and the index.

Parallel over processes (``spawn``): each worker opens its own pybullet connection once and
renders whole bags, one after another, writing each atomically (`bag_writer`); the parent
only shows progress, then writes ``index.json`` from what the workers return. Samples
render the same whatever the worker or the order (their own noise seeds, no physics
steps), so a dataset is the same, byte for byte, for the same seed and options.
"""

from __future__ import annotations

import dataclasses
import multiprocessing
import queue
import time
from collections.abc import Callable, Sequence
from pathlib import Path

from rs_exp.situations import SITUATION_SEED

from . import encoding
from .bag_writer import atomic_bag, partial_path, write_sample
from .index import INDEX_NAME, BagEntry, DatasetIndex, IndexEntry, sort_entries
from .messages import bag_messages
from .plan import SAMPLES_PER_BAG, BagPlan, bag_plans, failure_samples, spread, training_samples

Progress = Callable[[int], None]
"""Called with the number of samples just written."""


@dataclasses.dataclass(frozen=True)
class GenerationOptions:
    """What to generate and how."""

    out: Path
    seed: int = SITUATION_SEED
    jobs: int = 2
    failure_limit: int | None = None
    """At most this many failure situations, evenly spread (None: all 2340)."""
    training_limit: int | None = None
    """At most this many training samples, evenly spread (None: all 720)."""
    per_bag: int = SAMPLES_PER_BAG
    overrides: dict = dataclasses.field(default_factory=dict)
    """Simulator settings on top of `rs_exp.dataset.render.RENDER_OVERRIDES`."""


@dataclasses.dataclass(frozen=True)
class GenerationResult:
    index: DatasetIndex
    seconds: float
    size_bytes: int
    """All bags and the index."""

    @property
    def samples(self) -> int:
        return len(self.index.entries)


def plan_bags(options: GenerationOptions) -> tuple[BagPlan, ...]:
    failures = spread(failure_samples(options.seed), options.failure_limit)
    training = spread(training_samples(options.seed), options.training_limit)
    return bag_plans(failures, training, options.per_bag)


def generate(options: GenerationOptions, progress: Progress | None = None) -> GenerationResult:
    """Write the bags and ``index.json`` of ``options`` into ``options.out``."""
    start = time.perf_counter()
    out = Path(options.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / INDEX_NAME).unlink(missing_ok=True)  # the folder is no dataset until it is whole
    plans = plan_bags(options)
    if options.jobs <= 1:
        _start_worker(options.overrides, None)
        results = [_write_bag(plan, out, progress) for plan in plans]
    else:
        results = _in_processes(plans, out, options, progress)
    _remove_stale_bags(out, {plan.name for plan in plans})
    bags = tuple(bag for bag, _ in results)
    entries = sort_entries([entry for _, rows in results for entry in rows])
    index = DatasetIndex(bags, entries, generator_record(options))
    index.write(out)
    size = sum(bag.size for bag in bags) + (out / INDEX_NAME).stat().st_size
    return GenerationResult(index, time.perf_counter() - start, size)


def generator_record(options: GenerationOptions) -> dict:
    """How the dataset was made, as the index records it."""
    from .render import RENDER_OVERRIDES

    return {"seed": options.seed, "failure_limit": options.failure_limit,
            "training_limit": options.training_limit, "per_bag": options.per_bag,
            "simulator_overrides": {**RENDER_OVERRIDES, **options.overrides},
            "rgb_format": encoding.RGB_FORMAT, "depth_format": encoding.DEPTH_FORMAT}


# -- workers ----------------------------------------------------------------------------
_simulator = None
_progress_queue = None


def _start_worker(overrides: dict, progress_queue) -> None:
    """Once per worker process: one simulator, one pybullet connection."""
    global _simulator, _progress_queue
    from rs_exp.sim import Simulator

    from .render import dataset_config

    if _simulator is None:
        _simulator = Simulator(dataset_config(overrides)).setup()
    _progress_queue = progress_queue


def _write_bag(plan: BagPlan, out: Path, progress: Progress | None = None) -> tuple[
        BagEntry, list[IndexEntry]]:
    """Render the samples of one bag and write it; its entry and its samples' entries."""
    from .render import render_sample

    path = out / plan.name
    entries = []
    with atomic_bag(path) as bag:
        for planned in plan.samples:
            rendered = render_sample(_simulator, planned)
            write_sample(bag, bag_messages(rendered.rgb, rendered.depth, rendered.info,
                                           rendered.truth, planned.stamp), planned.stamp)
            entries.append(IndexEntry(plan.name, round(planned.stamp * 1e9), rendered.truth))
            if progress is not None:
                progress(1)
            if _progress_queue is not None:
                _progress_queue.put(1)
    return BagEntry(plan.name, path.stat().st_size, len(entries)), entries


def _write_bag_in_worker(task: tuple[BagPlan, Path]):
    return _write_bag(*task)


def _in_processes(plans: Sequence[BagPlan], out: Path, options: GenerationOptions,
                  progress: Progress | None):
    context = multiprocessing.get_context("spawn")
    progress_queue = context.Queue()
    with context.Pool(options.jobs, initializer=_start_worker,
                      initargs=(options.overrides, progress_queue)) as pool:
        pending = pool.map_async(_write_bag_in_worker, [(plan, out) for plan in plans],
                                 chunksize=1)
        while True:
            try:
                done = progress_queue.get(timeout=0.2)
            except queue.Empty:
                if pending.ready():
                    break
                continue
            if progress is not None:
                progress(done)
        return pending.get()  # re-raises a worker's exception; all progress is in by now


def _remove_stale_bags(out: Path, names: set[str]) -> None:
    """Dataset bags of an earlier run that this plan does not write, and partial bags left
    by a worker that died (the ones of this run are renamed or removed by now)."""
    for pattern in ("failures_*.bag", "training_*.bag"):
        for path in out.glob(pattern):
            if path.name not in names:
                path.unlink()
    for path in out.glob(partial_path(Path("*.bag")).name):
        path.unlink()
