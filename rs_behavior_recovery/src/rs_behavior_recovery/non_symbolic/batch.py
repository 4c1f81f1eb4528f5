"""The non-symbolic learner for ``R`` independent runs of an experiment (thesis 5.5, 3.7).

Every run has its own experience: per attempt the situation met, the solution taken and
its reward. A decision gathers each run's dissimilarities from the situation distances,
orders them (ties: older experience first) and applies the same selection and
exploration as the robot's :class:`~.learner.NonSymbolicLearner`, vectorised over runs.
All runs of a batch hold the same number of experiences, so one ``(R, N)`` step serves
them all. Given the ground-truth states, it also measures how much of the selection
belongs to the failure's own state (the limit of appendix A noted in SPEC 6).
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from rs_behavior_recovery.ground_truth.exploration import Exploration, Selection
from rs_behavior_recovery.non_symbolic.selection import (
    Cutoffs,
    ExperienceSelector,
    SortedExperience,
    selected_arms,
)
from rs_behavior_recovery.non_symbolic.situations import SituationDistances
from rs_behavior_recovery.solutions import SOLUTIONS


@dataclasses.dataclass(frozen=True)
class BatchChoice:
    """One decision per run, and the selection it was based on."""

    selection: Selection
    cutoffs: Cutoffs
    own_selected: np.ndarray
    """(R,) selected experiences of the failure's own state (-1 without states)."""
    own_stored: np.ndarray
    """(R,) stored experiences of the failure's own state (-1 without states)."""


class NonSymbolicBatch:
    """Experience-based recovery for ``n_runs`` runs over a dataset's situations."""

    def __init__(
        self,
        distances: SituationDistances,
        selector: ExperienceSelector,
        exploration: Exploration,
        n_runs: int = 1,
        n_actions: int = len(SOLUTIONS),
        random_state: Any = None,
    ) -> None:
        self.distances = distances
        self.selector = selector
        self.exploration = exploration
        self.n_runs = n_runs
        self.n_actions = n_actions
        self.random_state = random_state
        self.rng_ = np.random.default_rng(random_state)
        self.attempts_ = np.zeros(n_runs, dtype=np.int64)
        self.n_ = 0
        capacity = 256
        self.situation_ = np.zeros((n_runs, capacity), dtype=np.int64)
        self.state_ = np.full((n_runs, capacity), -1, dtype=np.int64)
        self.action_ = np.zeros((n_runs, capacity), dtype=np.int64)
        self.reward_ = np.zeros((n_runs, capacity))
        self.history_: list[BatchChoice] = []
        self.record = False
        """Keep every :class:`BatchChoice` in ``history_`` (for the own-share measurement)."""
        self._rows = np.arange(n_runs)[:, None]

    # -- the runner's interface (rs_exp.learners.BatchLearner) ---------------------------
    def choose(self, states: np.ndarray | None, situations: np.ndarray) -> np.ndarray:
        return self.decide(situations, states).selection.action

    def learn(
        self,
        states: np.ndarray | None,
        situations: np.ndarray,
        actions: np.ndarray,
        rewards: np.ndarray,
    ) -> None:
        """Store each run's experience (4.4); one attempt passes."""
        learns = self.exploration.learns(self.attempts_)
        if learns.any() and not learns.all():
            raise ValueError("all runs of a batch must learn at the same attempts")
        if learns.all():
            if self.n_ == self.situation_.shape[1]:
                self._grow()
            n = self.n_
            self.situation_[:, n] = situations
            self.state_[:, n] = -1 if states is None else states
            self.action_[:, n] = actions
            self.reward_[:, n] = rewards
            self.n_ += 1
        self.attempts_ += 1

    # -- deciding ------------------------------------------------------------------------
    def decide(
        self,
        situations: np.ndarray,
        states: np.ndarray | None = None,
        available: np.ndarray | None = None,
    ) -> BatchChoice:
        """A solution per run for the failure in dataset situation ``situations[r]``."""
        n = self.n_
        distance = np.take_along_axis(
            self.distances.rows(situations), self.situation_[:, :n], axis=1
        )
        order = np.argsort(distance, axis=1, kind="stable")  # 5.2
        experience = SortedExperience.complete(
            np.take_along_axis(distance, order, axis=1),
            self.action_[self._rows, order],
            self.reward_[self._rows, order],
            self.n_actions,
        )
        cutoffs = self.selector.cutoffs(experience)  # 5.3, 5.4, app. A
        arms = selected_arms(experience, cutoffs.k)  # app. A step 8
        selection = self.exploration.select(arms, self.attempts_, self.rng_, available)
        own_selected = own_stored = np.full(self.n_runs, -1)
        if states is not None:
            own = self.state_[:, :n] == np.asarray(states)[:, None]
            own_stored = own.sum(axis=1)
            taken = np.arange(n)[None, :] < cutoffs.k[:, None]
            own_selected = (own[self._rows, order] & taken).sum(axis=1)
        choice = BatchChoice(selection, cutoffs, own_selected, own_stored)
        if self.record:
            self.history_.append(choice)
        return choice

    def _grow(self) -> None:
        capacity = 2 * self.situation_.shape[1]
        for name in ("situation_", "state_", "action_", "reward_"):
            old = getattr(self, name)
            new = np.zeros((self.n_runs, capacity), dtype=old.dtype)
            new[:, : old.shape[1]] = old
            setattr(self, name, new)
