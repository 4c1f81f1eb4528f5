"""The recoverer interface: choose a solution for a failure, learn from its reward.

A recoverer sees a :class:`FailureContext` (what failed, with which options, and what
was observed) and returns a :class:`Decision`. After the chosen solution ran, the
architecture calls :meth:`Recoverer.learn` with the reward of thesis 4.2. The brain,
the live robot and the 1000-run experiments all go through this interface.
"""

from __future__ import annotations

import abc
import dataclasses
import numbers
from typing import Any, Mapping, Sequence

import numpy as np


@dataclasses.dataclass(frozen=True)
class FailureContext:
    """Everything a recoverer may look at when a behaviour fails."""

    behaviour: str
    """Name of the failing behaviour, e.g. ``enter_room``."""
    options: Sequence[str]
    """Names of the solutions the behaviour declares, e.g. ``("continue", "push", ...)``."""
    parameters: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    """The failing behaviour's configuration parameters."""
    label: str | None = None
    """Ground-truth failure state, when one is known (the ground-truth recoverer needs it)."""
    observation: Any = None
    """The failure's observation for recoverers that recognise it themselves."""
    stamp: float = 0.0
    """Time of the failure in seconds."""


@dataclasses.dataclass(frozen=True)
class Decision:
    """A recoverer's choice: one of the context's options, and why."""

    solution: str
    explanation: str = ""
    state: str = ""
    """The failure state the recoverer believes it is in (for statistics and logs)."""


class Recoverer(abc.ABC):
    """Chooses a recovery solution for a failure and learns from the outcome."""

    @abc.abstractmethod
    def choose(self, context: FailureContext) -> Decision:
        """Pick one of ``context.options``."""

    @abc.abstractmethod
    def learn(self, context: FailureContext, decision: Decision, reward: float) -> None:
        """Credit ``decision`` in ``context`` with ``reward`` (thesis 4.2)."""

    def statistics(self) -> list[tuple[str, str, int, float, float]]:
        """What was learned: ``(state, solution, count, mean_reward, std_reward)`` rows."""
        return []


def choice_generator(random_state: Any, attempt: int) -> np.random.Generator:
    """The random generator of a live recoverer's choice after ``attempt`` learned attempts.

    With an integer seed, a choice's randomness depends on the seed and on how many
    attempts were learned from, not on the draws made before: a brain restarted from its
    stored experience (replayed through :meth:`Recoverer.learn`) makes exactly the choices
    the uninterrupted brain makes. Without a seed every choice draws fresh entropy.
    """
    if isinstance(random_state, numbers.Integral):
        return np.random.default_rng([int(random_state), int(attempt)])
    if isinstance(random_state, np.random.Generator):
        return random_state
    return np.random.default_rng()
