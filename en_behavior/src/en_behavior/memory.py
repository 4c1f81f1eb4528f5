"""The central memory: named, time-stamped observations (thesis 3.2, SPEC 1b).

Perception fills the memory (in the brain node, from the perception topics during the
sensor-integration step of a tick); behaviours read it. As in BORG, three questions are
asked of it: the last observation of a name, the recent observations within a window,
and "is it now true that ...", i.e. does a recent enough observation satisfy a
predicate. The memory is thread-safe: ROS callbacks may add while the tick loop reads.
"""

from __future__ import annotations

import bisect
import collections
import dataclasses
import threading
from collections.abc import Callable
from typing import Any

from en_behavior.clock import Clock


@dataclasses.dataclass(frozen=True)
class Observation:
    """One observation: what was seen, under which name, and when."""

    name: str
    """What the observation is about, e.g. ``symbols`` or ``failure``."""
    value: Any
    """The observation itself (a perception module's converted message)."""
    stamp: float
    """When it was observed, in seconds of the brain's clock."""
    source: str = ""
    """Who told it, when a person did (a heard sentence's speaker); "" for perception."""


class Memory:
    """Keeps the last ``capacity`` observations of every name, ordered by stamp."""

    def __init__(self, clock: Clock, capacity: int = 100) -> None:
        if capacity < 1:
            raise ValueError(f"memory capacity must be at least 1, got {capacity}")
        self.clock = clock
        self.capacity = capacity
        self._lock = threading.Lock()
        self._observations: dict[str, collections.deque[Observation]] = {}

    def add(
        self, name: str, value: Any, stamp: float | None = None, source: str = ""
    ) -> Observation:
        """Remember ``value`` under ``name``, stamped now unless ``stamp`` is given, told by
        ``source`` (a speaker) if given."""
        observation = Observation(name, value, self.clock.now() if stamp is None else stamp, source)
        with self._lock:
            history = self._observations.setdefault(name, collections.deque(maxlen=self.capacity))
            if not history or history[-1].stamp <= observation.stamp:
                history.append(observation)
            else:  # a late message: keep the history ordered by stamp
                items = list(history)
                stamps = [item.stamp for item in items]
                items.insert(bisect.bisect_right(stamps, observation.stamp), observation)
                history.clear()
                history.extend(items[-self.capacity :])
        return observation

    def last(self, name: str, max_age: float | None = None) -> Observation | None:
        """The newest observation of ``name`` (no older than ``max_age`` s, if given)."""
        with self._lock:
            history = self._observations.get(name)
            observation = history[-1] if history else None
        if observation is None or (max_age is not None and self._age(observation) > max_age):
            return None
        return observation

    def recent(self, name: str, window: float) -> list[Observation]:
        """The observations of ``name`` of the last ``window`` seconds, oldest first."""
        with self._lock:
            history = list(self._observations.get(name, ()))
        return [observation for observation in history if self._age(observation) <= window]

    def is_true(
        self,
        name: str,
        predicate: Callable[[Any], bool] = bool,
        max_age: float | None = None,
    ) -> bool:
        """Is it now true that ...: the last observation of ``name``, no older than
        ``max_age`` seconds, satisfies ``predicate`` (by default: its value is truthy)."""
        observation = self.last(name, max_age)
        return observation is not None and bool(predicate(observation.value))

    def _age(self, observation: Observation) -> float:
        return self.clock.now() - observation.stamp
