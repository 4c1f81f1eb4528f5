"""The non-symbolic recoverer as a plug-in (thesis chapter 5): it compares snapshots itself.

Its presets: the selections of figure 5.4 (``dynamic``, ``all``, ``kN``, ``k<N>``), the
recoverers beyond the thesis (``discovery``, ``views``, ``objects``) and the exploration schemes
(``ie``, ``naive<N>``: dynamic selection with them); overrides may name the exploration's
keys alone. Its batch learner needs the feature vectors of the dataset situations; the
robot hands it the failure's colour and depth images and runs ``objects`` unless its method
names another preset.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from rs_behavior_recovery.ground_truth.exploration.presets import exploration_presets
from rs_behavior_recovery.non_symbolic.config import PRESETS, NonSymbolicConfig, fixed_selection
from rs_behavior_recovery.plugins import (
    BatchInputs,
    BatchLearner,
    Need,
    PerceptionInput,
    Presets,
    RecovererPlugin,
    RobotInputs,
)
from rs_behavior_recovery.recoverer import Recoverer


def _recoverer(config: NonSymbolicConfig, random_state: Any) -> Recoverer:
    from rs_behavior_recovery.non_symbolic.recoverer import NonSymbolicRecoverer

    return NonSymbolicRecoverer(config, random_state)


def _batch(
    config: NonSymbolicConfig, n_runs: int, random_state: Any, inputs: BatchInputs
) -> BatchLearner:
    from rs_behavior_recovery.non_symbolic.experiments import batch_learner

    # Without its own situation_features, the experiment's file of the config's feature set.
    if not config.situation_features:
        if inputs.situation_features is None:
            raise ValueError("the non-symbolic recoverer needs the situations' feature file")
        path = inputs.situation_features(config.features.kind.value)
        config = dataclasses.replace(config, situation_features=str(path))
    return batch_learner(config, n_runs, random_state)


CAMERA = (
    PerceptionInput("camera/rgb/image_raw", "sensor_msgs/Image", "colour"),
    PerceptionInput("camera/depth/image_raw", "sensor_msgs/Image", "depth"),
)
"""The colour and depth images the robot describes at each failure (5.1)."""

PLUGIN = RecovererPlugin(
    name="non_symbolic",
    schema=NonSymbolicConfig,
    make_batch=_batch,
    make_recoverer=_recoverer,
    presets=Presets(named=PRESETS, numbered={"k": fixed_selection}, default="egreedy")
    + exploration_presets(),
    needs=frozenset({Need.FEATURES}),
    robot=RobotInputs(observation_key="colour+depth", perception=CAMERA, preset="objects"),
    summary="uses the rewards of the most similar snapshots it remembers (chapter 5)",
)
"""``non_symbolic``: the thesis's defaults in the experiments (``non_symbolic/egreedy``),
``objects`` on the robot."""
