"""Whole files or the old ones: a writer killed mid-way, an exception, concurrent writers."""

import multiprocessing
import os
import signal
import stat
import subprocess
import sys
import textwrap

import pytest

from rs_util.atomic_files import PARTIAL_SUFFIX, atomic_output, exclusive


def test_the_new_content_replaces_the_file_when_the_block_ends(tmp_path):
    path = tmp_path / "sub" / "table.csv"
    with atomic_output(path, encoding="utf-8") as stream:
        stream.write("a,b\n")
        assert not path.exists()
    assert path.read_text(encoding="utf-8") == "a,b\n"
    assert sorted(p.name for p in path.parent.iterdir()) == ["table.csv"]


def test_the_file_gets_the_permissions_of_a_plain_open(tmp_path):
    old = os.umask(0o022)
    try:
        with atomic_output(tmp_path / "f.txt") as stream:
            stream.write("x")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "f.txt").stat().st_mode) == 0o644


def test_an_exception_leaves_the_old_file_and_no_partial_one(tmp_path):
    path = tmp_path / "report.md"
    path.write_text("old", encoding="utf-8")
    with pytest.raises(RuntimeError), atomic_output(path, encoding="utf-8") as stream:
        stream.write("half of the new")
        raise RuntimeError("disk full")
    assert path.read_text(encoding="utf-8") == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["report.md"]


def test_a_mode_that_does_not_write_a_whole_file_is_refused(tmp_path):
    with pytest.raises(ValueError, match="mode 'a'"), atomic_output(tmp_path / "f", "a"):
        pass


def test_a_writer_killed_while_writing_leaves_the_old_file(tmp_path):
    path = tmp_path / "summary.csv"
    path.write_text("the rows of earlier jobs\n", encoding="utf-8")
    writer = textwrap.dedent(
        f"""
        import sys, time
        from rs_util.atomic_files import atomic_output
        with atomic_output({str(path)!r}, encoding="utf-8") as stream:
            stream.write("new " * 100000)
            stream.flush()
            print("writing", flush=True)
            time.sleep(60)
        """
    )
    process = subprocess.Popen([sys.executable, "-c", writer], stdout=subprocess.PIPE, text=True)
    assert process.stdout.readline().strip() == "writing"
    process.send_signal(signal.SIGKILL)
    process.wait(timeout=30)
    assert path.read_text(encoding="utf-8") == "the rows of earlier jobs\n"
    partial = [p for p in tmp_path.iterdir() if p.name.endswith(PARTIAL_SUFFIX)]
    assert len(partial) == 1 and partial[0].name.startswith(".summary.csv.")


def _append_under_lock(path, word, times):
    for _ in range(times):
        with exclusive(path):
            text = path.read_text(encoding="utf-8") if path.exists() else ""
            with atomic_output(path, encoding="utf-8") as stream:
                stream.write(text + word + "\n")


def test_read_modify_writes_under_the_lock_lose_nothing(tmp_path):
    path = tmp_path / "metrics.csv"
    context = multiprocessing.get_context("fork")
    workers = [context.Process(target=_append_under_lock, args=(path, word, 40)) for word in "ab"]
    for worker in workers:
        worker.start()
    for worker in workers:
        worker.join(timeout=120)
        assert worker.exitcode == 0
    lines = path.read_text(encoding="utf-8").split()
    assert sorted(lines) == ["a"] * 40 + ["b"] * 40
