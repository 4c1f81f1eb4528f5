"""Exploration schemes of thesis 4.3 as pluggable strategies, and their typed config.

>>> scheme = make_exploration(ExplorationConfig(scheme=ExplorationScheme.NAIVE, n=100))
"""

from __future__ import annotations

import dataclasses

from rs_behavior_recovery.ground_truth.exploration.base import (
    REASONS,
    Exploration,
    ExplorationScheme,
    Reason,
    Selection,
    greedy,
    random_choice,
)
from rs_behavior_recovery.ground_truth.exploration.epsilon_greedy import EpsilonGreedy
from rs_behavior_recovery.ground_truth.exploration.interval_estimation import (
    IntervalEstimation,
    Quantile,
)
from rs_behavior_recovery.ground_truth.exploration.naive import Naive

__all__ = [
    "REASONS",
    "EpsilonGreedy",
    "Exploration",
    "ExplorationConfig",
    "ExplorationScheme",
    "IntervalEstimation",
    "Naive",
    "Quantile",
    "Reason",
    "Selection",
    "greedy",
    "make_exploration",
    "random_choice",
]


@dataclasses.dataclass(frozen=True)
class ExplorationConfig:
    """Exploration settings; the defaults are the thesis's (4.5, 4.6)."""

    scheme: ExplorationScheme = ExplorationScheme.EGREEDY
    """Thesis 4.6 uses epsilon-greedy for the ground-truth recoverer."""
    epsilon: float = 0.05
    """epsilon-greedy: probability of a uniformly random choice."""
    n: int = 25
    """Naive: number of random training attempts per run (the thesis shows 25 and 100)."""
    keep_learning: bool = True
    """Naive: keep learning from rewards after training (default: exploit training only)."""
    alpha: float = 0.05
    """Interval Estimation: the bound of the 100(1 - alpha)% confidence interval."""
    quantile: Quantile = Quantile.T
    """Interval Estimation: Student's t (default) or the normal z."""

    def __post_init__(self) -> None:
        make_exploration(self)  # validates the values


def make_exploration(config: ExplorationConfig) -> Exploration:
    """The exploration scheme that ``config`` names, with its hyperparameters."""
    if config.scheme is ExplorationScheme.NAIVE:
        return Naive(n=config.n, keep_learning=config.keep_learning)
    if config.scheme is ExplorationScheme.EGREEDY:
        return EpsilonGreedy(epsilon=config.epsilon)
    if config.scheme is ExplorationScheme.INTERVAL_ESTIMATION:
        return IntervalEstimation(alpha=config.alpha, quantile=config.quantile)
    raise ValueError(f"unknown exploration scheme {config.scheme!r}")
