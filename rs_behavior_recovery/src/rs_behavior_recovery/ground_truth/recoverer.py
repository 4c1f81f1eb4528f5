"""The live robot's ground-truth recoverer: the batch learner with one run (thesis chapter 4)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from rs_behavior_recovery.ground_truth.batch import GroundTruthBatch, GroundTruthConfig
from rs_behavior_recovery.ground_truth.exploration import Reason, make_exploration
from rs_behavior_recovery.recoverer import (
    Decision,
    FailureContext,
    Recoverer,
    SolutionNames,
    choice_generator,
)
from rs_behavior_recovery.solutions import SOLUTIONS, Solution

_VERBS = {
    Solution.CONTINUE.value: "continue",
    Solution.PUSH.value: "push",
    Solution.ASK.value: "ask",
    Solution.ALTERNATIVE_ROUTE.value: "take an alternative route",
}
"""How explanations say each solution."""


class GroundTruthRecoverer(Recoverer):
    """Learns the best solution per ground-truth failure label (``FailureContext.label``).

    A label gets a state index when first seen; option names map onto the solutions of
    :data:`SOLUTIONS` (a name outside them gets a new action). The learning itself is
    :class:`GroundTruthBatch` with ``n_runs = 1``, the code the experiments run.
    """

    def __init__(self, config: GroundTruthConfig | None = None, random_state: Any = None) -> None:
        self.config = config if config is not None else GroundTruthConfig()
        self.random_state = random_state
        self.batch_ = GroundTruthBatch(
            make_exploration(self.config.exploration), n_runs=1, random_state=random_state
        )
        self.states_: dict[str, int] = {}
        self.actions_ = SolutionNames(
            [solution.value for solution in SOLUTIONS], grow=lambda: self.batch_.add_action()
        )

    # -- Recoverer -------------------------------------------------------------------------
    def choose(self, context: FailureContext) -> Decision:
        label = _label(context)
        state = self._state(label)
        available = self.actions_.available(context.options)
        self.batch_.rng_ = choice_generator(self.random_state, int(self.batch_.attempts_[0]))
        selection = self.batch_.choose(np.array([state]), available[None, :])
        action = int(selection.action[0])
        solution = self.actions_[action]
        return Decision(
            solution=solution,
            state=label,
            explanation=self._explain(label, action, selection.reason_of(0)),
        )

    def learn(self, context: FailureContext, decision: Decision, reward: float) -> None:
        state = self._state(_label(context))
        action = self.actions_.index(decision.solution)
        self.batch_.learn(np.array([state]), np.array([action]), np.array([float(reward)]))

    def statistics(self) -> list[tuple[str, str, int, float, float]]:
        table = self.batch_.table_
        count, mean, std = table.count()[0], table.mean()[0], table.std()[0]
        return [
            (label, self.actions_[a], int(count[s, a]), float(mean[s, a]), float(std[s, a]))
            for label, s in self.states_.items()
            for a in range(len(self.actions_))
        ]

    # -- mapping names to indices ----------------------------------------------------------
    def _state(self, label: str) -> int:
        return self.states_.setdefault(label, len(self.states_))

    def _explain(self, label: str, action: int, reason: Reason) -> str:
        table = self.batch_.table_
        state = self.states_[label]
        n = int(table.count()[0, state, action])
        mean = float(table.mean()[0, state, action])
        name = _VERBS.get(self.actions_[action], self.actions_[action].replace("_", " "))
        if reason is Reason.RANDOM:
            return f"I will {name} to explore: a random choice in state '{label}'."
        if reason is Reason.UNTRIED:
            return f"I will {name}, because I have not tried it yet in state '{label}'."
        if reason is Reason.UPPER_BOUND:
            if n == 0:
                return f"I will {name}, because I have not tried it yet in state '{label}'."
            if n == 1:
                return (
                    f"I will {name}, because in state '{label}' I have tried it only once, "
                    "too few to rule it out."
                )
            return (
                f"I will {name}, because in state '{label}' it has the best optimistic "
                f"estimate of its reward (mean {mean:.2f} over {n} tries)."
            )
        return (
            f"I will {name}, because in state '{label}' it earned the best reward so far "
            f"(mean {mean:.2f} over {n} tries)."
        )


def _label(context: FailureContext) -> str:
    if context.label is None:
        raise ValueError("the ground-truth recoverer needs FailureContext.label")
    return context.label


def create_ground_truth(
    config: Mapping | None = None, random_state: Any = None
) -> GroundTruthRecoverer:
    """A :class:`GroundTruthRecoverer` from a (nested or dotted) config mapping."""
    from rs_util.config import load_config

    return GroundTruthRecoverer(load_config(GroundTruthConfig, config), random_state)
