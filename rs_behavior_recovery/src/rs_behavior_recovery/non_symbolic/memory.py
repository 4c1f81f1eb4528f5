"""The robot's experience (thesis 4.4) as growable arrays, searched by dissimilarity (5.2).

Each experience is the failure's feature vector (5.1), the solution taken and its reward
(4.2). Features are stored as ``float32`` rows of a preallocated array whose capacity
doubles when full, so adding is amortised O(1) and a query is one pass over memory.

A query computes every Euclidean distance (the dissimilarity of 5.2), because appendix A
compares windows with the mean over all experience. With N = 10,000 that pass dominates
a decision, so it uses ``|x|^2 - 2 x.q + |q|^2`` in ``float32`` (one matrix-vector pass
over rows stored relative to a fixed centre, which keeps the cancellation small), then
recomputes the nearest candidates from their differences (no cancellation) before
ordering them.
"""

from __future__ import annotations

import os

import numpy as np

from rs_behavior_recovery.non_symbolic.selection import SortedExperience
from rs_util.atomic_files import atomic_output


class ExperienceMemory:
    """Feature vectors, actions and rewards of every stored recovery attempt."""

    def __init__(self, n_features: int, n_actions: int, capacity: int = 1024) -> None:
        if n_features < 1 or n_actions < 1 or capacity < 1:
            raise ValueError("need n_features, n_actions and capacity >= 1")
        self.n_features = n_features
        self.n_actions = n_actions
        self.n_ = 0
        self.centre_: np.ndarray | None = None
        self.max_sq_norm_ = 0.0
        self._rows = np.empty((capacity, n_features), dtype=np.float32)
        self._sq_norm = np.empty(capacity, dtype=np.float32)
        self._action = np.empty(capacity, dtype=np.int64)
        self._reward = np.empty(capacity, dtype=np.float64)
        self.count_total_ = np.zeros(n_actions, dtype=np.int64)
        self.reward_total_ = np.zeros(n_actions)

    # -- storing -------------------------------------------------------------------------
    def add(self, features: np.ndarray, action: int, reward: float) -> None:
        """Store one experience."""
        if not 0 <= action < self.n_actions:
            raise IndexError(f"action {action} outside 0..{self.n_actions - 1}")
        if self.centre_ is None:
            # The first vector is the centre: all later ones are rows relative to it.
            self.centre_ = np.asarray(features, dtype=np.float64).copy()
        if self.n_ == self._rows.shape[0]:
            self._grow()
        row = (np.asarray(features, dtype=np.float64) - self.centre_).astype(np.float32)
        self._rows[self.n_] = row
        self._sq_norm[self.n_] = row @ row
        self.max_sq_norm_ = max(self.max_sq_norm_, float(self._sq_norm[self.n_]))
        self._action[self.n_] = action
        self._reward[self.n_] = reward
        self.count_total_[action] += 1
        self.reward_total_[action] += reward
        self.n_ += 1

    def add_action(self) -> int:
        """A new action column (a behaviour declared a new solution); returns its index."""
        self.count_total_ = np.append(self.count_total_, 0)
        self.reward_total_ = np.append(self.reward_total_, 0.0)
        self.n_actions += 1
        return self.n_actions - 1

    # -- reading -------------------------------------------------------------------------
    @property
    def actions(self) -> np.ndarray:
        return self._action[: self.n_]

    @property
    def rewards(self) -> np.ndarray:
        return self._reward[: self.n_]

    def features(self) -> np.ndarray:
        """The stored feature vectors, (N, F) ``float64`` (a copy)."""
        if self.centre_ is None:
            return np.empty((0, self.n_features))
        return self._rows[: self.n_].astype(np.float64) + self.centre_

    def squared_distances(self, query: np.ndarray) -> np.ndarray:
        """Approximate squared Euclidean distances to every experience (float32), (N,)."""
        q = self._relative(query)
        squared = self._sq_norm[: self.n_] - 2.0 * np.einsum("ij,j->i", self._rows[: self.n_], q)
        squared += q @ q
        return np.maximum(squared, 0.0, out=squared)

    def nearest(
        self, query: np.ndarray, prefix: int, squared: np.ndarray | None = None
    ) -> tuple[np.ndarray, SortedExperience]:
        """The ``prefix`` most similar experiences in order: their indices and arrays.

        Ties keep the order of storage (older first). The totals cover all experience.
        ``squared`` are this query's :meth:`squared_distances`, if already computed.
        """
        n = self.n_
        if n == 0:
            empty = np.empty((1, 0))
            return np.empty(0, dtype=np.int64), SortedExperience(
                empty,
                empty.astype(np.int64),
                empty,
                np.zeros(1, dtype=np.int64),
                np.zeros(1),
                self.count_total_[None].copy(),
                self.reward_total_[None].copy(),
            )
        if squared is None:
            squared = self.squared_distances(query)
        if prefix >= n:
            candidates = np.arange(n)
        else:
            # Every experience that could be among the nearest ``prefix`` given the float32
            # error of the pass (bounded far above it by the margin), in storage order.
            bound = np.partition(squared, prefix - 1)[prefix - 1]
            candidates = np.flatnonzero(squared <= bound + self._margin(query))
        exact = self._exact(query, candidates)
        order = np.argsort(exact, kind="stable")[:prefix]
        index = candidates[order]
        total = float(
            np.sqrt(squared).sum(dtype=np.float64)
            - np.sqrt(squared[candidates]).sum(dtype=np.float64)
            + exact.sum()
        )
        experience = SortedExperience(
            exact[order][None],
            self._action[index][None],
            self._reward[index][None],
            np.array([n]),
            np.array([total]),
            self.count_total_[None].copy(),
            self.reward_total_[None].copy(),
        )
        return index, experience

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the experience to an ``.npz`` file: ``features``, ``actions``, ``rewards``."""
        path = os.fspath(path)
        path = path if path.endswith(".npz") else f"{path}.npz"  # as numpy names it
        with atomic_output(path, "wb") as stream:
            np.savez_compressed(
                stream, features=self.features(), actions=self.actions, rewards=self.rewards
            )

    @classmethod
    def load(cls, path: str | os.PathLike[str], n_actions: int = 1) -> ExperienceMemory:
        """The experience written by :meth:`save`."""
        with np.load(path) as data:
            return cls.from_arrays(data["features"], data["actions"], data["rewards"], n_actions)

    @classmethod
    def from_arrays(
        cls, features: np.ndarray, actions: np.ndarray, rewards: np.ndarray, n_actions: int = 1
    ) -> ExperienceMemory:
        """A memory holding the given experiences; at least ``n_actions`` actions."""
        n_actions = max(n_actions, int(np.max(actions, initial=-1)) + 1)
        memory = cls(np.shape(features)[1], n_actions, capacity=max(len(actions), 1))
        for x, a, r in zip(features, actions, rewards, strict=True):
            memory.add(x, int(a), float(r))
        return memory

    # -- internals -----------------------------------------------------------------------
    def _relative(self, query: np.ndarray) -> np.ndarray:
        # An empty memory has no centre yet; its distances are empty whatever the query.
        centre: float | np.ndarray = 0.0 if self.centre_ is None else self.centre_
        return (np.asarray(query, dtype=np.float64) - centre).astype(np.float32)

    def _exact(self, query: np.ndarray, index: np.ndarray) -> np.ndarray:
        """Distances from differences (no cancellation), summed in float64."""
        difference = self._rows[index] - self._relative(query)
        return np.sqrt(np.einsum("ij,ij->i", difference, difference, dtype=np.float64))

    def _margin(self, query: np.ndarray) -> float:
        """A bound on the float32 error of a squared distance, about 100 times too large."""
        q = self._relative(query)
        return 1e-5 * (self.max_sq_norm_ + float(q @ q) + 1e-3)

    def _grow(self) -> None:
        capacity = 2 * self._rows.shape[0]
        self._rows = _resized(self._rows, capacity)
        self._sq_norm = _resized(self._sq_norm, capacity)
        self._action = _resized(self._action, capacity)
        self._reward = _resized(self._reward, capacity)


def _resized(array: np.ndarray, capacity: int) -> np.ndarray:
    out = np.empty((capacity, *array.shape[1:]), dtype=array.dtype)
    out[: array.shape[0]] = array
    return out
