#!/usr/bin/python3
"""Benchmark: a sweep on a local Dask cluster against the same cells run serially, a worker
and a sweep killed midway, and the identity of every cell across engines.

Runs the grid ``--grid`` (default ``rs_exp/sweeps/epsilon.yaml``: 4 methods x 3 values x
2 scenarios x 2 seeds, 1000 runs each = 48 cells), each time into a fresh folder:

1. serially in this process, and on a local cluster of ``--workers`` (default 2) workers,
   alternately, ``--repeats`` times (default 1); prints each wall time, the medians and
   their ratio;
2. on a local cluster of one worker, and, with ``--scheduler`` (e.g. the cluster of
   ``tools/start_dask.sh``), on that scheduler's workers, one of which is killed (SIGKILL)
   once two cells are stored: every cell must arrive;
3. a sweep on the local cluster killed (SIGKILL, the whole process) once a third of the
   cells is stored, then run again: prints how many cells each run ran;

and compares every cell of every run with the first serial run's, bit for bit. Records
``sweep.*`` rows in the metrics CSV.

Each timed run also reports its CPU time (this process and its reaped children, the local
cluster's workers): on a machine shared with other jobs, wall time over CPU time shows how
much of a core the run was given. ``--timing-only`` stops after the timed runs.

Usage: ``tools/benchmark_sweep.py [--grid G] [--workers 2] [--repeats 1] [--scheduler ADDR]
[--timing-only] [--dir DIR] [--metrics results/metrics.csv]``
"""

from __future__ import annotations

import os
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
for _package in ("rs_behavior_recovery", "rs_util", "rs_exp"):
    if str(ROOT / _package / "src") not in sys.path:
        sys.path.append(str(ROOT / _package / "src"))

import numpy as np  # noqa: E402

from rs_exp.cluster import Engine, dask_client  # noqa: E402
from rs_exp.results_io import update_metrics  # noqa: E402
from rs_exp.sweep import Grid, GridError, grid_cells, load_cell, load_grid, run_sweep  # noqa: E402
from rs_exp.sweep.cells import CELLS_DIR  # noqa: E402
from rs_util.cli import ArgumentParser, entry_point, positive_int  # noqa: E402

CPU_SECONDS: dict[str, list[float]] = {"serial": [], "local": []}
"""CPU time of each timed run: this process and its reaped children (the local cluster's
workers), so that a machine shared with other jobs shows how much of a core a run got."""


def cpu_seconds() -> float:
    times = os.times()
    return times.user + times.system + times.children_user + times.children_system


def timed(grid: Grid, out: Path, engine: Engine, **kwargs) -> float:
    cpu = cpu_seconds()
    result = run_sweep(grid, out, engine, **kwargs)
    cpu = cpu_seconds() - cpu
    assert result.ran == len(result.rows), "a fresh folder runs every cell"
    print(
        f"  {engine.value:<14} {kwargs} {result.ran} cells: {result.seconds:.1f} s wall, "
        f"{cpu:.1f} s CPU",
        flush=True,
    )
    CPU_SECONDS["serial" if engine is Engine.SERIAL else "local"].append(cpu)
    return result.seconds


def differing(grid: Grid, reference: Path, other: Path) -> int:
    """Cells of ``other`` missing or not equal, bit for bit, to those of ``reference``."""
    bad = 0
    for cell in grid_cells(grid):
        a, b = load_cell(reference / grid.name, cell), load_cell(other / grid.name, cell)
        bad += a is None or b is None or not np.array_equal(a, b)
    return bad


def stored(folder: Path) -> int:
    return len(list((folder / CELLS_DIR).glob("*.npz")))


def kill_a_worker(grid: Grid, out: Path, scheduler: str) -> int:
    """Sweep on ``scheduler``, SIGKILL one of its workers once two cells are stored; the
    cells the sweep ran."""
    outcome = {}
    thread = threading.Thread(
        target=lambda: outcome.update(
            result=run_sweep(grid, out, Engine.SCHEDULER, scheduler, progress=False)
        )
    )
    with dask_client(scheduler) as client:
        pids = client.run(os.getpid)
        thread.start()
        while stored(out / grid.name) < 2 and thread.is_alive():
            time.sleep(0.05)
        victim = next(iter(pids.values()))
        os.kill(victim, signal.SIGKILL)
        print(f"  killed worker pid {victim} with {stored(out / grid.name)} cells stored")
        thread.join()
        client.wait_for_workers(len(pids), timeout=120)
    return outcome["result"].ran


def kill_the_sweep(grid_path: Path, grid: Grid, out: Path, workers: int) -> tuple[int, int]:
    """The cells stored when a local-cluster sweep is killed at a third, and the cells its
    rerun runs."""
    command = [sys.executable, "-m", "rs_exp.sweep.cli", str(grid_path), "--out", str(out)]
    process = subprocess.Popen(
        [*command, "--workers", str(workers), "--no-progress"],
        env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)},
        start_new_session=True,
    )
    total = len(grid_cells(grid))
    while stored(out / grid.name) < total // 3 and process.poll() is None:
        time.sleep(0.05)
    os.killpg(process.pid, signal.SIGKILL)  # the sweep and its cluster's processes
    process.wait()
    before = stored(out / grid.name)
    rerun = run_sweep(grid, out, Engine.LOCAL_CLUSTER, workers=workers, progress=False)
    print(f"  killed the sweep with {before}/{total} cells stored; the rerun ran {rerun.ran}")
    assert rerun.reused == before
    return before, rerun.ran


@entry_point("benchmark_sweep", GridError)
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="benchmark_sweep", description=__doc__.split("\n\n")[0])
    parser.add_argument("--grid", type=Path, default=ROOT / "rs_exp/sweeps/epsilon.yaml")
    parser.add_argument("--workers", type=positive_int, default=2)
    parser.add_argument("--repeats", type=positive_int, default=1)
    parser.add_argument("--scheduler", default=None)
    parser.add_argument(
        "--timing-only", action="store_true", help="only the serial and local-cluster runs"
    )
    parser.add_argument("--dir", type=Path, default=None)
    parser.add_argument("--metrics", type=Path, default=Path("results/metrics.csv"))
    args = parser.parse_args(argv)
    grid = load_grid(args.grid)
    cells = len(grid_cells(grid))
    base = Path(args.dir or tempfile.mkdtemp(prefix="rs_sweep_bench_"))
    print(f"{args.grid}: {cells} cells of {grid.runs} runs; folders in {base}")

    serial, local = [], []
    for repeat in range(args.repeats):
        serial.append(timed(grid, base / f"serial{repeat}", Engine.SERIAL, progress=False))
        local.append(
            timed(grid, base / f"local{repeat}", Engine.LOCAL_CLUSTER, workers=args.workers)
        )
    reference = base / "serial0"
    runs = {f"local{r}": base / f"local{r}" for r in range(args.repeats)}
    runs.update({f"serial{r}": base / f"serial{r}" for r in range(1, args.repeats)})
    s, w = statistics.median(serial), statistics.median(local)
    cs, cw = (statistics.median(CPU_SECONDS[k]) for k in ("serial", "local"))
    print(
        f"serial {s:.1f} s ({cs:.1f} s CPU), local cluster of {args.workers} workers "
        f"{w:.1f} s ({cw:.1f} s CPU): x{s / w:.2f}"
    )
    metrics = [
        ("sweep.cells", cells, "cells"),
        ("sweep.serial_s", f"{s:.1f}", "s"),
        ("sweep.local_cluster_s", f"{w:.1f}", "s"),
        ("sweep.speedup", f"{s / w:.2f}", "x"),
        ("sweep.serial_cpu_s", f"{cs:.1f}", "s"),
        ("sweep.local_cluster_cpu_s", f"{cw:.1f}", "s"),
    ]
    if args.timing_only:
        bad = sum(differing(grid, reference, folder) for folder in runs.values())
        print(f"cells differing from the first serial run's: {bad}")
        update_metrics(args.metrics, [*metrics, ("sweep.differing_cells", bad, "cells")])
        return 1 if bad else 0
    timed(grid, base / "local1worker", Engine.LOCAL_CLUSTER, workers=1, progress=False)
    runs["local cluster, 1 worker"] = base / "local1worker"
    if args.scheduler:
        ran = kill_a_worker(grid, base / "killed_worker", args.scheduler)
        print(f"  with a worker killed the sweep ran {ran}/{cells} cells")
        runs["scheduler, a worker killed"] = base / "killed_worker"
    before, rerun = kill_the_sweep(args.grid, grid, base / "killed_sweep", args.workers)
    runs["killed and rerun"] = base / "killed_sweep"

    print("identity with the first serial run (cells differing or missing):")
    bad = 0
    for name, folder in runs.items():
        count = differing(grid, reference, folder)
        bad += count
        print(f"  {name:<28} {count}/{cells}")
    update_metrics(
        args.metrics,
        [
            *metrics,
            ("sweep.killed_stored_cells", before, "cells"),
            ("sweep.rerun_cells", rerun, "cells"),
            ("sweep.differing_cells", bad, "cells"),
        ],
    )
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
