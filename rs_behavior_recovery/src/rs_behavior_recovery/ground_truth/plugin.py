"""The ground-truth recoverer as a plug-in (thesis chapter 4): told each failure's label.

Its presets are the exploration schemes of 4.3 (``ground_truth/naive25``,
``ground_truth/ie,quantile=z``); its batch learner needs the failures' ground-truth states,
or, for an experiment's oracle, the decisive state of each situation.
"""

from __future__ import annotations

from typing import Any

from rs_behavior_recovery.ground_truth.batch import GroundTruthBatch, GroundTruthConfig
from rs_behavior_recovery.ground_truth.exploration import make_exploration
from rs_behavior_recovery.ground_truth.exploration.presets import exploration_presets
from rs_behavior_recovery.plugins import BatchInputs, BatchLearner, Need, RecovererPlugin
from rs_behavior_recovery.recoverer import Recoverer


def _recoverer(config: GroundTruthConfig, random_state: Any) -> Recoverer:
    from rs_behavior_recovery.ground_truth.recoverer import GroundTruthRecoverer

    return GroundTruthRecoverer(config, random_state)


def _batch(
    config: GroundTruthConfig, n_runs: int, random_state: Any, inputs: BatchInputs
) -> BatchLearner:
    from rs_behavior_recovery.ground_truth.experiments import GroundTruthBatchLearner

    batch = GroundTruthBatch(
        make_exploration(config.exploration), n_runs=n_runs, random_state=random_state
    )
    return GroundTruthBatchLearner(batch, inputs.n_states, inputs.situation_states)


PLUGIN = RecovererPlugin(
    name="ground_truth",
    schema=GroundTruthConfig,
    make_batch=_batch,
    make_recoverer=_recoverer,
    presets=exploration_presets(),
    needs=frozenset({Need.LABELS}),
    summary="learns per ground-truth failure label (chapter 4)",
)
"""``ground_truth``: the failure's label (``FailureContext.label``, from the failure event)
decides; the scene's symbols are what the brain keeps with each experience."""
