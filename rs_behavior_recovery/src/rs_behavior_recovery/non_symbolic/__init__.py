"""Non-symbolic failure recovery (thesis chapter 5, appendix A): ROS-free.

A failure is described by histograms of its colour and depth snapshot (5.1); decisions
use the rewards of the most similar past failures (5.2), as many as the two sliding-window
cut-offs of appendix A select (5.3, 5.4).

Example::

    features = snapshot_features(colour, depth)    # (450,) from uint8 RGB, float32 metres
    recoverer = NonSymbolicRecoverer(random_state=0)
    decision = recoverer.choose(FailureContext("enter_room", options, observation=features))
"""

from __future__ import annotations

from rs_behavior_recovery.non_symbolic.batch import BatchChoice, NonSymbolicBatch
from rs_behavior_recovery.non_symbolic.config import NonSymbolicConfig, load_non_symbolic_config
from rs_behavior_recovery.non_symbolic.errors import NonSymbolicError, SnapshotError
from rs_behavior_recovery.non_symbolic.experiments import batch_learner
from rs_behavior_recovery.non_symbolic.features import (
    N_FEATURES,
    EmptyArea,
    FeatureConfig,
    as_feature_vector,
    feature_slices,
    snapshot_features,
)
from rs_behavior_recovery.non_symbolic.learner import Choice, NonSymbolicLearner
from rs_behavior_recovery.non_symbolic.memory import ExperienceMemory
from rs_behavior_recovery.non_symbolic.recoverer import NonSymbolicRecoverer, create_non_symbolic
from rs_behavior_recovery.non_symbolic.selection import (
    Criteria,
    Cutoffs,
    ExperienceSelector,
    SelectionMode,
    SortedExperience,
    selected_arms,
    sliding_window_cutoff,
)
from rs_behavior_recovery.non_symbolic.situations import (
    SituationDistances,
    feature_matrix,
    load_situation_distances,
)

__all__ = [
    "N_FEATURES",
    "BatchChoice",
    "Choice",
    "Criteria",
    "Cutoffs",
    "EmptyArea",
    "ExperienceMemory",
    "ExperienceSelector",
    "FeatureConfig",
    "NonSymbolicBatch",
    "NonSymbolicConfig",
    "NonSymbolicError",
    "NonSymbolicLearner",
    "NonSymbolicRecoverer",
    "SelectionMode",
    "SituationDistances",
    "SnapshotError",
    "SortedExperience",
    "as_feature_vector",
    "batch_learner",
    "create_non_symbolic",
    "feature_matrix",
    "feature_slices",
    "load_non_symbolic_config",
    "load_situation_distances",
    "selected_arms",
    "sliding_window_cutoff",
    "snapshot_features",
]
