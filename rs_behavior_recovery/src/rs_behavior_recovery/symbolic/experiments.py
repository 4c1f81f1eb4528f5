"""The fast batch path of the experiments: ``R`` independent runs of ``T`` attempts (3.7).

:class:`SymbolicBatchLearner` is the symbolic learner (:class:`SymbolicBatch`) behind the
array interface of the experiment runner (``choose(states, situations)``, ``learn``), one
vectorised step per attempt. The runner (rs_exp) plays the failures and samples the
rewards; this package knows nothing of either.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from rs_behavior_recovery.symbolic.calibrated import CalibratedBatch
from rs_behavior_recovery.symbolic.config import SymbolicConfig, SymbolicLearner, build
from rs_behavior_recovery.symbolic.induced import InducedBatch
from rs_behavior_recovery.symbolic.induced_tests import candidate_tests, level_partitions
from rs_behavior_recovery.symbolic.learner import SymbolicBatch
from rs_util.ontology import Ontology
from rs_util.sentence import to_concepts


class SymbolicBatchLearner:
    """The runner's batch-learner interface over :class:`SymbolicBatch` (or, with
    ``learner: calibrated``, :class:`CalibratedBatch`; with ``learner: induced``,
    :class:`InducedBatch`).

    ``scenes[i]`` is what the robot sees in dataset situation ``i`` (e.g.
    ``situation.concepts``); the runner's state labels are not used: the symbolic
    recoverer interprets the scene itself.
    """

    def __init__(
        self,
        scenes: Sequence[Any],
        n_runs: int,
        config: SymbolicConfig | None = None,
        random_state: Any = None,
    ) -> None:
        config = config if config is not None else SymbolicConfig()
        ontology, representations = build(config)
        self.batch_: SymbolicBatch | CalibratedBatch | InducedBatch
        if config.learner is SymbolicLearner.INDUCED:
            self.batch_ = make_induced(config, ontology, n_runs, random_state)
        else:
            self.batch_ = make_batch(config, representations, n_runs, random_state)
        self.scene_of_ = np.array(
            [self.batch_.add_scene(to_concepts(s, ontology)) for s in scenes], dtype=np.int64
        )

    def choose(self, states: np.ndarray | None, situations: np.ndarray) -> np.ndarray:
        return self.batch_.choose(self.scene_of_[situations]).action

    def learn(
        self,
        states: np.ndarray | None,
        situations: np.ndarray,
        actions: np.ndarray,
        rewards: np.ndarray,
    ) -> None:
        self.batch_.learn(self.scene_of_[situations], actions, rewards)


def make_batch(
    config: SymbolicConfig, representations: Sequence[Any], n_runs: int, random_state: Any
) -> SymbolicBatch | CalibratedBatch:
    """The learner ``config.learner`` names, over ``representations``, for ``n_runs`` runs."""
    if config.learner is SymbolicLearner.CALIBRATED:
        return CalibratedBatch(
            representations,
            n_runs=n_runs,
            prior_strength=config.prior_strength,
            explore_by=config.explore_by,
            upper_quantile=config.upper_quantile,
            min_tries=config.min_tries,
            random_state=random_state,
        )
    return SymbolicBatch(
        representations, n_runs=n_runs, epsilon=config.epsilon, random_state=random_state
    )


def make_induced(
    config: SymbolicConfig, ontology: Ontology, n_runs: int, random_state: Any
) -> InducedBatch:
    """The induced learner over the tests the ontology allows, for ``n_runs`` runs."""
    tests = candidate_tests(ontology)
    return InducedBatch(
        tests,
        n_runs=n_runs,
        prior_strength=config.prior_strength,
        split_cost=config.split_cost,
        leaf_strength=config.leaf_strength,
        max_depth=config.max_depth,
        refit_every=config.refit_every,
        random_state=random_state,
        partitions=level_partitions(tests, config.level_facets) if config.level_facets else (),
        cell_cost=config.cell_cost,
        sample_model=config.sample_model,
    )
