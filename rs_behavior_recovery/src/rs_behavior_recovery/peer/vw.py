"""Vowpal Wabbit's contextual bandit as a batch learner of ``R`` runs (``peer/vw``).

Each run is one VW workspace with ``--cb_explore_adf`` (action-dependent features: one
line per solution, ``|a <solution>``, beside the shared context ``|c <tokens>``, crossed
by ``-q ca``), exploring ε-greedy or by SquareCB. The context of a dataset situation is a
function the plug-in is given (:func:`concept_tokens`: one token per word of each concept
and per conjunction of its words); the learner never sees a label or a rule. The cost of
an attempt is its reward scaled to [-1, 0] by the largest reward the run has seen.
"""

from __future__ import annotations

import enum
import itertools
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from rs_behavior_recovery.solutions import SOLUTIONS
from rs_util.concepts import Concept

Context = Callable[[Any], list[str]]
"""What a situation (its concepts, or whatever the plug-in's needs hand it) is to VW: the
tokens of its shared context line."""


class VWExploration(enum.Enum):
    """How the contextual bandit explores."""

    EPSILON = "epsilon"
    """ε-greedy: a uniformly random solution with probability ``epsilon``."""
    SQUARECB = "squarecb"
    """SquareCB (Foster and Rakhlin): probabilities from the gaps of the predicted costs."""


def concept_tokens(concepts: Sequence[Concept]) -> list[str]:
    """Each concept's words and every conjunction of them (``red``, ``red_ball``,
    ``left_red_ball``, ...); ``nothing`` for an empty scene."""
    tokens: set[str] = set()
    for concept in concepts:
        words = [word.value for word in concept.words().values()]
        for size in range(1, len(words) + 1):
            tokens.update("_".join(c) for c in itertools.combinations(words, size))
    return sorted(tokens) or ["nothing"]


def feature_tokens(vector: np.ndarray) -> list[str]:
    """A raw feature vector as VW's numeric features ``f<i>:<value>``, its zeros left out
    (VW reads an absent feature as 0); ``empty`` for an all-zero vector."""
    values = np.asarray(vector, dtype=np.float64).ravel()
    if not np.isfinite(values).all():
        raise ValueError("a feature vector holds NaN or infinite values")
    return [f"f{i}:{values[i]:.6g}" for i in np.flatnonzero(values)] or ["empty"]


class VWBatch:
    """``R`` independent VW contextual bandits over the situations' contexts."""

    def __init__(
        self,
        contexts: Sequence[list[str]],
        n_runs: int,
        exploration: VWExploration = VWExploration.EPSILON,
        epsilon: float = 0.05,
        gamma_scale: float = 10.0,
        random_state: Any = None,
    ) -> None:
        import vowpalwabbit  # imported here: only this peer needs it

        self.exploration = VWExploration(exploration)
        self.n_runs = n_runs
        self.n_actions = len(SOLUTIONS)
        self.rng_ = np.random.default_rng(random_state)
        seeds = self.rng_.integers(0, 2**31 - 1, size=n_runs)
        explore = (
            f"--epsilon {epsilon}"
            if self.exploration is VWExploration.EPSILON
            else f"--squarecb --gamma_scale {gamma_scale}"
        )
        self.workspaces_ = [
            vowpalwabbit.Workspace(
                f"--cb_explore_adf -q ca {explore} --quiet --random_seed {int(seed)}"
            )
            for seed in seeds
        ]
        self.shared_ = [f"shared |c {' '.join(tokens)}" for tokens in contexts]
        self.actions_ = [f"|a {solution.value}" for solution in SOLUTIONS]
        self.best_reward_ = np.zeros(n_runs)
        self.probability_ = np.ones(n_runs)

    def _example(self, situation: int, chosen: tuple[int, float, float] | None = None) -> list:
        lines = [self.shared_[situation]]
        for index, action in enumerate(self.actions_):
            if chosen is not None and chosen[0] == index:
                lines.append(f"0:{chosen[1]:.6f}:{chosen[2]:.6f} {action}")
            else:
                lines.append(action)
        return lines

    def choose(self, states: np.ndarray | None, situations: np.ndarray) -> np.ndarray:
        actions = np.empty(self.n_runs, dtype=np.int64)
        draws = self.rng_.random(self.n_runs)  # the action is drawn from VW's pmf here
        for run, (vw, situation) in enumerate(zip(self.workspaces_, situations, strict=True)):
            pmf = np.asarray(vw.predict(self._example(int(situation))), dtype=float)
            pmf = pmf / pmf.sum()
            action = int(np.searchsorted(np.cumsum(pmf), draws[run], side="right"))
            actions[run] = min(action, self.n_actions - 1)
            self.probability_[run] = pmf[actions[run]]
        return actions

    def learn(
        self,
        states: np.ndarray | None,
        situations: np.ndarray,
        actions: np.ndarray,
        rewards: np.ndarray,
    ) -> None:
        self.best_reward_ = np.maximum(self.best_reward_, rewards)
        scale = np.where(self.best_reward_ > 0, self.best_reward_, 1.0)
        for run, vw in enumerate(self.workspaces_):
            cost = -float(rewards[run]) / scale[run]
            example = self._example(
                int(situations[run]), (int(actions[run]), cost, float(self.probability_[run]))
            )
            vw.learn(example)
