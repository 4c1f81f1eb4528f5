"""``rosrun rs_exp run_experiment``: any recoverer x exploration x scenario as learning curves.

Example (thesis figure 4.1, scenario 1)::

    rosrun rs_exp run_experiment --scenario scenario1 --recoverer ground_truth \\
        --exploration naive25 naive100 egreedy ie --runs 1000 --seed 0 --out /tmp/fig

Per curve it writes ``<scenario>__<method>.csv`` (``attempt,mean,ci_low,ci_high``), per
run the final means (``final_means.csv``, for Welch's t-test), one PNG with a panel per
scenario and ``summary.csv`` (``scenario,method,final_mean,auc,runs,attempts``).
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

import numpy as np

from rs_exp.methods import Method
from rs_exp.plotting import save_figure
from rs_exp.runner import CurveSpec, run_curves
from rs_util.cli import ArgumentParser, entry_point, non_negative_int, positive_int


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    parser = ArgumentParser(
        prog="run_experiment",
        description=__doc__.split("\n\n")[0],
        epilog=__doc__.split("\n\n", 1)[1],
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument(
        "--scenario",
        nargs="+",
        default=["scenario1"],
        help="scenario names (rs_exp/scenarios) or YAML paths; one panel each",
    )
    parser.add_argument(
        "--recoverer",
        default="ground_truth",
        help="recoverer: ground_truth, symbolic, non_symbolic, oracle, or "
        "package.module:ATTRIBUTE of a plug-in (rs_behavior_recovery.plugins)",
    )
    parser.add_argument(
        "--exploration",
        nargs="+",
        default=[""],
        metavar="PRESET",
        help="the recoverer's presets, one curve each (default: its default preset), with "
        "optional overrides: for ground_truth naive<N>, egreedy, ie, e.g. egreedy,epsilon=0.1 "
        "or ie,quantile=z; for symbolic e.g. dynamic, bayes+sp, calibrated",
    )
    parser.add_argument(
        "--runs", type=positive_int, default=1000, help="independent runs per curve"
    )
    parser.add_argument(
        "--attempts",
        type=positive_int,
        default=None,
        help="attempts per run (default: the scenario's)",
    )
    parser.add_argument(
        "--seed", type=non_negative_int, default=0, help="seed; same seed, same curves"
    )
    parser.add_argument(
        "--max-memory",
        type=positive_int,
        default=None,
        metavar="BYTES",
        help="refuse curves that need more memory than this (default: what is available)",
    )
    parser.add_argument(
        "--jobs",
        type=positive_int,
        default=None,
        help="worker processes (default: all cores); results do not depend on it",
    )
    parser.add_argument("--rewards", default=None, help="reward table (default: the thesis's)")
    parser.add_argument(
        "--out", type=Path, default=Path("results/experiment"), help="output folder"
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    return parser.parse_args(argv)


@entry_point("run_experiment")
def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    methods = [Method(args.recoverer, preset) for preset in args.exploration]
    specs = [
        CurveSpec(scenario, method, args.runs, args.attempts, args.seed)
        for scenario in args.scenario
        for method in methods
    ]
    curves = run_curves(
        specs,
        jobs=args.jobs,
        progress=not args.no_progress,
        rewards=args.rewards,
        max_memory=args.max_memory,
    )
    args.out.mkdir(parents=True, exist_ok=True)
    for curve in curves:
        curve.write_csv(args.out / f"{curve.file_stem()}.csv")
    scenarios = list(dict.fromkeys(curve.scenario for curve in curves))
    save_figure(
        [(s, [c for c in curves if c.scenario == s]) for s in scenarios], args.out / "curves.png"
    )
    with open(args.out / "summary.csv", "w", newline="", encoding="utf-8") as stream:
        writer = csv.writer(stream)
        writer.writerow(["scenario", "method", "final_mean", "auc", "runs", "attempts"])
        for c in curves:
            writer.writerow(
                [c.scenario, c.method, f"{c.final_mean:.4f}", f"{c.auc:.4f}", c.runs, c.attempts]
            )
            print(f"{c.scenario:<12} {c.method:<40} final {c.final_mean:.3f}  auc {c.auc:.3f}")
    finals = np.stack([c.final_means for c in curves], axis=1)
    header = ",".join(c.file_stem() for c in curves)
    np.savetxt(
        args.out / "final_means.csv", finals, delimiter=",", fmt="%.4f", header=header, comments=""
    )
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
