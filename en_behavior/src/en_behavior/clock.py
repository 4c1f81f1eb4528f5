"""Where the architecture reads the time.

Every duration the architecture measures (the d_o and d_a of thesis 4.2, the tick
period) comes from a :class:`Clock`, so that tests use :class:`FakeClock`, the brain
node ROS time (which follows ``/clock`` when ``use_sim_time`` is set) and the offline
experiments whatever time they simulate.
"""

from __future__ import annotations

import abc
import threading
import time


class Clock(abc.ABC):
    """A source of time in seconds."""

    @abc.abstractmethod
    def now(self) -> float:
        """The current time in seconds."""


class MonotonicClock(Clock):
    """Wall time that never jumps back (``time.monotonic``)."""

    def now(self) -> float:
        return time.monotonic()


class FakeClock(Clock):
    """A clock that only moves when told to: for tests and simulations."""

    def __init__(self, start: float = 0.0) -> None:
        self._now = float(start)
        self._lock = threading.Lock()

    def now(self) -> float:
        with self._lock:
            return self._now

    def advance(self, seconds: float) -> float:
        """Move time forward by ``seconds`` (>= 0) and return the new time."""
        if seconds < 0:
            raise ValueError(f"a clock does not run backwards (advance by {seconds})")
        with self._lock:
            self._now += seconds
            return self._now
