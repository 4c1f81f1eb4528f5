"""Ground-truth failure recovery (thesis chapter 4), free of ROS.

The robot is told the failure state as a label, so learning reduces to a k-armed bandit
per state over the recovery solutions (4.1, 4.2). :mod:`.action_values` keeps the rewards
per (run, state, action) (4.4); :mod:`.exploration` holds the schemes of 4.3, which the
recoverers of chapters 5 and 6 reuse; :mod:`.batch` is the learner for ``R`` runs that the
experiments run, :mod:`.recoverer` the live robot's ``R = 1`` wrapper around it.
"""

from rs_behavior_recovery.ground_truth.action_values import ActionValueTable, ArmStatistics
from rs_behavior_recovery.ground_truth.batch import GroundTruthBatch, GroundTruthConfig
from rs_behavior_recovery.ground_truth.recoverer import GroundTruthRecoverer, create_ground_truth

__all__ = [
    "ActionValueTable",
    "ArmStatistics",
    "GroundTruthBatch",
    "GroundTruthConfig",
    "GroundTruthRecoverer",
    "create_ground_truth",
]
