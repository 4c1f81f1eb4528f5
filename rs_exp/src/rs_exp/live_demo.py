"""`python -m rs_exp.live_demo`: run the live demo, measure it, write metrics.csv.

Runs `roslaunch rs_exp arena.launch` (its own master on a free port) `--runs` times with
the same seed, reads each run's record (`rita_sim ~record`: what the world built and the
brain's experiences), and writes

    demo.best_rate_first20, demo.best_rate_last20   share of attempts whose chosen
                                                    solution is the situation's best
    demo.attempts, demo.wall_s                      of the first run
    demo.repeatable                                 1 when every run has the same
                                                    situations, decisions and outcomes

to `--metrics` (only these rows), plus the PNGs of the first `--frames` failures.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import re
import signal
import subprocess
import sys
import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rs_behavior_recovery.methods import robot_method
from rs_exp.results_io import update_metrics
from rs_util.cli import ArgumentParser, entry_point, non_negative_int, positive_int
from rs_util.network import free_port

RECOVERERS = ("ground_truth", "symbolic", "non_symbolic")
"""The recoverers arena.launch's ``recoverer`` takes, each with an optional ``/preset``."""


def recoverer_method(text: str) -> str:
    """``--recoverer``: a recoverer of :data:`RECOVERERS`, with an optional preset and
    overrides as the robot runs them (``non_symbolic/objects``)."""
    family = text.partition("/")[0]
    if family not in RECOVERERS:
        raise argparse.ArgumentTypeError(
            f"{text!r}: arena.launch takes {', '.join(RECOVERERS)}, each with an optional /preset"
        )
    try:
        robot_method(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None
    return text


def metric_prefix(recoverer: str) -> str:
    """``demo.`` for the ground-truth demo; ``demo.<recoverer>.`` for another one, its
    preset and overrides in the name (``demo.non_symbolic.objects.``)."""
    if recoverer == "ground_truth":
        return "demo."
    return "demo." + re.sub(r"[^A-Za-z0-9_.]+", "_", recoverer.replace("/", ".")) + "."


@dataclass(frozen=True)
class Run:
    attempts: list[dict[str, Any]]
    """Per attempt, in order: the world's record joined with the brain's experience."""
    wall_s: float

    def sequence(self) -> list[tuple[Any, ...]]:
        """What must repeat: situation, entrance, label, the decision and its outcome."""
        return [
            (a["situation"], a["entrance"], a["label"], a["solution"], a["success"])
            for a in self.attempts
        ]

    def best_rate(self, first: int, last: int | None) -> float:
        chosen = [a["solution"] == a["best"] for a in self.attempts[first:last]]
        return sum(chosen) / len(chosen) if chosen else float("nan")


def read_record(path: Path) -> list[dict[str, Any]]:
    """Join the record's `attempt` and `experience` lines by attempt number."""
    worlds: dict[int, dict[str, Any]] = {}
    experiences: dict[int, dict[str, Any]] = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        item = json.loads(line)
        (worlds if item.pop("kind") == "attempt" else experiences)[item["attempt"]] = item
    joined = []
    for attempt in sorted(experiences):
        if attempt in worlds:
            joined.append(
                {
                    **worlds[attempt],
                    "solution": experiences[attempt]["solution"],
                    "success": experiences[attempt]["success"],
                    "reward": experiences[attempt]["reward"],
                    "duration": experiences[attempt]["duration"],
                }
            )
    return joined


def run_demo(
    seed: int,
    attempts: int,
    record: Path,
    frames_dir: Path | None = None,
    frames: int = 0,
    timeout: float = 1800.0,
    scenario: str = "scenario1",
    recoverer: str = "ground_truth",
    env: Mapping[str, str] | None = None,
) -> Run:
    """One `arena.launch`: it ends by itself after the brain's last attempt.

    The brain exits after its `attempts` attempts (arena.launch's `exit_when_done`) and the
    launch with it; `timeout` guards against a launch that does not end. `wall_s` is from the
    launch to the record's last experience (looked for every 0.5 s, or at once when the launch
    ends), without the shutdown. `env`
    is the environment of the launch (default: this process's; another one may have sourced
    another workspace).
    """
    # roslaunch runs its nodes in ROS_HOME: the node must get absolute paths.
    record = record.resolve()
    frames_dir = frames_dir.resolve() if frames_dir is not None else None
    port = free_port()
    environment = dict(
        os.environ if env is None else env, ROS_MASTER_URI=f"http://localhost:{port}"
    )
    record.parent.mkdir(parents=True, exist_ok=True)
    if record.exists():
        record.unlink()
    command = [
        "roslaunch",
        "-p",
        str(port),
        "rs_exp",
        "arena.launch",
        f"seed:={seed}",
        f"attempts:={attempts}",
        f"scenario:={scenario}",
        f"recoverer:={recoverer}",
        f"record:={record}",
        "output:=log",
    ]
    if frames_dir is not None and frames:
        command += [f"frames_dir:={frames_dir}", f"frames_at_failures:={frames}"]
    began = time.monotonic()
    process = subprocess.Popen(
        command,
        env=environment,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    wall = None
    try:
        while process.poll() is None:
            if wall is None and _experiences(record) >= attempts:
                wall = time.monotonic() - began
            if time.monotonic() - began > timeout:
                raise TimeoutError(f"arena.launch did not end in {timeout:.0f} s")
            with contextlib.suppress(subprocess.TimeoutExpired):
                process.wait(timeout=0.5)  # returns as soon as the launch ends
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGINT)  # the launch's own process group only
            try:
                process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()
    done = _experiences(record)
    if process.returncode or done < attempts:
        raise RuntimeError(
            f"roslaunch ended with code {process.returncode} after {done} of {attempts} attempts"
        )
    if wall is None:  # the last experience and the end came within one poll
        wall = time.monotonic() - began
    return Run(read_record(record)[:attempts], wall)


def _experiences(record: Path) -> int:
    if not record.exists():
        return 0
    return record.read_text(encoding="utf-8").count('"kind": "experience"')


@entry_point("measure_live_demo")
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="measure_live_demo", description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=non_negative_int, default=1)
    parser.add_argument("--attempts", type=positive_int, default=100)
    parser.add_argument("--runs", type=positive_int, default=2, help="same-seed runs to compare")
    parser.add_argument("--metrics", type=Path, default=Path("results/metrics.csv"))
    parser.add_argument(
        "--out",
        type=Path,
        default=Path("results/live_demo"),
        help="records (run_N.jsonl) and frames/",
    )
    parser.add_argument("--frames", type=positive_int, default=4, help="failures to save as PNGs")
    parser.add_argument(
        "--recoverer",
        type=recoverer_method,
        default="ground_truth",
        help="arena.launch's recoverer: ground_truth (default), symbolic or non_symbolic, "
        "with an optional /preset (non_symbolic/objects); another one's rows are "
        "demo.<recoverer>.<preset>.*",
    )
    args = parser.parse_args(argv)
    prefix = metric_prefix(args.recoverer)
    runs = []
    for n in range(args.runs):
        frames_dir = args.out / "frames" if n == 0 else None
        run = run_demo(
            args.seed,
            args.attempts,
            args.out / f"run_{n + 1}.jsonl",
            frames_dir,
            args.frames if n == 0 else 0,
            recoverer=args.recoverer,
        )
        print(f"run {n + 1}: {len(run.attempts)} attempts in {run.wall_s:.1f} s")
        runs.append(run)
    first = runs[0]
    window = min(20, len(first.attempts))
    repeatable = all(run.sequence() == first.sequence() for run in runs[1:])
    metrics = [
        (f"{prefix}best_rate_first20", round(first.best_rate(0, window), 4), "fraction"),
        (
            f"{prefix}best_rate_last20",
            round(first.best_rate(len(first.attempts) - window, None), 4),
            "fraction",
        ),
        (f"{prefix}attempts", len(first.attempts), "attempts"),
        (f"{prefix}wall_s", round(first.wall_s, 1), "s"),
        (f"{prefix}repeatable", int(repeatable), "bool"),
    ]
    update_metrics(args.metrics, metrics)
    for name, value, unit in metrics:
        print(f"{name},{value},{unit}")
    for run in runs[1:]:
        pairs = zip(first.attempts, run.attempts, strict=False)
        gaps = [abs(a["duration"] - b["duration"]) for a, b in pairs]
        print(f"largest duration difference to run 1: {max(gaps, default=0.0):.3f} s")
    return 0 if repeatable else 1


if __name__ == "__main__":
    sys.exit(main())
