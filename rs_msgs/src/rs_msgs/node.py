"""A node's start: its private parameters read into its typed settings, logged, or refused.

Every node of the stack starts the same way (KISS-ICP's: one schema, one loader, every
value logged)::

    config = start_node("listen", read, argv)   # read(parameters, where) -> ListenConfig

`start_node` writes standard output line by line (`rs_util.cli.line_buffered_stdout`),
calls ``rospy.init_node``, hands the node's ``~`` parameters and its resolved name to
``read`` (a `rs_util.config` loader of the node's schema) and logs each setting, one line a
dotted key: ``/listen: max_seconds = 60.0``. A bad value is refused as the README says:
one FATAL line ``listen: error: <what, where, which key>`` and exit status 2 (`refuse`,
which a node also calls for a bad file its parameters name). ``RS_DEBUG=1`` (or
``--debug`` among the node's arguments) shows the traceback as well.
"""

from __future__ import annotations

import os
import sys
import traceback
from collections.abc import Callable, Mapping, Sequence
from typing import Any, NoReturn, TypeVar

import rospy

from rs_util.cli import (
    DEBUG_FLAG,
    DEBUG_VARIABLE,
    EXIT_BAD_INPUT,
    INPUT_ERRORS,
    input_error_line,
    line_buffered_stdout,
)
from rs_util.config import flatten

T = TypeVar("T")


def start_node(
    name: str,
    read: Callable[[dict[str, Any], str], T],
    argv: Sequence[str] | None = None,
    *,
    settings: Callable[[T], Mapping[str, Any]] = flatten,
    errors: tuple[type[BaseException], ...] = (),
    **init: Any,
) -> T:
    """Start the node ``name`` and return its settings, ``read(parameters, where)`` of its
    private parameters; log ``settings(config)`` (default: every setting by its dotted key).
    An error of bad input (`rs_util.cli.INPUT_ERRORS`, ``errors``) while reading is
    `refuse`\\ d. ``init`` goes to ``rospy.init_node`` (``anonymous``, ...)."""
    args = list(sys.argv if argv is None else argv)
    line_buffered_stdout()
    rospy.init_node(name, argv=args, **init)
    where = rospy.get_name()
    try:
        config = read(dict(rospy.get_param("~", {})), where)
    except (*INPUT_ERRORS, *errors) as error:
        refuse(name, error, debug=DEBUG_FLAG in args)
    for key, value in settings(config).items():
        rospy.loginfo("%s: %s = %r", where, key, value)
    return config


def refuse(name: str, error: BaseException | str, debug: bool = False) -> NoReturn:
    """Log one FATAL line ``name: error: ...`` (URL passwords masked) and exit with status 2;
    with ``debug`` or ``RS_DEBUG=1``, the traceback first."""
    if debug or os.environ.get(DEBUG_VARIABLE, "") not in ("", "0"):
        traceback.print_exc()
    rospy.logfatal(input_error_line(name, error))
    raise SystemExit(EXIT_BAD_INPUT)
