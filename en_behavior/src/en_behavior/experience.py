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
from collections.abc import Iterable, Iterator, Mapping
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
    advised: bool = False
    """Whether the solution was a person's advice (a heard command), not the recoverer's
    choice; the recoverer learns from it all the same."""


@dataclasses.dataclass(frozen=True)
class Summary:
    """Totals over a set of experiences."""

    attempts: int
    successes: int
    mean_reward: float


def best_solutions(experiences: Iterable[Experience]) -> dict[str, tuple[str, int, float] | None]:
    """Per failure state (in the order first met), the solution with the highest mean
    reward as ``(solution, tries, mean reward)``; ``None`` where no attempt resolved the
    failure (every mean reward 0). A tie goes to the solution tried first."""
    rewards: dict[str, dict[str, list[float]]] = {}
    for experience in experiences:
        by_solution = rewards.setdefault(experience.state, {})
        by_solution.setdefault(experience.solution, []).append(experience.reward)
    best: dict[str, tuple[str, int, float] | None] = {}
    for state, by_solution in rewards.items():
        means = {solution: sum(r) / len(r) for solution, r in by_solution.items()}
        solution = max(means, key=means.__getitem__)
        tries, reward = len(by_solution[solution]), means[solution]
        best[state] = (solution, tries, reward) if reward > 0 else None
    return best


def describe(experiences: Iterable[Experience]) -> str:
    """One line on what ``experiences`` amount to, for the log at the end of a run, e.g.
    ``"3 attempts, 1 resolved, mean reward 0.0314; best by mean reward: ball: push
    (1 try, 0.0943); box: none resolved (2 attempts)"``."""
    kept = list(experiences)
    if not kept:
        return "no attempts"
    resolved = sum(1 for experience in kept if experience.success)
    mean = sum(experience.reward for experience in kept) / len(kept)
    per_state = []
    for state, best in best_solutions(kept).items():
        if best is None:
            n = sum(1 for experience in kept if experience.state == state)
            per_state.append(f"{state}: none resolved ({_count(n, 'attempt')})")
        else:
            solution, tries, reward = best
            per_state.append(f"{state}: {solution} ({_count(tries, 'try')}, {reward:.4f})")
    return (
        f"{_count(len(kept), 'attempt')}, {resolved} resolved, mean reward {mean:.4f}; "
        f"best by mean reward: {'; '.join(per_state)}"
    )


def _count(n: int, noun: str) -> str:
    plural = "tries" if noun == "try" else f"{noun}s"
    return f"{n} {noun if n == 1 else plural}"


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
