"""The epsilon-greedy exploration scheme (thesis 4.3.2, SPEC 5)."""

from __future__ import annotations

import numpy as np

from rs_behavior_recovery.ground_truth.action_values import ArmStatistics
from rs_behavior_recovery.ground_truth.exploration.base import (
    Exploration,
    ExplorationScheme,
    Reason,
    Selection,
    all_available,
    code,
    greedy,
    random_choice,
    take,
)


class EpsilonGreedy(Exploration):
    """Random with probability ``epsilon``; else an untried action; else greedy.

    An action not yet tried in the failure state comes before the greedy choice (random
    among the untried ones): the thesis attributes epsilon-greedy's gap to 1.0 to its 5%
    random choices alone (4.5), which holds only if untried actions get tried (SPEC 5).
    """

    scheme = ExplorationScheme.EGREEDY

    def __init__(self, epsilon: float = 0.05) -> None:
        if not 0.0 <= epsilon <= 1.0:
            raise ValueError(f"epsilon must lie in [0, 1], got {epsilon}")
        self.epsilon = epsilon

    def select(
        self,
        arms: ArmStatistics,
        attempt: np.ndarray,
        rng: np.random.Generator,
        available: np.ndarray | None = None,
    ) -> Selection:
        available = all_available(arms, available)
        # Every draw happens for every run, so the random stream does not depend on the data.
        explore = rng.random(available.shape[0]) < self.epsilon
        explored = random_choice(available, rng)
        untried_mask = available & (arms.count == 0)
        has_untried = untried_mask.any(axis=1)
        untried = random_choice(np.where(has_untried[:, None], untried_mask, available), rng)
        exploited = greedy(arms.mean, available, rng)

        action = np.where(explore, explored, np.where(has_untried, untried, exploited))
        reason = np.where(
            explore,
            code(Reason.RANDOM),
            np.where(has_untried, code(Reason.UNTRIED), code(Reason.GREEDY)),
        )
        score = np.where(explore | has_untried, np.nan, take(arms.mean, exploited))
        return Selection(action, reason, score)
