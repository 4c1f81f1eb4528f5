"""Benchmark: ms per frame and exact match, pre-filtered pipeline against plain region growing.

Both variants train their own templates on the same training samples and perceive the same
failure frames; a frame's time runs from the images to the symbols (cloud, normals, region
growing, features, template classification), on one core. Samples come from the recorded
dataset when ``--dataset`` names one (default ``data/dataset`` if its index exists), else
from the simulator (`samples.rendered_samples`, cached under /tmp).

With ``--workers N`` the frames (training and failure) are perceived by N processes, each
pinned to a core of its own, one frame at a time: a frame is still timed on one core, and
the templates, symbols and exact match are those of one process (the results come back in
the frames' order).

    rosrun rs_exp benchmark_perception [--failures 117] [--training 2] [--workers 1] [--profile]
    .venv/bin/python tools/benchmark_perception.py ...        # the same, without rosrun
"""

from __future__ import annotations

import dataclasses
import multiprocessing
import os
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from rs_exp.dataset.errors import DatasetError
from rs_exp.perception.profile import median_profile, profile_table
from rs_exp.perception.samples import (
    PerceptionSample,
    dataset_samples,
    failure_plan,
    rendered_samples,
    training_plan,
)
from rs_exp.results_io import update_metrics
from rs_symbol_grounding.config import PerceptionConfig, load_config
from rs_symbol_grounding.pipeline import Evaluation, fit, observation
from rs_util.cli import ArgumentParser, entry_point, positive_int


@dataclasses.dataclass
class VariantResult:
    name: str
    ms_per_frame: list[float]
    evaluation: Evaluation
    profile: dict[str, float] | None = None

    @property
    def median_ms(self) -> float:
        return float(np.median(self.ms_per_frame))


_WORK: dict[str, Any] = {}
"""What the forked workers read: the function they map (set before the pool forks)."""


def _pin_worker(cores: Any) -> None:
    """A pool worker's start: a core of its own, the next of ``cores`` (a shared queue)."""
    os.sched_setaffinity(0, {cores.get()})


def _call(item: Any) -> Any:
    return _WORK["function"](item)


def mapped(function: Callable[[Any], Any], items: Sequence[Any], cores: list[int]) -> list[Any]:
    """``function`` of each item in order: in this process with one core, else in one
    forked process per core, each pinned to its core and taking one item at a time."""
    if len(cores) <= 1:
        return [function(item) for item in items]
    context = multiprocessing.get_context("fork")
    queue = context.Queue()
    for core in cores:
        queue.put(core)
    _WORK["function"] = function
    try:
        with context.Pool(len(cores), initializer=_pin_worker, initargs=(queue,)) as pool:
            return pool.map(_call, items, chunksize=1)
    finally:
        _WORK.clear()


def run_variant(
    name: str,
    config: PerceptionConfig,
    training: list[PerceptionSample],
    failures: list[PerceptionSample],
    profile: bool = False,
    cores: list[int] | None = None,
) -> VariantResult:
    cores = cores or []
    observations = mapped(lambda sample: observation(sample, config), training, cores)
    perception = fit((o for o in observations if o is not None), config)

    def timed(sample: PerceptionSample) -> tuple[float, Any]:
        rgb, depth, intrinsics, _truth, camera_pose = sample
        start = time.perf_counter()
        predicted = perception.perceive(rgb, depth, intrinsics, camera_pose=camera_pose)
        return 1000.0 * (time.perf_counter() - start), predicted

    evaluation = Evaluation.for_classes(perception.templates.classes_)
    times = []
    for sample, (ms, predicted) in zip(failures, mapped(timed, failures, cores), strict=True):
        times.append(ms)
        evaluation.add(sample[3], predicted)
    stages = median_profile(perception, failures) if profile else None
    return VariantResult(name, times, evaluation, stages)


@entry_point("benchmark_perception", DatasetError)
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="benchmark_perception", description=__doc__.splitlines()[0])
    parser.add_argument("--dataset", type=Path, default=None)
    parser.add_argument(
        "--training",
        type=positive_int,
        default=2,
        help="training samples per configuration (of 10; 72 configurations)",
    )
    parser.add_argument(
        "--failures",
        type=positive_int,
        default=117,
        help="failure situations, spread evenly over the 2340",
    )
    parser.add_argument("--config", type=Path, default=None, help="perception YAML")
    parser.add_argument("--metrics", type=Path, default=Path("results/metrics.csv"))
    parser.add_argument("--all-cores", action="store_true", help="do not pin to one core")
    parser.add_argument(
        "--workers",
        type=positive_int,
        default=1,
        help="processes perceiving the frames, each pinned to a core of its own",
    )
    parser.add_argument(
        "--profile", action="store_true", help="also the median milliseconds of every stage"
    )
    args = parser.parse_args(argv)
    config = load_config(args.config)  # a bad file is refused before any frame is made
    available = sorted(os.sched_getaffinity(0))
    if args.workers > len(available):
        parser.error(f"--workers {args.workers}: this process may run on {len(available)} cores")
    cores = available[: args.workers] if args.workers > 1 else []
    if not args.all_cores and not cores:
        os.sched_setaffinity(0, {available[0]})
    dataset = args.dataset or (
        Path("data/dataset") if Path("data/dataset/index.json").exists() else None
    )
    if dataset is not None:
        training = list(dataset_samples(dataset, "training", args.training * 72))
        failures = list(dataset_samples(dataset, "failure", args.failures))
        source = f"dataset {dataset}"
    else:
        training = list(rendered_samples(training_plan(args.training)))
        failures = list(rendered_samples(failure_plan(args.failures)))
        source = "simulator renders"
    workers = f", {args.workers} workers (a core each)" if cores else ""
    print(f"{source}: {len(training)} training samples, {len(failures)} failure frames{workers}")
    results = [
        run_variant("filtered", config, training, failures, args.profile, cores),
        run_variant("plain", config.plain(), training, failures, args.profile, cores),
    ]
    for r in results:
        print(
            f"{r.name:9s} median {r.median_ms:7.1f} ms/frame  exact match "
            f"{r.evaluation.exact_match:.3f} ({r.evaluation.exact}/{r.evaluation.samples})"
        )
        accuracy = ", ".join(f"{k} {v:.2f}" for k, v in r.evaluation.property_accuracy().items())
        print(f"          properties of same-type pairs: {accuracy}")
    speedup = results[1].median_ms / results[0].median_ms
    print(f"speedup vs plain region growing: {speedup:.2f}")
    if args.profile:
        print(f"median ms per stage over {len(failures)} frames:")
        print(profile_table({r.name: r.profile for r in results if r.profile is not None}))
    filtered, plain = results
    args.metrics.parent.mkdir(parents=True, exist_ok=True)
    update_metrics(
        args.metrics,
        [
            ("perception.ms_per_frame", f"{filtered.median_ms:.1f}", "ms"),
            ("perception.ms_per_frame_plain", f"{plain.median_ms:.1f}", "ms"),
            ("perception.speedup_vs_plain_region_growing", f"{speedup:.2f}", "x"),
            ("perception.benchmark_exact_match", f"{filtered.evaluation.exact_match:.3f}", "rate"),
            (
                "perception.benchmark_exact_match_plain",
                f"{plain.evaluation.exact_match:.3f}",
                "rate",
            ),
            ("perception.evaluated_frames", len(failures), "frames"),
            ("perception.training_samples", len(training), "samples"),
        ],
    )
    return 0
