"""Experience selection: how many of the most similar experiences to use (thesis 5.3, 5.4).

The experiences are ordered by increasing dissimilarity to the current failure (5.2).
:class:`ExperienceSelector` picks ``k`` of them: all (``k = N``), a fixed number (the
k-nearest neighbours of 5.3), or ``k`` chosen on the fly by the two cut-off criteria of
5.4, each a sliding window run exactly as appendix A writes it, the lower one winning.

Arrays carry a leading run axis ``R`` (the experiments decide for many independent runs
at once; the robot is ``R = 1``). A :class:`SortedExperience` may hold only the nearest
``L`` of the ``N`` experiences (a prefix of the ordering) as long as its totals are those
of all ``N``: appendix A compares windows with the whole training set (step 3).
"""

from __future__ import annotations

import dataclasses
import enum

import numpy as np

from rs_behavior_recovery.ground_truth.action_values import ArmStatistics


class SelectionMode(enum.Enum):
    """How many of the most similar experiences a decision uses."""

    DYNAMIC = "dynamic"
    """``k`` from the two cut-off criteria of 5.4 and appendix A, the lower one winning."""
    FIXED = "fixed"
    """The ``k`` most similar experiences (k-nearest neighbours, 5.3)."""
    ALL = "all"
    """Every experience, ``k = N``: the mean best action over everything learned."""


class Criteria(enum.Enum):
    """Which cut-off criteria of 5.4 the dynamic selection applies."""

    BOTH = "both"
    """Both; the lower cut-off is the selection (5.4, the thesis)."""
    DISSIMILARITY = "dissimilarity"
    """Only "a sudden increase in dissimilarity"."""
    SCORE = "score"
    """Only "a sudden change in the distribution of scores" (appendix A)."""


@dataclasses.dataclass(frozen=True)
class SortedExperience:
    """The nearest ``L`` experiences of each run in order of dissimilarity, with totals.

    ``distance``, ``action``, ``reward`` are ``(R, L)``; the totals cover all ``N``
    experiences of a run, of which these are the first ``L``.
    """

    distance: np.ndarray
    action: np.ndarray
    reward: np.ndarray
    n_total: np.ndarray
    """(R,) number of experiences N."""
    distance_total: np.ndarray
    """(R,) sum of the dissimilarities of all N experiences."""
    count_total: np.ndarray
    """(R, A) experiences per action among all N."""
    reward_total: np.ndarray
    """(R, A) sum of rewards per action among all N."""

    @classmethod
    def complete(
        cls, distance: np.ndarray, action: np.ndarray, reward: np.ndarray, n_actions: int
    ) -> SortedExperience:
        """All ``N`` experiences (``L = N``): the totals are sums over the arrays."""
        onehot = _onehot(action, n_actions)
        n = np.full(distance.shape[0], distance.shape[1], dtype=np.int64)
        return cls(
            distance,
            action,
            reward,
            n,
            distance.sum(axis=1),
            onehot.sum(axis=1),
            (onehot * reward[:, :, None]).sum(axis=1),
        )

    @property
    def n_actions(self) -> int:
        return self.count_total.shape[1]

    @property
    def prefix(self) -> int:
        """L: how many of the nearest experiences are held."""
        return self.distance.shape[1]


@dataclasses.dataclass(frozen=True)
class Cutoffs:
    """The selection of each run: arrays (R,)."""

    k: np.ndarray
    """Experiences used: the lower of the two cut-offs (dynamic) or the fixed k."""
    dissimilarity: np.ndarray
    """Cut-off of the dissimilarity criterion (N where it does not apply)."""
    score: np.ndarray
    """Cut-off of the score-distribution criterion (N where it does not apply)."""
    resolved: np.ndarray
    """False where a prefix was too short to place the cut-off: sort more and retry."""


class ExperienceSelector:
    """Chooses ``k`` among experiences ordered by dissimilarity (thesis 5.3, 5.4, app. A).

    ``window`` is appendix A's m (10; 5.4's rule of thumb asks for at least the number of
    action types squared, 16 here: the thesis itself used 10). Dynamic selection starts
    once ``min_experiences`` are stored (5.4, figure 5.4: 10); before that, and whenever
    ``N <= window`` leaves no window to move, all experience is used. ``threshold`` is the
    normalised distance of appendix A step 6 that ends the window's walk (1.0).
    """

    def __init__(
        self,
        mode: SelectionMode = SelectionMode.DYNAMIC,
        k: int = 10,
        window: int = 10,
        min_experiences: int = 10,
        threshold: float = 1.0,
        criteria: Criteria = Criteria.BOTH,
    ) -> None:
        if k < 1 or window < 1 or min_experiences < 0 or threshold <= 0:
            raise ValueError("need k >= 1, window >= 1, min_experiences >= 0, threshold > 0")
        self.mode = SelectionMode(mode)
        self.k = k
        self.window = window
        self.min_experiences = min_experiences
        self.threshold = threshold
        self.criteria = Criteria(criteria)

    def cutoffs(self, experience: SortedExperience) -> Cutoffs:
        """The selection of every run (step 8 then uses the first ``k``)."""
        n = experience.n_total
        resolved = np.ones(n.shape, dtype=bool)
        if self.mode is SelectionMode.ALL:
            return Cutoffs(n.copy(), n.copy(), n.copy(), resolved)
        if self.mode is SelectionMode.FIXED:
            k = np.minimum(n, self.k)
            return Cutoffs(k, n.copy(), n.copy(), resolved & (k <= experience.prefix))
        d_k, d_found = self._dissimilarity_cutoff(experience)
        s_k, s_found = self._score_cutoff(experience)
        use_d = self.criteria is not Criteria.SCORE
        use_s = self.criteria is not Criteria.DISSIMILARITY
        d_k, d_found = (d_k, d_found) if use_d else (n.copy(), np.zeros_like(resolved))
        s_k, s_found = (s_k, s_found) if use_s else (n.copy(), np.zeros_like(resolved))
        # 5.4: "the lowest cut-off criterion ... is used for the final selection".
        k = np.minimum(d_k, s_k)
        enabled = (n >= self.min_experiences) & (n > self.window)
        k, d_k, s_k = (np.where(enabled, x, n) for x in (k, d_k, s_k))
        # A criterion not met inside a prefix of L cuts beyond L, so a cut found by the
        # other one is the lower; with neither found, only a longer prefix can tell.
        complete = experience.prefix >= n
        resolved = ~enabled | complete | (use_d & d_found) | (use_s & s_found)
        return Cutoffs(k, d_k, s_k, resolved)

    # -- the two criteria of 5.4, both built as appendix A ------------------------------
    def _dissimilarity_cutoff(self, e: SortedExperience) -> tuple[np.ndarray, np.ndarray]:
        """Criterion 1: the window's mean dissimilarity instead of its mean rewards."""
        ones = np.ones_like(e.distance)
        return sliding_window_cutoff(
            e.distance[:, :, None],
            ones[:, :, None],
            e.distance_total[:, None],
            e.n_total[:, None],
            self.window,
            self.threshold,
            e.n_total,
        )

    def _score_cutoff(self, e: SortedExperience) -> tuple[np.ndarray, np.ndarray]:
        """Criterion 2: appendix A, per action type the mean reward in the window."""
        onehot = _onehot(e.action, e.n_actions)
        return sliding_window_cutoff(
            onehot * e.reward[:, :, None],
            onehot,
            e.reward_total,
            e.count_total,
            self.window,
            self.threshold,
            e.n_total,
        )


def sliding_window_cutoff(
    values: np.ndarray,
    counts: np.ndarray,
    total_values: np.ndarray,
    total_counts: np.ndarray,
    window: int,
    threshold: float,
    n_total: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Appendix A, steps 1-7, for every run at once: ``(k, found)``, arrays (R,).

    ``values`` and ``counts`` (R, L, F) are per sorted experience what it adds to each of
    the F means (F = action types, a reward and a 1 in its action's column; or F = 1, its
    dissimilarity and 1); ``total_*`` (R, F) are the same summed over all N experiences.
    A mean over no experience is 0 (an action absent from a window scores 0, as untried
    actions do in SPEC 5). Where no window of the prefix ends the walk, ``k = N``, and
    ``found`` is False.
    """
    n_runs, length, _ = values.shape
    n_total = np.asarray(n_total)
    if length <= window:
        return n_total.copy(), np.zeros(n_runs, dtype=bool)
    zero = np.zeros((n_runs, 1, values.shape[2]))
    cum_v = np.concatenate([zero, np.cumsum(values, axis=1)], axis=1)
    cum_c = np.concatenate([zero, np.cumsum(counts, axis=1)], axis=1)
    # Window starting at s covers sorted positions s .. s + m - 1, for s = 0 .. L - m.
    w_sum = cum_v[:, window:] - cum_v[:, :-window]
    w_cnt = cum_c[:, window:] - cum_c[:, :-window]
    w_mean = np.where(w_cnt > 0, w_sum / np.maximum(w_cnt, 1), 0.0)
    w_i = w_mean[:, 0]  # steps 1-2
    w_t = np.where(total_counts > 0, total_values / np.maximum(total_counts, 1), 0.0)  # 3
    d_it = np.linalg.norm(w_i - w_t, axis=1)  # step 4
    d_ic = np.linalg.norm(w_mean[:, 1:] - w_i[:, None], axis=2)  # step 6a-c, s = 1 .. L-m
    with np.errstate(divide="ignore", invalid="ignore"):
        d_n = d_ic / d_it[:, None]  # step 6d
    # d_it = 0 (the nearest window already looks like the whole set): any change is an
    # infinite jump and cuts, no change (0 / 0) never does; IEEE division says just that.
    exceeded = d_n > threshold
    found = exceeded.any(axis=1)
    moves = exceeded.argmax(axis=1) + 1  # i after step 6e
    return np.where(found, window + moves, n_total), found  # step 7: k = m + i


def selected_arms(experience: SortedExperience, k: np.ndarray) -> ArmStatistics:
    """Counts, sums and sums of squares of the rewards per action among the first ``k``.

    An action absent from the selection has count 0: untried for the exploration scheme.
    """
    take = np.arange(experience.prefix)[None, :] < np.asarray(k)[:, None]
    onehot = _onehot(experience.action, experience.n_actions) & take[:, :, None]
    reward = experience.reward[:, :, None]
    return ArmStatistics(
        onehot.sum(axis=1), (onehot * reward).sum(axis=1), (onehot * reward**2).sum(axis=1)
    )


def _onehot(action: np.ndarray, n_actions: int) -> np.ndarray:
    return np.asarray(action)[:, :, None] == np.arange(n_actions)
