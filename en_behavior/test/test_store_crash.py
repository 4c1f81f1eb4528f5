"""SIGKILL the writer at random moments: nothing committed is lost or torn (crash_test.py)."""

import csv
import importlib.util
import sqlite3
import subprocess
import sys
from pathlib import Path

import pytest

TOOL = Path(__file__).resolve().parents[2] / "tools" / "crash_test.py"


@pytest.fixture(scope="module")
def crash_test():
    spec = importlib.util.spec_from_file_location("crash_test", TOOL)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_three_kills_in_100_attempts_lose_nothing_and_tear_nothing(tmp_path):
    metrics = tmp_path / "metrics.csv"
    metrics.write_text("name,value,unit\nother.metric,1,s\nexperience.crash_kills,99,kills\n")
    run = subprocess.run(
        [
            sys.executable,
            str(TOOL),
            "--kills",
            "3",
            "--attempts",
            "100",
            "--seed",
            "1",
            "--metrics",
            str(metrics),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0, run.stdout + run.stderr
    assert "crash test: PASSED" in run.stdout
    with metrics.open() as stream:
        rows = {row["name"]: row for row in csv.DictReader(stream)}
    assert rows["other.metric"]["value"] == "1"  # other rows are kept
    assert rows["experience.lost_attempts"]["value"] == "0"
    assert rows["experience.crash_kills"]["value"] == "3"


def written(crash_test, tmp_path, attempts):
    db, log = tmp_path / "experience.db", tmp_path / "committed.log"
    assert crash_test.write(db, log, attempts) == 0
    return db, log


def test_the_check_finds_an_attempt_logged_as_committed_but_missing(crash_test, tmp_path):
    db, log = written(crash_test, tmp_path, 10)
    with log.open("a") as stream:
        stream.write("11\n")
    assert crash_test.check(db, log, 10)["lost"] == [11]


def test_the_check_finds_a_torn_attempt_and_orphaned_children(crash_test, tmp_path):
    db, log = written(crash_test, tmp_path, 10)
    connection = sqlite3.connect(db)
    connection.execute("UPDATE experiences SET reward = -1 WHERE attempt = 4")
    connection.execute(
        "DELETE FROM feature_vectors WHERE id = (SELECT max(id) FROM feature_vectors)"
    )
    connection.commit()
    connection.close()
    result = crash_test.check(db, log, 10)
    assert result["torn"] == [4, 10] and result["orphans"] == -1
    assert result["lost"] == [] and result["integrity"] == ["ok"]


def test_a_writer_goes_on_after_the_last_stored_attempt(crash_test, tmp_path):
    db, log = written(crash_test, tmp_path, 5)
    assert crash_test.write(db, log, 8) == 0
    assert crash_test.logged(log) == list(range(1, 9))
    assert crash_test.check(db, log, 8)["missing"] == []
