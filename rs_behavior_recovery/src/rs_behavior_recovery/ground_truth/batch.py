"""Ground-truth failure recovery (thesis chapter 4): a k-armed bandit per known failure state.

The robot is told the failure state as a label, so learning reduces to one bandit per
state over the recovery solutions, explored by a scheme of thesis 4.3.

:class:`GroundTruthBatch` is the algorithm, vectorised over ``R`` independent runs: the
1000-run experiments run it directly. :class:`GroundTruthRecoverer` is the live robot's
:class:`~rs_behavior_recovery.recoverer.Recoverer`, a thin ``R = 1`` wrapper around the
same batch object that maps labels and option names to indices.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from rs_behavior_recovery.ground_truth.action_values import ActionValueTable
from rs_behavior_recovery.ground_truth.exploration import (
    Exploration,
    ExplorationConfig,
    Selection,
)
from rs_behavior_recovery.solutions import SOLUTIONS


@dataclasses.dataclass(frozen=True)
class GroundTruthConfig:
    """Settings of the ground-truth recoverer (``config/ground_truth.yaml`` holds the same)."""

    exploration: ExplorationConfig = dataclasses.field(default_factory=ExplorationConfig)


class GroundTruthBatch:
    """The ground-truth learner for ``n_runs`` independent runs.

    Each run has its own action-value table and attempt counter; all runs share the random
    generator seeded by ``random_state``, so a seed fixes the whole batch.
    """

    def __init__(
        self,
        exploration: Exploration,
        n_runs: int = 1,
        n_actions: int = len(SOLUTIONS),
        random_state: Any = None,
    ) -> None:
        self.exploration = exploration
        self.n_runs = n_runs
        self.n_actions = n_actions
        self.random_state = random_state
        self.table_ = ActionValueTable(n_runs, n_actions)
        self.attempts_ = np.zeros(n_runs, dtype=np.int64)
        self.rng_ = np.random.default_rng(random_state)

    def choose(self, states: np.ndarray, available: np.ndarray | None = None) -> Selection:
        """One action per run for the failure state ``states[r]`` of each run ``r``."""
        states = np.asarray(states, dtype=np.int64)
        self.table_.ensure_states(int(states.max(initial=-1)) + 1)
        arms = self.table_.arms(states)
        return self.exploration.select(arms, self.attempts_, self.rng_, available)

    def learn(self, states: np.ndarray, actions: np.ndarray, rewards: np.ndarray) -> None:
        """Credit each run's action with its reward (thesis 4.2, 4.4); one attempt passes."""
        states = np.asarray(states, dtype=np.int64)
        self.table_.ensure_states(int(states.max(initial=-1)) + 1)
        self.table_.update(states, actions, rewards, mask=self.exploration.learns(self.attempts_))
        self.attempts_ += 1

    def add_action(self) -> int:
        """Append an action for every run (a behaviour declared a new solution)."""
        self.n_actions += 1
        return self.table_.add_action()
