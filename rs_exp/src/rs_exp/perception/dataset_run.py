"""Train on a recorded dataset's training samples and evaluate on its failures (thesis 7.7).

    python -m rs_exp.perception.dataset_run --dataset data/dataset --out data/perception

Each sample's camera pose in its reference frame (`samples.reference_camera_pose`) goes
with it. ``--jobs`` processes (default: all cores) each open the dataset once and turn
parts of it into surfaces' features, the training parts first: the templates are fitted
as soon as the training parts are in, while the processes go on with the failures, whose
features are then classified as they come. Everything is put back in sample order, so the
result does not depend on the number of processes (a failure's symbols are the templates'
classification of its surfaces' features, what `SymbolPerception.perceive` does).

writes ``templates.npz`` (what the symbol_perception node loads), ``evaluation.json``
(exact match, the confusion matrices per concept and property), ``perceived.json`` (the
concepts perceived in each failure situation, in situation order: the symbols of the
experiments with symbol perception) and the metrics rows (`dataset_timing`):
``perception.exact_match``, ``perception.dataset_failures``, ``perception.training_s``,
``perception.evaluation_s`` and where the time went.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import time
from collections.abc import Iterator
from multiprocessing.pool import Pool
from pathlib import Path
from typing import Any

from tqdm import tqdm

from rs_exp.dataset import Dataset, DatasetIndex
from rs_exp.dataset.errors import DatasetError
from rs_exp.perception.dataset_timing import Timing
from rs_exp.perception.samples import samples_of
from rs_exp.results_io import update_metrics
from rs_symbol_grounding.config import PerceptionConfig, load_config
from rs_symbol_grounding.pipeline import (
    Evaluation,
    SymbolPerception,
    concepts_of,
    fit,
    observation,
    training_features,
)
from rs_util.atomic_files import atomic_output
from rs_util.cli import ArgumentParser, entry_point, non_negative_int
from rs_util.concepts import Concept


def evaluation_dict(result: Evaluation) -> dict[str, Any]:
    return {
        "samples": result.samples,
        "exact": result.exact,
        "exact_match": result.exact_match,
        "property_accuracy": result.property_accuracy(),
        "concept_confusion": {
            k: {"rows_truth_absent_present": v.tolist()}
            for k, v in sorted(result.concept_confusion.items())
        },
        "property_confusion": {
            name: [{"truth": t, "predicted": p, "count": n} for (t, p), n in sorted(counts.items())]
            for name, counts in sorted(result.property_confusion.items())
        },
    }


PARTS_PER_JOB = 12
"""Each kind of sample is split into this many parts per process: small enough that the
processes finish together and progress shows, each part costs one task message."""

TRAINING, FAILURE = "training", "failure"

_dataset: Dataset | None = None
"""The dataset of this process, opened once (`_open_dataset`)."""


def _open_dataset(folder: Path) -> None:
    global _dataset
    _dataset = Dataset.open(folder, verify=False)


_Task = tuple[str, int, int, int | None, PerceptionConfig]
"""(kind, part i, of n parts, limit, config): which samples a process perceives."""


def _features_of_part(task: _Task) -> tuple[str, int, list[Any], float, float]:
    """Part i of n of a kind of sample: per sample its observation (training; None if it
    does not show one concept) or its truth and features (failure), in order; and the CPU
    seconds of reading and of perceiving."""
    kind, i, n, limit, config = task
    assert _dataset is not None, "the dataset is opened when the process starts"
    items: list[Any] = []  # Observation | None, or (truth, features)
    reading, perceiving = 0.0, 0.0
    samples = samples_of(_dataset, kind, limit, (i, n))
    while True:
        started = time.process_time()
        sample = next(samples, None)
        read = time.process_time()
        reading += read - started
        if sample is None:
            break
        if kind == TRAINING:
            items.append(observation(sample, config))
        else:
            rgb, depth, k, truth, pose = sample
            items.append((concepts_of(truth), training_features(rgb, depth, k, config, pose)))
        perceiving += time.process_time() - read
    return kind, i, items, reading, perceiving


def run(
    config: PerceptionConfig,
    folder: Path,
    limits: tuple[int | None, int | None],
    pool: Pool | None,
    jobs: int,
    progress: bool = False,
) -> tuple[SymbolPerception, Evaluation, Timing]:
    """Templates fitted to the training samples, the evaluation of the failures (``limits``:
    how many of each, None: all), and where the time went; in ``pool``'s ``jobs``
    processes, or in this one when ``pool`` is None."""
    timing = Timing(jobs=jobs, started=time.perf_counter(), cpu_started=time.process_time())
    n = jobs * PARTS_PER_JOB
    tasks = [(TRAINING, i, n, limits[0], config) for i in range(n)]
    tasks += [(FAILURE, i, n, limits[1], config) for i in range(n)]
    results: Iterator[tuple[str, int, list[Any], float, float]]
    if pool is None:
        _open_dataset(folder)
        results = map(_features_of_part, tasks)
    else:
        results = pool.imap_unordered(_features_of_part, tasks)
    parts: dict[str, dict[int, list[Any]]] = {TRAINING: {}, FAILURE: {}}
    perceived: dict[int, list[list[Concept]]] = {}
    perception = None
    total = _count(folder, limits[1])
    with tqdm(total=total, unit="frame", desc="perception", disable=not progress) as bar:
        for kind, i, items, reading, perceiving in results:
            parts[kind][i] = items
            timing.add_part(kind, len(items), reading, perceiving)
            if kind == FAILURE:
                bar.update(len(items))
            if perception is None and len(parts[TRAINING]) == n:
                observations = [o for o in _in_order(parts[TRAINING], n) if o is not None]
                with timing.main("fit"):
                    perception = fit(observations, config)
            if perception is not None:
                for j in sorted(set(parts[FAILURE]) - set(perceived)):
                    with timing.main("classify"):
                        perceived[j] = [perception.classify(f) for _, f in parts[FAILURE][j]]
    assert perception is not None, "every training part came back"
    result = Evaluation.for_classes(perception.templates.classes_)
    truths = (truth for truth, _ in _in_order(parts[FAILURE], n))
    for truth, predicted in zip(truths, _in_order(perceived, n), strict=True):
        result.add(truth, predicted)
    timing.finish()
    return perception, result, timing


def _in_order(parts: dict[int, list[Any]], n: int) -> Iterator[Any]:
    """The items of parts 0..n-1 (each every n-th) back in sample order."""
    total = sum(len(p) for p in parts.values())
    return (parts[i % n][i // n] for i in range(total))


def _count(folder: Path, limit: int | None) -> int:
    count = sum(entry.kind == FAILURE for entry in DatasetIndex.read(folder).entries)
    return count if limit is None else min(limit, count)


@entry_point("perception_dataset_run", DatasetError)
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="perception_dataset_run", description=__doc__.splitlines()[0])
    parser.add_argument("--dataset", type=Path, default=Path("data/dataset"))
    parser.add_argument("--out", type=Path, default=Path("results/perception"))
    parser.add_argument("--config", type=Path, default=None)
    parser.add_argument("--training-limit", type=non_negative_int, default=None)
    parser.add_argument("--failure-limit", type=non_negative_int, default=None)
    parser.add_argument("--metrics", type=Path, default=Path("results/metrics.csv"))
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument(
        "--jobs",
        type=int,
        default=None,
        help="processes that perceive the samples (default: all cores); "
        "the result does not depend on it",
    )
    args = parser.parse_args(argv)
    config = load_config(args.config)
    total = _count(args.dataset, args.failure_limit)
    jobs = max(1, min(args.jobs or len(os.sched_getaffinity(0)), max(total, 1)))
    # The workers are forked before training starts threads (scikit-learn's, rosbag's):
    # a fork copies the locks those hold, not the threads that would release them.
    pool = (
        multiprocessing.get_context("fork").Pool(
            jobs, initializer=_open_dataset, initargs=(args.dataset,)
        )
        if jobs > 1
        else None
    )
    try:
        perception, result, timing = run(
            config,
            args.dataset,
            (args.training_limit, args.failure_limit),
            pool,
            jobs,
            progress=not args.no_progress,
        )
    finally:
        if pool is not None:
            pool.close()
    args.out.mkdir(parents=True, exist_ok=True)
    # Each file whole or not at all (the main job reuses them when they are there);
    # perceived.json, which says the run is complete, last.
    perception.save(args.out / "templates.npz")
    with atomic_output(args.out / "evaluation.json", encoding="utf-8") as stream:
        stream.write(json.dumps(evaluation_dict(result), indent=1))
    with atomic_output(args.out / "perceived.json", encoding="utf-8") as stream:
        stream.write(json.dumps([[c.to_text() for c in scene] for scene in result.perceived]))
    print(f"exact match {result.exact_match:.3f} ({result.exact}/{result.samples})")
    print(
        "  properties of same-type pairs: "
        + ", ".join(f"{k} {v:.2f}" for k, v in result.property_accuracy().items())
    )
    for kind, m in sorted(result.concept_confusion.items()):
        print(f"  {kind:7s} absent->[{m[0, 0]} {m[0, 1]}] present->[{m[1, 0]} {m[1, 1]}]")
    print(timing.summary())
    update_metrics(
        args.metrics,
        [
            ("perception.exact_match", f"{result.exact_match:.3f}", "rate"),
            ("perception.dataset_failures", result.samples, "frames"),
            *timing.rows(),
        ],
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
