"""The journal of refused experiences: framing, torn tails, damage, replay into the store
once and only once, and the second place when the store's disk is full. Real files and a
real SQLite store throughout; the full disk is a small tmpfs."""

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from store_fixtures import make_experience
from test_store_faults import Reports, fill, small_tmpfs, wait_until

from en_behavior.storage import SqlExperienceStore, parse_location
from en_behavior.storage.cli import main as experience_cli
from en_behavior.storage.errors import StoreGoneError
from en_behavior.storage.journal import HEADER, ExperienceJournal, read_frames
from en_behavior.storage.retrying import RetryingStore
from en_behavior.storage.robot_claim import refuse_gone_store


def journal_in(*folders):
    return ExperienceJournal(list(folders), "exp.db.experiences-r.spool")


def written(journal, count, robot="r"):
    experiences = [make_experience(n) for n in range(1, count + 1)]
    for experience in experiences:
        journal.append(robot, experience)
    return experiences


def test_appended_experiences_read_back_equal_and_in_order(tmp_path):
    journal = journal_in(tmp_path)
    experiences = written(journal, 5)
    contents = ExperienceJournal([tmp_path], journal.files[0].name).read()
    assert [entry.experience for entry in contents.entries] == experiences
    assert [entry.robot for entry in contents.entries] == ["r"] * 5
    assert contents.problems == []


def test_a_torn_last_frame_is_dropped_at_every_cut_and_never_read_as_an_experience(tmp_path):
    journal = journal_in(tmp_path)
    experiences = written(journal, 3)
    data = journal.files[0].read_bytes()
    whole, _, last_start = read_frames(data[: data.rfind(b"RSJ1")])
    assert len(whole) == 2
    for cut in range(last_start + 1, len(data)):
        entries, problems, end = read_frames(data[:cut])
        assert [entry.experience for entry in entries] == experiences[:2], cut
        assert end == last_start and len(problems) == 1 and "torn last frame" in problems[0]


def test_the_next_append_cuts_a_torn_tail_off_so_that_the_journal_reads_whole(tmp_path):
    journal = journal_in(tmp_path)
    experiences = written(journal, 3)
    file = journal.files[0]
    file.write_bytes(file.read_bytes()[:-7])  # a kill in the middle of the third append
    again = journal_in(tmp_path)  # the next brain
    again.append("r", make_experience(4))
    contents = again.read()
    assert [e.experience for e in contents.entries] == [*experiences[:2], make_experience(4)]
    assert contents.problems == []


@pytest.mark.parametrize("where", ["magic", "length", "checksum", "payload"])
def test_a_damaged_frame_between_whole_ones_is_skipped_and_reported(tmp_path, where):
    journal = journal_in(tmp_path)
    experiences = written(journal, 4)
    data = bytearray(journal.files[0].read_bytes())
    frames = [index for index in range(len(data)) if data.startswith(b"RSJ1", index)]
    offset = (
        frames[1] + {"magic": 1, "length": 5, "checksum": 9, "payload": HEADER.size + 20}[where]
    )
    data[offset] ^= 0x41
    entries, problems, _ = read_frames(bytes(data))
    assert [entry.experience for entry in entries] == [experiences[0], *experiences[2:]]
    assert len(problems) == 1 and "damaged bytes" in problems[0]


def test_random_garbage_reads_as_no_experience(tmp_path):
    import numpy as np

    rng = np.random.default_rng(0)
    frame = journal_in(tmp_path)
    written(frame, 1)
    good = frame.files[0].read_bytes()
    for n in range(200):
        noise = rng.integers(0, 256, size=int(rng.integers(1, 400)), dtype=np.uint8).tobytes()
        if n % 2:
            noise = good[: int(rng.integers(1, len(good)))] + noise  # a frame's start, then junk
        entries, problems, end = read_frames(noise)
        assert entries == [] and end == 0 and problems


def make_store(path, robot="r"):
    store = SqlExperienceStore(path, robot=robot)
    store.claim_robot()
    return store


def test_replaying_the_journal_stores_each_experience_once_and_removes_the_journal(tmp_path):
    path = tmp_path / "exp.db"
    store = make_store(path)
    journal = ExperienceJournal.for_store(store.location, "r")
    experiences = written(journal, 6)
    for experience in experiences[:4]:  # the last brain died after these were committed
        store.add(experience)
    writes = RetryingStore(store, Reports(), journal=journal)
    assert writes.recover() == 6
    assert store.experiences() == experiences
    assert not journal.exists()
    assert writes.recover() == 0 and store.experiences() == experiences  # twice: nothing new
    writes.close()


def test_a_restart_that_finds_the_store_refusing_keeps_the_journal_and_teaches_its_experiences(
    tmp_path,
):
    path = tmp_path / "exp.db"
    store = make_store(path)
    store.add(make_experience(1))
    journal = ExperienceJournal.for_store(store.location, "r")
    journal.append("r", make_experience(2))
    journal.append("r", make_experience(3))
    moved = tmp_path / "away.db"
    os.rename(path, moved)
    path.write_bytes(b"")  # another file in its place: the store refuses to write into it
    writes = RetryingStore(store, Reports(), first_delay=0.05, max_delay=0.1, journal=journal)
    assert writes.recover() == 2
    assert writes.waiting == 2 and journal.exists()
    assert [e.attempt for e in writes.experiences()] == [1, 2, 3]
    assert writes.last_attempt() == 3
    os.replace(moved, path)  # the store comes back: the retries store the journal's
    assert wait_until(lambda: writes.waiting == 0)
    assert [e.attempt for e in store.experiences()] == [1, 2, 3]
    assert not journal.exists()
    writes.close()


def test_a_full_disk_sends_the_journal_to_the_second_place_and_a_restart_stores_all(tmp_path):
    second = tmp_path / "second"
    with small_tmpfs("1m") as folder:
        store = make_store(folder / "exp.db")
        journal = ExperienceJournal.for_store(store.location, "r", second)
        writes = RetryingStore(store, Reports(), first_delay=30, max_delay=30, journal=journal)
        writes.add(make_experience(1))
        filler = fill(folder)
        for n in range(2, 40):
            writes.add(make_experience(n))
        assert writes.waiting > 0 and writes.journaled == writes.waiting
        assert journal.files[1].exists(), "the second place took what the full disk refused"
        # The brain is killed here: nothing is closed, nothing is written on.
        filler.unlink()
        restarted = make_store_after_kill(folder / "exp.db", store)
        again = RetryingStore(
            restarted,
            Reports(),
            journal=ExperienceJournal.for_store(restarted.location, "r", second),
        )
        again.recover()
        assert [e.attempt for e in restarted.experiences()] == list(range(1, 40))
        assert not journal.exists()
        again.close()


def make_store_after_kill(path, dead):
    dead.close()  # what the kernel does for a killed process: its claim and files go
    return make_store(path)


def test_a_journal_append_that_no_place_takes_leaves_the_experience_kept_in_memory(tmp_path):
    with small_tmpfs("1m") as folder:
        store = make_store(folder / "exp.db")
        reports = Reports()
        writes = RetryingStore(
            store, reports, first_delay=0.05, max_delay=0.1, journal=journal_in(folder)
        )
        filler = fill(folder)
        writes.add(make_experience(1))
        assert writes.waiting == 1 and writes.journaled == 0
        assert any("cannot journal attempt 1" in text for text in reports.said), reports.lines
        filler.unlink()
        assert wait_until(lambda: writes.waiting == 0)
        assert [e.attempt for e in store.experiences()] == [1]
        writes.close()


def test_a_store_that_is_gone_is_refused_in_one_line_and_init_starts_one_on_purpose(
    tmp_path, capsys
):
    path = tmp_path / "exp.db"
    make_store(path).close()
    refuse_gone_store(parse_location(path))  # there: nothing to refuse
    path.unlink()
    Path(f"{path}-wal").unlink(missing_ok=True)
    with pytest.raises(StoreGoneError) as refused:
        refuse_gone_store(parse_location(path))
    text = str(refused.value)
    assert "\n" not in text and str(path) in text and "init" in text and "new_store" in text
    assert not path.exists()
    assert experience_cli(["--db", str(path), "init"]) == 0
    assert "holds 0 experiences" in capsys.readouterr().out
    refuse_gone_store(parse_location(path))
    assert experience_cli(["--db", str(path), "init"]) == 2  # not over a store that is there


def test_a_journal_beside_a_missing_store_shows_that_it_was_there(tmp_path):
    path = tmp_path / "exp.db"
    journal = ExperienceJournal.for_store(parse_location(path), "r")
    journal.append("r", make_experience(1))
    with pytest.raises(StoreGoneError, match="is gone"):
        refuse_gone_store(parse_location(path), journal.files)


KILLED_WRITER = """
import sys
from pathlib import Path
from store_fixtures import make_experience
from en_behavior.storage import SqlExperienceStore
from en_behavior.storage.journal import ExperienceJournal
from en_behavior.storage.retrying import RetryingStore
path = Path(sys.argv[1])
store = SqlExperienceStore(path, robot="r")
store.claim_robot()
writes = RetryingStore(store, lambda text, speak: None, 30, 30,
                       ExperienceJournal.for_store(store.location, "r"))
writes.add(make_experience(1))
path.unlink()
for n in range(2, 21):
    writes.add(make_experience(n))
    print(n, flush=True)
input()
"""


def test_a_brain_killed_after_its_store_was_deleted_loses_none_of_what_it_journaled(tmp_path):
    path = tmp_path / "exp.db"
    folder = os.path.dirname(__file__)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([folder, *sys.path])}
    writer = subprocess.Popen(
        [sys.executable, "-c", KILLED_WRITER, str(path)],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
        env=env,
    )
    try:
        reported = [int(writer.stdout.readline()) for _ in range(19)]
        writer.send_signal(signal.SIGKILL)
        writer.wait(10)
    finally:
        writer.kill()
    with pytest.raises(StoreGoneError):
        refuse_gone_store(parse_location(path))
    for leftover in (f"{path}-wal", f"{path}-shm"):  # of the deleted store: the operator
        Path(leftover).unlink(missing_ok=True)  # starts a new one on purpose
    assert experience_cli(["--db", str(path), "init"]) == 0
    store = make_store(path)
    writes = RetryingStore(
        store, Reports(), journal=ExperienceJournal.for_store(store.location, "r")
    )
    assert writes.recover() == 19
    assert [e.attempt for e in store.experiences()] == reported
    writes.close()
