"""One robot's non-symbolic learner: experience, selection, exploration (thesis 5, 4.3).

A decision orders the stored experience by dissimilarity to the failure (5.2), keeps the
``k`` most similar (5.3, 5.4, appendix A step 8) and lets the exploration scheme of 4.3
choose among the solutions by their rewards within that selection; a solution absent
from the selection counts as untried (SPEC 6). Learning stores the experience (4.4).
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from rs_behavior_recovery.ground_truth.action_values import ArmStatistics
from rs_behavior_recovery.ground_truth.exploration import Exploration, Selection
from rs_behavior_recovery.non_symbolic.memory import ExperienceMemory
from rs_behavior_recovery.non_symbolic.selection import (
    Cutoffs,
    ExperienceSelector,
    SortedExperience,
    selected_arms,
)


@dataclasses.dataclass(frozen=True)
class Choice:
    """A decision and what it was based on."""

    selection: Selection
    cutoffs: Cutoffs
    arms: ArmStatistics
    """Statistics of every solution among the selected experiences, (1, A)."""
    neighbours: np.ndarray
    """Memory indices of the selected experiences, most similar first."""
    experience: SortedExperience
    """The ordered experience the cut-offs were found in (at least the selected)."""


class NonSymbolicLearner:
    """Experience-based choice of a recovery solution for one robot (``R = 1``)."""

    def __init__(
        self,
        selector: ExperienceSelector,
        exploration: Exploration,
        n_features: int,
        n_actions: int,
        prefix: int = 128,
        random_state: Any = None,
    ) -> None:
        self.selector = selector
        self.exploration = exploration
        self.n_features = n_features
        self.n_actions = n_actions
        self.prefix = prefix
        self.random_state = random_state
        self.memory_ = ExperienceMemory(n_features, n_actions)
        self.rng_ = np.random.default_rng(random_state)
        self.attempts_ = np.zeros(1, dtype=np.int64)

    def choose(self, features: np.ndarray, available: np.ndarray | None = None) -> Choice:
        """A solution for the failure described by ``features`` (``available``: (A,))."""
        index, experience, cutoffs = self.neighbourhood(features)
        k = int(cutoffs.k[0])
        arms = selected_arms(experience, cutoffs.k)
        mask = None if available is None else np.asarray(available, dtype=bool)[None]
        selection = self.exploration.select(arms, self.attempts_, self.rng_, mask)
        return Choice(selection, cutoffs, arms, index[:k], experience)

    def neighbourhood(self, features: np.ndarray) -> tuple[np.ndarray, SortedExperience, Cutoffs]:
        """The ordered experience and the cut-offs: a prefix sort, longer only if needed."""
        prefix = self.prefix
        memory = self.memory_
        squared = memory.squared_distances(features) if memory.n_ else None
        while True:
            index, experience = memory.nearest(features, prefix, squared)
            cutoffs = self.selector.cutoffs(experience)
            if cutoffs.resolved.all() or prefix >= self.memory_.n_:
                return index, experience, cutoffs
            prefix *= 8

    def learn(self, features: np.ndarray, action: int, reward: float) -> None:
        """Store the experience (4.4), unless the scheme stopped learning; one attempt passes."""
        if self.exploration.learns(self.attempts_)[0]:
            self.memory_.add(features, action, reward)
        self.attempts_ += 1

    def add_action(self) -> int:
        """Append an action (a behaviour declared a new solution)."""
        self.n_actions += 1
        return self.memory_.add_action()
