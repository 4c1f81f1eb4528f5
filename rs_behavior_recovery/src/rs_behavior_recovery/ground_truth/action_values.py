"""A vectorised action-value table for a batch of independent runs (thesis 4.2, 4.4).

Per (run, failure state, action) the table keeps the count ``n``, the sum and the sum of
squares of the rewards, which is all the exploration schemes of thesis 4.3 need (mean,
sample standard deviation, count). ``R`` runs learn side by side without sharing
anything; the live robot is the case ``R = 1``. States are added as they are first seen,
so the table grows along the state axis (and, for a behaviour that declares a new
solution, along the action axis).
"""

from __future__ import annotations

import dataclasses

import numpy as np


@dataclasses.dataclass(frozen=True)
class ArmStatistics:
    """The statistics of every action in the current state of each run: arrays ``(R, A)``."""

    count: np.ndarray
    total: np.ndarray
    total_sq: np.ndarray

    @property
    def mean(self) -> np.ndarray:
        """Mean reward; 0 for an action never tried (SPEC 5: it scores 0)."""
        return self.total / np.maximum(self.count, 1)

    @property
    def std(self) -> np.ndarray:
        """Sample standard deviation (ddof = 1); 0 for fewer than two rewards."""
        n = self.count
        variance = (self.total_sq - self.total**2 / np.maximum(n, 1)) / np.maximum(n - 1, 1)
        # Round-off can make a zero variance slightly negative.
        return np.where(n >= 2, np.sqrt(np.maximum(variance, 0.0)), 0.0)


class ActionValueTable:
    """Counts, sums and sums of squares of rewards per (run, state, action)."""

    def __init__(self, n_runs: int, n_actions: int, n_states: int = 0) -> None:
        if n_runs < 1 or n_actions < 1 or n_states < 0:
            raise ValueError("need n_runs >= 1, n_actions >= 1 and n_states >= 0")
        self.n_runs = n_runs
        self.n_actions = n_actions
        self.n_states = n_states
        capacity = max(n_states, 8)
        self._count = np.zeros((n_runs, capacity, n_actions), dtype=np.int64)
        self._total = np.zeros((n_runs, capacity, n_actions))
        self._total_sq = np.zeros((n_runs, capacity, n_actions))
        self._runs = np.arange(n_runs)

    # -- growing ---------------------------------------------------------------------------
    def ensure_states(self, n_states: int) -> None:
        """Make room for state indices ``0 .. n_states - 1`` (capacity doubles, amortised)."""
        if n_states > self._count.shape[1]:
            capacity = max(n_states, 2 * self._count.shape[1])
            grow = ((0, 0), (0, capacity - self._count.shape[1]), (0, 0))
            self._count = np.pad(self._count, grow)
            self._total = np.pad(self._total, grow)
            self._total_sq = np.pad(self._total_sq, grow)
        self.n_states = max(self.n_states, n_states)

    def add_action(self) -> int:
        """Append an action column (all runs, all states); returns its index."""
        grow = ((0, 0), (0, 0), (0, 1))
        self._count = np.pad(self._count, grow)
        self._total = np.pad(self._total, grow)
        self._total_sq = np.pad(self._total_sq, grow)
        self.n_actions += 1
        return self.n_actions - 1

    # -- reading and writing ---------------------------------------------------------------
    def arms(self, states: np.ndarray) -> ArmStatistics:
        """Statistics of all actions in state ``states[r]`` of each run ``r``: arrays (R, A)."""
        states = self._check(states)
        return ArmStatistics(
            self._count[self._runs, states].copy(),
            self._total[self._runs, states].copy(),
            self._total_sq[self._runs, states].copy(),
        )

    def update(
        self,
        states: np.ndarray,
        actions: np.ndarray,
        rewards: np.ndarray,
        mask: np.ndarray | None = None,
    ) -> None:
        """Add one reward per run: run ``r`` took ``actions[r]`` in ``states[r]``.

        Runs with ``mask[r] == False`` are left unchanged (a scheme that stopped learning).
        """
        states = self._check(states)
        actions = np.asarray(actions, dtype=np.int64)
        rewards = np.asarray(rewards, dtype=float)
        runs = self._runs
        if mask is not None:
            mask = np.asarray(mask, dtype=bool)
            runs, states, actions, rewards = runs[mask], states[mask], actions[mask], rewards[mask]
        # One entry per run, so the fancy-indexed in-place additions never collide.
        self._count[runs, states, actions] += 1
        self._total[runs, states, actions] += rewards
        self._total_sq[runs, states, actions] += rewards**2

    def count(self) -> np.ndarray:
        """Counts of all states: (R, S, A)."""
        return self._count[:, : self.n_states]

    def mean(self) -> np.ndarray:
        """Mean rewards of all states: (R, S, A), 0 where never tried."""
        return self._stats().mean

    def std(self) -> np.ndarray:
        """Sample standard deviations (ddof = 1) of all states: (R, S, A)."""
        return self._stats().std

    def _stats(self) -> ArmStatistics:
        s = self.n_states
        return ArmStatistics(self._count[:, :s], self._total[:, :s], self._total_sq[:, :s])

    def _check(self, states: np.ndarray) -> np.ndarray:
        states = np.asarray(states, dtype=np.int64)
        if states.shape != (self.n_runs,):
            raise ValueError(
                f"expected one state per run, shape ({self.n_runs},), got {states.shape}"
            )
        if states.size and (states.min() < 0 or states.max() >= self.n_states):
            raise IndexError(
                f"state index outside 0..{self.n_states - 1}; call ensure_states first"
            )
        return states
