"""The oracle (``oracle/<preset>``), a recoverer that exists only in the experiments.

It is the ground-truth recoverer told each failure's decisive state (the scenario's
``decisive`` labelling), which no robot can know: the best a learner of the scenario's
solutions can do, the yardstick of the other recoverers (:mod:`rs_exp.oracle_share`). It
takes the ground truth's presets (``oracle/ie``) and is a plug-in like any other; the
experiments name it in :data:`rs_exp.methods.EXPERIMENT_PLUGINS`.
"""

from __future__ import annotations

import dataclasses

from rs_behavior_recovery.ground_truth.plugin import PLUGIN as GROUND_TRUTH
from rs_behavior_recovery.plugins import Need

ORACLE = dataclasses.replace(
    GROUND_TRUTH,
    name="oracle",
    make_recoverer=None,
    needs=frozenset({Need.DECISIVE_LABELS}),
    summary="the ground-truth recoverer told the decisive state (experiments only)",
)
