"""The edge between a command line and the project's errors: one line, exit status 2.

Every command line program of the workspace wraps its ``main`` in :func:`entry_point`::

    @entry_point("run_experiment")
    def main(argv: list[str] | None = None) -> int:
        args = ArgumentParser(prog="run_experiment").parse_args(argv)
        ...

A bad input (a `ValueError` such as ``ConfigError`` or ``ScenarioError``, an `OSError`,
a YAML error, or an error type the program names) is printed as one line,
``prog: error: <what, where, which field>``, with any URL password masked, and ``main``
returns :data:`EXIT_BAD_INPUT`. ``--debug`` on the command line (or ``RS_DEBUG=1``) prints
the traceback first. :class:`ArgumentParser` reports its own errors the same way, on one
line without the usage text. A node's ``main`` takes ``report=rospy.logfatal`` so that a
bad parameter or file at start is that one line in its log (and on ``/rosout``); while it
runs, a node catches the same errors per message, logs :func:`input_error_line` and goes on.
"""

from __future__ import annotations

import argparse
import functools
import inspect
import math
import os
import sys
import traceback
from collections.abc import Callable, Sequence
from typing import Any, NoReturn

from rs_util.secrets import mask_secrets

EXIT_BAD_INPUT = 2
"""Exit status of a program that refused its input (argparse's own)."""
DEBUG_FLAG = "--debug"
DEBUG_VARIABLE = "RS_DEBUG"
"""``RS_DEBUG=1`` shows the traceback of a refused input, as ``--debug`` does."""


class InputError(ValueError):
    """An input (file, argument, message) the program cannot use; the message names what,
    where and which field."""


MAX_TOKEN = 120
"""A run of more than this many characters without a blank is shortened in an error line."""
MAX_LINE = 1000
"""An error line is at most about this long; the middle of a longer one is left out."""

INPUT_ERRORS: tuple[type[BaseException], ...] = (ValueError, OSError, RecursionError, MemoryError)
"""What counts as bad input everywhere; a program adds its own (a store's, a dataset's)."""


def line_buffered_stdout() -> None:
    """Write standard output line by line: a node's log file (roslaunch's ``output=log``)
    then holds every line even when roslaunch ends the node with SIGTERM, which leaves no
    time to flush a buffer. Every node calls it first (:func:`entry_point` with a
    ``report`` does)."""
    if hasattr(sys.stdout, "reconfigure"):
        sys.stdout.reconfigure(line_buffering=True)


def entry_point(
    prog: str,
    *errors: type[BaseException],
    report: Callable[[str], Any] | None = None,
) -> Callable[[Callable[..., int | None]], Callable[..., int]]:
    """Wrap ``main(argv)`` (or ``main()``) so that the errors of bad input
    (:data:`INPUT_ERRORS` and ``errors``) print one line (to stderr, or to ``report``) and
    return :data:`EXIT_BAD_INPUT`. With a ``report`` (a node's), standard output is
    line-buffered first (:func:`line_buffered_stdout`)."""

    def wrap(main: Callable[..., int | None]) -> Callable[..., int]:
        takes_argv = bool(inspect.signature(main).parameters)

        @functools.wraps(main)
        def guarded(argv: Sequence[str] | None = None) -> int:
            args = list(sys.argv[1:] if argv is None else argv)
            debug = DEBUG_FLAG in args or os.environ.get(DEBUG_VARIABLE, "") not in ("", "0")
            args = [arg for arg in args if arg != DEBUG_FLAG]
            if report is not None:
                line_buffered_stdout()
            try:
                return (main(args) if takes_argv else main()) or 0
            except (*INPUT_ERRORS, *errors) as error:
                if debug:
                    traceback.print_exc()
                line = input_error_line(prog, error)
                if report is None:
                    print(line, file=sys.stderr)
                else:
                    report(line)
                return EXIT_BAD_INPUT
            except KeyboardInterrupt:
                print(f"{prog}: interrupted", file=sys.stderr)
                return 130

        return guarded

    return wrap


def input_error_line(prog: str, error: BaseException | str) -> str:
    """``prog: error: <message>`` on one line, URL passwords masked."""
    return f"{prog}: error: {one_line(error)}"


def one_line(error: BaseException | str) -> str:
    """The text of ``error`` on one line (line breaks and runs of blanks become one blank),
    URL passwords masked, bounded (a value echoed from the input is shortened to its start
    and end, :data:`MAX_TOKEN`, :data:`MAX_LINE`); an empty message says the error's type."""
    text = " ".join(_shortened(word) for word in mask_secrets(str(error)).split())
    if isinstance(error, RecursionError):
        text = f"nested too deeply to read ({text})"
    elif isinstance(error, MemoryError):
        text = f"not enough memory ({text or 'the input asks for more than there is'})"
    elif isinstance(error, KeyError):
        text = f"missing {text}"
    if not text and isinstance(error, BaseException):
        text = type(error).__name__
    if len(text) > MAX_LINE:
        head, tail = text[: MAX_LINE * 3 // 4], text[-MAX_LINE // 4 :]
        text = f"{head} [... {len(text) - MAX_LINE} characters left out ...] {tail}"
    return mask_secrets(text)


def _shortened(word: str) -> str:
    if len(word) <= MAX_TOKEN:
        return word
    head, tail = word[: MAX_TOKEN * 2 // 3], word[-MAX_TOKEN // 3 :]
    return f"{head}[... {len(word) - MAX_TOKEN} characters left out ...]{tail}"


class ArgumentParser(argparse.ArgumentParser):
    """`argparse.ArgumentParser` whose errors are one line, ``prog: error: ...``, exit 2,
    that lists ``--debug`` and takes no abbreviated option."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs.setdefault("allow_abbrev", False)  # --attempt is a typo, not --attempts
        super().__init__(*args, **kwargs)
        if self.add_help:
            self.add_argument(
                DEBUG_FLAG,
                action="store_true",
                default=argparse.SUPPRESS,
                help=f"show the traceback of an error (also {DEBUG_VARIABLE}=1)",
            )

    def error(self, message: str) -> NoReturn:
        print(input_error_line(self.prog, message), file=sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)


def positive_int(text: str) -> int:
    """An argparse ``type``: an integer of at least 1."""
    return _bounded_int(text, 1, "a positive integer")


def non_negative_int(text: str) -> int:
    """An argparse ``type``: an integer of at least 0."""
    return _bounded_int(text, 0, "an integer of at least 0")


def non_negative_float(text: str) -> float:
    """An argparse ``type``: a finite number of at least 0."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number of at least 0, got {text!r}") from None
    if not math.isfinite(value) or value < 0:
        raise argparse.ArgumentTypeError(f"must be a number of at least 0, got {text!r}")
    return value


def _bounded_int(text: str, least: int, what: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be {what}, got {text!r}") from None
    if value < least:
        raise argparse.ArgumentTypeError(f"must be {what}, got {value}")
    return value
