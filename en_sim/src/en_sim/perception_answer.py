"""Holding a world's clock until symbol perception has answered for a frame (no rospy).

A simulator or a replay that leaves the symbols to ``symbol_perception`` publishes a frame,
then waits, with simulated time standing still, until ``symbols`` arrive stamped at or
after that frame, so that the brain decides on them:

    answer = PerceptionAnswer()          # its `received` subscribed to `symbols`
    answer.expect(stamp); publish(frame)
    if not answer.wait(timeout): warn()
"""

from __future__ import annotations

import threading
from typing import Any


class PerceptionAnswer:
    """Whether symbols stamped at or after the expected frame's stamp have come."""

    def __init__(self) -> None:
        self._answered = threading.Event()
        self._expected: Any = None

    def expect(self, stamp: Any) -> None:
        """A frame stamped ``stamp`` (a genpy/rospy Time) is about to be published."""
        self._expected = stamp
        self._answered.clear()

    def received(self, message: Any) -> None:
        """Subscriber callback of ``symbols`` (any thread)."""
        if self._expected is not None and message.header.stamp >= self._expected:
            self._answered.set()

    def wait(self, timeout: float) -> bool:
        """Up to ``timeout`` wall seconds; True if the answer came."""
        return self._answered.wait(timeout)
