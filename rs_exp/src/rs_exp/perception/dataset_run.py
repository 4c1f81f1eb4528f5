"""Train on a recorded dataset's training samples and evaluate on its failures (thesis 7.7).

    python -m rs_exp.perception.dataset_run --dataset data/dataset --out data/perception

Each sample's camera pose in its reference frame (`samples.reference_camera_pose`) goes
with it; the training samples and the failures are perceived by ``--jobs`` processes
(default: all cores), added back in their order, so the result does not depend on their
number.

writes ``templates.npz`` (what the symbol_perception node loads), ``evaluation.json``
(exact match, the confusion matrices per concept and property), ``perceived.json`` (the
concepts perceived in each failure situation, in situation order: the symbols of the
experiments with symbol perception) and the metrics rows ``perception.exact_match``,
``perception.dataset_failures`` and ``perception.evaluation_s``.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import time
from pathlib import Path

from tqdm import tqdm

from rs_exp.dataset import DatasetIndex
from rs_exp.dataset.errors import DatasetError
from rs_exp.perception.samples import dataset_samples
from rs_exp.results_io import update_metrics
from rs_symbol_grounding.config import PerceptionConfig, load_config
from rs_symbol_grounding.pipeline import (
    Evaluation,
    SymbolPerception,
    concepts_of,
    evaluate,
    fit,
    observation,
    train,
)
from rs_util.cli import ArgumentParser, entry_point, non_negative_int


def evaluation_dict(result: Evaluation) -> dict:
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


PARTS_PER_JOB = 4
"""The failures are split into this many parts per process, so that progress shows as the
parts finish."""


def evaluate_in_parallel(
    perception: SymbolPerception,
    folder: Path,
    limit: int | None,
    pool,
    jobs: int,
    total: int,
    progress: bool = False,
) -> Evaluation:
    """`evaluate` on the ``total`` failures of the dataset, split into parts over the
    ``jobs`` processes of `pool` (each part reads its own every n-th sample); the samples
    are added back in situation order."""
    with tqdm(total=total, unit="frame", desc="perception", disable=not progress) as bar:
        if pool is None:
            samples = dataset_samples(folder, "failure", limit)
            return evaluate(perception, _counted(samples, bar))
        n = max(1, min(total, jobs * PARTS_PER_JOB))
        parts: list[list] = [[] for _ in range(n)]
        tasks = [(perception, folder, limit, (i, n)) for i in range(n)]
        for i, perceived in pool.imap_unordered(_perceive_part, tasks):
            parts[i] = perceived
            bar.update(len(perceived))
    result = Evaluation.for_classes(perception.templates.classes_)
    for i in range(sum(len(p) for p in parts)):
        result.add(*parts[i % n][i // n])
    return result


def _perceive_part(task) -> tuple[int, list]:
    perception, folder, limit, part = task
    return part[0], [
        (concepts_of(truth), perception.perceive(rgb, depth, k, camera_pose=pose))
        for rgb, depth, k, truth, pose in dataset_samples(folder, "failure", limit, part)
    ]


def train_in_parallel(
    config: PerceptionConfig, folder: Path, limit: int | None, pool, jobs: int
) -> SymbolPerception:
    """`train` on the dataset's training samples, perceived in parts over the ``jobs``
    processes of `pool` and fitted in sample order."""
    if pool is None:
        return train(dataset_samples(folder, "training", limit), config)
    n = jobs * PARTS_PER_JOB
    parts: list[list] = [[] for _ in range(n)]
    tasks = [(config, folder, limit, (i, n)) for i in range(n)]
    for i, observations in pool.imap_unordered(_observe_part, tasks):
        parts[i] = observations
    ordered = (parts[i % n][i // n] for i in range(sum(len(p) for p in parts)))
    return fit((o for o in ordered if o is not None), config)


def _observe_part(task) -> tuple[int, list]:
    """Part i of n of the training samples: each one's observation, or None (in order)."""
    config, folder, limit, part = task
    return part[0], [
        observation(s, config) for s in dataset_samples(folder, "training", limit, part)
    ]


def _counted(samples, bar):
    for sample in samples:
        yield sample
        bar.update(1)


def _failures(folder: Path, limit: int | None) -> int:
    count = sum(entry.kind == "failure" for entry in DatasetIndex.read(folder).entries)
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
        help="processes that perceive the failures (default: all cores); "
        "the result does not depend on it",
    )
    args = parser.parse_args(argv)
    config = load_config(args.config)
    total = _failures(args.dataset, args.failure_limit)
    jobs = max(1, min(args.jobs or len(os.sched_getaffinity(0)), total))
    # The workers are forked before training starts threads (scikit-learn's, rosbag's):
    # a fork copies the locks those hold, not the threads that would release them.
    pool = multiprocessing.get_context("fork").Pool(jobs) if jobs > 1 else None
    try:
        start = time.perf_counter()
        perception = train_in_parallel(config, args.dataset, args.training_limit, pool, jobs)
        trained = time.perf_counter()
        result = evaluate_in_parallel(
            perception,
            args.dataset,
            args.failure_limit,
            pool,
            jobs,
            total,
            progress=not args.no_progress,
        )
    finally:
        if pool is not None:
            pool.close()
    args.out.mkdir(parents=True, exist_ok=True)
    perception.save(args.out / "templates.npz")
    (args.out / "evaluation.json").write_text(json.dumps(evaluation_dict(result), indent=1))
    (args.out / "perceived.json").write_text(
        json.dumps([[c.to_text() for c in scene] for scene in result.perceived])
    )
    print(
        f"trained in {trained - start:.0f} s; exact match {result.exact_match:.3f} "
        f"({result.exact}/{result.samples}) in {time.perf_counter() - trained:.0f} s"
    )
    print(
        "  properties of same-type pairs: "
        + ", ".join(f"{k} {v:.2f}" for k, v in result.property_accuracy().items())
    )
    for kind, m in sorted(result.concept_confusion.items()):
        print(f"  {kind:7s} absent->[{m[0, 0]} {m[0, 1]}] present->[{m[1, 0]} {m[1, 1]}]")
    update_metrics(
        args.metrics,
        [
            ("perception.exact_match", f"{result.exact_match:.3f}", "rate"),
            ("perception.dataset_failures", result.samples, "frames"),
            ("perception.training_s", f"{trained - start:.1f}", "s"),
            ("perception.evaluation_s", f"{time.perf_counter() - trained:.1f}", "s"),
        ],
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
