#!/usr/bin/python3
"""Store-fault kills of the brain: SIGKILL the real brain while its store refuses writes,
and check that no experience the world reported to it is lost.

As ``tools/brain_crash_test.py`` (whose graph and checks this uses): a ROS master, the
``dataset_world`` node journaling every outcome it reports, and the ``brain`` node on an
SQLite store, with a second place for its journal (``~store_journal_fallback``, a folder
on another disk). ``--cycles`` times, at seeded moments:

* ``--fault disk-full``: the store is on a small tmpfs (``mount -t tmpfs``; the test is
  skipped, saying why, only where that cannot be mounted). Once the brain stores, the
  test fills the disk; the brain is killed while it runs on, restarted on the full disk,
  killed again, and restarted after the space is freed;
* ``--fault deleted``: once the brain stores, the store file is deleted (the test keeps a
  hard link, as an operator's backup); the brain is killed while it runs on; the next
  brain must refuse the store that is gone (exit 2, one line naming what to do); the file
  is put back and the brain restarted.

A last life ends by itself after ``--last`` more attempts. Then every outcome the world
reported is checked as in the crash test: none false (every stored experience an outcome
the world reported, with its solution and success), none twice, none lost. Prints the
figures and sets the ``brain.<fault>_*`` rows of the metrics CSV; exit status 0 when the
checks hold. Needs ``source devel/setup.bash`` and root (to mount) for ``disk-full``.

Usage: ``tools/brain_store_fault_test.py --fault disk-full [--cycles 3] [--seed 0]``
"""

from __future__ import annotations

import argparse
import contextlib
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from brain_crash_test import (
    LIFE,
    ROBOT,
    ROOT,
    Graph,
    add_run_arguments,
    check,
    key,
    outcomes,
    stored,
)  # noqa: E402
from en_behavior.storage import parse_location  # noqa: E402
from en_behavior.storage.journal import ExperienceJournal  # noqa: E402

FAULTS = ("disk-full", "deleted")
STORE_DISK = "4m"
"""The tmpfs the store lives on for ``disk-full``: room for the test's attempts."""


@contextlib.contextmanager
def store_disk(folder: Path, fault: str) -> Iterator[str]:
    """``folder`` made the store's disk: a small tmpfs for ``disk-full``. Yields "" or,
    if it cannot be mounted, the reason."""
    folder.mkdir()
    if fault != "disk-full":
        yield ""
        return
    done = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", f"size={STORE_DISK}", "tmpfs", str(folder)],
        capture_output=True,
        text=True,
    )
    if done.returncode != 0:
        yield f"cannot mount a {STORE_DISK} tmpfs here: {done.stderr.strip() or done.returncode}"
        return
    try:
        yield ""
    finally:
        subprocess.run(["umount", "--lazy", str(folder)], check=False)


def fill(folder: Path) -> Path:
    """A file that takes what is left of the file system."""
    filler = folder / "filler"
    with filler.open("wb", buffering=0) as out, contextlib.suppress(OSError):
        while True:
            out.write(bytes(65536))
    with filler.open("ab", buffering=0) as out, contextlib.suppress(OSError):
        while True:
            out.write(bytes(512))
    return filler


def wait_for_stores(graph: Graph, more: int, timeout: float = 180.0) -> None:
    """Until the store holds ``more`` attempts more than now (the brain stores again)."""
    start = len(stored(graph))
    deadline = time.monotonic() + timeout
    while len(stored(graph)) < start + more:
        if time.monotonic() > deadline:
            raise SystemExit(f"brain_store_fault_test: the brain stored nothing ({graph.folder})")
        if graph.brain is not None and graph.brain.poll() is not None:
            raise SystemExit(f"brain_store_fault_test: the brain exited ({graph.folder})")
        time.sleep(0.5)


def journal_of(graph: Graph, second_only: bool = False) -> ExperienceJournal:
    """The brain's journal (both places, or only the second)."""
    journal = ExperienceJournal.for_store(
        parse_location(graph.store), ROBOT, graph.folder / "second"
    )
    if second_only:
        journal.files = journal.files[1:]
    return journal


def last_attempt(graph: Graph) -> int:
    """The highest attempt in the store or in the brain's journal."""
    attempts = [e.attempt for e in stored(graph)]
    attempts += [entry.experience.attempt for entry in journal_of(graph).read().entries]
    return max(attempts, default=0)


class Run:
    """The kills of one fault, and the end of every life (a kill or a refusal)."""

    def __init__(self, graph: Graph, fault: str, seed: int, lasting: tuple[float, float]) -> None:
        self.graph, self.fault = graph, fault
        self.rng = np.random.default_rng(seed)
        self.lasting = lasting
        self.ends: list[float] = []
        self.kills = 0
        self.refusals: list[bool] = []
        self.second_place: list[int] = []
        self.faults: list[tuple[float, float]] = []
        """Wall times from each fault's start until the store takes writes again."""
        """Experiences in the journal's second place at each first kill on a full disk."""

    def pause(self) -> None:
        time.sleep(float(self.rng.uniform(*self.lasting)))

    def kill(self) -> None:
        if self.graph.brain is not None and self.graph.brain.poll() is not None:
            raise SystemExit(f"brain_store_fault_test: the brain exited ({self.graph.folder})")
        self.ends.append(self.graph.kill_brain())
        self.kills += 1
        print(f"kill {self.kills} ({self.fault})", flush=True)

    def refused_start(self) -> None:
        """The next brain, on a store that is gone, must exit 2 with one line naming it."""
        self.graph.start_brain(attempts=10**6)
        assert self.graph.brain is not None
        code = self.graph.brain.wait(180)
        self.ends.append(time.time())
        log = (self.graph.folder / "brain.log").read_text(encoding="utf-8", errors="replace")
        said = log.split(LIFE)[-1]
        refused = code == 2 and f"{self.graph.store} is gone" in said and "init" in said
        self.refusals.append(refused)
        print(f"a brain on the deleted store: exit {code}, refused: {refused}", flush=True)

    def cycle(self, final: int | None) -> None:
        """One fault: begins once the brain stores, ends with a brain started on the store
        that takes writes again (``final``: with that many attempts in all)."""
        graph = self.graph
        wait_for_stores(graph, 2)
        time.sleep(float(self.rng.uniform(0.0, 2.0)))
        if self.fault == "disk-full":
            filler = fill(graph.store.parent)
            began = time.time()
            self.pause()
            self.kill()
            self.second_place.append(len(journal_of(graph, second_only=True).read().entries))
            graph.start_brain(attempts=10**6)  # on the full disk
            self.pause()
            self.kill()
            filler.unlink()
        else:
            began = time.time()
            backup = graph.folder / "backup.db"
            os.link(graph.store, backup)
            graph.store.unlink()
            self.pause()
            self.kill()
            self.refused_start()
            os.link(backup, graph.store)  # put back
            backup.unlink()
        self.faults.append((began, time.time()))
        attempts = 10**6 if final is None else last_attempt(graph) + final
        graph.start_brain(attempts=attempts)


def fault_figures(graph: Graph, faults: list[tuple[float, float]]) -> dict[str, int]:
    """Outcomes the world reported while the store refused writes, and how many of them
    are stored (the rest: heard by no brain, see ``check``)."""
    keys = {key(e.stamp) for e in stored(graph)}
    during = [
        o
        for o in outcomes(graph)
        if not o["abandoned"] and any(start <= o["wall"] < end for start, end in faults)
    ]
    return {
        "reported_during_faults": len(during),
        "stored_of_those": sum(1 for o in during if key(o["failed_at"]) in keys),
    }


def journal_figures(graph: Graph) -> dict[str, int]:
    """What the brains' logs say of the journal: experiences a brain found there, and
    experiences that reached no journal (kept in memory only)."""
    log = (graph.folder / "brain.log").read_text(encoding="utf-8", errors="replace")
    found = [int(n) for n in re.findall(r"holds (\d+) experiences the last brain kept", log)]
    unjournaled = len(re.findall(r"cannot journal attempt \d+", log))
    return {"from_journal": sum(found), "not_journaled": unjournaled}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fault", choices=FAULTS, required=True)
    parser.add_argument("--cycles", type=int, default=3, help="faults (default 3)")
    parser.add_argument(
        "--lasting",
        type=float,
        nargs=2,
        default=(10.0, 25.0),
        metavar="S",
        help="wall s from a fault (or a restart in it) to the kill (default 10 25)",
    )
    add_run_arguments(parser)
    args = parser.parse_args(argv)
    folder = Path(tempfile.mkdtemp(prefix="rs_brain_fault_"))
    started = time.monotonic()
    with store_disk(folder / "store", args.fault) as skipped:
        if skipped:
            print(f"brain store-fault test ({args.fault}): SKIPPED: {skipped}")
            shutil.rmtree(folder, ignore_errors=True)
            return 0
        graph = Graph(
            folder,
            args.seed,
            args.speed,
            store=folder / "store" / "experience.db",
            brain_parameters=(
                f"_store_journal_fallback:={folder / 'second'}",
                "_store_retry_first:=0.5",
                "_store_retry_max:=2.0",
            ),
        )
        run = Run(graph, args.fault, args.seed, tuple(args.lasting))
        try:
            graph.start_brain(attempts=10**6)
            for n in range(args.cycles):
                run.cycle(args.last if n + 1 == args.cycles else None)
            assert graph.brain is not None
            code = graph.brain.wait(300)
            if code != 0:
                raise SystemExit(f"brain_store_fault_test: the last brain exited with {code}")
            time.sleep(1.0)  # the world's last journal lines
        finally:
            graph.stop()
        result = check(graph, run.ends, args.in_flight)
        figures = {**fault_figures(graph, run.faults), **journal_figures(graph)}
    wall = time.monotonic() - started
    ok = all(run.refusals) and not (result["false"] or result["duplicates"] or result["lost"])
    ok = ok and figures["not_journaled"] == 0
    name = args.fault.replace("-", "_")
    print(f"brain.{name}_kills = {run.kills} SIGKILLs in {wall:.0f} s ({graph.lives} lives)")
    for figure, value in {**result, **figures}.items():
        print(f"  {figure}: {value if isinstance(value, int) else len(value)} {value or ''}")
    if run.refusals:
        print(f"  gone store refused: {sum(run.refusals)} of {len(run.refusals)} starts")
    if run.second_place:
        print(f"  in the second place at the first kill of each full disk: {run.second_place}")
    print(f"brain store-fault test ({args.fault}):", "PASSED" if ok else "FAILED", folder)
    if not args.keep:
        shutil.rmtree(folder, ignore_errors=True)
    sys.path.append(str(ROOT / "rs_exp" / "src"))
    from rs_exp.results_io import update_metrics

    update_metrics(
        args.metrics,
        [
            (f"brain.{name}_kills", run.kills, "kills"),
            (f"brain.{name}_caused", result["caused"], "attempts"),
            (f"brain.{name}_stored", result["stored"], "attempts"),
            (f"brain.{name}_false_experiences", len(result["false"]), "attempts"),
            (f"brain.{name}_duplicates", len(result["duplicates"]), "attempts"),
            (f"brain.{name}_lost", len(result["lost"]), "attempts"),
            (f"brain.{name}_reported_in_fault", figures["reported_during_faults"], "attempts"),
            (f"brain.{name}_stored_of_fault", figures["stored_of_those"], "attempts"),
        ],
    )
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
