"""Faults under a running brain's store: deleted or replaced, a leftover WAL, a full disk,
a second brain of the same robot name. Real SQLite files throughout."""

import contextlib
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
from store_fixtures import make_experience

from en_behavior.storage import SqlExperienceStore, StoreError
from en_behavior.storage.errors import RobotBusyError, StoreReplacedError
from en_behavior.storage.retrying import RetryingStore


class Reports:
    def __init__(self):
        self.lines = []

    def __call__(self, text, speak):
        self.lines.append((text, speak))

    @property
    def said(self):
        return [text for text, speak in self.lines if speak]


def wait_until(condition, timeout=10.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and not condition():
        time.sleep(0.02)
    return condition()


# -- deleted, replaced, leftover WAL ------------------------------------------------------
def test_a_store_deleted_under_the_writer_is_reported_at_the_next_write_and_not_recreated(
    tmp_path,
):
    path = tmp_path / "exp.db"
    with SqlExperienceStore(path, robot="r") as store:
        store.add(make_experience(1))
        path.unlink()
        with pytest.raises(StoreReplacedError, match=r"exp\.db was deleted .*not recreated"):
            store.add(make_experience(2))
        assert not path.exists()


def test_a_store_replaced_under_the_writer_is_reported_and_the_new_file_left_alone(tmp_path):
    path, other = tmp_path / "exp.db", tmp_path / "other.db"
    with SqlExperienceStore(other, robot="o") as store:
        store.add(make_experience(7))
    content = other.read_bytes()
    with SqlExperienceStore(path, robot="r") as store:
        store.add(make_experience(1))
        os.replace(other, path)
        with pytest.raises(StoreReplacedError, match="replaced by another file"):
            store.add(make_experience(2))
        assert path.read_bytes() == content


def test_a_wal_without_its_database_is_refused_at_open_and_left_as_it_is(tmp_path):
    wal = tmp_path / "exp.db-wal"
    wal.write_bytes(b"\x37\x7f\x06\x82" + bytes(60))
    with pytest.raises(StoreError, match="missing but its write-ahead log .*exp.db-wal"):
        SqlExperienceStore(tmp_path / "exp.db", robot="r")
    assert not (tmp_path / "exp.db").exists() and wal.stat().st_size == 64


# -- retried writes -----------------------------------------------------------------------
def test_refused_writes_are_kept_reported_once_and_stored_in_order_when_the_store_returns(
    tmp_path,
):
    path, link = tmp_path / "exp.db", tmp_path / "saved.db"
    reports = Reports()
    with SqlExperienceStore(path, robot="r") as inner:
        store = RetryingStore(inner, reports, first_delay=0.05, max_delay=0.2)
        store.add(make_experience(1))
        os.link(path, link)
        path.unlink()  # the store is gone: writes are refused
        for attempt in (2, 3, 4):
            store.add(make_experience(attempt))  # never raises
        assert store.waiting == 3 and [e.attempt for e in store.experiences()] == [1, 2, 3, 4]
        assert wait_until(lambda: len(reports.lines) >= 3)
        assert len(reports.said) == 1 and "cannot store attempt 2" in reports.said[0]
        os.link(link, path)  # the same file is back
        assert wait_until(lambda: store.waiting == 0)
        assert [e.attempt for e in inner.experiences()] == [1, 2, 3, 4]
        assert "accepts writes again; stored the 3 experiences" in reports.said[-1]
        store.add(make_experience(5))
        assert store.waiting == 0 and len(inner) == 5
        store.close()


@contextlib.contextmanager
def small_tmpfs(size="1m"):
    """A tmpfs of ``size`` (pytest.skip with the reason where it cannot be mounted)."""
    folder = Path(tempfile.mkdtemp(prefix="rs_full_"))
    if shutil.which("mount") is None:
        pytest.skip("no mount command to make a small tmpfs")
    done = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(folder)],
        capture_output=True,
        text=True,
    )
    if done.returncode != 0:
        folder.rmdir()
        pytest.skip(f"cannot mount a small tmpfs here: {done.stderr.strip() or done.returncode}")
    try:
        yield folder
    finally:
        subprocess.run(["umount", str(folder)], check=False)
        folder.rmdir()


def fill(folder):
    """A file that takes what is left of the file system."""
    filler = folder / "filler"
    with filler.open("wb", buffering=0) as out, contextlib.suppress(OSError):
        while True:
            out.write(bytes(4096))
    return filler


def test_a_full_disk_keeps_the_experiences_until_space_is_freed_and_the_writer_lives_on():
    reports = Reports()
    with small_tmpfs() as folder, SqlExperienceStore(folder / "exp.db", robot="r") as inner:
        store = RetryingStore(inner, reports, first_delay=0.05, max_delay=0.2)
        store.add(make_experience(1))
        filler = fill(folder)
        big = [make_experience(n) for n in range(2, 12)]
        for experience in big:
            store.add(type(experience)(**{**experience.__dict__, "observation": "x" * 20000}))
        assert store.waiting > 0
        assert any("full" in text for text in reports.said), reports.lines
        filler.unlink()
        assert wait_until(lambda: store.waiting == 0)
        assert [e.attempt for e in inner.experiences()] == list(range(1, 12))
        store.close()


# -- two brains, one robot ----------------------------------------------------------------
def test_a_second_claim_of_a_robot_name_on_a_store_is_refused_naming_the_holder(tmp_path):
    path = tmp_path / "exp.db"
    with (
        SqlExperienceStore(path, robot="amigo") as first,
        SqlExperienceStore(path, robot="amigo") as second,
        SqlExperienceStore(path, robot="sergey") as other,
    ):
        first.claim_robot()
        with pytest.raises(RobotBusyError, match=f"'amigo' already writes .*pid {os.getpid()}"):
            second.claim_robot()
        other.claim_robot()  # another robot's name is free
        first.close()
        second.claim_robot()  # released with its holder


CLAIMER = """
import sys, time
from en_behavior.storage import SqlExperienceStore
store = SqlExperienceStore(sys.argv[1], robot="amigo")
store.claim_robot()
print("claimed", flush=True)
time.sleep(60)
"""


def test_a_killed_brain_leaves_no_stale_claim(tmp_path):
    path = tmp_path / "exp.db"
    SqlExperienceStore(path, robot="amigo").close()
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    holder = subprocess.Popen(
        [sys.executable, "-c", CLAIMER, str(path)], stdout=subprocess.PIPE, text=True, env=env
    )
    try:
        assert holder.stdout.readline().strip() == "claimed"
        with SqlExperienceStore(path, robot="amigo") as second:
            with pytest.raises(RobotBusyError, match=f"pid {holder.pid} "):
                second.claim_robot()
            holder.send_signal(signal.SIGKILL)
            holder.wait(10)
            second.claim_robot()
    finally:
        holder.kill()
        holder.wait(10)


def test_the_brain_goes_on_through_a_full_disk_and_stores_every_attempt_once_space_is_back():
    import numpy as np
    from behaviour_doubles import ScriptedRecoverer
    from test_done import BlockedEntrances

    from en_behavior.brain import Brain
    from en_behavior.clock import FakeClock
    from en_behavior.config import TaskConfig
    from en_behavior.failure_handling import FailureHandler
    from en_behavior.memory import Memory
    from en_behavior.task import attempt_budget, build_task

    reports = Reports()
    with small_tmpfs() as folder, SqlExperienceStore(folder / "exp.db", robot="r") as inner:
        store = RetryingStore(inner, reports, first_delay=0.05, max_delay=0.2)
        filler = fill(folder)
        clock = FakeClock()
        handler = FailureHandler(ScriptedRecoverer(["push"] * 40), store=store)
        root = build_task(
            TaskConfig(),
            BlockedEntrances(clock),
            handler,
            np.random.default_rng(0),
            until=attempt_budget(handler, 30),
        )
        brain = Brain(root, Memory(clock), rate=10.0)
        brain.run(sleep=clock.advance, should_stop=lambda: clock.now() > 1000.0)
        assert handler.attempts == 30 and store.waiting > 0, "the brain ran on, the disk full"
        assert any("full" in text for text in reports.said)
        filler.unlink()
        assert wait_until(lambda: store.waiting == 0)
        assert [e.attempt for e in inner.experiences()] == list(range(1, 31))
        store.close()
