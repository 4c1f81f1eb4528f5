"""What the bad-input tables check of a refusal: exit 2, one line naming the field, no
traceback, nothing written."""

from __future__ import annotations

from pathlib import Path


def run(main, argv):
    try:
        return main(argv)
    except SystemExit as exited:  # argparse's own refusals
        return exited.code


def assert_refused(status, captured, prog, words, *absent: Path):
    lines = (captured.out + captured.err).strip().splitlines()
    assert status == 2, lines
    assert len(lines) == 1, lines
    assert lines[0].startswith(f"{prog}: error: "), lines
    assert "Traceback" not in lines[0]
    for word in [words] if isinstance(words, str) else words:
        assert word in lines[0], lines
    for path in absent:
        assert not path.exists(), f"{path} was written"
