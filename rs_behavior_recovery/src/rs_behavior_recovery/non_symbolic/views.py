"""Several views of a snapshot, each with its own discovered states; the best predictor decides.

The hue x depth vector (:mod:`.hue_depth`) splits by colour what only an object's shape
may decide, so its discovered states fragment and each fragment learns alone. Views of
the same vector, each coarser or narrower, generalise where the finer one splits:

- ``joint``: the hue x depth vector itself;
- ``depth``: the depth bins summed over the colour classes (shape and distance alone);
- ``hue``: the colour classes summed over the depth bins;
- ``near``: the hue x depth bins of the nearer three quarters of ``near_max`` (2.25 m),
  where the blocking object stands, without the distractors behind it;
- ``near_hue``: the colour classes of ``near``, summed over its depth bins;
- ``door``, ``door_depth``, ``door_hue``, ``door_near``, ``door_near_hue``: the same views
  of the second hue x depth vector of ``features.kind: hue_depth_doorway``, the near
  pixels that stand in front of the doorway (:mod:`.doorway`), without the distractors
  beside it that lie as near as the blocking concept.

A view sums shares, so each is the square root of the summed squares of the vector's
values. Every view discovers its states and keeps their action values as
:mod:`.discovery` does, with its own radius. Each view also predicts every outcome
before it is seen: the success probability (reward above 0) of the chosen solution in
its state, ``(successes + 1) / (tries + 2)`` (a Beta(1, 1) prior). Its running log-loss
on these predictions is a proper score; each decision uses the action values of the
view of the least loss so far (ties: the first listed); with ``kin``, a young state there
is guided by its kin (:mod:`.kin`). :class:`ViewsBatch` runs ``R``
runs of an experiment; the robot's learner (:mod:`.views_learner`) is ``R = 1``. Both
compute the views by :func:`view_matrices`, find states by
:func:`~.discovery.discovered_states` and score and pick the views by :class:`ViewScores`
and :func:`chosen_arms`, so the two paths decide alike.
"""

from __future__ import annotations

import dataclasses
import enum
from collections.abc import Sequence
from typing import Any

import numpy as np

from rs_behavior_recovery.ground_truth.action_values import ArmStatistics
from rs_behavior_recovery.ground_truth.exploration import Exploration, Selection
from rs_behavior_recovery.non_symbolic.discovery import DiscoveryBatch
from rs_behavior_recovery.non_symbolic.kin import kin_source, preferred, with_kin
from rs_behavior_recovery.non_symbolic.situations import SituationDistances
from rs_behavior_recovery.solutions import SOLUTIONS


class View(enum.Enum):
    """A view of the hue x depth vector."""

    JOINT = "joint"
    DEPTH = "depth"
    HUE = "hue"
    NEAR = "near"
    NEAR_HUE = "near_hue"
    DOOR = "door"
    DOOR_DEPTH = "door_depth"
    DOOR_HUE = "door_hue"
    DOOR_NEAR = "door_near"
    DOOR_NEAR_HUE = "door_near_hue"

    @property
    def block(self) -> int:
        """Which hue x depth vector of the features the view reads: 0 the whole snapshot,
        1 what stands in front of the doorway (``features.kind: hue_depth_doorway``)."""
        return 1 if self.value.startswith("door") else 0

    @property
    def of_block(self) -> View:
        """The same view of its block's vector (``door_hue`` -> ``hue``)."""
        return {View.DOOR: View.JOINT}.get(self, View(self.value.removeprefix("door_")))


def view_features(features: np.ndarray, view: View, depth_bins: int, blocks: int = 1) -> np.ndarray:
    """The ``view`` of ``blocks`` hue x depth vectors ``(n, blocks * classes * depth_bins)``,
    one after the other (:attr:`View.block` says which one the view reads)."""
    features = np.asarray(features, dtype=np.float64)
    if features.ndim != 2 or features.shape[1] % (depth_bins * blocks):
        raise ValueError(
            f"expected {blocks} hue x depth vector(s) (n, {blocks} x classes x {depth_bins}), "
            f"got {features.shape}"
        )
    if view.block >= blocks:
        raise ValueError(
            f"views: {view.value!r} needs the doorway's half of the features "
            "(features.kind: hue_depth_doorway)"
        )
    size = features.shape[1] // blocks
    features = features[:, view.block * size : (view.block + 1) * size]
    view = view.of_block
    grid = features.reshape(features.shape[0], -1, depth_bins)  # (n, classes, depth bins)
    if view is View.JOINT:
        return features
    if view is View.DEPTH:
        return np.sqrt((grid**2).sum(axis=1))
    if view is View.HUE:
        return np.sqrt((grid**2).sum(axis=2))
    near = grid[:, :, : max(1, (3 * depth_bins) // 4)]
    if view is View.NEAR_HUE:
        return np.sqrt((near**2).sum(axis=2))
    return near.reshape(features.shape[0], -1)


def view_matrices(
    features: np.ndarray, views: Sequence[View], depth_bins: int, blocks: int = 1
) -> list[np.ndarray]:
    """Each view of hue x depth vectors ``(n, F)``, in the order of ``views``."""
    return [view_features(features, view, depth_bins, blocks) for view in views]


def view_radii(views: Sequence[tuple[View, float]], radius: float) -> list[float]:
    """Each view's radius: its own, or ``radius`` where it names none (0)."""
    return [view_radius if view_radius > 0 else radius for _, view_radius in views]


def view_set(
    views: Sequence[tuple[View, float]], radius: float
) -> tuple[tuple[View, ...], list[float]]:
    """The views of a configuration and their radii (`view_radii`); at least one."""
    if not views:
        raise ValueError("views: need at least one view")
    return tuple(View(view) for view, _ in views), view_radii(views, radius)


def success_of(rewards: np.ndarray) -> np.ndarray:
    """1.0 where an outcome succeeded (reward above 0), else 0.0."""
    return (np.asarray(rewards) > 0).astype(np.float64)


class SuccessCounts:
    """Tries and successes (reward > 0) per run, discovered state and action."""

    def __init__(self, n_runs: int, n_actions: int) -> None:
        self.tries_ = np.zeros((n_runs, 0, n_actions))
        self.successes_ = np.zeros((n_runs, 0, n_actions))

    def probability(self, states: np.ndarray, actions: np.ndarray) -> np.ndarray:
        """Each run's Beta(1, 1)-smoothed success probability of its action, (R,)."""
        self._ensure(int(states.max(initial=-1)) + 1)
        rows = np.arange(states.size)
        return (self.successes_[rows, states, actions] + 1.0) / (
            self.tries_[rows, states, actions] + 2.0
        )

    def add(self, states: np.ndarray, actions: np.ndarray, success: np.ndarray) -> None:
        self._ensure(int(states.max(initial=-1)) + 1)
        rows = np.arange(states.size)
        self.tries_[rows, states, actions] += 1.0
        self.successes_[rows, states, actions] += success

    def record(self, states: np.ndarray, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Each run's successes and tries of its action in its state, (R,) each."""
        self._ensure(int(states.max(initial=-1)) + 1)
        rows = np.arange(states.size)
        return self.successes_[rows, states, actions], self.tries_[rows, states, actions]

    def add_action(self) -> None:
        """Append an action (a behaviour declared a new solution)."""
        pad = ((0, 0), (0, 0), (0, 1))
        self.tries_ = np.pad(self.tries_, pad)
        self.successes_ = np.pad(self.successes_, pad)

    def _ensure(self, n_states: int) -> None:
        have = self.tries_.shape[1]
        if n_states > have:
            grow = max(n_states, 2 * have) - have
            pad = ((0, 0), (0, grow), (0, 0))
            self.tries_ = np.pad(self.tries_, pad)
            self.successes_ = np.pad(self.successes_, pad)


class ViewScores:
    """Every view's running log-loss and success counts, for ``n_runs`` runs."""

    def __init__(self, n_runs: int, n_views: int, n_actions: int) -> None:
        self.loss_ = np.zeros((n_runs, n_views))
        self.counts_ = [SuccessCounts(n_runs, n_actions) for _ in range(n_views)]

    def best(self) -> np.ndarray:
        """Each run's view of the least loss so far (ties: the first view), (R,)."""
        return np.argmin(self.loss_, axis=1)

    def score(self, states: Sequence[np.ndarray], actions: np.ndarray, success: np.ndarray) -> None:
        """Charge each view the log-loss of its prediction, then count the outcome.

        ``states[v]`` (R,) are the runs' states in view ``v``; ``success`` (R,) 1 or 0.
        """
        actions = np.asarray(actions)
        for v, (state, counts) in enumerate(zip(states, self.counts_, strict=True)):
            p = counts.probability(state, actions)
            self.loss_[:, v] -= success * np.log(p) + (1.0 - success) * np.log1p(-p)
            counts.add(state, actions, success)

    def add_action(self) -> None:
        for counts in self.counts_:
            counts.add_action()


def chosen_arms(arms: Sequence[ArmStatistics], best: np.ndarray) -> ArmStatistics:
    """Each run's action values in view ``best[r]``, from every view's ``arms`` (R, A)."""
    rows = np.arange(best.size)
    return ArmStatistics(
        *(
            np.stack([getattr(a, name) for a in arms], axis=1)[rows, best]
            for name in ("count", "total", "total_sq")
        )
    )


@dataclasses.dataclass(frozen=True)
class KinConfig:
    """How a young state takes its kin's guidance (:mod:`.kin`)."""

    tries: int = 3
    """Tries of the source's best solution before its record is taken."""
    rate: float = 0.75
    """The least success rate of the source's best solution for its record to be taken."""


class ViewsBatch:
    """Discovered states in every view; each run decides by its best-predicting view."""

    def __init__(
        self,
        features: np.ndarray,
        views: tuple[tuple[View, float], ...],
        depth_bins: int,
        exploration: Exploration,
        radius: float,
        n_runs: int = 1,
        n_actions: int = len(SOLUTIONS),
        random_state: Any = None,
        blocks: int = 1,
        kin: KinConfig | None = None,
    ) -> None:
        self.views, radii = view_set(views, radius)
        matrices = view_matrices(features, self.views, depth_bins, blocks)
        # The views' own generators are never drawn from: this batch explores.
        self.batches_ = [
            DiscoveryBatch(
                SituationDistances(matrix, matrix.shape[1]), exploration, r, n_runs, n_actions
            )
            for matrix, r in zip(matrices, radii, strict=True)
        ]
        self.exploration = exploration
        self.kin = kin
        self.rng_ = np.random.default_rng(random_state)
        self.scores_ = ViewScores(n_runs, len(views), n_actions)
        self.arms_: list[ArmStatistics] = []

    @property
    def loss_(self) -> np.ndarray:
        """Each run's running log-loss per view, (R, V)."""
        return self.scores_.loss_

    def choose(self, states: np.ndarray | None, situations: np.ndarray) -> np.ndarray:
        return self.decide(situations).action

    def decide(self, situations: np.ndarray, available: np.ndarray | None = None) -> Selection:
        """A solution per run, by the action values of its least-loss view."""
        self.arms_ = [batch.state_arms(situations) for batch in self.batches_]
        view = self.scores_.best()
        arms = chosen_arms(self.arms_, view)
        attempts = self.batches_[0].values_.attempts_
        if self.kin is None:
            return self.exploration.select(arms, attempts, self.rng_, available)
        parents = [batch.parent_arms() for batch in self.batches_]
        source, has = kin_source(self.arms_, [a for _, a in parents], [h for h, _ in parents], view)
        arms = with_kin(arms, source, has, self.kin.tries, self.kin.rate)
        selection = self.exploration.select(arms, attempts, self.rng_, available)
        return preferred(selection, arms, source, has, available)

    def learn(
        self,
        states: np.ndarray | None,
        situations: np.ndarray,
        actions: np.ndarray,
        rewards: np.ndarray,
    ) -> None:
        """Score every view's prediction of the outcomes, then let every view learn them."""
        if not self.arms_:
            raise RuntimeError("learn follows a decision")
        view_states = [batch.last_state_ for batch in self.batches_]
        assert all(state is not None for state in view_states)
        self.scores_.score(view_states, actions, success_of(rewards))  # type: ignore[arg-type]
        for batch in self.batches_:
            batch.learn(states, situations, actions, rewards)
        self.arms_ = []
