"""Train on a recorded dataset's training samples and evaluate on its failures (thesis 7.7).

    python -m rs_symbol_grounding.dataset_run --dataset data/dataset --out results/perception

writes ``templates.npz`` (what the symbol_perception node loads), ``evaluation.json``
(exact match, the confusion matrices per concept and property), ``perceived.json`` (the
concepts perceived in each failure situation, in situation order: the symbols of the
experiments with symbol perception) and the metrics rows ``perception.dataset_exact_match``,
``perception.dataset_failures`` and ``perception.evaluation_s``.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import time
from pathlib import Path

from .config import load_config
from .pipeline import Evaluation, evaluate, train
from .samples import dataset_samples


def evaluation_dict(result: Evaluation) -> dict:
    return {
        "samples": result.samples, "exact": result.exact, "exact_match": result.exact_match,
        "property_accuracy": result.property_accuracy(),
        "concept_confusion": {k: {"rows_truth_absent_present": v.tolist()}
                              for k, v in sorted(result.concept_confusion.items())},
        "property_confusion": {name: [{"truth": t, "predicted": p, "count": n}
                                      for (t, p), n in sorted(counts.items())]
                               for name, counts in sorted(result.property_confusion.items())},
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dataset", type=Path, default=Path("data/dataset"))
    parser.add_argument("--out", type=Path, default=Path("results/perception"))
    parser.add_argument("--config", type=Path, default=None)
    parser.add_argument("--training-limit", type=int, default=None)
    parser.add_argument("--failure-limit", type=int, default=None)
    parser.add_argument("--metrics", type=Path, default=Path("results/metrics.csv"))
    args = parser.parse_args(argv)
    config = load_config(args.config)
    start = time.perf_counter()
    perception = train(dataset_samples(args.dataset, "training", args.training_limit), config)
    trained = time.perf_counter()
    result = evaluate(perception, dataset_samples(args.dataset, "failure", args.failure_limit))
    args.out.mkdir(parents=True, exist_ok=True)
    perception.save(args.out / "templates.npz")
    (args.out / "evaluation.json").write_text(json.dumps(evaluation_dict(result), indent=1))
    (args.out / "perceived.json").write_text(json.dumps(
        [[dataclasses.asdict(c) for c in scene] for scene in result.perceived]))
    print(f"trained in {trained - start:.0f} s; exact match {result.exact_match:.3f} "
          f"({result.exact}/{result.samples}) in {time.perf_counter() - trained:.0f} s")
    print("  properties of same-type pairs: " + ", ".join(
        f"{k} {v:.2f}" for k, v in result.property_accuracy().items()))
    for kind, m in sorted(result.concept_confusion.items()):
        print(f"  {kind:7s} absent->[{m[0, 0]} {m[0, 1]}] present->[{m[1, 0]} {m[1, 1]}]")
    try:
        from rs_exp.results_io import update_metrics
    except ImportError:
        return 0
    update_metrics(args.metrics, [
        ("perception.dataset_exact_match", f"{result.exact_match:.3f}", "rate"),
        ("perception.dataset_failures", result.samples, "frames"),
        ("perception.training_s", f"{trained - start:.1f}", "s"),
        ("perception.evaluation_s", f"{time.perf_counter() - trained:.1f}", "s")])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
