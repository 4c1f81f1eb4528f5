"""The robot's views learner (``rule: views`` on the live robot, ``R = 1``).

Each view keeps its own snapshots and discovered states in a
:class:`~.discovery.DiscoveryLearner` (memory of that view's vectors, the state of each,
chapter 4's action values per state). The views are computed by
:func:`~.views.view_matrices`, the least-loss view is picked and every view is scored
by :class:`~.views.ViewScores`, and the deciding view's action values are read by
:func:`~.views.chosen_arms`: the code of :class:`~.views.ViewsBatch`, so for one seed the
robot and the experiments decide alike on the same failures.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from typing import Any

import numpy as np

from rs_behavior_recovery.ground_truth.action_values import ArmStatistics
from rs_behavior_recovery.ground_truth.exploration import Exploration, Reason, Selection
from rs_behavior_recovery.non_symbolic.discovery import DiscoveryLearner
from rs_behavior_recovery.non_symbolic.kin import kin_source, preferred, with_kin
from rs_behavior_recovery.non_symbolic.memory import ExperienceMemory
from rs_behavior_recovery.non_symbolic.views import (
    KinConfig,
    View,
    ViewScores,
    chosen_arms,
    success_of,
    view_matrices,
    view_set,
)


@dataclasses.dataclass(frozen=True)
class ViewsLook:
    """Where one snapshot falls in every view, and which view decides."""

    vectors: list[np.ndarray]
    """The snapshot in each view."""
    states: np.ndarray
    """(V,) its discovered state in each view."""
    new: np.ndarray
    """(V,) whether that state is new (nothing remembered within the view's radius)."""
    distance: np.ndarray
    """(V,) the nearest remembered snapshot in each view (infinite when none)."""
    view: int
    """The view of the least running log-loss (ties: the first)."""
    parents: np.ndarray
    """(V,) each view's parent of the snapshot's state (:mod:`.kin`; -1: none)."""


class ViewsLearner:
    """Discovered states in several views of the hue x depth vector, for one robot."""

    def __init__(
        self,
        views: Sequence[tuple[View, float]],
        depth_bins: int,
        exploration: Exploration,
        radius: float,
        n_features: int,
        n_actions: int,
        random_state: Any = None,
        blocks: int = 1,
        kin: KinConfig | None = None,
    ) -> None:
        self.views, self.radii = view_set(views, radius)
        self.depth_bins = depth_bins
        self.blocks = blocks
        self.kin = kin
        sizes = [
            m.shape[1]
            for m in view_matrices(np.zeros((1, n_features)), self.views, depth_bins, blocks)
        ]
        self.learners_ = [
            DiscoveryLearner(exploration, r, size, n_actions, random_state)
            for size, r in zip(sizes, self.radii, strict=True)
        ]
        self.scores_ = ViewScores(1, len(self.views), n_actions)

    @property
    def attempts(self) -> int:
        return self.learners_[0].attempts

    @property
    def memory_(self) -> ExperienceMemory:
        """The first view's memory: every snapshot's action and reward, in order."""
        return self.learners_[0].memory_

    def vectors(self, features: np.ndarray) -> list[np.ndarray]:
        """The snapshot in each view."""
        return [
            m[0] for m in view_matrices(features[None], self.views, self.depth_bins, self.blocks)
        ]

    def why_new(self, view: int) -> str:
        """Why a snapshot opens a new state in ``view``, for the explanation."""
        return f"nothing I remember within {self.radii[view]:g}"

    def look(self, features: np.ndarray) -> ViewsLook:
        """The snapshot's state in every view, and the deciding view."""
        vectors = self.vectors(features)
        found = [
            learner.place(vector) for learner, vector in zip(self.learners_, vectors, strict=True)
        ]
        return ViewsLook(
            vectors,
            np.array([state for state, _, _, _ in found], dtype=np.int64),
            np.array([new for _, new, _, _ in found], dtype=bool),
            np.array([distance for _, _, distance, _ in found]),
            int(self.scores_.best()[0]),
            np.array([parent for _, _, _, parent in found], dtype=np.int64),
        )

    def arms(self, look: ViewsLook) -> ArmStatistics:
        """The action values of the deciding view's state, (1, A), with its kin's record
        where that applies (:mod:`.kin`)."""
        every = self._every_arms(look)
        arms = chosen_arms(every, np.array([look.view]))
        if self.kin is None:
            return arms
        source, has = self._source(look, every)
        return with_kin(arms, source, has, self.kin.tries, self.kin.rate)

    def choose(
        self,
        arms: ArmStatistics,
        available: np.ndarray | None,
        rng: np.random.Generator,
        look: ViewsLook | None = None,
    ) -> Selection:
        """The exploration scheme's choice among ``arms`` (as the batch: the first view's
        attempts), the kin's best first among the untried ones (with ``look``)."""
        selection = self.learners_[0].choose(arms, available, rng)
        if self.kin is None or look is None:
            return selection
        source, has = self._source(look, self._every_arms(look))
        mask = None if available is None else np.asarray(available, dtype=bool)[None]
        return preferred(selection, arms, source, has, mask)

    def _every_arms(self, look: ViewsLook) -> list[ArmStatistics]:
        return [
            learner.arms(vector, int(state))
            for learner, vector, state in zip(
                self.learners_, look.vectors, look.states, strict=True
            )
        ]

    def _source(
        self, look: ViewsLook, every: list[ArmStatistics]
    ) -> tuple[ArmStatistics, np.ndarray]:
        """The kin of the deciding view's state (:func:`~.kin.kin_source`)."""
        parents = [
            learner.parent_arms(int(state), int(parent))
            for learner, state, parent in zip(
                self.learners_, look.states, look.parents, strict=True
            )
        ]
        return kin_source(
            every, [a for _, a in parents], [h for h, _ in parents], np.array([look.view])
        )

    def record(self, look: ViewsLook, action: int) -> tuple[int, int]:
        """Successes and tries of ``action`` in the deciding view's state."""
        successes, tries = self.scores_.counts_[look.view].record(
            look.states[look.view : look.view + 1], np.array([action])
        )
        return int(successes[0]), int(tries[0])

    def learn(self, look: ViewsLook, action: int, reward: float) -> None:
        """Score every view's prediction of the outcome, then let every view learn it."""
        self.scores_.score(
            [look.states[v : v + 1] for v in range(len(self.views))],
            np.array([action]),
            success_of(np.array([reward])),
        )
        for v, learner in enumerate(self.learners_):
            learner.learn(
                look.vectors[v], int(look.states[v]), action, reward, int(look.parents[v])
            )

    def add_action(self) -> int:
        """Append an action (a behaviour declared a new solution) in every view."""
        self.scores_.add_action()
        indices = {learner.add_action() for learner in self.learners_}
        (index,) = indices  # every view has the same actions
        return index


def explain(
    name: str,
    learner: ViewsLearner,
    look: ViewsLook,
    selection: Selection,
    arms: ArmStatistics,
    action: int,
) -> str:
    """Why ``name`` was chosen: the view, its discovered state and the counts there."""
    v = look.view
    view, state = learner.views[v].value, int(look.states[v])
    if look.new[v]:
        where = f"a new state {state} ({learner.why_new(v)})"
    else:
        where = f"state {state} (nearest remembered snapshot {look.distance[v]:.3f} away)"
    successes, tries = learner.record(look, action)
    record = f"it worked {successes} of {tries} times" if tries else "I have not tried it yet"
    seen = f"in view {view} this looks like {where}, where {record}"
    reason = selection.reason_of(0)
    if reason is Reason.RANDOM:
        return f"I will {name} to explore, a random choice: {seen}."
    detail = ""
    if tries and reason is Reason.GREEDY:
        detail = f" (mean reward {float(arms.mean[0, action]):.2f}, the best there)"
    elif reason is Reason.GREEDY:  # only the kin's record makes an untried one greedy
        detail = (
            f" (mean reward {float(arms.mean[0, action]):.2f} in a kindred state, the best there)"
        )
    elif tries and reason is Reason.UPPER_BOUND:
        bound = float(selection.score[0])
        detail = (
            f" (upper bound {bound:.2f}, the highest there)"
            if np.isfinite(bound)
            else " (tried fewer than twice there)"
        )
    return f"I will {name}, because {seen}{detail}."
