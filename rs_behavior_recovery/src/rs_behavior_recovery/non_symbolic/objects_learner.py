"""The robot's objects learner (``rule: objects`` on the live robot, ``R = 1``).

Each view of :class:`~.object_sets.ObjectView` keeps the segment sets of the snapshots
it has seen, each with its discovered state, in an :class:`EvidenceLearner`: a failure is
compared with every remembered set by the optimal matching of :mod:`.object_sets` and
placed on evidence (:func:`~.evidence.evidence_states`, or at a radius with
``state_rule: radius``), with chapter 4's action values per state. The least-loss view
decides, as :class:`~.views_learner.ViewsLearner` does, so for one seed the robot and the
experiments' :class:`~.objects_batch.ObjectsBatch` place the same failures in the same
states and read the same values.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, cast

import numpy as np

from rs_behavior_recovery.ground_truth.exploration import Exploration
from rs_behavior_recovery.non_symbolic.discovery import DiscoveryLearner, discovered_states
from rs_behavior_recovery.non_symbolic.evidence import StateRule, evidence_states
from rs_behavior_recovery.non_symbolic.kin import nearest_states
from rs_behavior_recovery.non_symbolic.object_sets import (
    ObjectView,
    SetWeights,
    segment_points,
    set_distance_rows,
)
from rs_behavior_recovery.non_symbolic.objects import ObjectsConfig
from rs_behavior_recovery.non_symbolic.views import KinConfig, ViewScores
from rs_behavior_recovery.non_symbolic.views_learner import ViewsLearner


class EvidenceLearner(DiscoveryLearner):
    """One view's remembered segment sets, each with its discovered state.

    A view's vector of a snapshot is its weighted segment points, ``S x D`` values, then
    which of the ``S`` slots hold a segment (:func:`pack`).
    """

    def __init__(
        self,
        exploration: Exploration,
        state_rule: StateRule,
        radius: float,
        bandwidth: float,
        concentration: float,
        slots: int,
        dims: int,
        missing: float,
        n_actions: int,
        random_state: Any = None,
    ) -> None:
        super().__init__(exploration, radius, slots * (dims + 1), n_actions, random_state)
        self.state_rule = state_rule
        self.bandwidth = bandwidth
        self.concentration = concentration
        self.slots, self.dims, self.missing = slots, dims, missing
        self.points_ = np.zeros((64, slots, dims))
        self.present_ = np.zeros((64, slots), dtype=bool)

    def unpack(self, vector: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """A view's vector as one set: points (1, S, D) and which are present (1, S)."""
        cut = self.slots * self.dims
        points = np.asarray(vector[:cut], dtype=np.float64).reshape(1, self.slots, self.dims)
        return points, np.asarray(vector[cut:]) > 0.5

    def place(self, features: np.ndarray) -> tuple[int, bool, float, int]:
        """The state of a view's vector, whether it is new, the nearest remembered set's
        distance, and the state's parent (:mod:`.kin`; -1: none)."""
        n = self.memory_.n_
        if n == 0:
            return self.n_states_, True, np.inf, -1
        points, present = self.unpack(features)
        distance = set_distance_rows(
            points, present.reshape(1, -1), self.points_[:n], self.present_[:n], self.missing
        )
        stored = self.state_[:n][None]
        n_states = np.array([self.n_states_])
        if self.state_rule is StateRule.EVIDENCE:
            state, new = evidence_states(
                distance, stored, n_states, self.bandwidth, self.concentration
            )
        else:
            state, new = discovered_states(distance, stored, n_states, self.radius)
        parent = nearest_states(distance, stored) if new[0] else self.parents_.of(state)
        return int(state[0]), bool(new[0]), float(distance.min()), int(parent[0])

    def learn(
        self, features: np.ndarray, state: int, action: int, reward: float, parent: int = -1
    ) -> None:
        n = self.memory_.n_
        if n == self.points_.shape[0]:
            self.points_ = np.concatenate([self.points_, np.zeros_like(self.points_)])
            self.present_ = np.concatenate([self.present_, np.zeros_like(self.present_)])
        points, present = self.unpack(features)
        self.points_[n], self.present_[n] = points[0], present
        super().learn(features, state, action, reward, parent)


def pack(points: np.ndarray, present: np.ndarray) -> np.ndarray:
    """One set's points (S, D) and presence (S,) as a view's vector (S x D + S values)."""
    return np.concatenate([points.ravel(), present.astype(np.float64)])


class ObjectsLearner(ViewsLearner):
    """Discovered states on segment sets in several views, for one robot."""

    def __init__(
        self,
        views: Sequence[tuple[ObjectView, float]],
        objects: ObjectsConfig,
        weights: SetWeights,
        exploration: Exploration,
        state_rule: StateRule,
        radius: float,
        bandwidth: float,
        concentration: float,
        n_actions: int,
        random_state: Any = None,
        kin: KinConfig | None = None,
    ) -> None:
        if not views:
            raise ValueError("object_views: need at least one view")
        self.object_views = tuple(view for view, _ in views)
        self.views = cast(Any, list(self.object_views))  # what the views learner names
        self.radii = [width if width > 0 else bandwidth for _, width in views]
        """Each view's kernel width (``state_rule: evidence``)."""
        self.objects, self.weights = objects, weights
        self.kin = kin
        dims = objects.slot_size - 1
        self.evidence_ = [
            EvidenceLearner(
                exploration,
                state_rule,
                radius,
                width,
                concentration,
                objects.max_segments,
                dims,
                weights.missing,
                n_actions,
                random_state,
            )
            for width in self.radii
        ]
        self.learners_ = list[DiscoveryLearner](self.evidence_)
        self.scores_ = ViewScores(1, len(self.views), n_actions)

    def vectors(self, features: np.ndarray) -> list[np.ndarray]:
        found = []
        for view in self.object_views:
            points, present = segment_points(features[None], self.objects, self.weights, view)
            found.append(pack(points[0], present[0]))
        return found

    def why_new(self, view: int) -> str:
        learner = self.evidence_[view]
        if learner.state_rule is StateRule.EVIDENCE:
            return "no state I remember has enough evidence near it"
        return f"nothing I remember within {learner.radius:g}"
