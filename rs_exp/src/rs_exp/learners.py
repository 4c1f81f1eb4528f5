"""Batch learners for the experiments: what a method's plug-in makes of what it needs.

The runner drives a learner with one failure per run per attempt: the state indices (for
recoverers told the ground truth) and the dataset situations (for recoverers that
perceive the scene themselves). A plug-in declares what its batch learner needs
(:class:`~rs_behavior_recovery.plugins.Need`); :func:`batch_inputs` hands it that, and
nothing here knows one recoverer from another.
"""

from __future__ import annotations

import functools
from typing import Any

import numpy as np

from rs_behavior_recovery.plugins import BatchInputs, BatchLearner, Need
from rs_exp import workspace
from rs_exp.methods import Method
from rs_exp.perceived_scenes import read_perceived_scenes
from rs_exp.scenario import Scenario
from rs_exp.situations import build_situations


def make_batch_learner(
    method: Method, n_runs: int, random_state: int | np.random.SeedSequence, scenario: Scenario
) -> BatchLearner:
    """The batch learner of ``method`` for ``n_runs`` runs of ``scenario``, all of its
    randomness from ``random_state`` (a seed or a ``SeedSequence``)."""
    plugin = method.plugin
    return plugin.batch(method.config(), n_runs, random_state, batch_inputs(method, scenario))


def batch_inputs(method: Method, scenario: Scenario) -> BatchInputs:
    """What the plug-in of ``method`` needs from ``scenario`` and the dataset."""
    needs = method.plugin.needs
    given: dict[str, Any] = {}
    if Need.LABELS in needs:
        given["n_states"] = scenario.n_states
    if Need.DECISIVE_LABELS in needs:
        given["n_states"] = len(scenario.decisive_labels)
        given["situation_states"] = scenario.decisive_state
    if Need.CONCEPTS in needs:
        # Each dataset situation's concepts, never its label: the ground truth's, or with
        # +sp what symbol perception found in its images.
        situations = build_situations()
        if method.perceives:
            given["concepts"] = read_perceived_scenes(workspace.perceived_path(), len(situations))
        else:
            given["concepts"] = [situation.concepts for situation in situations]
    if Need.FEATURES in needs:
        # The main job's data/features/situation_features*.npy of a feature set, or that of
        # the dataset variant the method names (dataset=facing).
        given["situation_features"] = functools.partial(_features_path, method.dataset)
    return BatchInputs(**given)


def _features_path(dataset: str | None, kind: str) -> str:
    return str(workspace.situation_features_path(dataset, kind))
