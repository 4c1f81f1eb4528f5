"""The experiments' path: :class:`GroundTruthBatch` behind the runner's array interface.

The runner (rs_exp) draws the failures and samples the rewards; the learner is told each
failure's state, the runner's ``states``, or, when the experiment labels the situations
itself (the oracle's decisive states), the state of each run's situation.
"""

from __future__ import annotations

import numpy as np

from rs_behavior_recovery.ground_truth.batch import GroundTruthBatch


class GroundTruthBatchLearner:
    """:class:`GroundTruthBatch` told the failure states (thesis chapter 4).

    ``situation_states``: the state of each dataset situation, which then replaces the
    runner's ``states``; ``n_states`` states are allocated up front either way.
    """

    def __init__(
        self,
        batch: GroundTruthBatch,
        n_states: int,
        situation_states: np.ndarray | None = None,
    ) -> None:
        self.batch = batch
        self.situation_states = situation_states
        batch.table_.ensure_states(n_states)

    def choose(self, states: np.ndarray | None, situations: np.ndarray) -> np.ndarray:
        return self.batch.choose(self._states(states, situations)).action

    def learn(
        self,
        states: np.ndarray | None,
        situations: np.ndarray,
        actions: np.ndarray,
        rewards: np.ndarray,
    ) -> None:
        self.batch.learn(self._states(states, situations), actions, rewards)

    def _states(self, states: np.ndarray | None, situations: np.ndarray) -> np.ndarray:
        if self.situation_states is None:
            assert states is not None, "the ground-truth recoverer is told the states"
            return states
        return self.situation_states[situations]
