"""Vowpal Wabbit's contextual bandit as a plug-in (``peer/vw``, ``peer/vw_squarecb``).

:func:`vw_plugin` makes the plug-in of a context: by default :data:`PLUGIN`, whose
context is each situation's concepts (``Need.CONCEPTS``, with ``+sp`` the perceived
ones, :func:`~rs_behavior_recovery.peer.vw.concept_tokens`); another context (feature
vectors, say) is another call with its own ``needs``. It exists only in the experiments.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import Any

import numpy as np

from rs_behavior_recovery.peer.vw import (
    Context,
    VWBatch,
    VWExploration,
    concept_tokens,
    feature_tokens,
)
from rs_behavior_recovery.plugins import BatchInputs, BatchLearner, Need, Presets, RecovererPlugin


@dataclasses.dataclass(frozen=True)
class VWConfig:
    """Settings of the VW peer."""

    exploration: VWExploration = VWExploration.EPSILON
    """ε-greedy or SquareCB."""
    epsilon: float = 0.05
    """ε-greedy: the probability of a random solution (VW's default)."""
    gamma_scale: float = 10.0
    """SquareCB: the scale of its learning-rate schedule (VW's default)."""

    def __post_init__(self) -> None:
        if not 0.0 <= self.epsilon <= 1.0:
            raise ValueError(f"epsilon must lie in [0, 1], got {self.epsilon}")
        if not self.gamma_scale > 0.0:
            raise ValueError(f"gamma_scale must be positive, got {self.gamma_scale}")


def vw_plugin(
    context: Context = concept_tokens,
    needs: frozenset[Need] = frozenset({Need.CONCEPTS}),
    situations: Callable[[BatchInputs], Any] = lambda inputs: inputs.concepts,
    name: str = "peer",
) -> RecovererPlugin:
    """The VW peer whose context of situation ``i`` is ``context(situations(inputs)[i])``."""

    def batch(
        config: VWConfig, n_runs: int, random_state: Any, inputs: BatchInputs
    ) -> BatchLearner:
        given = situations(inputs)
        if given is None:
            raise ValueError(
                f"the {name} recoverer's batch learner needs {sorted(n.value for n in needs)}"
            )
        return VWBatch(
            [context(item) for item in given],
            n_runs,
            exploration=config.exploration,
            epsilon=config.epsilon,
            gamma_scale=config.gamma_scale,
            random_state=random_state,
        )

    return RecovererPlugin(
        name=name,
        schema=VWConfig,
        make_batch=batch,
        presets=Presets(
            named={
                "vw": {"exploration": VWExploration.EPSILON.value},
                "vw_squarecb": {"exploration": VWExploration.SQUARECB.value},
            },
            default="vw",
        ),
        needs=needs,
        summary="Vowpal Wabbit's contextual bandit over each situation's context (experiments)",
    )


PLUGIN = vw_plugin()
"""``peer/vw`` (ε-greedy) and ``peer/vw_squarecb``: VW over the situations' concepts."""

RAW_FEATURES = "objects"
"""The feature set the raw-feature peer is given: ``non_symbolic/objects``' segment
vectors (``features.kind: objects``), what that learner compares."""


def _raw_features(inputs: BatchInputs) -> Any:
    if inputs.situation_features is None:
        return None
    return np.load(inputs.situation_features(RAW_FEATURES))


RAW_PLUGIN = vw_plugin(
    context=feature_tokens,
    needs=frozenset({Need.FEATURES}),
    situations=_raw_features,
    name="peer_raw",
)
"""``peer_raw/vw`` and ``peer_raw/vw_squarecb``: VW whose context is each situation's raw
feature vector (:data:`RAW_FEATURES`), the yardstick of the non-symbolic learners."""
