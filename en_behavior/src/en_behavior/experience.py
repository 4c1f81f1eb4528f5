"""Experience gained at every failure (thesis 4.4) and where it is kept.

The brain writes one :class:`Experience` per recovery attempt into an
:class:`ExperienceStore`. The store is an interface: :class:`InMemoryExperienceStore`
serves the tests and the brain node for now; a durable store (SQLite) implements the
same three methods and plugs in without changes to the brain.
"""

from __future__ import annotations

import abc
import dataclasses
import threading
from collections.abc import Iterator, Mapping
from typing import Any


@dataclasses.dataclass(frozen=True)
class Experience:
    """One recovery attempt as remembered (thesis 4.4)."""

    attempt: int
    """1-based number of the attempt in this brain's life."""
    behaviour: str
    """Name of the failing behaviour."""
    parameters: Mapping[str, Any]
    """Its configuration parameters."""
    observation: str
    """The failure's observation as the recoverer saw it, as text."""
    state: str
    """The failure state: the ground-truth label, or the recoverer's belief."""
    solution: str
    """The solution that was carried out."""
    technique: str
    """Its technique (``rs_behavior_recovery.solutions.Technique`` value)."""
    success: bool
    """Was the failure resolved?"""
    duration: float
    """Seconds from the failure until resolved or not (``d_o + d_a``)."""
    d_o: float
    """The original behaviour's span (see :mod:`en_behavior.reward`)."""
    d_a: float
    """The alternative behaviour's span (Cancel and replace), else 0."""
    reward: float
    """Thesis 4.2."""
    stamp: float
    """When the failure happened."""


@dataclasses.dataclass(frozen=True)
class Summary:
    """Totals over a set of experiences."""

    attempts: int
    successes: int
    mean_reward: float


class ExperienceStore(abc.ABC):
    """Keeps experiences; implementations must be safe to use from several threads."""

    @abc.abstractmethod
    def add(self, experience: Experience) -> None:
        """Keep ``experience``."""

    @abc.abstractmethod
    def experiences(self, behaviour: str | None = None) -> list[Experience]:
        """All kept experiences (of ``behaviour`` only, if given), oldest first."""

    def summary(self, behaviour: str | None = None) -> Summary:
        """Attempts, successes and mean reward (of ``behaviour`` only, if given)."""
        kept = self.experiences(behaviour)
        if not kept:
            return Summary(0, 0, 0.0)
        return Summary(
            attempts=len(kept),
            successes=sum(1 for experience in kept if experience.success),
            mean_reward=sum(experience.reward for experience in kept) / len(kept),
        )

    def __len__(self) -> int:
        return len(self.experiences())

    def __iter__(self) -> Iterator[Experience]:
        return iter(self.experiences())


class InMemoryExperienceStore(ExperienceStore):
    """Keeps experiences in a list for the life of the process."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._experiences: list[Experience] = []

    def add(self, experience: Experience) -> None:
        with self._lock:
            self._experiences.append(experience)

    def experiences(self, behaviour: str | None = None) -> list[Experience]:
        with self._lock:
            kept = list(self._experiences)
        return [e for e in kept if behaviour is None or e.behaviour == behaviour]
