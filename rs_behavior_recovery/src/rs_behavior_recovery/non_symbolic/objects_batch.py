"""Discovered states on segment sets, in views of the scene; the best predictor decides.

``rule: objects`` (``features.kind: objects``): each view (:class:`.object_sets.
ObjectView`: every segment, or those in front of the doorway) compares snapshots by the
optimal matching of their segments (:mod:`.object_sets`) and discovers its states on
evidence (:mod:`.evidence`, or at a fixed radius with ``state_rule: radius``). Each view
keeps its states' action values and its running log-loss as :mod:`.views` does, and
each run decides by its least-loss view (:class:`~.views.ViewScores`,
:func:`~.views.chosen_arms`): where only what blocks the door decides (scenario 3), the
doorway's view predicts best; where a ball on the side decides, the whole scene's.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rs_behavior_recovery.ground_truth.action_values import ArmStatistics
from rs_behavior_recovery.ground_truth.exploration import Exploration
from rs_behavior_recovery.non_symbolic.discovery import DiscoveryBatch, discovered_states
from rs_behavior_recovery.non_symbolic.evidence import StateRule, evidence_states
from rs_behavior_recovery.non_symbolic.kin import nearest_states
from rs_behavior_recovery.non_symbolic.object_sets import ObjectView, SetDistances, SetWeights
from rs_behavior_recovery.non_symbolic.objects import ObjectsConfig
from rs_behavior_recovery.non_symbolic.views import KinConfig, ViewsBatch, ViewScores
from rs_behavior_recovery.solutions import SOLUTIONS


class EvidenceBatch(DiscoveryBatch):
    """:class:`.discovery.DiscoveryBatch` with the states placed by ``state_rule``."""

    def __init__(
        self,
        distances: Any,
        exploration: Exploration,
        state_rule: StateRule,
        radius: float,
        bandwidth: float,
        concentration: float,
        n_runs: int = 1,
        n_actions: int = len(SOLUTIONS),
    ) -> None:
        super().__init__(distances, exploration, radius, n_runs, n_actions)
        self.state_rule = state_rule
        self.bandwidth = bandwidth
        self.concentration = concentration

    def state_arms(self, situations: np.ndarray) -> ArmStatistics:
        distance = np.take_along_axis(
            self.distances.rows(situations), self.situation_[:, : self.n_], axis=1
        )
        stored = self.state_[:, : self.n_]
        if self.state_rule is StateRule.EVIDENCE:
            state, new = evidence_states(
                distance, stored, self.n_states_, self.bandwidth, self.concentration
            )
        else:
            state, new = discovered_states(distance, stored, self.n_states_, self.radius)
        self.last_parent_ = np.where(new, nearest_states(distance, stored), self.parents_.of(state))
        self.last_state_ = state
        table = self.values_.table_
        table.ensure_states(int(state.max(initial=-1)) + 1)
        return table.arms(state)


class ObjectsBatch(ViewsBatch):
    """Segment-set views, each with its discovered states; each run decides by its
    best-predicting view (:class:`~.views.ViewsBatch`'s decision and learning)."""

    def __init__(
        self,
        features: np.ndarray,
        views: tuple[tuple[ObjectView, float], ...],
        objects: ObjectsConfig,
        weights: SetWeights,
        exploration: Exploration,
        state_rule: StateRule,
        radius: float,
        bandwidth: float,
        concentration: float,
        n_runs: int = 1,
        n_actions: int = len(SOLUTIONS),
        random_state: Any = None,
        kin: KinConfig | None = None,
    ) -> None:
        if not views:
            raise ValueError("object_views: need at least one view")
        self.object_views = tuple(view for view, _ in views)
        self.batches_ = [
            EvidenceBatch(
                object_distances(features, objects, weights, view),
                exploration,
                state_rule,
                radius,
                width if width > 0 else bandwidth,
                concentration,
                n_runs,
                n_actions,
            )
            for view, width in views
        ]
        self.exploration = exploration
        self.kin = kin
        self.rng_ = np.random.default_rng(random_state)
        self.scores_ = ViewScores(n_runs, len(views), n_actions)
        self.arms_: list[ArmStatistics] = []


_DISTANCES: dict[tuple[int, ObjectsConfig, SetWeights, ObjectView], SetDistances] = {}


def object_distances(
    features: np.ndarray, objects: ObjectsConfig, weights: SetWeights, view: ObjectView
) -> SetDistances:
    """The matching distances of a view, shared by the learners of a process over the same
    feature matrix (each row is computed once)."""
    key = (id(features), objects, weights, view)
    if key not in _DISTANCES:
        _DISTANCES[key] = SetDistances(features, objects, weights, view)
    return _DISTANCES[key]
