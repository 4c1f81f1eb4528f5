"""The symbolic learner (thesis 6.2, 6.3.3), vectorised over ``R`` independent runs.

Per run, per symbol ``(representation, symbol)`` and per solution it keeps how often the
solution succeeded and failed with the symbol present, and per solution how often it
succeeded and failed at all: the sufficient statistics of equations 6.2-6.8, updated
incrementally, so a decision never scans the stored experiences. A scene is registered
once (:meth:`SymbolicBatch.add_scene`): its symbols under every representation become rows
of the count arrays. The experiments run ``R = 1000``; the live robot is ``R = 1``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from typing import Any

import numpy as np

from rs_behavior_recovery.ground_truth.exploration.base import greedy, random_choice
from rs_behavior_recovery.solutions import SOLUTIONS
from rs_behavior_recovery.symbolic import bayes
from rs_behavior_recovery.symbolic.representations import Representation
from rs_util.concepts import Concept, scene_key

PADDING = 0
"""Row of the count arrays that stands for "no symbol" in a padded scene; always zero."""
NO_SYMBOL: tuple[int, str] = (-1, "")
"""The ``(representation, symbol)`` of row :data:`PADDING`, which stands for none."""


@dataclasses.dataclass(frozen=True)
class SymbolicChoice:
    """One solution per run, with what the choice rests on (arrays ``(R,)``)."""

    action: np.ndarray
    score: np.ndarray
    """``p(s|r(O))`` of the chosen solution in the winning representation (6.9)."""
    representation: np.ndarray
    """Index of the winning representation."""
    symbol: np.ndarray
    """Row of the strongest symbol of the winning representation for the solution."""
    explored: np.ndarray
    """True where an epsilon-greedy step chose at random."""


class SymbolicBatch:
    """Naive Bayes over dynamic representations (6.1-6.9) for ``n_runs`` runs.

    ``epsilon`` > 0 adds epsilon-greedy exploration on top (SPEC 7: off by default). All
    runs share the generator seeded by ``random_state``; ties break uniformly at random.
    """

    def __init__(
        self,
        representations: Sequence[Representation],
        n_runs: int = 1,
        n_actions: int = len(SOLUTIONS),
        epsilon: float = 0.0,
        random_state: Any = None,
    ) -> None:
        if not representations:
            raise ValueError("need at least one representation")
        if not 0.0 <= epsilon <= 1.0:
            raise ValueError(f"epsilon must lie in [0, 1], got {epsilon}")
        self.representations = list(representations)
        self.n_runs = n_runs
        self.n_actions = n_actions
        self.epsilon = epsilon
        self.random_state = random_state
        self.rng_ = np.random.default_rng(random_state)
        self.symbols_: list[tuple[int, str]] = [NO_SYMBOL]  # row -> (representation, symbol)
        self.rows_: dict[tuple[int, str], int] = {}
        self.scenes_: dict[tuple[str, ...], int] = {}
        self._scene_rows = np.zeros((16, len(self.representations), 1), dtype=np.int64)
        shape = (n_runs, 16, n_actions)
        self.o_success_: np.ndarray = np.zeros(shape, dtype=np.int32)
        self.o_failure_: np.ndarray = np.zeros(shape, dtype=np.int32)
        self.o_reward_: np.ndarray = np.zeros(shape)
        self.o_reward_sq_: np.ndarray = np.zeros(shape)
        self.n_success_ = np.zeros((n_runs, n_actions), dtype=np.int64)
        self.n_failure_ = np.zeros((n_runs, n_actions), dtype=np.int64)
        self._runs = np.arange(n_runs)

    # -- scenes ----------------------------------------------------------------------------
    def add_scene(self, concepts: Sequence[Concept]) -> int:
        """The id of a scene, registering its symbols under every representation."""
        key = scene_key(concepts)
        if key in self.scenes_:
            return self.scenes_[key]
        rows = [
            [self._row(i, symbol) for symbol in r.transform(concepts)]
            for i, r in enumerate(self.representations)
        ]
        scene = len(self.scenes_)
        width = max(len(r) for r in rows)
        # Room for the new scene: capacity doubles, so registering is amortised O(1).
        grow_scenes = self._scene_rows.shape[0] if scene == self._scene_rows.shape[0] else 0
        grow_width = max(0, width - self._scene_rows.shape[2])
        if grow_scenes or grow_width:
            self._scene_rows = np.pad(
                self._scene_rows,
                ((0, grow_scenes), (0, 0), (0, grow_width)),
                constant_values=PADDING,
            )
        for i, r in enumerate(rows):
            self._scene_rows[scene, i, : len(r)] = r
        self.scenes_[key] = scene
        return scene

    @property
    def scene_rows_(self) -> np.ndarray:
        """Symbol rows of every registered scene ``(n_scenes, n_rep, K)``, PADDING-filled."""
        return self._scene_rows[: len(self.scenes_)]

    def symbols_of(self, scene: int, representation: int) -> list[str]:
        """The symbols ``r(O)`` of a registered scene."""
        rows = self.scene_rows_[scene, representation]
        return [self.symbols_[row][1] for row in rows if row != PADDING]

    # -- equations 6.2-6.9 -----------------------------------------------------------------
    def scores(self, scenes: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``p(s|r(O))`` per run, representation and solution ``(R, n_rep, A)``.

        Also returns ``p(s|o)`` per symbol ``(R, n_rep, K, A)`` and the symbol rows
        ``(R, n_rep, K)`` it refers to (``PADDING`` where a scene has fewer symbols).
        """
        rows = self.scene_rows_[np.asarray(scenes, dtype=np.int64)]
        runs = self._runs[:, None, None]
        n_success = self.n_success_[:, None, None, :]
        n_failure = self.n_failure_[:, None, None, :]
        # 6.3-6.8 per symbol, then 6.2 over the symbols of each representation.
        p_so = bayes.symbol_posterior(
            self.o_success_[runs, rows], self.o_failure_[runs, rows], n_success, n_failure
        )
        p_given_obs = bayes.combine(p_so, (rows != PADDING)[..., None], axis=-2)
        tried = (self.n_success_ + self.n_failure_ > 0)[:, None, :]
        return np.where(tried, p_given_obs, bayes.NEUTRAL), p_so, rows

    def choose(self, scenes: np.ndarray, available: np.ndarray | None = None) -> SymbolicChoice:
        """Equations 6.1 and 6.9: the solution of highest ``p(s|r(O))`` over all representations."""
        scores, p_so, rows = self.scores(scenes)
        if available is None:
            available = np.ones((self.n_runs, self.n_actions), dtype=bool)
        available = np.broadcast_to(available, (self.n_runs, self.n_actions))
        # 6.9: for each solution its best representation; 6.1 then picks the solution.
        best = scores.max(axis=1)  # (R, A)
        action = greedy(best, available, self.rng_)
        explored = np.zeros(self.n_runs, dtype=bool)
        if self.epsilon > 0.0:
            explored = self.rng_.random(self.n_runs) < self.epsilon
            action = np.where(explored, random_choice(available, self.rng_), action)
        # The explanation: the first representation that reaches the chosen score, and its
        # symbol with the highest p(s|o) for the chosen solution.
        chosen = scores[self._runs, :, action]  # (R, n_rep)
        representation = chosen.argmax(axis=1)
        symbol_p = p_so[self._runs, representation, :, action]  # (R, K)
        symbol_rows = rows[self._runs, representation]
        strongest = np.where(symbol_rows != PADDING, symbol_p, -np.inf).argmax(axis=1)
        return SymbolicChoice(
            action,
            chosen[self._runs, representation],
            representation,
            symbol_rows[self._runs, strongest],
            explored,
        )

    def learn(self, scenes: np.ndarray, actions: np.ndarray, rewards: np.ndarray) -> None:
        """Count each run's experience: success is a reward > 0 (6.4-6.6)."""
        rows = self.scene_rows_[np.asarray(scenes, dtype=np.int64)].reshape(self.n_runs, -1)
        actions = np.asarray(actions, dtype=np.int64)
        rewards = np.asarray(rewards, dtype=float)
        success = rewards > 0.0
        runs, columns = self._runs[:, None], actions[:, None]
        # Within a run a scene's rows are distinct except PADDING, which is reset below.
        self.o_success_[runs, rows, columns] += success[:, None]
        self.o_failure_[runs, rows, columns] += ~success[:, None]
        self.o_reward_[runs, rows, columns] += rewards[:, None]
        self.o_reward_sq_[runs, rows, columns] += rewards[:, None] ** 2
        for counts in (self.o_success_, self.o_failure_, self.o_reward_, self.o_reward_sq_):
            counts[:, PADDING] = 0
        self.n_success_[self._runs, actions] += success
        self.n_failure_[self._runs, actions] += ~success

    def add_action(self) -> int:
        """Append a solution for every run (a behaviour declared a new one)."""
        grow = ((0, 0), (0, 0), (0, 1))
        for name in ("o_success_", "o_failure_", "o_reward_", "o_reward_sq_"):
            setattr(self, name, np.pad(getattr(self, name), grow))
        self.n_success_ = np.pad(self.n_success_, ((0, 0), (0, 1)))
        self.n_failure_ = np.pad(self.n_failure_, ((0, 0), (0, 1)))
        self.n_actions += 1
        return self.n_actions - 1

    def _row(self, representation: int, symbol: str) -> int:
        key = (representation, symbol)
        if key not in self.rows_:
            self.rows_[key] = len(self.symbols_)
            self.symbols_.append(key)
            if len(self.symbols_) > self.o_success_.shape[1]:
                grow = ((0, 0), (0, self.o_success_.shape[1]), (0, 0))
                for name in ("o_success_", "o_failure_", "o_reward_", "o_reward_sq_"):
                    setattr(self, name, np.pad(getattr(self, name), grow))
        return self.rows_[key]
