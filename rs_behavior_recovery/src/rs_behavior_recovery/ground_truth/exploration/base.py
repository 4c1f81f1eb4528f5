"""What every exploration scheme shares: the selection result and greedy choice (thesis 4.3).

A scheme sees batched statistics, arrays ``(R, A)`` for ``R`` independent runs and ``A``
actions (the current failure state of each run), and returns one action per run. All
randomness comes from the generator it is given, and every call draws the same amount
of it whatever the statistics, so that a seed fixes the whole run.
"""

from __future__ import annotations

import abc
import dataclasses
import enum
from typing import ClassVar

import numpy as np

from rs_behavior_recovery.ground_truth.action_values import ArmStatistics


class ExplorationScheme(enum.Enum):
    """The exploration schemes of thesis 4.3 (SPEC 5)."""

    NAIVE = "naive"
    """Uniformly random for the first N attempts of a run, then greedy (4.3.1)."""
    EGREEDY = "egreedy"
    """Random with probability epsilon, else untried actions first, else greedy (4.3.2)."""
    INTERVAL_ESTIMATION = "ie"
    """Highest upper bound of the confidence interval of the mean reward (4.3.3)."""


class Reason(enum.Enum):
    """Why a scheme picked an action (the robot's explanation)."""

    GREEDY = "greedy"
    """It has the highest mean reward so far."""
    RANDOM = "random"
    """A uniformly random exploration step."""
    UNTRIED = "untried"
    """It was never tried in this failure state."""
    UPPER_BOUND = "upper_bound"
    """It has the highest upper confidence bound of the mean reward."""


REASONS: tuple[Reason, ...] = tuple(Reason)
"""Order of the reason codes in :attr:`Selection.reason`."""


@dataclasses.dataclass(frozen=True)
class Selection:
    """One action per run, with the reason code (index into ``REASONS``) and its score."""

    action: np.ndarray
    reason: np.ndarray
    score: np.ndarray
    """Mean reward (greedy), upper bound (IE) or NaN (random, untried)."""

    def reason_of(self, run: int = 0) -> Reason:
        return REASONS[int(self.reason[run])]


def code(reason: Reason) -> int:
    """The integer code of ``reason`` in :attr:`Selection.reason`."""
    return REASONS.index(reason)


def random_choice(mask: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Per row, one column index drawn uniformly among the ``True`` entries of ``mask``."""
    keys = np.where(mask, rng.random(mask.shape), -1.0)
    return keys.argmax(axis=1)


def greedy(scores: np.ndarray, available: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Per row, the available column with the highest score; ties break uniformly at random."""
    masked = np.where(available, scores, -np.inf)
    best = masked.max(axis=1, keepdims=True)
    return random_choice(available & (masked == best), rng)


def take(values: np.ndarray, columns: np.ndarray) -> np.ndarray:
    """``values[r, columns[r]]`` for every row ``r``."""
    return np.take_along_axis(values, columns[:, None], axis=1)[:, 0]


class Exploration(abc.ABC):
    """An exploration scheme: picks one action per run from its statistics."""

    scheme: ClassVar[ExplorationScheme]

    @abc.abstractmethod
    def select(
        self,
        arms: ArmStatistics,
        attempt: np.ndarray,
        rng: np.random.Generator,
        available: np.ndarray | None = None,
    ) -> Selection:
        """Pick an action per run.

        ``arms`` holds the (R, A) statistics of each run's current state, ``attempt[r]`` the
        number of attempts run ``r`` made before this one, and ``available`` (R, A) which
        actions the failing behaviour offers (all, if ``None``).
        """

    def learns(self, attempt: np.ndarray) -> np.ndarray:
        """Whether each run still learns from the reward of attempt ``attempt[r]``."""
        return np.ones(np.shape(attempt), dtype=bool)


def all_available(arms: ArmStatistics, available: np.ndarray | None) -> np.ndarray:
    """The availability mask, all ``True`` by default; every row needs one action."""
    if available is None:
        return np.ones(arms.count.shape, dtype=bool)
    available = np.asarray(available, dtype=bool)
    if not available.any(axis=1).all():
        raise ValueError("every run needs at least one available action")
    return available
