"""The experiment path: learning curves from a per-situation feature matrix (5.5, 3.7).

The input is a feature matrix with one row per dataset situation, ``(n_situations,
450)`` (features of each recorded snapshot, 5.1). :func:`batch_learner` builds the
learner for ``R`` runs over it that the experiment runner (rs_exp) drives: the runner
draws the failures and samples the rewards, this package knows nothing of either.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rs_behavior_recovery.ground_truth.exploration import make_exploration
from rs_behavior_recovery.non_symbolic.batch import NonSymbolicBatch
from rs_behavior_recovery.non_symbolic.config import NonSymbolicConfig, ValueRule
from rs_behavior_recovery.non_symbolic.discovery import DiscoveryBatch
from rs_behavior_recovery.non_symbolic.objects_batch import ObjectsBatch
from rs_behavior_recovery.non_symbolic.situations import (
    SituationDistances,
    load_situation_distances,
)
from rs_behavior_recovery.non_symbolic.views import ViewsBatch


def batch_learner(
    config: NonSymbolicConfig,
    n_runs: int,
    random_state: Any = None,
    distances: SituationDistances | np.ndarray | None = None,
) -> NonSymbolicBatch | DiscoveryBatch | ViewsBatch | ObjectsBatch:
    """A batch learner; without ``distances``, from ``config.situation_features``."""
    if distances is None:
        distances = load_situation_distances(config.situation_features, config.features.n_features)
    elif not isinstance(distances, SituationDistances):
        distances = SituationDistances(distances, config.features.n_features)
    if config.rule is ValueRule.OBJECTS:
        return ObjectsBatch(
            distances.features,
            config.object_view_list(),
            config.features.objects,
            config.set_weights,
            make_exploration(config.exploration),
            config.state_rule,
            config.radius,
            config.bandwidth,
            config.concentration,
            n_runs,
            random_state=random_state,
            kin=config.kin_config(),
        )
    if config.rule is ValueRule.VIEWS:
        return ViewsBatch(
            distances.features,
            config.view_list(),
            config.features.hue_depth.depth_bins,
            make_exploration(config.exploration),
            config.radius,
            n_runs,
            random_state=random_state,
            blocks=config.features.hue_depth_blocks,
            kin=config.kin_config(),
        )
    if config.rule is ValueRule.DISCOVERED_STATES:
        return DiscoveryBatch(
            distances,
            make_exploration(config.exploration),
            config.radius,
            n_runs,
            random_state=random_state,
            pool_k=config.pool_k,
        )
    return NonSymbolicBatch(
        distances,
        config.selector(),
        make_exploration(config.exploration),
        n_runs=n_runs,
        random_state=random_state,
    )
