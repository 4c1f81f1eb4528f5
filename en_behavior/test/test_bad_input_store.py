"""Bad input to the ``experience`` tool: one line naming the field, exit 2, the store unchanged.

Every case runs the tool's ``main`` in-process on a store of four experiences and checks
the exit status, that the output is one line ``experience: error: ...`` naming the field
(or the URL, the column), that no traceback and no password is shown, that the store's
bytes are those of before and that no other file appeared (no SQLite file named after a
mistyped URL). A valid file with one bad row stores nothing: all rows or none.
"""

from __future__ import annotations

import csv
import hashlib
import io
import subprocess
import sys
from pathlib import Path

import pytest
from store_fixtures import make_experience

from en_behavior.storage import SqlExperienceStore
from en_behavior.storage.cli import main
from en_behavior.storage.csv_io import write_csv
from en_behavior.storage.records import Record

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "experience"
SECRET = "s3cretpw"


@pytest.fixture
def store(tmp_path):
    path = tmp_path / "experience.db"
    with SqlExperienceStore(path, robot="amigo") as opened:
        for attempt in range(1, 5):
            opened.add(make_experience(attempt))
    return path


def good_csv() -> list[str]:
    stream = io.StringIO()
    write_csv(stream, [Record("rita", make_experience(a + 10)) for a in range(3)])
    return stream.getvalue().splitlines()


def changed(column: str, value: str, row: int = 1) -> str:
    """The good CSV with ``column`` of data row ``row`` set to ``value`` (other rows valid)."""
    lines = good_csv()
    header = lines[0].split(",")
    rows = list(csv.reader(lines))
    rows[row][header.index(column)] = value
    out = io.StringIO()
    csv.writer(out, lineterminator="\n").writerows(rows)
    return out.getvalue()


def snapshot(folder: Path) -> dict[str, str]:
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


def assert_refused(status, captured, fields, before, folder):
    lines = (captured.out + captured.err).strip().splitlines()
    assert status == 2, lines
    assert len(lines) == 1, lines
    assert lines[0].startswith("experience"), lines
    assert " error: " in lines[0], lines
    for field in [fields] if isinstance(fields, str) else fields:
        assert field in lines[0], lines
    assert "Traceback" not in lines[0] and SECRET not in lines[0], lines
    assert snapshot(folder) == before


IMPORT_ROWS = [
    ("stamp", "inf"),
    ("stamp", "nan"),
    ("stamp", "-inf"),
    ("stamp", "-1.0"),
    ("duration", "-5"),
    ("duration", "1e999"),
    ("d_o", "-0.5"),
    ("d_a", "nan"),
    ("reward", "inf"),
    ("reward", "many"),
    ("robot", "r" * 200),
    ("robot", ""),
    ("robot", "robot\x07bell"),
    ("behaviour", "b" * 129),
    ("behaviour", ""),
    ("solution", "s" * 65),
    ("technique", ""),
    ("attempt", "0"),
    ("attempt", "-3"),
    ("attempt", "1.5"),
    ("attempt", str(2**40)),
    ("success", "maybe"),
    ("parameters", "{not json"),
    ("parameters", "[1, 2]"),
    ("parameters", "[" * 10000 + "]" * 10000),
    ("parameters", '{"a": ' * 100 + "1" + "}" * 100),
]


@pytest.mark.parametrize("column, value", IMPORT_ROWS)
@pytest.mark.parametrize("row", [1, 3], ids=["first_row", "last_row"])
def test_an_import_with_one_bad_row_stores_none_of_its_rows(
    store, tmp_path, capsys, column, value, row
):
    bad = tmp_path / "bad.csv"
    bad.write_text(changed(column, value, row), encoding="utf-8")
    before = snapshot(tmp_path)
    status = main(["--db", str(store), "import", str(bad)])
    fields = [f"line {row + 1}", column]
    assert_refused(status, capsys.readouterr(), fields, before, tmp_path)


SHAPES = {
    "short_row": lambda lines: "\n".join([*lines[:2], ",".join(lines[2].split(",")[:5])]),
    "long_row": lambda lines: "\n".join([*lines[:2], lines[2] + ",extra,more"]),
    "missing_column": lambda lines: "\n".join(",".join(line.split(",")[1:]) for line in lines),
    "empty_file": lambda lines: "",
    "header_only_foreign": lambda lines: "a,b,c\n1,2,3",
    "huge_field": lambda lines: lines[0] + "\n" + "x" * 200_000,
}
SHAPE_WORDS = {
    "short_row": "column",
    "long_row": "columns",
    "missing_column": "missing columns: robot",
    "empty_file": "not an experience CSV",
    "header_only_foreign": "missing columns",
    "huge_field": "line",
}


@pytest.mark.parametrize("shape", SHAPES)
def test_an_import_file_of_the_wrong_shape_is_refused(store, tmp_path, capsys, shape):
    bad = tmp_path / "bad.csv"
    bad.write_text(SHAPES[shape](good_csv()), encoding="utf-8")
    before = snapshot(tmp_path)
    status = main(["--db", str(store), "import", str(bad)])
    assert_refused(status, capsys.readouterr(), SHAPE_WORDS[shape], before, tmp_path)


def test_an_import_file_that_is_not_text_is_refused(store, tmp_path, capsys):
    bad = tmp_path / "bad.csv"
    bad.write_bytes(b"\xff\xfe\x00garbage\x00" * 100)
    before = snapshot(tmp_path)
    status = main(["--db", str(store), "import", str(bad)])
    assert_refused(status, capsys.readouterr(), "bad.csv", before, tmp_path)


STORES = [
    (f"postgresql//rs:{SECRET}@127.0.0.1:5433/rs", "rs:***@127.0.0.1"),
    (f"postgre-sql://rs:{SECRET}@127.0.0.1:5433/rs", "rs:***@127.0.0.1"),
    (f"postgres:/rs:{SECRET}@127.0.0.1/rs", "looks like a URL"),
    (f"rs:{SECRET}@127.0.0.1/rs", "rs:***@127.0.0.1"),
    (f"mysql://rs:{SECRET}@127.0.0.1/rs", "unsupported store"),
    ("sqlite://", "in memory"),
    ("sqlite:///:memory:", "in memory"),
    ("memory", "in memory"),
    ("oracle+cx://host/db", "unsupported store"),
]


@pytest.mark.parametrize("url, words", STORES)
@pytest.mark.parametrize("command", ["stats", "import"])
def test_a_mistyped_or_meaningless_store_is_refused_without_its_password(
    store, tmp_path, capsys, monkeypatch, url, words, command
):
    monkeypatch.chdir(tmp_path)
    good = tmp_path / "good.csv"
    good.write_text("\n".join(good_csv()) + "\n", encoding="utf-8")
    before = snapshot(tmp_path)
    argv = ["--db", url, command] + ([str(good)] if command == "import" else [])
    assert_refused(main(argv), capsys.readouterr(), words, before, tmp_path)


@pytest.mark.parametrize(
    "argv, words",
    [
        (["--db-file", "missing_url_file", "stats"], "missing_url_file"),
        (["--db", "nowhere.db", "stats"], "no store at"),
        (["--db", "experience.db", "import", "missing.csv"], "missing.csv"),
        (["--db", "experience.db", "export"], "FILE.csv"),
        (["--db", "experience.db", "vacuum"], "COMMAND"),
        (["--db", "experience.db", "stats", "--robots", "x"], "--robots"),
    ],
)
def test_bad_arguments_are_refused_in_one_line(store, tmp_path, capsys, monkeypatch, argv, words):
    monkeypatch.chdir(tmp_path)
    before = snapshot(tmp_path)
    try:
        status = main(argv)
    except SystemExit as exited:  # argparse's own refusals
        status = exited.code
    assert_refused(status, capsys.readouterr(), words, before, tmp_path)


def test_an_empty_url_file_is_refused(store, tmp_path, capsys):
    url_file = tmp_path / "url"
    url_file.write_text("# nothing here\n")
    before = snapshot(tmp_path)
    status = main(["--db-file", str(url_file), "stats"])
    assert_refused(status, capsys.readouterr(), "holds no store URL", before, tmp_path)


def test_the_script_says_one_line_and_shows_the_traceback_only_with_debug(store, tmp_path):
    url = f"postgresql//rs:{SECRET}@127.0.0.1/rs"
    plain = subprocess.run(
        [sys.executable, str(SCRIPT), "--db", url, "stats"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert plain.returncode == 2
    assert plain.stderr.strip().splitlines() == [plain.stderr.strip()]
    assert SECRET not in plain.stderr and "Traceback" not in plain.stderr
    debug = subprocess.run(
        [sys.executable, str(SCRIPT), "--db", url, "stats", "--debug"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert debug.returncode == 2 and "Traceback" in debug.stderr
    assert SECRET not in debug.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["experience.db"]
