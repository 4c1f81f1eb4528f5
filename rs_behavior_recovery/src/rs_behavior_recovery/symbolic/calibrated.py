"""A calibrated symbolic learner beside the faithful one of equations 6.1-6.9.

It keeps the thesis's representations and replaces what docs/symbolic.md measures as
their limits:

* **Evidence.** Per run, representation *cell* (the set of symbols ``r(O)`` of a scene)
  and solution, it counts successes and failures; the success rate of a solution in a
  cell is the mean of a Beta posterior whose prior is the solution's success rate over
  all cells (smoothed, ``(successes + 1) / (tries + 2)``) with weight
  ``prior_strength``. A solution whose success does not depend on the scene (the safe
  alternative route) thus keeps its success rate, and failures are never thrown away.
* **Representation.** Each representation predicts every outcome before it is learned;
  its running log-loss (a proper score, the negative log of its prequential marginal
  likelihood) decides: the representation with the lowest loss is used.
* **Exploration.** In the cell of the chosen representation, a solution tried there fewer
  than ``min_tries`` times comes first; otherwise each solution's success rate is read at
  an upper quantile of its posterior (``upper_bound``), drawn from it (``thompson``) or
  taken at its mean (``mean``), and multiplied by the solution's mean reward on success.
  There is no blind epsilon.

Like :class:`~rs_behavior_recovery.symbolic.learner.SymbolicBatch` it runs ``R``
independent runs at once (the experiments) or one (the live robot), from counts only.
"""

from __future__ import annotations

import dataclasses
import enum
from collections.abc import Sequence
from typing import Any

import numpy as np
from scipy.special import betaincinv

from rs_behavior_recovery.ground_truth.exploration.base import greedy
from rs_behavior_recovery.solutions import SOLUTIONS
from rs_behavior_recovery.symbolic.representations import Representation
from rs_util.concepts import Concept, scene_key


class ExploreBy(enum.Enum):
    """How the calibrated learner weighs what it does not know yet."""

    THOMPSON = "thompson"
    """A success rate drawn from each solution's Beta posterior."""
    UPPER_BOUND = "upper_bound"
    """The ``upper_quantile`` of each solution's Beta posterior."""
    MEAN = "mean"
    """The posterior mean: greedy once every solution was tried in the cell."""


@dataclasses.dataclass(frozen=True)
class CalibratedChoice:
    """One solution per run and the evidence it rests on (arrays ``(R,)``)."""

    action: np.ndarray
    representation: np.ndarray
    """Index of the representation of lowest running log-loss."""
    cell: np.ndarray
    """The scene's cell in that representation."""
    successes: np.ndarray
    """Successes of the chosen solution in that cell."""
    tries: np.ndarray
    """Tries of the chosen solution in that cell."""
    untried: np.ndarray
    """True where the solution was chosen because it was tried fewer than ``min_tries``
    times in the cell."""
    exploring: np.ndarray
    """True where a tried solution was chosen although another has the higher mean."""
    best: np.ndarray
    """The solution of highest posterior mean value (the greedy choice)."""


def smoothed_rate(n_success: np.ndarray, n_failure: np.ndarray) -> np.ndarray:
    """``(successes + 1) / (tries + 2)``: a success rate that is never 0 or 1."""
    return (n_success + 1.0) / (n_success + n_failure + 2.0)


def success_reward(reward_sum: np.ndarray, n_success: np.ndarray) -> np.ndarray:
    """Each solution's mean reward on success ``(R, A)``; before its first success the
    best mean of the others (1 before any success at all)."""
    known = n_success > 0
    mean = np.divide(reward_sum, n_success, out=np.zeros(known.shape), where=known)
    best = np.where(known, mean, -np.inf).max(axis=1)
    fallback = np.where(known.any(axis=1), best, 1.0)
    return np.where(known, mean, fallback[:, None])


class CalibratedBatch:
    """Beta evidence per representation cell, log-loss choice of representation."""

    def __init__(
        self,
        representations: Sequence[Representation],
        n_runs: int = 1,
        n_actions: int = len(SOLUTIONS),
        prior_strength: float = 0.5,
        explore_by: ExploreBy = ExploreBy.UPPER_BOUND,
        upper_quantile: float = 0.75,
        min_tries: int = 2,
        random_state: Any = None,
    ) -> None:
        if not representations:
            raise ValueError("need at least one representation")
        if not prior_strength > 0.0:
            raise ValueError(f"prior_strength must be positive, got {prior_strength}")
        if not 0.5 <= upper_quantile < 1.0:
            raise ValueError(f"upper_quantile must lie in [0.5, 1), got {upper_quantile}")
        if min_tries < 0:
            raise ValueError(f"min_tries cannot be negative, got {min_tries}")
        self.representations = list(representations)
        self.n_runs = n_runs
        self.n_actions = n_actions
        self.prior_strength = float(prior_strength)
        self.explore_by = ExploreBy(explore_by)
        self.upper_quantile = upper_quantile
        self.min_tries = int(min_tries)
        self.random_state = random_state
        self.rng_ = np.random.default_rng(random_state)
        self.cells_: list[tuple[int, tuple[str, ...]]] = []  # cell -> (representation, symbols)
        self.cell_ids_: dict[tuple[int, tuple[str, ...]], int] = {}
        self.scenes_: dict[tuple[str, ...], int] = {}
        self._scene_cells = np.zeros((16, len(self.representations)), dtype=np.int64)
        self.success_ = np.zeros((n_runs, 16, n_actions), dtype=np.int32)
        self.failure_ = np.zeros((n_runs, 16, n_actions), dtype=np.int32)
        self.n_success_ = np.zeros((n_runs, n_actions), dtype=np.int64)
        self.n_failure_ = np.zeros((n_runs, n_actions), dtype=np.int64)
        self.reward_sum_ = np.zeros((n_runs, n_actions))
        self.loss_ = np.zeros((n_runs, len(self.representations)))
        self._runs = np.arange(n_runs)

    # -- scenes and cells -----------------------------------------------------------------
    def add_scene(self, concepts: Sequence[Concept]) -> int:
        """The id of a scene, registering its cell under every representation."""
        key = scene_key(concepts)
        if key in self.scenes_:
            return self.scenes_[key]
        cells = [self._cell(i, r.transform(concepts)) for i, r in enumerate(self.representations)]
        scene = len(self.scenes_)
        if scene == self._scene_cells.shape[0]:
            self._scene_cells = np.pad(self._scene_cells, ((0, scene), (0, 0)))
        self._scene_cells[scene] = cells
        self.scenes_[key] = scene
        return scene

    def cell_of(self, scene: int, representation: int) -> int:
        return int(self._scene_cells[scene, representation])

    def symbols_of_cell(self, cell: int) -> tuple[str, ...]:
        return self.cells_[cell][1]

    # -- the model ------------------------------------------------------------------------
    def prior_mean(self) -> np.ndarray:
        """Each solution's smoothed success rate over all cells ``(R, A)``."""
        return smoothed_rate(self.n_success_, self.n_failure_)

    def success_reward(self) -> np.ndarray:
        """Each solution's mean reward on success ``(R, A)`` (:func:`success_reward`)."""
        return success_reward(self.reward_sum_, self.n_success_)

    def posterior(self, cells: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Beta parameters ``(a, b)`` of every solution's success rate in ``cells`` ``(R, A)``."""
        m, prior = self.prior_strength, self.prior_mean()
        success = self.success_[self._runs, cells]
        failure = self.failure_[self._runs, cells]
        return success + m * prior, failure + m * (1.0 - prior)

    def choose(self, scenes: np.ndarray, available: np.ndarray | None = None) -> CalibratedChoice:
        """Per run: the representation of lowest log-loss, then a solution in its cell."""
        scenes = np.asarray(scenes, dtype=np.int64)
        if available is None:
            available = np.ones((self.n_runs, self.n_actions), dtype=bool)
        available = np.broadcast_to(available, (self.n_runs, self.n_actions))
        representation = self.loss_.argmin(axis=1)  # the first of equal losses
        cells = self._scene_cells[scenes, representation]
        a, b = self.posterior(cells)
        tries = self.success_[self._runs, cells] + self.failure_[self._runs, cells]
        value = self.success_reward()
        mean = a / (a + b) * value
        untried = available & (tries < self.min_tries)
        if self.explore_by is ExploreBy.THOMPSON:
            rate = self.rng_.beta(a, b)
        elif self.explore_by is ExploreBy.UPPER_BOUND:
            rate = betaincinv(a, b, self.upper_quantile)
        else:
            rate = a / (a + b)
        some_untried = untried.any(axis=1)
        pool = np.where(some_untried[:, None], untried, available)
        action = greedy(np.where(some_untried[:, None], 0.0, rate * value), pool, self.rng_)
        best = greedy(mean, available, self.rng_)
        chosen_mean = mean[self._runs, action]
        return CalibratedChoice(
            action=action,
            representation=representation,
            cell=cells,
            successes=self.success_[self._runs, cells, action],
            tries=tries[self._runs, action],
            untried=some_untried,
            exploring=~some_untried & (chosen_mean < mean[self._runs, best]),
            best=best,
        )

    def learn(self, scenes: np.ndarray, actions: np.ndarray, rewards: np.ndarray) -> None:
        """Score every representation's prediction of the outcome, then count it."""
        cells = self._scene_cells[np.asarray(scenes, dtype=np.int64)]  # (R, n_rep)
        actions = np.asarray(actions, dtype=np.int64)
        rewards = np.asarray(rewards, dtype=float)
        success = rewards > 0.0
        runs, columns = self._runs[:, None], actions[:, None]
        m = self.prior_strength
        prior = self.prior_mean()[self._runs, actions][:, None]
        s = self.success_[runs, cells, columns]
        f = self.failure_[runs, cells, columns]
        p = (s + m * prior) / (s + f + m)
        self.loss_ -= np.log(np.where(success[:, None], p, 1.0 - p))
        # A scene's cells are distinct across representations, so no index repeats in a run.
        self.success_[runs, cells, columns] += success[:, None]
        self.failure_[runs, cells, columns] += ~success[:, None]
        self.n_success_[self._runs, actions] += success
        self.n_failure_[self._runs, actions] += ~success
        self.reward_sum_[self._runs, actions] += np.where(success, rewards, 0.0)

    def add_action(self) -> int:
        """Append a solution for every run (a behaviour declared a new one)."""
        self.success_ = np.pad(self.success_, ((0, 0), (0, 0), (0, 1)))
        self.failure_ = np.pad(self.failure_, ((0, 0), (0, 0), (0, 1)))
        for name in ("n_success_", "n_failure_", "reward_sum_"):
            setattr(self, name, np.pad(getattr(self, name), ((0, 0), (0, 1))))
        self.n_actions += 1
        return self.n_actions - 1

    def _cell(self, representation: int, symbols: tuple[str, ...]) -> int:
        key = (representation, tuple(sorted(symbols)))
        if key not in self.cell_ids_:
            self.cell_ids_[key] = len(self.cells_)
            self.cells_.append(key)
            capacity = self.success_.shape[1]
            if len(self.cells_) > capacity:
                grow = ((0, 0), (0, capacity), (0, 0))
                self.success_ = np.pad(self.success_, grow)
                self.failure_ = np.pad(self.failure_, grow)
        return self.cell_ids_[key]
