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
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any

import numpy as np


@dataclasses.dataclass(frozen=True)
class FailureStatus:
    """How a remote server said a goal failed (an actionlib goal's terminal state)."""

    outcome: str
    """``aborted``, ``rejected``, ``lost`` or ``timeout``."""
    text: str = ""
    """The server's status text, e.g. ``blocked by a person``."""
    code: int | None = None
    """The outcome code of the action's result, where its result has one."""

    @property
    def state(self) -> str:
        """The failure state this status stands for: ``aborted: blocked by a person``,
        with `` (code 3)`` where the result has an outcome code."""
        text = f"{self.outcome}: {self.text}" if self.text else self.outcome
        return text if self.code is None else f"{text} (code {self.code})"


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
    status: FailureStatus | None = None
    """What the failed server said, for a failure of a remote action; None otherwise."""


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

    def remembered(self, context: FailureContext) -> str:
        """Words for an experience store to keep beside its own text of the context's
        observation, from which :meth:`learn` learns the context again after a restart
        (the stored text split at spaces is the replayed observation); empty: none."""
        return ""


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


class SolutionNames:
    """A live recoverer's solution names and the action indices of its learner.

    The solutions of the thesis come first, in the order of ``SOLUTIONS``; a behaviour may
    declare others, which get the next index while ``grow`` adds an action to the learner.
    """

    def __init__(self, names: Sequence[str], grow: Callable[[], Any]) -> None:
        self._names = list(names)
        self._grow = grow

    def index(self, name: str) -> int:
        """The action index of ``name``, new ones appended."""
        if name not in self._names:
            self._names.append(name)
            self._grow()
        return self._names.index(name)

    def available(self, options: Sequence[str]) -> np.ndarray:
        """A mask over the actions: which of them ``options`` declares."""
        if not options:
            raise ValueError("the failing behaviour declares no options")
        indices = [self.index(name) for name in options]
        mask = np.zeros(len(self._names), dtype=bool)
        mask[indices] = True
        return mask

    def __getitem__(self, action: int) -> str:
        return self._names[action]

    def __len__(self) -> int:
        return len(self._names)

    def __iter__(self) -> Iterator[str]:
        return iter(self._names)

    def __contains__(self, name: object) -> bool:
        return name in self._names
