#!/usr/bin/python3
"""Crash test of the experience store: SIGKILL a writer at random moments, lose nothing.

A writer process writes attempts 1..N through ``SqlExperienceStore`` (each attempt one
transaction: the experience, its observation, two feature sets and their vectors) and,
after each ``add`` returned, appends the attempt's number to a log. This tool kills the
writer with SIGKILL ``--kills`` times at seeded random moments (most while it writes,
some while it starts and opens or migrates the store), restarts it each time to go on
after the last attempt the store holds, lets the last one finish, and then checks:

* no committed attempt is lost: every number in the log is in the store;
* the database is intact: ``PRAGMA integrity_check`` says ``ok``;
* every attempt is there whole or not at all: each attempt exactly once, every column
  as written, its observation with all feature sets and vectors, and nothing orphaned.

Prints the result and sets ``experience.crash_kills`` and ``experience.lost_attempts``
in the metrics CSV (``name,value,unit``; other rows are kept). Exit status 0 when every
check holds.

Usage: ``tools/crash_test.py [--kills 20] [--attempts 1000] [--seed 0]
[--metrics results/metrics.csv] [--db FILE]``
"""

from __future__ import annotations

import argparse
import os
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
for _package in ("en_behavior", "rs_behavior_recovery", "rs_util", "rs_exp"):
    if str(ROOT / _package / "src") not in sys.path:
        sys.path.append(str(ROOT / _package / "src"))

import numpy as np  # noqa: E402

ROBOT = "crash_writer"
SOLUTIONS = ("continue", "push", "ask", "alternative_route")
STARTUP_KILL_EVERY = 5
"""Every 5th kill strikes at a random time after the start (importing, opening, migrating)."""


# -- what the writer writes: a pure function of the attempt number ------------------------
def expected_experience(attempt: int):
    from en_behavior.experience import Experience

    rng = np.random.default_rng([7, attempt])
    solution = SOLUTIONS[int(rng.integers(len(SOLUTIONS)))]
    success = bool(rng.random() < 0.7)
    d_o, d_a = float(rng.uniform(5, 15)), float(rng.uniform(0, 5))
    return Experience(
        attempt=attempt,
        behaviour="enter_room",
        parameters={"entrance": int(attempt % 3), "speed": 0.5},
        observation=f"nearby-red-middle-ball distant-blue-left-box #{attempt}",
        state=f"state-{attempt % 13}",
        solution=solution,
        technique="continue",
        success=success,
        duration=d_o + d_a,
        d_o=d_o,
        d_a=d_a,
        reward=1.0 / (d_o + d_a) if success else 0.0,
        stamp=attempt * 1.5,
    )


def expected_observation(attempt: int):
    from en_behavior.storage import FeatureSet, Observation

    rng = np.random.default_rng([11, attempt])
    surfaces = int(attempt % 4) + 1
    return Observation(
        stamp=attempt * 1.5,
        label=f"scene-{attempt}",
        feature_sets=(
            FeatureSet(
                "surface",
                rng.random((surfaces, 28)),
                tuple(f"segment-{i}" for i in range(surfaces)),
            ),
            FeatureSet("histogram", rng.random((1, 450))),
        ),
    )


def write(db: Path, log: Path, attempts: int) -> int:
    """The writer: go on after the store's last attempt; log each number once committed."""
    from en_behavior.storage import SqlExperienceStore

    store = SqlExperienceStore(db, robot=ROBOT)
    fd = os.open(log, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    for attempt in range(store.last_attempt() + 1, attempts + 1):
        store.add(expected_experience(attempt), observation=expected_observation(attempt))
        os.write(fd, b"%d\n" % attempt)  # only after add() returned: committed
    os.close(fd)
    store.close()
    return 0


# -- the killer --------------------------------------------------------------------------
def logged(log: Path) -> list[int]:
    if not log.exists():
        return []
    return [int(line) for line in log.read_text().split()]


def start_writer(db: Path, log: Path, attempts: int) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, __file__, "--write", str(db), str(log), "--attempts", str(attempts)]
    )


def last_logged(log: Path) -> int:
    """The last number in the log, read from its tail (the log grows while we poll)."""
    try:
        with log.open("rb") as stream:
            stream.seek(max(0, log.stat().st_size - 32))
            tail = stream.read().split()
    except FileNotFoundError:
        return 0
    return int(tail[-1]) if tail else 0


def stored_max(db: Path) -> int:
    """The last attempt in the store (one more than logged: killed after a commit)."""
    if not db.exists():
        return 0
    connection = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    try:
        return int(connection.execute("SELECT max(attempt) FROM experiences").fetchone()[0] or 0)
    except sqlite3.OperationalError:  # killed before the schema was created
        return 0
    finally:
        connection.close()


def crash(db: Path, log: Path, attempts: int, kills: int, seed: int) -> int:
    """Kill the writer ``kills`` times; returns how many SIGKILLs met a running writer."""
    rng = np.random.default_rng(seed)
    targets = np.sort(rng.choice(np.arange(1, int(attempts * 0.95)), size=kills, replace=False))
    delivered = 0
    for kill, target in enumerate(targets):
        before = last_logged(log)
        writer = start_writer(db, log, attempts)
        if kill % STARTUP_KILL_EVERY == 0:  # while importing, opening or migrating
            deadline = time.monotonic() + rng.uniform(0.0, 1.0)
            while (
                writer.poll() is None and time.monotonic() < deadline and last_logged(log) == before
            ):
                time.sleep(0.0005)
        else:
            # once it writes (past the target, or past where it began if that is further)
            while writer.poll() is None and last_logged(log) < max(target, before + 1):
                time.sleep(0.0005)
            time.sleep(rng.uniform(0.0, 0.003))  # somewhere inside the next transactions
        running = writer.poll() is None
        if running:
            writer.send_signal(signal.SIGKILL)
            delivered += 1
        writer.wait()
        after = last_logged(log)
        phase = (
            "missed: the writer had finished"
            if not running
            else "while writing"
            if after > before
            else "while starting"
        )
        print(
            f"kill {kill + 1}/{kills} {phase}: logged {after}, stored {stored_max(db)}", flush=True
        )
    writer = start_writer(db, log, attempts)
    if writer.wait() != 0:
        raise SystemExit(f"the last writer failed with status {writer.returncode}")
    return delivered


# -- the checks --------------------------------------------------------------------------
def check(db: Path, log: Path, attempts: int) -> dict[str, object]:
    from en_behavior.storage import SqlExperienceStore

    committed = set(logged(log))
    connection = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    integrity = [row[0] for row in connection.execute("PRAGMA integrity_check")]
    counts = {
        table: connection.execute(f"SELECT count(*) FROM {table}").fetchone()[0]
        for table in ("experiences", "observations", "feature_sets", "feature_vectors")
    }
    connection.close()
    with SqlExperienceStore(db, robot=ROBOT) as store:
        records = store.records(robot=ROBOT)
        observations = store.observations(robot=ROBOT)
    experiences = [record.experience for record in records]
    stored = [experience.attempt for experience in experiences]
    torn = [e.attempt for e in experiences if e != expected_experience(e.attempt)]
    attempt_of = {record.id: record.experience.attempt for record in records}
    taken_for: dict[int | None, list] = {}
    for item in observations:
        taken_for.setdefault(attempt_of.get(item.experience_id), []).append(item.observation)
    torn += [n for n in stored if taken_for.get(n) != [expected_observation(n)]]
    vectors = sum(n % 4 + 1 + 1 for n in stored)  # surfaces + one histogram
    orphans = (
        counts["observations"]
        - len(stored)
        + counts["feature_sets"]
        - 2 * len(stored)
        + counts["feature_vectors"]
        - vectors
        + len(taken_for.get(None, []))
    )
    return {
        "lost": sorted(committed - set(stored)),
        "missing": sorted(set(range(1, attempts + 1)) - set(stored)),
        "duplicated": len(stored) - len(set(stored)),
        "out_of_order": stored != sorted(stored),
        "torn": sorted(set(torn)),
        "orphans": orphans,
        "integrity": integrity,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--kills", type=int, default=20, help="SIGKILLs (default 20)")
    parser.add_argument("--attempts", type=int, default=1000, help="attempts (default 1000)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the kill moments")
    parser.add_argument(
        "--metrics",
        type=Path,
        default=ROOT / "results" / "metrics.csv",
        help="metrics CSV to update (default results/metrics.csv)",
    )
    parser.add_argument(
        "--db",
        type=Path,
        default=None,
        help="database file to use (default: a fresh temporary one)",
    )
    parser.add_argument(
        "--write", nargs=2, metavar=("DB", "LOG"), type=Path, help=argparse.SUPPRESS
    )  # the writer process
    args = parser.parse_args(argv)
    if args.write:
        return write(args.write[0], args.write[1], args.attempts)

    with tempfile.TemporaryDirectory(prefix="rs_crash_") as scratch:
        db = args.db or Path(scratch) / "experience.db"
        log = Path(scratch) / "committed.log"
        start = time.perf_counter()
        kills = crash(db, log, args.attempts, args.kills, args.seed)
        result = check(db, log, args.attempts)
        wall = time.perf_counter() - start
    ok = (
        not result["lost"]
        and not result["missing"]
        and not result["duplicated"]
        and not result["out_of_order"]
        and not result["torn"]
        and not result["orphans"]
        and result["integrity"] == ["ok"]
    )
    print(
        f"experience.crash_kills = {kills} SIGKILLs during {args.attempts} attempts ({wall:.1f} s)"
    )
    print(f"experience.lost_attempts = {len(result['lost'])}")
    for name, value in result.items():
        print(f"  {name}: {value if value else 'none' if name != 'integrity' else value}")
    print("crash test:", "PASSED" if ok else "FAILED")
    from rs_exp.results_io import update_metrics

    update_metrics(
        args.metrics,
        [
            ("experience.crash_kills", kills, "kills"),
            ("experience.lost_attempts", len(result["lost"]), "attempts"),
        ],
    )
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
