"""The live robot's symbolic recoverer: the batch learner with one run (thesis chapter 6)."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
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
from rs_behavior_recovery.symbolic.config import (
    SymbolicConfig,
    SymbolicLearner,
    build,
    load_symbolic_config,
)
from rs_behavior_recovery.symbolic.explanation import explain, state_name
from rs_behavior_recovery.symbolic.learner import SymbolicBatch
from rs_util.sentence import to_concepts


@dataclasses.dataclass(frozen=True)
class Experience:
    """One stored recovery attempt (thesis 4.4); decisions use the counts, not these."""

    scene: int
    solution: str
    reward: float
    stamp: float


class SymbolicRecoverer(Recoverer):
    """Chooses by equations 6.1-6.9 from what it sees in ``FailureContext.observation``.

    An observation is a list of concepts (mappings ``{type, colour, location, distance}``,
    observation strings such as ``nearby-red-middle-ball``, or objects with those
    attributes), a sentence ("There is a red ball nearby in the middle."), or ``None`` /
    ``[]`` for nothing. ``context.options`` are the solutions it may choose among.
    """

    def __init__(self, config: SymbolicConfig | None = None, random_state: Any = None) -> None:
        self.config = config if config is not None else SymbolicConfig()
        self.random_state = random_state
        self.ontology_, representations = build(self.config)
        self.batch_ = SymbolicBatch(
            representations, n_runs=1, epsilon=self.config.epsilon, random_state=random_state
        )
        self.actions_ = SolutionNames(
            [solution.value for solution in SOLUTIONS], grow=lambda: self.batch_.add_action()
        )
        self.experiences_: list[Experience] = []

    # -- Recoverer -------------------------------------------------------------------------
    def choose(self, context: FailureContext) -> Decision:
        scene = self._scene(context)
        self.batch_.rng_ = choice_generator(self.random_state, len(self.experiences_))
        available = self.actions_.available(context.options)[None]
        choice = self.batch_.choose(np.array([scene]), available)
        action = int(choice.action[0])
        representation = self.batch_.representations[int(choice.representation[0])]
        row = int(choice.symbol[0])
        symbol = self.batch_.symbols_[row][1]
        batch = self.batch_
        tried = bool(batch.o_success_[0, row, action] + batch.o_failure_[0, row, action])
        solution = self.actions_[action]
        return Decision(
            solution=solution,
            explanation=explain(solution, representation, symbol, tried, bool(choice.explored[0])),
            state=state_name(representation, symbol),
        )

    def learn(self, context: FailureContext, decision: Decision, reward: float) -> None:
        scene = self._scene(context)
        action = self.actions_.index(decision.solution)
        self.batch_.learn(np.array([scene]), np.array([action]), np.array([float(reward)]))
        self.experiences_.append(Experience(scene, decision.solution, float(reward), context.stamp))

    def statistics(self) -> list[tuple[str, str, int, float, float]]:
        """Per ``representation:symbol`` and solution tried with it: count, mean, std."""
        batch = self.batch_
        count = batch.o_success_[0] + batch.o_failure_[0]
        rows = []
        for row, (index, symbol) in enumerate(batch.symbols_[1:], start=1):
            name = state_name(batch.representations[index], symbol)
            for action in np.nonzero(count[row])[0]:
                n = int(count[row, action])
                mean = batch.o_reward_[0, row, action] / n
                var = (batch.o_reward_sq_[0, row, action] - n * mean**2) / max(n - 1, 1)
                rows.append(
                    (
                        name,
                        self.actions_[action],
                        n,
                        float(mean),
                        float(np.sqrt(max(var, 0.0))) if n > 1 else 0.0,
                    )
                )
        return rows

    # -- mapping observations and names to indices -----------------------------------------
    def _scene(self, context: FailureContext) -> int:
        return self.batch_.add_scene(to_concepts(context.observation, self.ontology_))


def create_symbolic(config: Mapping | None = None, random_state: Any = None) -> Recoverer:
    """A :class:`SymbolicRecoverer` from a (nested or dotted) config mapping, or with
    ``learner: calibrated`` a
    :class:`~rs_behavior_recovery.symbolic.calibrated_recoverer.CalibratedRecoverer`."""
    return symbolic_recoverer(load_symbolic_config(config), random_state)


def symbolic_recoverer(settings: SymbolicConfig, random_state: Any = None) -> Recoverer:
    """The recoverer of the learner ``settings.learner`` names (see :func:`create_symbolic`)."""
    if settings.learner is SymbolicLearner.INDUCED:
        from rs_behavior_recovery.symbolic.induced_recoverer import InducedRecoverer

        return InducedRecoverer(settings, random_state)
    if settings.learner is SymbolicLearner.CALIBRATED:
        from rs_behavior_recovery.symbolic.calibrated_recoverer import CalibratedRecoverer

        return CalibratedRecoverer(settings, random_state)
    return SymbolicRecoverer(settings, random_state)
