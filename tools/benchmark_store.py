#!/usr/bin/python3
"""Benchmark: how long writing one attempt to the SQLite experience store takes.

Writes ``--writes`` attempts (default 2000) one ``add`` each (one transaction, WAL,
``synchronous=FULL``: an fsync per attempt) into a fresh SQLite file, ``--repeats``
times (default 3), and prints the median and 95th percentile of every repetition;
then the same with the attempt's observation (three 28-value surface vectors and one
450-value histogram). Records the median of the medians in the metrics CSV as
``experience.write_ms`` (and ``experience.write_with_observation_ms``). Target: at most
1 ms.

Usage: ``tools/benchmark_store.py [--writes 2000] [--repeats 3] [--dir DIR]
[--metrics results/metrics.csv]``
"""

from __future__ import annotations

import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
for _package in ("en_behavior", "rs_behavior_recovery", "rs_util", "rs_exp"):
    if str(ROOT / _package / "src") not in sys.path:
        sys.path.append(str(ROOT / _package / "src"))

import numpy as np  # noqa: E402

from en_behavior.experience import Experience  # noqa: E402
from en_behavior.storage import FeatureSet, Observation, SqlExperienceStore  # noqa: E402
from rs_util.cli import ArgumentParser, entry_point, positive_int  # noqa: E402

TARGET_MS = 1.0


def experience(attempt: int) -> Experience:
    return Experience(
        attempt=attempt,
        behaviour="enter_room",
        parameters={"entrance": 1, "speed": 0.5},
        observation="nearby-red-middle-ball distant-blue-left-box",
        state="ball",
        solution="push",
        technique="halt_and_resume",
        success=True,
        duration=10.3,
        d_o=10.3,
        d_a=0.0,
        reward=1 / 10.3,
        stamp=attempt * 1.5,
    )


def observation(rng: np.random.Generator) -> Observation:
    return Observation(
        stamp=1.0,
        feature_sets=(
            FeatureSet("surface", rng.random((3, 28))),
            FeatureSet("histogram", rng.random((1, 450))),
        ),
    )


def time_writes(folder: Path, writes: int, with_observation: bool) -> list[float]:
    """Milliseconds of each ``add`` into a fresh store."""
    rng = np.random.default_rng(0)
    path = Path(tempfile.mkdtemp(dir=folder)) / "experience.db"
    with SqlExperienceStore(path, robot="benchmark") as store:
        times = []
        for attempt in range(1, writes + 1):
            item = experience(attempt)
            seen = observation(rng) if with_observation else None
            start = time.perf_counter()
            store.add(item, observation=seen)
            times.append((time.perf_counter() - start) * 1e3)
        assert len(store) == writes
    return times


def measure(folder: Path, writes: int, repeats: int, with_observation: bool) -> float:
    medians = []
    what = "with observation" if with_observation else "experience only"
    for repeat in range(repeats):
        times = time_writes(folder, writes, with_observation)
        medians.append(statistics.median(times))
        print(
            f"{what}, run {repeat + 1}/{repeats}: median {medians[-1]:.3f} ms, "
            f"p95 {np.percentile(times, 95):.3f} ms, max {max(times):.2f} ms over "
            f"{writes} writes",
            flush=True,
        )
    return statistics.median(medians)


@entry_point("benchmark_store")
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="benchmark_store", description=__doc__.split("\n\n")[0])
    parser.add_argument("--writes", type=positive_int, default=2000, help="writes per run (2000)")
    parser.add_argument("--repeats", type=positive_int, default=3, help="timed runs (default 3)")
    parser.add_argument(
        "--dir",
        type=Path,
        default=None,
        help="where the database files go (default: the temporary folder)",
    )
    parser.add_argument(
        "--metrics",
        type=Path,
        default=ROOT / "results" / "metrics.csv",
        help="metrics CSV to update (default results/metrics.csv)",
    )
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory(prefix="rs_store_bench_", dir=args.dir) as folder:
        plain = measure(Path(folder), args.writes, args.repeats, with_observation=False)
        full = measure(Path(folder), args.writes, args.repeats, with_observation=True)
    verdict = "within" if plain <= TARGET_MS else "ABOVE"
    print(
        f"experience.write_ms = {plain:.3f} ms median per attempt on SQLite "
        f"({verdict} the {TARGET_MS:g} ms target)"
    )
    print(f"experience.write_with_observation_ms = {full:.3f} ms")
    from rs_exp.results_io import update_metrics

    update_metrics(
        args.metrics,
        [
            ("experience.write_ms", f"{plain:.3f}", "ms"),
            ("experience.write_with_observation_ms", f"{full:.3f}", "ms"),
        ],
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
