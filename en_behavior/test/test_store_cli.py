"""The ``experience`` tool: stats, export and import, the store named without secrets."""

import subprocess
import sys
from pathlib import Path

import pytest
from store_fixtures import make_experience

from en_behavior.storage import SqlExperienceStore
from en_behavior.storage.cli import main
from en_behavior.storage.csv_io import read_csv, write_csv

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "experience"


@pytest.fixture
def db(tmp_path):
    path = tmp_path / "experience.db"
    with SqlExperienceStore(path, robot="amigo") as store:
        store.add(make_experience(1, state="ball", solution="push", reward=0.25))
        store.add(make_experience(2, state="ball", solution="push", success=False))
        store.add(make_experience(3, state="box", solution="alternative_route", reward=0.1))
        store.add(make_experience(4, state="box", behaviour="grasp", solution="ask", success=False))
    return path


def test_stats_show_count_mean_reward_and_success_rate_per_state_and_solution(db, capsys):
    assert main(["--db", str(db), "stats"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].split() == ["state", "solution", "count", "mean", "reward", "success"]
    assert out[1].split() == ["ball", "push", "2", "0.1250", "50.0%"]
    assert out[2].split() == ["box", "alternative_route", "1", "0.1000", "100.0%"]
    assert out[-1] == "4 attempts by 1 robot(s): amigo"


def test_stats_of_one_behaviour(db, capsys):
    assert main(["--db", str(db), "stats", "--behaviour", "grasp"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[1].split() == ["box", "ask", "1", "0.0000", "0.0%"] and len(out) == 3


def test_export_then_import_into_another_store_gives_equal_experiences(db, tmp_path, capsys):
    exported, other = tmp_path / "fleet.csv", tmp_path / "other.db"
    assert main(["--db", str(db), "export", str(exported)]) == 0
    assert main(["--db", f"sqlite:///{other}", "import", str(exported)]) == 0
    assert main(["--db", str(other), "import", str(exported)]) == 0
    out = capsys.readouterr().out
    assert "imported 4 experiences" in out and "imported 0 experiences" in out
    assert SqlExperienceStore(other).records() == SqlExperienceStore(db).records()


def test_csv_round_trips_every_field_exactly(db, tmp_path):
    records = SqlExperienceStore(db).records()
    path = tmp_path / "x.csv"
    with path.open("w", newline="") as stream:
        write_csv(stream, records)
    with path.open(newline="") as stream:
        back = read_csv(stream)
    assert [(r.robot, r.experience) for r in back] == [(r.robot, r.experience) for r in records]


def test_a_bad_csv_row_is_named_by_its_line(db, tmp_path, capsys):
    exported = tmp_path / "bad.csv"
    main(["--db", str(db), "export", str(exported)])
    lines = exported.read_text().splitlines()
    lines[2] = lines[2].replace("true", "maybe").replace("false", "maybe")
    exported.write_text("\n".join(lines) + "\n")
    assert main(["--db", str(db), "import", str(exported)]) == 2
    assert "line 3" in capsys.readouterr().err


def test_the_store_comes_from_a_file_or_the_environment(db, tmp_path, monkeypatch, capsys):
    url_file = tmp_path / "url"
    url_file.write_text(f"# the store\nsqlite:///{db}\n")
    assert main(["--db-file", str(url_file), "stats"]) == 0
    monkeypatch.setenv("RS_EXPERIENCE_URL", str(db))
    assert main(["stats"]) == 0
    monkeypatch.delenv("RS_EXPERIENCE_URL")
    assert main(["stats"]) == 2
    assert "no store given" in capsys.readouterr().err


def test_a_missing_store_is_an_error_not_a_new_file(tmp_path, capsys):
    assert main(["--db", str(tmp_path / "nowhere.db"), "stats"]) == 2
    assert "there is no store" in capsys.readouterr().err
    assert not (tmp_path / "nowhere.db").exists()


def test_a_foreign_file_is_an_error_message(tmp_path, capsys):
    path = tmp_path / "notes.db"
    path.write_text("not a database at all, just notes " * 10)
    assert main(["--db", str(path), "stats"]) == 2
    assert "not an SQLite database" in capsys.readouterr().err


def test_the_script_runs_the_cli(db):
    run = subprocess.run(
        [sys.executable, str(SCRIPT), "--db", str(db), "stats"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert run.returncode == 0, run.stderr
    assert "4 attempts by 1 robot(s)" in run.stdout
