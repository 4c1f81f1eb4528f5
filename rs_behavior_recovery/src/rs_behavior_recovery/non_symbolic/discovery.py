"""Failure states discovered from the snapshots alone, and action values per state.

With features that nearly identify a failure's state (:mod:`.hue_depth`: the nearest
other snapshot has the same state 98% of the time), the recoverer can do what the
ground-truth recoverer does without being told the state. Each stored snapshot carries
the number of the state it was put in. A new failure joins the state of its nearest
stored snapshot when that lies within ``radius`` (Euclidean, 5.2); otherwise it opens a
new state. States are sets of snapshots chained by near neighbours, so a state may be
long (the same object nearer or farther) as long as it is dense.

The action values are those of chapter 4, per discovered state: count, mean and spread
of every solution's rewards in the state, chosen by the exploration scheme (interval
estimation by default): a new state has every solution untried, and no selection floor
hides what was tried. :class:`DiscoveryBatch` runs ``R`` runs of an experiment over a
dataset's situations; :class:`DiscoveryLearner` is the robot's (``R = 1``). Both call
:func:`discovered_states`, so the two paths decide alike.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rs_behavior_recovery.ground_truth.action_values import ArmStatistics
from rs_behavior_recovery.ground_truth.batch import GroundTruthBatch
from rs_behavior_recovery.ground_truth.exploration import Exploration, Selection
from rs_behavior_recovery.non_symbolic.kin import StateParents, nearest_states
from rs_behavior_recovery.non_symbolic.memory import ExperienceMemory
from rs_behavior_recovery.non_symbolic.situations import SituationDistances
from rs_behavior_recovery.solutions import SOLUTIONS


def neighbour_arms(
    distance: np.ndarray, actions: np.ndarray, rewards: np.ndarray, k: int, n_actions: int
) -> ArmStatistics:
    """Counts, sums and sums of squares per action of each run's ``k`` nearest snapshots."""
    k = min(k, distance.shape[1])
    counts = np.zeros((distance.shape[0], n_actions), dtype=np.int64)
    if k == 0:
        return ArmStatistics(counts, np.zeros(counts.shape), np.zeros(counts.shape))
    nearest = np.argsort(distance, axis=1, kind="stable")[:, :k]  # ties: the older first
    action = np.take_along_axis(actions, nearest, axis=1)
    reward = np.take_along_axis(rewards, nearest, axis=1)
    onehot = action[:, :, None] == np.arange(n_actions)
    return ArmStatistics(
        onehot.sum(axis=1),
        (onehot * reward[:, :, None]).sum(axis=1),
        (onehot * reward[:, :, None] ** 2).sum(axis=1),
    )


def pooled(a: ArmStatistics, b: ArmStatistics) -> ArmStatistics:
    """The statistics of two sets of rewards together."""
    return ArmStatistics(a.count + b.count, a.total + b.total, a.total_sq + b.total_sq)


def discovered_states(
    distance: np.ndarray, states: np.ndarray, n_states: np.ndarray, radius: float
) -> tuple[np.ndarray, np.ndarray]:
    """The state of each run's failure, and whether it is new: arrays (R,).

    ``distance`` (R, N) from the failure to every stored snapshot, ``states`` (R, N) their
    states, ``n_states`` (R,) the states each run has discovered. The nearest snapshot
    (ties: the older) within ``radius`` gives its state; none gives state ``n_states[r]``.
    """
    if distance.shape[1] == 0:
        return np.asarray(n_states).copy(), np.ones(distance.shape[0], dtype=bool)
    nearest = np.argmin(distance, axis=1)
    rows = np.arange(distance.shape[0])
    new = distance[rows, nearest] > radius
    return np.where(new, n_states, states[rows, nearest]), new


class DiscoveryBatch:
    """Discovered states and their action values for ``n_runs`` runs over the situations."""

    def __init__(
        self,
        distances: SituationDistances,
        exploration: Exploration,
        radius: float,
        n_runs: int = 1,
        n_actions: int = len(SOLUTIONS),
        random_state: Any = None,
        pool_k: int = 0,
    ) -> None:
        self.distances = distances
        self.radius = radius
        self.pool_k = pool_k
        self.n_actions = n_actions
        self.action_ = np.zeros((n_runs, 256), dtype=np.int64)
        self.reward_ = np.zeros((n_runs, 256))
        self.n_runs = n_runs
        self.values_ = GroundTruthBatch(exploration, n_runs, n_actions, random_state)
        self.n_ = 0
        self.situation_ = np.zeros((n_runs, 256), dtype=np.int64)
        self.state_ = np.zeros((n_runs, 256), dtype=np.int64)
        self.n_states_ = np.zeros(n_runs, dtype=np.int64)
        self.last_state_: np.ndarray | None = None
        self.parents_ = StateParents(n_runs)
        self.last_parent_ = np.full(n_runs, -1, dtype=np.int64)
        """Each run's parent of its last state (:mod:`.kin`): the nearest snapshot's state
        when the state is new, else the one recorded when it was."""

    @property
    def rng_(self) -> np.random.Generator:
        return self.values_.rng_

    @rng_.setter
    def rng_(self, rng: np.random.Generator) -> None:
        self.values_.rng_ = rng

    # -- the runner's interface (rs_exp.learners.BatchLearner) ---------------------------
    def choose(self, states: np.ndarray | None, situations: np.ndarray) -> np.ndarray:
        return self.decide(situations).action

    def decide(self, situations: np.ndarray, available: np.ndarray | None = None) -> Selection:
        """A solution per run for the failure in dataset situation ``situations[r]``."""
        arms = self.state_arms(situations)
        values = self.values_
        return values.exploration.select(arms, values.attempts_, values.rng_, available)

    def state_arms(self, situations: np.ndarray) -> ArmStatistics:
        """The action values of each run's discovered state (kept for :meth:`learn`)."""
        distance = np.take_along_axis(
            self.distances.rows(situations), self.situation_[:, : self.n_], axis=1
        )
        stored = self.state_[:, : self.n_]
        state, new = discovered_states(distance, stored, self.n_states_, self.radius)
        self.last_parent_ = np.where(new, nearest_states(distance, stored), self.parents_.of(state))
        self.last_state_ = state
        values = self.values_
        values.table_.ensure_states(int(state.max(initial=-1)) + 1)
        arms = values.table_.arms(state)
        if self.pool_k:
            n = self.n_
            arms = pooled(
                arms,
                neighbour_arms(
                    distance, self.action_[:, :n], self.reward_[:, :n], self.pool_k, self.n_actions
                ),
            )
        return arms

    def parent_arms(self) -> tuple[np.ndarray, ArmStatistics]:
        """Whether each run's last state has a parent, and the parent's action values."""
        parent, state = self.last_parent_, self.last_state_
        if state is None:
            raise RuntimeError("parent_arms follows a decision")
        has = parent >= 0
        return has, self.values_.table_.arms(np.where(has, parent, state))

    def learn(
        self,
        states: np.ndarray | None,
        situations: np.ndarray,
        actions: np.ndarray,
        rewards: np.ndarray,
    ) -> None:
        """Store each run's snapshot in its discovered state and credit the state's action."""
        state = self.last_state_
        if state is None:
            raise RuntimeError("learn follows a decision")
        if self.n_ == self.situation_.shape[1]:
            for name in ("situation_", "state_", "action_", "reward_"):
                old = getattr(self, name)
                setattr(self, name, np.concatenate([old, np.zeros_like(old)], axis=1))
        self.situation_[:, self.n_] = situations
        self.state_[:, self.n_] = state
        self.action_[:, self.n_] = actions
        self.reward_[:, self.n_] = rewards
        self.n_ += 1
        self.parents_.record(state, self.last_parent_, state >= self.n_states_)
        self.n_states_ = np.maximum(self.n_states_, state + 1)
        self.values_.learn(state, actions, rewards)
        self.last_state_ = None


class DiscoveryLearner:
    """The robot's discovered states: its snapshots in memory, each with its state."""

    def __init__(
        self,
        exploration: Exploration,
        radius: float,
        n_features: int,
        n_actions: int,
        random_state: Any = None,
        pool_k: int = 0,
    ) -> None:
        self.radius = radius
        self.pool_k = pool_k
        self.n_features = n_features
        self.memory_ = ExperienceMemory(n_features, n_actions)
        self.values_ = GroundTruthBatch(exploration, 1, n_actions, random_state)
        self.state_ = np.zeros(1024, dtype=np.int64)
        self.n_states_ = 0
        self.parents_ = StateParents(1)

    @property
    def attempts(self) -> int:
        return int(self.values_.attempts_[0])

    def state_of(self, features: np.ndarray) -> tuple[int, bool, float]:
        """The discovered state of a snapshot, whether it is new, and the nearest distance."""
        state, new, distance, _ = self.place(features)
        return state, new, distance

    def place(self, features: np.ndarray) -> tuple[int, bool, float, int]:
        """:meth:`state_of`, and the state's parent (:mod:`.kin`; -1: none)."""
        n = self.memory_.n_
        if n == 0:
            return self.n_states_, True, np.inf, -1
        index, experience = self.memory_.nearest(features, 1)
        distance = experience.distance[:, :1]
        stored = self.state_[index[:1]][None]
        state, new = discovered_states(distance, stored, np.array([self.n_states_]), self.radius)
        parent = nearest_states(distance, stored) if new[0] else self.parents_.of(state)
        return int(state[0]), bool(new[0]), float(distance[0, 0]), int(parent[0])

    def parent_arms(self, state: int, parent: int) -> tuple[np.ndarray, ArmStatistics]:
        """Whether ``state`` has a ``parent`` (:meth:`place`), and the parent's values."""
        table = self.values_.table_
        table.ensure_states(max(state, parent) + 1)
        has = np.array([parent >= 0])
        return has, table.arms(np.array([parent if parent >= 0 else state]))

    def arms(self, features: np.ndarray, state: int) -> ArmStatistics:
        """The action values of ``state``, pooled with the ``pool_k`` nearest snapshots."""
        values = self.values_
        values.table_.ensure_states(state + 1)
        arms = values.table_.arms(np.array([state]))
        memory = self.memory_
        if self.pool_k and memory.n_:
            _, nearest = memory.nearest(features, self.pool_k)
            arms = pooled(
                arms,
                neighbour_arms(
                    nearest.distance, nearest.action, nearest.reward, self.pool_k, memory.n_actions
                ),
            )
        return arms

    def choose(
        self, arms: ArmStatistics, available: np.ndarray | None, rng: np.random.Generator
    ) -> Selection:
        """The exploration scheme's choice among the action values ``arms`` (1, A)."""
        values = self.values_
        mask = None if available is None else np.asarray(available, dtype=bool)[None]
        return values.exploration.select(arms, values.attempts_, rng, mask)

    def learn(
        self, features: np.ndarray, state: int, action: int, reward: float, parent: int = -1
    ) -> None:
        """Store the snapshot in ``state`` (a new one with ``parent``, :meth:`place`) and
        credit the state's ``action``."""
        n = self.memory_.n_
        if n == self.state_.size:
            self.state_ = np.concatenate([self.state_, np.zeros_like(self.state_)])
        self.memory_.add(features, action, reward)
        self.state_[n] = state
        new = np.array([state >= self.n_states_])
        self.parents_.record(np.array([state]), np.array([parent]), new)
        self.n_states_ = max(self.n_states_, state + 1)
        self.values_.learn(np.array([state]), np.array([action]), np.array([reward]))

    def add_action(self) -> int:
        self.memory_.add_action()
        return self.values_.add_action()
