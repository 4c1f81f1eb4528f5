"""The live robot's induced symbolic recoverer: :class:`InducedBatch` with one run.

``recoverer: symbolic`` with ``learner: induced`` (the ``induced`` preset) builds it. It
reads observations as the other symbolic recoverers do, draws each choice from (seed,
attempt) and regrows its tree after the same numbers of experiences, so that a brain
restarted from its stored experience (which replays them in order) chooses exactly as
before. It says the rule it induced and the counts that decided.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rs_behavior_recovery.recoverer import (
    Decision,
    FailureContext,
    Recoverer,
    SolutionNames,
    choice_generator,
)
from rs_behavior_recovery.solutions import SOLUTIONS
from rs_behavior_recovery.symbolic.config import SymbolicConfig, build
from rs_behavior_recovery.symbolic.experiments import make_induced
from rs_behavior_recovery.symbolic.explanation import GERUNDS, VERBS
from rs_util.sentence import to_concepts


class InducedRecoverer(Recoverer):
    """Chooses by the induced learner from ``FailureContext.observation``."""

    def __init__(self, config: SymbolicConfig, random_state: Any = None) -> None:
        self.config = config
        self.random_state = random_state
        self.ontology_, _ = build(config)
        self.batch_ = make_induced(config, self.ontology_, 1, random_state)
        self.actions_ = SolutionNames(
            [solution.value for solution in SOLUTIONS], grow=lambda: self.batch_.add_action()
        )
        self.attempts_ = 0

    def choose(self, context: FailureContext) -> Decision:
        scene = self._scene(context)
        self.batch_.rng_ = choice_generator(self.random_state, self.attempts_)
        available = self.actions_.available(context.options)[None]
        choice = self.batch_.choose(np.array([scene]), available)
        solution = self.actions_[int(choice.action[0])]
        rule, successes, tries = self.batch_.explain(0, scene, int(choice.action[0]))
        explanation = explain_rule(
            solution, rule, successes=successes, tries=tries, exploring=bool(choice.exploring[0])
        )
        return Decision(solution, explanation, f"induced:{rule}")

    def learn(self, context: FailureContext, decision: Decision, reward: float) -> None:
        scene = self._scene(context)
        action = self.actions_.index(decision.solution)
        self.batch_.learn(np.array([scene]), np.array([action]), np.array([float(reward)]))
        self.attempts_ += 1

    def rules(self) -> list[str]:
        """The induced rule of every leaf of the tree, in leaf order."""
        tree = self.batch_.trees_[0]
        leaves = sorted(leaf for leaf in tree.leaf if leaf >= 0)
        return [self.batch_.describe_leaf(0, leaf) for leaf in leaves]

    def _scene(self, context: FailureContext) -> int:
        return self.batch_.add_scene(to_concepts(context.observation, self.ontology_))


def explain_rule(
    solution: str, rule: str, successes: int, tries: int, exploring: bool = False
) -> str:
    """ "I will ask, because when a person is there on the left, asking worked 21 of 23
    times." ``exploring``: chosen by its posterior draw though another has the higher mean."""
    verb = VERBS.get(solution, solution.replace("_", " "))
    gerund = GERUNDS.get(solution, solution.replace("_", " "))
    if tries == 0:
        return f"I will {verb}, because I have not tried {gerund} yet when {rule}."
    counts = f"{gerund} worked {successes} of {tries} time{'' if tries == 1 else 's'}"
    if exploring:
        return f"I will {verb}, to learn more: when {rule}, {counts}."
    return f"I will {verb}, because when {rule}, {counts}."
