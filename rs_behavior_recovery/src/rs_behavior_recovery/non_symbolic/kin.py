"""A young discovered state guided by its kin: the same snapshot's state in the other
views, else the state it was split from.

A failure state is found as several discovered states (fragments), and ε-greedy tries
every solution once in each. Beyond a view's radius the nearest snapshot is too often of
another state (on the main dataset: 58-76% of the time at up to 1.5 radii) to join it or
to take its values, so a fragment's kin only guides it where that cannot mislead:

- its **source** is, for the deciding view, the snapshot's state in the first other view
  whose state has settled (:func:`settled_best`: the best solution's mean reward above 0),
  else the state of the nearest remembered snapshot when the fragment was opened (its
  parent, :class:`StateParents`);
- among the solutions the fragment has not tried, the source's best comes first (the
  exploration still tries the others unless the next rule applies);
- once the fragment's own best agrees with the source's, and the source's best was tried
  at least ``tries`` times with a success rate of at least ``rate``
  (:func:`success_rate`), the fragment takes the source's record, at most one try each,
  for the solutions it has not tried, so it stops trying what the source has already
  found wanting. A safe solution that succeeds anywhere half the time never qualifies.

The fragment's own counts are never changed. :class:`~.views.ViewsBatch` and the
robot's :class:`~.views_learner.ViewsLearner` both call :func:`kin_source`,
:func:`with_kin` and :func:`preferred`, so the two paths decide alike.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from rs_behavior_recovery.ground_truth.action_values import ArmStatistics
from rs_behavior_recovery.ground_truth.exploration import Reason, Selection
from rs_behavior_recovery.ground_truth.exploration.base import code


class StateParents:
    """Each run's parent of every discovered state (-1: none), ``(R, S)``: the state of
    the nearest remembered snapshot when the state was opened."""

    def __init__(self, n_runs: int) -> None:
        self.parent_ = np.full((n_runs, 8), -1, dtype=np.int64)

    def of(self, states: np.ndarray) -> np.ndarray:
        """Each run's parent of its state, (R,)."""
        self._ensure(int(states.max(initial=-1)) + 1)
        return self.parent_[np.arange(states.size), states]

    def record(self, states: np.ndarray, parents: np.ndarray, new: np.ndarray) -> None:
        """Remember the parents of the runs' ``new`` states."""
        self._ensure(int(states.max(initial=-1)) + 1)
        rows = np.flatnonzero(new)
        self.parent_[rows, states[rows]] = parents[rows]

    def _ensure(self, n_states: int) -> None:
        have = self.parent_.shape[1]
        if n_states > have:
            grow = ((0, 0), (0, max(n_states, 2 * have) - have))
            self.parent_ = np.pad(self.parent_, grow, constant_values=-1)


def nearest_states(distance: np.ndarray, states: np.ndarray) -> np.ndarray:
    """Each run's state of the nearest stored snapshot (ties: the older), -1 with none."""
    if distance.shape[1] == 0:
        return np.full(distance.shape[0], -1, dtype=np.int64)
    nearest = np.argmin(distance, axis=1)
    return states[np.arange(distance.shape[0]), nearest]


def settled_best(arms: ArmStatistics, tries: int = 1) -> np.ndarray:
    """Each run's best solution (the highest mean reward, ties: the first) if its mean is
    above 0 and it was tried at least ``tries`` times, else -1: (R,)."""
    mean = arms.mean
    best = np.argmax(mean, axis=1)
    rows = np.arange(best.size)
    settled = (mean[rows, best] > 0) & (arms.count[rows, best] >= max(tries, 1))
    return np.where(settled, best, -1)


def success_rate(arms: ArmStatistics) -> np.ndarray:
    """Each solution's share of successful tries from its rewards' sums alone,
    ``total**2 / (count * total_sq)``: exact when every success pays the same, 0 untried."""
    denominator = arms.count * arms.total_sq
    safe = np.where(denominator > 0, denominator, 1.0)
    return np.where(denominator > 0, arms.total**2 / safe, 0.0)


def choose_rows(take: np.ndarray, a: ArmStatistics, b: ArmStatistics) -> ArmStatistics:
    """``a``'s rows where ``take`` (R,), else ``b``'s."""
    t = take[:, None]
    return ArmStatistics(
        np.where(t, a.count, b.count),
        np.where(t, a.total, b.total),
        np.where(t, a.total_sq, b.total_sq),
    )


def kin_source(
    arms: Sequence[ArmStatistics],
    parent_arms: Sequence[ArmStatistics],
    has_parent: Sequence[np.ndarray],
    view: np.ndarray,
) -> tuple[ArmStatistics, np.ndarray]:
    """Each run's source for its deciding ``view`` (R,) and whether it has one (R,).

    ``arms[v]`` are the snapshot's state's values in view ``v``, ``parent_arms[v]`` its
    parent's there (where ``has_parent[v]``)."""
    source = parent_arms[0]
    found = np.zeros(view.size, dtype=bool)
    for v in range(len(arms)):  # the deciding view's parent first, then overridden
        mine = (view == v) & has_parent[v]
        source = choose_rows(mine, parent_arms[v], source)
        found |= mine
    for v in reversed(range(len(arms))):  # the first settled other view wins
        other = (view != v) & (settled_best(arms[v]) >= 0)
        source = choose_rows(other, arms[v], source)
        found |= other
    return source, found


def with_kin(
    arms: ArmStatistics, source: ArmStatistics, has: np.ndarray, tries: int, rate: float
) -> ArmStatistics:
    """``arms`` with the source's record (at most one try each) for the untried solutions,
    where the state's own best agrees with the source's settled, reliable best."""
    rows = np.arange(has.size)
    best = settled_best(source, tries)
    reliable = success_rate(source)[rows, np.maximum(best, 0)] >= rate
    agree = has & (best >= 0) & reliable & (settled_best(arms) == best)
    pseudo = np.where(agree[:, None] & (arms.count == 0), np.minimum(source.count, 1), 0)
    scale = pseudo / np.maximum(source.count, 1)
    return ArmStatistics(
        arms.count + pseudo,
        arms.total + source.total * scale,
        arms.total_sq + source.total_sq * scale,
    )


def preferred(
    selection: Selection,
    arms: ArmStatistics,
    source: ArmStatistics,
    has: np.ndarray,
    available: np.ndarray | None = None,
) -> Selection:
    """``selection`` with the source's best in place of an untried solution drawn at
    random, where that best is untried (and available) too."""
    rows = np.arange(has.size)
    best = np.where(has, settled_best(source), -1)
    column = np.maximum(best, 0)
    take = (selection.reason == code(Reason.UNTRIED)) & (best >= 0)
    take &= arms.count[rows, column] == 0
    if available is not None:
        take &= np.asarray(available, dtype=bool)[rows, column]
    return Selection(np.where(take, best, selection.action), selection.reason, selection.score)
