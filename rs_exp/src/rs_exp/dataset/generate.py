"""Generate the dataset: render every planned sample and write the bags and the index.

Parallel over processes (``spawn``): each worker opens its own pybullet connection once and
renders whole bags, one after another, writing each atomically (`bag_writer`); the parent
only shows progress, then writes ``index.json`` from what the workers return. Samples
render the same whatever the worker or the order (their own noise seeds, no physics
steps), so a dataset is the same, byte for byte, for the same seed and options; that is
also why ``resume`` may keep the whole bags of an interrupted run with the same options
(``.generation.json`` records them) and render only the rest.
"""

from __future__ import annotations

import dataclasses
import json
import multiprocessing
import os
import queue
import time
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import TYPE_CHECKING, Any

from rs_exp.situations import SITUATION_SEED, THESIS_NOISE, PoseNoise
from rs_util.input_files import load_json

if TYPE_CHECKING:
    from en_sim import Simulator

from . import encoding
from .bag_reader import bag_entries, open_dataset_bag
from .bag_writer import atomic_bag, partial_path, write_sample
from .errors import DatasetError
from .index import INDEX_NAME, BagEntry, DatasetIndex, IndexEntry, sort_entries
from .messages import bag_messages
from .plan import (
    DEFAULT_VISIBILITY,
    ENTRANCES,
    SAMPLES_PER_BAG,
    BagPlan,
    Visibility,
    bag_plans,
    failure_samples,
    spread,
    training_samples,
)

GENERATION_NAME = ".generation.json"
"""The options of the run that wrote a folder's bags, for ``--resume``."""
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
    resume: bool = False
    """Keep the whole bags of an earlier run with the same options; render the others."""
    noise: PoseNoise = THESIS_NOISE
    """The pose noise of the situations and training samples (the thesis's by default)."""
    entrances: tuple[str, ...] = tuple(place.value for place in ENTRANCES)
    """The entrances the failures rotate over (all three by default)."""
    visibility: Visibility = DEFAULT_VISIBILITY
    """When a sample shows its concepts; otherwise its pose noise is drawn again."""
    scheduler: str | None = None
    """Render on Dask (`rs_exp.cluster`): a scheduler's address, or ``local`` for a local
    cluster of ``jobs`` workers; None: ``jobs`` processes of this machine."""


@dataclasses.dataclass(frozen=True)
class GenerationResult:
    index: DatasetIndex
    seconds: float
    size_bytes: int
    """All files of the dataset: bags, index and the generation record."""

    @property
    def samples(self) -> int:
        return len(self.index.entries)


def plan_bags(options: GenerationOptions) -> tuple[BagPlan, ...]:
    failures = spread(
        failure_samples(options.seed, options.noise, options.entrances), options.failure_limit
    )
    training = spread(training_samples(options.seed, noise=options.noise), options.training_limit)
    return bag_plans(failures, training, options.per_bag)


def generate(options: GenerationOptions, progress: Progress | None = None) -> GenerationResult:
    """Write the bags and ``index.json`` of ``options`` into ``options.out``."""
    start = time.perf_counter()
    out = Path(options.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / INDEX_NAME).unlink(missing_ok=True)  # the folder is no dataset until it is whole
    plans = plan_bags(options)
    record = generator_record(options)
    kept = _kept_bags(out, plans, record) if options.resume else []
    _remove_stale_bags(out, {bag.name for bag, _ in kept})  # bags of other options go first
    _write_json(out / GENERATION_NAME, record)
    if kept and progress is not None:
        progress(sum(bag.samples for bag, _ in kept))
    todo = [plan for plan in plans if plan.name not in {bag.name for bag, _ in kept}]
    if not todo:
        results = []
    elif options.scheduler is not None:
        from .on_cluster import render_on_cluster

        results = render_on_cluster(todo, out, options, progress)
    elif options.jobs <= 1:
        _start_worker(options.overrides, None)
        results = [
            _write_bag(plan, out, options.noise, options.visibility, progress) for plan in todo
        ]
    else:
        results = _in_processes(todo, out, options, progress)
    _remove_stale_bags(out, {plan.name for plan in plans})
    results = sorted(kept + results, key=lambda result: result[0].name)
    bags = tuple(bag for bag, _ in results)
    entries = sort_entries([entry for _, rows in results for entry in rows])
    index = DatasetIndex(bags, entries, generator_record(options))
    index.write(out)
    size = sum(bag.size for bag in bags) + sum(
        (out / name).stat().st_size for name in (INDEX_NAME, GENERATION_NAME)
    )
    return GenerationResult(index, time.perf_counter() - start, size)


def _kept_bags(
    out: Path, plans: Sequence[BagPlan], record: dict[str, Any]
) -> list[tuple[BagEntry, list[IndexEntry]]]:
    """The bags of an earlier run with the same record that hold what their plan says."""
    try:
        earlier = load_json(out / GENERATION_NAME)
    except (OSError, ValueError):
        return []
    if not same_record(earlier, record):
        return []
    kept = []
    for plan in plans:
        path = out / plan.name
        if not path.is_file():
            continue
        try:
            bag = open_dataset_bag(path, len(plan.samples))
        except DatasetError:
            continue  # cut short or otherwise broken: render it again
        with bag:
            entries = bag_entries(bag, plan.name)
        found = [(e.kind, e.index, e.stamp_ns, e.label) for e in entries]
        planned = [
            (s.kind.value, s.index, round(s.stamp * 1e9), s.situation.label) for s in plan.samples
        ]
        if found == planned:
            kept.append((BagEntry(plan.name, path.stat().st_size, len(entries)), entries))
    return kept


def same_record(stored: Mapping[str, Any], record: dict[str, Any]) -> bool:
    """Whether a stored generator record (``.generation.json``, the index's) is ``record``."""
    return json.loads(json.dumps(dict(stored))) == json.loads(json.dumps(record))


def is_current(options: GenerationOptions) -> bool:
    """Whether ``options.out`` holds a whole dataset made with ``options`` (its index
    records them), so that it need not be generated again."""
    try:
        return same_record(DatasetIndex.read_generator(options.out), generator_record(options))
    except DatasetError:
        return False


def _write_json(path: Path, data: dict[str, Any]) -> None:
    temporary = path.with_name(f"{path.name}.partial")
    temporary.write_text(json.dumps(data, sort_keys=True) + "\n", encoding="utf-8")
    os.replace(temporary, path)


def generator_record(options: GenerationOptions) -> dict[str, Any]:
    """How the dataset was made, as the index records it."""
    from .render import RENDER_OVERRIDES

    return {
        "seed": options.seed,
        "failure_limit": options.failure_limit,
        "training_limit": options.training_limit,
        "per_bag": options.per_bag,
        "pose_noise": options.noise.to_dict(),
        "entrances": list(options.entrances),
        "visibility": options.visibility.to_dict(),
        "simulator_overrides": {**RENDER_OVERRIDES, **options.overrides},
        "rgb_format": encoding.RGB_FORMAT,
        "depth_format": encoding.DEPTH_FORMAT,
    }


# -- workers ----------------------------------------------------------------------------
_simulator: Simulator | None = None
_simulator_overrides: dict | None = None
_progress_queue: multiprocessing.Queue[int] | None = None


def _start_worker(overrides: dict, progress_queue: multiprocessing.Queue[int] | None) -> None:
    """Once per worker process (and again when the settings change, as they may on a
    long-lived cluster worker): one simulator, one pybullet connection."""
    global _simulator, _simulator_overrides, _progress_queue
    from en_sim import Simulator

    from .render import dataset_config

    if _simulator is not None and _simulator_overrides != overrides:
        _simulator.close()
        _simulator = None
    if _simulator is None:
        _simulator = Simulator(dataset_config(overrides)).setup()
        _simulator_overrides = dict(overrides)
    _progress_queue = progress_queue


def _write_bag(
    plan: BagPlan,
    out: Path,
    noise: PoseNoise,
    visibility: Visibility,
    progress: Progress | None = None,
) -> tuple[BagEntry, list[IndexEntry]]:
    """Render the samples of one bag (drawn with ``noise``, redrawn by ``visibility``) and
    write it; its entry and its samples' entries."""
    from .render import render_visible

    path = out / plan.name
    entries = []
    assert _simulator is not None, "the worker's simulator is made when the worker starts"
    with atomic_bag(path) as bag:
        for planned in plan.samples:
            rendered = render_visible(_simulator, planned, noise, visibility)
            write_sample(
                bag,
                bag_messages(
                    rendered.rgb, rendered.depth, rendered.info, rendered.truth, planned.stamp
                ),
                planned.stamp,
            )
            entries.append(IndexEntry(plan.name, round(planned.stamp * 1e9), rendered.truth))
            if progress is not None:
                progress(1)
            if _progress_queue is not None:
                _progress_queue.put(1)
    return BagEntry(plan.name, path.stat().st_size, len(entries)), entries


class WorkerDiedError(RuntimeError):
    """A worker process ended without finishing its bag (killed, or the renderer crashed)."""


def _in_processes(
    plans: Sequence[BagPlan], out: Path, options: GenerationOptions, progress: Progress | None
) -> list[tuple[BagEntry, list[IndexEntry]]]:
    """Each bag in a worker; unlike multiprocessing.Pool, the executor notices a worker
    that dies (its task would otherwise never end)."""
    context = multiprocessing.get_context("spawn")
    progress_queue = context.Queue()
    with ProcessPoolExecutor(
        min(options.jobs, len(plans)),
        mp_context=context,
        initializer=_start_worker,
        initargs=(options.overrides, progress_queue),
    ) as pool:
        pending = [
            pool.submit(_write_bag, plan, out, options.noise, options.visibility) for plan in plans
        ]
        while not all(future.done() for future in pending):
            try:
                done = progress_queue.get(timeout=0.2)
            except queue.Empty:
                continue
            if progress is not None:
                progress(done)
        try:
            return [future.result() for future in pending]  # re-raises a worker's exception
        except BrokenProcessPool:
            raise WorkerDiedError(
                f"a worker process died while writing the bags of {out}; the whole bags are "
                "kept: run again with --resume to render the others"
            ) from None


def _remove_stale_bags(out: Path, names: set[str]) -> None:
    """Dataset bags other than ``names``, and partial bags left by a worker that died."""
    for pattern in ("failures_*.bag", "training_*.bag"):
        for path in out.glob(pattern):
            if path.name not in names:
                path.unlink()
    for path in out.glob(partial_path(Path("*.bag")).name):
        path.unlink()
