"""The symbolic recoverer as a plug-in (thesis chapter 6): it interprets the failure's concepts.

Its presets (:data:`~rs_behavior_recovery.symbolic.config.PRESETS`): ``dynamic``, the
representations of 6.3.4 (the default); ``bayes``, the original one alone (6.2);
``calibrated``, the calibrated learner. Its batch learner needs the concepts of each
dataset situation; the robot hands it the ``symbols`` of the failure scene.
"""

from __future__ import annotations

from typing import Any

from rs_behavior_recovery.plugins import (
    BatchInputs,
    BatchLearner,
    Need,
    Presets,
    RecovererPlugin,
)
from rs_behavior_recovery.recoverer import Recoverer
from rs_behavior_recovery.symbolic.config import PRESETS, SymbolicConfig


def _recoverer(config: SymbolicConfig, random_state: Any) -> Recoverer:
    from rs_behavior_recovery.symbolic.recoverer import symbolic_recoverer

    return symbolic_recoverer(config, random_state)


def _batch(
    config: SymbolicConfig, n_runs: int, random_state: Any, inputs: BatchInputs
) -> BatchLearner:
    from rs_behavior_recovery.symbolic.experiments import SymbolicBatchLearner

    if inputs.concepts is None:
        raise ValueError("the symbolic recoverer's batch learner needs the situations' concepts")
    return SymbolicBatchLearner(inputs.concepts, n_runs, config, random_state)


PLUGIN = RecovererPlugin(
    name="symbolic",
    schema=SymbolicConfig,
    make_batch=_batch,
    make_recoverer=_recoverer,
    presets=Presets(named=PRESETS, default="dynamic"),
    needs=frozenset({Need.CONCEPTS}),
    summary="interprets the failure's concepts with naive Bayes over representations (chapter 6)",
)
"""``symbolic``: reads the scene's ``symbols`` (the robot) or each situation's concepts
(the experiments, with ``+sp`` the perceived ones)."""
