"""rs_behavior_recovery: which recovery solution fits a failure (thesis chapters 4-6), free of ROS.

The root holds what every recoverer shares: the interface (:mod:`.recoverer`), the
solutions and techniques (:mod:`.solutions`), the plug-in a recoverer declares itself
with (:mod:`.plugins`), the recoverers by name (:mod:`.registry`) and the method strings
that name one with a preset (:mod:`.methods`). Each chapter has its subpackage, which
declares its plug-in in its ``plugin.py``: :mod:`.ground_truth` (chapter 4, with the
exploration schemes of 4.3 that the other recoverers reuse), :mod:`.non_symbolic`
(chapter 5) and :mod:`.symbolic` (chapter 6).
"""

from rs_behavior_recovery.plugins import BatchLearner, Need, RecovererPlugin
from rs_behavior_recovery.recoverer import Decision, FailureContext, Recoverer
from rs_behavior_recovery.registry import RecovererName, create
from rs_behavior_recovery.solutions import SOLUTIONS, Solution, Technique

__all__ = [
    "SOLUTIONS",
    "BatchLearner",
    "Decision",
    "FailureContext",
    "Need",
    "Recoverer",
    "RecovererName",
    "RecovererPlugin",
    "Solution",
    "Technique",
    "create",
]
