"""The command line edge: one line for bad input, exit 2, the traceback only when asked."""

import pytest

from rs_util.cli import (
    MAX_LINE,
    ArgumentParser,
    InputError,
    entry_point,
    non_negative_float,
    one_line,
    positive_int,
)
from rs_util.secrets import mask_secrets


@entry_point("prog")
def refuse(argv):
    raise InputError("scenario.yaml: field 'attempts'\nmust be a positive integer")


@entry_point("prog")
def fail_with_a_bug(argv):
    raise KeyError("not an input error")


def test_a_bad_input_is_one_line_and_exit_2(capsys):
    assert refuse([]) == 2
    err = capsys.readouterr().err
    assert err == "prog: error: scenario.yaml: field 'attempts' must be a positive integer\n"


@pytest.mark.parametrize("how", ["flag", "variable"])
def test_debug_shows_the_traceback_first(capsys, monkeypatch, how):
    if how == "variable":
        monkeypatch.setenv("RS_DEBUG", "1")
    assert refuse(["--debug"] if how == "flag" else []) == 2
    err = capsys.readouterr().err
    assert err.startswith("Traceback") and err.endswith("must be a positive integer\n")


def test_a_programming_error_is_not_taken_for_bad_input():
    with pytest.raises(KeyError):
        fail_with_a_bug([])


def test_the_parser_says_its_error_in_one_line_without_abbreviations(capsys):
    parser = ArgumentParser(prog="prog")
    parser.add_argument("--attempts", type=positive_int)
    for argv in (["--attempts", "0"], ["--attempt", "3"]):
        with pytest.raises(SystemExit) as exited:
            parser.parse_args(argv)
        assert exited.value.code == 2
        lines = capsys.readouterr().err.splitlines()
        assert len(lines) == 1 and lines[0].startswith("prog: error: ")


@pytest.mark.parametrize("text", ["-0.5", "nan", "inf", "-inf", "soon", "", "1e400"])
def test_a_non_negative_float_refuses_negative_infinite_and_not_a_number(text, capsys):
    parser = ArgumentParser(prog="prog")
    parser.add_argument("--pause", type=non_negative_float)
    with pytest.raises(SystemExit) as exited:
        parser.parse_args([f"--pause={text}"])
    assert exited.value.code == 2
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == 1 and "--pause" in lines[0] and "at least 0" in lines[0]


@pytest.mark.parametrize("text, value", [("0", 0.0), ("0.1", 0.1), ("2e3", 2000.0)])
def test_a_non_negative_float_is_read(text, value):
    assert non_negative_float(text) == value


@pytest.mark.parametrize(
    "text, masked",
    [
        ("postgresql://rs:pw@host/db", "postgresql://rs:***@host/db"),
        ("postgresql//rs:pw@host/db", "postgresql//rs:***@host/db"),
        ("postgre-sql://rs:pw@host:5/db", "postgre-sql://rs:***@host:5/db"),
        ("no store at rs:pw@host", "no store at rs:***@host"),
        ("postgresql://rs@host/db", "postgresql://rs@host/db"),
        ("/tmp/experience.db", "/tmp/experience.db"),
    ],
)
def test_a_url_password_is_masked_wherever_it_stands(text, masked):
    assert mask_secrets(text) == masked


def test_a_message_with_a_password_is_masked_on_the_edge(capsys):
    @entry_point("prog")
    def leak(argv):
        raise ValueError("cannot reach postgresql://rs:hunter2@db/rs")

    assert leak([]) == 2
    assert "hunter2" not in capsys.readouterr().err


def test_a_long_value_echoed_in_an_error_is_shortened_to_its_start_and_end():
    value = "a" * 5000 + "END"
    line = one_line(ValueError(f"s.yaml: field 'draw' is '{value}', expected one of situation"))
    assert len(line) < 300
    assert line.startswith("s.yaml: field 'draw' is 'aaa") and "END'," in line
    assert "4886 characters left out" in line and line.endswith("expected one of situation")


def test_an_error_line_of_many_words_keeps_its_start_and_end():
    line = one_line(ValueError("start " + "word " * 2000 + "end"))
    assert len(line) <= MAX_LINE + 60
    assert line.startswith("start word") and line.endswith("word end")
    assert "characters left out" in line


def test_a_password_in_a_long_url_stays_masked():
    url = "postgresql://rs:secret@host/" + "d" * 500
    line = one_line(OSError(f"no store at {url}"))
    assert "secret" not in line and "rs:***@host" in line


def test_a_node_entry_point_writes_its_output_line_by_line(monkeypatch):
    import io

    stream = io.TextIOWrapper(io.BytesIO(), encoding="utf-8")
    monkeypatch.setattr("sys.stdout", stream)
    lines = []

    @entry_point("node", report=lines.append)
    def node():
        return 0

    assert not stream.line_buffering
    assert node([]) == 0
    assert stream.line_buffering
