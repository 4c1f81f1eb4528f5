#!/usr/bin/python3
"""Crash test of the brain: SIGKILL the real brain node at random moments while its world
outlives it, and compare what the brain stored with what the world caused.

A ROS master, the ``dataset_world`` node (no recordings: the situations are told as
ground-truth symbols) and the ``brain`` node on an SQLite store run as in the rostests.
The world journals every recovery outcome it reports (``~journal``: the failure's stamp,
the solution, success, the wall time). This tool kills the brain ``--kills`` times with
SIGKILL at seeded random moments (some while it starts, most while it recovers), restarts
it at once each time (it replays the store and numbers its attempts on), lets the last
life end by itself after ``--last`` more attempts, and then checks:

* no false experience: every stored experience is an outcome the world reported, with its
  solution and success (a restarted brain's command is never taken for one of the dead
  brain's instances), and none is stored twice;
* none lost: every outcome the world reported to a live brain that issued its command, at
  least ``--in-flight`` wall seconds before that brain was killed, is stored. An outcome
  reported later was still on its way when the brain died (``in_flight``), and one
  reported after it died was heard by nobody (``after_death``: the next brain drops a
  report on an id it did not issue): nothing was learned from either, so they are
  counted apart.

Before the first kill, a second brain of the same robot name is started on the store: it
must be refused (exit status 2, naming the holder).

Prints the figures and sets the ``brain.crash_*`` rows of the metrics CSV. Exit status 0
when both checks hold. Needs a sourced workspace (``source devel/setup.bash``).

Usage: ``tools/brain_crash_test.py [--kills 20] [--seed 0] [--metrics results/metrics.csv]``
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from rs_util.network import free_port

ROOT = Path(__file__).resolve().parents[1]
ROBOT = "crash_brain"
ID_RUN = 2**24
"""Ids one brain process issues at most (``en_behavior.remote.ID_RUN``)."""
LIFE = "=== a new life of the brain\n"
NAVIGATION = ROOT / "rs_exp" / "config" / "dataset_world_navigation.yaml"
"""The brain's ~navigation against the dataset world."""


class Graph:
    """The master, the world and the brain, in ``folder``."""

    def __init__(
        self,
        folder: Path,
        seed: int,
        speed: float,
        store: Path | None = None,
        brain_parameters: tuple[str, ...] = (),
    ) -> None:
        self.folder, self.seed = folder, seed
        self.store, self.journal = store or folder / "experience.db", folder / "journal.jsonl"
        self.brain_parameters = brain_parameters
        port = free_port()
        self.env = {
            **os.environ,
            "ROS_MASTER_URI": f"http://127.0.0.1:{port}",
            "ROS_HOME": str(folder / "ros"),
            "ROS_LOG_DIR": str(folder / "log"),
        }
        self.master = self._spawn(["rosmaster", "--core", "-p", str(port)], "master")
        self._wait_for_master()
        subprocess.run(["rosparam", "set", "/use_sim_time", "true"], env=self.env, check=True)
        # The brain drives the world's actions, as the launch files have it.
        subprocess.run(
            ["rosparam", "load", str(NAVIGATION), "/brain/navigation"], env=self.env, check=True
        )
        self.world = self._spawn(
            ["rosrun", "rs_exp", "dataset_world", "__name:=world", '_dataset:=""']
            + [f"_seed:={seed}", "_attempts:=100000", "_approach:=1.0", f"_speed:={speed}"]
            + [f"_journal:={self.journal}"],
            "world",
        )
        self.brain: subprocess.Popen | None = None
        self.lives = 0
        self.twin_refused = False

    def _spawn(self, command: list[str], name: str) -> subprocess.Popen:
        log = (self.folder / f"{name}.log").open("a")
        return subprocess.Popen(
            command, env=self.env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True
        )

    def _wait_for_master(self) -> None:
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline:
            if subprocess.run(["rosparam", "list"], env=self.env, capture_output=True).returncode:
                time.sleep(0.2)
            else:
                return
        raise SystemExit("brain_crash_test: the ROS master did not start")

    def start_brain(self, attempts: int) -> None:
        self.lives += 1
        with (self.folder / "brain.log").open("a") as log:
            log.write(LIFE)
        self.brain = self._spawn(
            ["rosrun", "en_behavior", "brain", f"_experience_store:={self.store}"]
            + [f"_robot_name:={ROBOT}", f"_seed:={self.seed + self.lives}"]
            + [f"_attempts:={attempts}", "_exit_when_done:=true", *self.brain_parameters],
            "brain",
        )

    def kill_brain(self) -> float:
        assert self.brain is not None
        os.killpg(self.brain.pid, signal.SIGKILL)  # rosrun and the node
        self.brain.wait(10)
        return time.time()

    def stop(self) -> None:
        for process in (self.brain, self.world, self.master):
            if process is not None and process.poll() is None:
                os.killpg(process.pid, signal.SIGINT)
                try:
                    process.wait(15)
                except subprocess.TimeoutExpired:
                    os.killpg(process.pid, signal.SIGKILL)
                    process.wait(5)


def stored(graph: Graph) -> list:
    from en_behavior.storage import SqlExperienceStore

    if not graph.store.exists():
        return []
    with SqlExperienceStore(graph.store, robot="crash_reader") as store:
        return store.experiences(robot=ROBOT)


def outcomes(graph: Graph) -> list[dict]:
    if not graph.journal.exists():
        return []
    lines = graph.journal.read_text(encoding="utf-8").splitlines()
    return [json.loads(line) for line in lines if line.strip()]


def first_ids(graph: Graph) -> list[int | None]:
    """Each life's first behaviour instance id, from the brain's log (None: killed before
    it said)."""
    text = (graph.folder / "brain.log").read_text(encoding="utf-8", errors="replace")
    lives = text.split(LIFE)[1:]
    found = [re.search(r"behaviour instance ids from (\d+)", life) for life in lives]
    return [int(match.group(1)) if match else None for match in found]


def key(stamp: float) -> float:
    return round(stamp, 6)


def check(graph: Graph, kills: list[float], in_flight: float) -> dict[str, object]:
    experiences, journal = stored(graph), outcomes(graph)
    caused = {key(o["failed_at"]): o for o in journal if not o["abandoned"]}
    seen: dict[float, int] = {}
    false = []
    for experience in experiences:
        k = key(experience.stamp)
        seen[k] = seen.get(k, 0) + 1
        cause = caused.get(k)
        if cause is None or (cause["solution"], cause["success"]) != (
            experience.solution,
            experience.success,
        ):
            false.append((experience.attempt, experience.solution, experience.success))
    lives = list(zip(first_ids(graph), kills + [float("inf")], strict=True))
    lost, flying, unheard = [], [], []
    for k, outcome in caused.items():
        if k in seen:
            continue
        issued = [(first, end) for first, end in lives if first is not None]
        issued = [(first, end) for first, end in issued if first <= outcome["enter_id"]]
        end = max(issued)[1] if issued else float("inf")  # the life that issued the id
        if outcome["wall"] < end - in_flight:
            lost.append(outcome["attempt"])
        else:
            (flying if outcome["wall"] < end else unheard).append(outcome["attempt"])
    return {
        "caused": len(caused),
        "stored": len(experiences),
        "abandoned": sum(1 for o in journal if o["abandoned"]),
        "false": false,
        "duplicates": sorted(k for k, n in seen.items() if n > 1),
        "lost": lost,
        "in_flight": flying,
        "after_death": unheard,
    }


def twin_is_refused(graph: Graph) -> bool:
    """Once the brain runs, a second brain of its robot name on its store must exit with
    status 2, saying who holds the name."""
    deadline = time.monotonic() + 120.0
    while time.monotonic() < deadline and first_ids(graph)[-1] is None:
        time.sleep(0.2)
    twin = graph._spawn(
        ["rosrun", "en_behavior", "brain", "__name:=brain_twin"]
        + [f"_experience_store:={graph.store}", f"_robot_name:={ROBOT}"],
        "twin",
    )
    try:
        code = twin.wait(120)
    except subprocess.TimeoutExpired:
        os.killpg(twin.pid, signal.SIGKILL)
        twin.wait(10)
        return False
    said = (graph.folder / "twin.log").read_text(encoding="utf-8", errors="replace")
    refused = code == 2 and f"robot '{ROBOT}' already writes" in said
    print(f"a second brain named {ROBOT}: exit {code}, refused: {refused}", flush=True)
    return refused


def crash(graph: Graph, kills: int, seed: int, last: int, low: float, high: float) -> list[float]:
    """Kill and restart ``kills`` times; then one life that ends by itself after ``last``
    more attempts. Returns the wall times of the kills."""
    rng = np.random.default_rng(seed)
    moments = []
    graph.start_brain(attempts=10**6)
    graph.twin_refused = twin_is_refused(graph)
    for n in range(kills):
        time.sleep(float(rng.uniform(low, high)))
        if graph.brain is not None and graph.brain.poll() is not None:
            raise SystemExit(f"brain_crash_test: the brain exited by itself ({graph.folder})")
        moments.append(graph.kill_brain())
        print(f"kill {n + 1}/{kills}: {len(stored(graph))} stored", flush=True)
        if n + 1 < kills:
            graph.start_brain(attempts=10**6)
    graph.start_brain(attempts=max((e.attempt for e in stored(graph)), default=0) + last)
    assert graph.brain is not None
    code = graph.brain.wait(300)
    if code != 0:
        raise SystemExit(f"brain_crash_test: the last brain exited with {code} ({graph.folder})")
    time.sleep(1.0)  # the world's last journal lines
    return moments


def add_run_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of a run of kills: seed, the last life, speed, in flight, output."""
    parser.add_argument("--seed", type=int, default=0, help="seed of the kill moments")
    parser.add_argument("--last", type=int, default=5, help="attempts of the last life")
    parser.add_argument("--speed", type=float, default=10.0, help="simulated s per wall s")
    parser.add_argument("--in-flight", type=float, default=0.5, help="wall s (default 0.5)")
    parser.add_argument("--metrics", type=Path, default=ROOT / "results" / "metrics.csv")
    parser.add_argument("--keep", action="store_true", help="keep the folder of the run")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--kills", type=int, default=20, help="SIGKILLs (default 20)")
    parser.add_argument("--between", type=float, nargs=2, default=(3.0, 12.0), metavar="S")
    add_run_arguments(parser)
    args = parser.parse_args(argv)
    folder = Path(tempfile.mkdtemp(prefix="rs_brain_crash_"))
    started = time.monotonic()
    graph = Graph(folder, args.seed, args.speed)
    try:
        moments = crash(graph, args.kills, args.seed, args.last, *args.between)
    finally:
        graph.stop()
    wall = time.monotonic() - started
    result = check(graph, moments, args.in_flight)
    ok = graph.twin_refused and not (result["false"] or result["duplicates"] or result["lost"])
    print(f"brain.crash_kills = {args.kills} SIGKILLs in {wall:.0f} s ({graph.lives} lives)")
    for name, value in result.items():
        print(f"  {name}: {value if isinstance(value, int) else len(value)} {value or ''}")
    print("brain crash test:", "PASSED" if ok else "FAILED", folder if args.keep else "")
    if not args.keep:
        shutil.rmtree(folder, ignore_errors=True)
    sys.path.append(str(ROOT / "rs_exp" / "src"))
    from rs_exp.results_io import update_metrics

    update_metrics(
        args.metrics,
        [
            ("brain.crash_kills", args.kills, "kills"),
            ("brain.twin_refused", int(graph.twin_refused), "bool"),
            ("brain.crash_caused", result["caused"], "attempts"),
            ("brain.crash_stored", result["stored"], "attempts"),
            ("brain.crash_false_experiences", len(result["false"]), "attempts"),
            ("brain.crash_lost", len(result["lost"]), "attempts"),
            ("brain.crash_in_flight", len(result["in_flight"]), "attempts"),
            ("brain.crash_after_death", len(result["after_death"]), "attempts"),
        ],
    )
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
