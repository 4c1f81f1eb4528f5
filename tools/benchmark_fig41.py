#!/usr/bin/python3
"""Benchmark: wall time of the 12 curves of thesis figure 4.1 at 1000 runs x 200 attempts.

Runs scenarios 1-3 x {naive25, naive100, egreedy, ie} (rs_exp.figures.FIG_4_1) a number
of times (default 3), prints every wall time and the median, and records the median in
``results/metrics.csv`` as ``benchmark.fig41_wall_s`` (and refreshes ``REPORT.md``).
Target: at most 60 s on 2 cores.

Usage: ``tools/benchmark_fig41.py [--repeats 3] [--jobs N] [--out results]`` with the
workspace's ``devel/setup.bash`` sourced.
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

from rs_exp import workspace
from rs_exp.figures import FIG_4_1
from rs_exp.report import write_report
from rs_exp.reproduce import FULL_RUNS, figure_specs
from rs_exp.results_io import update_metrics
from rs_exp.runner import available_cores, run_curves
from rs_util.cli import ArgumentParser, entry_point, positive_int

TARGET_S = 60.0


@entry_point("benchmark_fig41")
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="benchmark_fig41", description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--repeats", type=positive_int, default=3, help="timed repetitions (default 3)"
    )
    parser.add_argument("--runs", type=positive_int, default=FULL_RUNS, help="runs per curve")
    parser.add_argument(
        "--jobs", type=positive_int, default=None, help="worker processes (default: all)"
    )
    parser.add_argument(
        "--out",
        type=Path,
        default=None,
        help="results folder holding metrics.csv (default: <workspace>/results)",
    )
    args = parser.parse_args(argv)

    specs = figure_specs(FIG_4_1, args.runs, seed=0)
    walls = []
    for repeat in range(args.repeats):
        start = time.perf_counter()
        run_curves(specs, jobs=args.jobs, progress=False)
        walls.append(time.perf_counter() - start)
        print(f"run {repeat + 1}/{args.repeats}: {walls[-1]:.2f} s", flush=True)
    median = statistics.median(walls)
    cores = args.jobs or available_cores()
    verdict = "within" if median <= TARGET_S else "ABOVE"
    print(
        f"figure 4.1, {len(specs)} curves x {args.runs} runs x 200 attempts on {cores} "
        f"process(es): median {median:.2f} s ({verdict} the {TARGET_S:.0f} s target)"
    )
    out = args.out or workspace.results_dir()
    update_metrics(
        out / "metrics.csv",
        [
            ("benchmark.fig41_wall_s", f"{median:.2f}", "s"),
            ("benchmark.fig41_processes", cores, "processes"),
        ],
    )
    if (out / "summary.csv").is_file():
        write_report(out)  # the report's metrics table includes the benchmark
    return 0


if __name__ == "__main__":
    sys.exit(main())
