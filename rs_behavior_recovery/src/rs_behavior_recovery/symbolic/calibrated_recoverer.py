"""The live robot's calibrated symbolic recoverer: :class:`CalibratedBatch` with one run.

``recoverer: symbolic`` with ``learner: calibrated`` (and the representations of
``config/representations_calibrated.yaml``, the ``calibrated`` preset) builds it. It
reads observations as :class:`~rs_behavior_recovery.symbolic.recoverer.SymbolicRecoverer`
does, draws each choice from (seed, attempt), so that a brain restarted from its stored
experience chooses exactly as before, and says the counts that decided.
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
from rs_behavior_recovery.symbolic.calibrated import CalibratedBatch
from rs_behavior_recovery.symbolic.config import SymbolicConfig, build
from rs_behavior_recovery.symbolic.explanation import cell_name, explain_evidence
from rs_util.sentence import to_concepts


class CalibratedRecoverer(Recoverer):
    """Chooses by the calibrated learner from ``FailureContext.observation``."""

    def __init__(self, config: SymbolicConfig, random_state: Any = None) -> None:
        self.config = config
        self.random_state = random_state
        self.ontology_, representations = build(config)
        self.batch_ = CalibratedBatch(
            representations,
            n_runs=1,
            prior_strength=config.prior_strength,
            explore_by=config.explore_by,
            upper_quantile=config.upper_quantile,
            min_tries=config.min_tries,
            random_state=random_state,
        )
        self.actions_ = SolutionNames(
            [solution.value for solution in SOLUTIONS], grow=lambda: self.batch_.add_action()
        )
        self.attempts_ = 0
        # (cell, action) -> [count, reward sum, sum of squares], for statistics().
        self.rewards_: dict[tuple[int, int], list[float]] = {}

    def choose(self, context: FailureContext) -> Decision:
        scene = self._scene(context)
        self.batch_.rng_ = choice_generator(self.random_state, self.attempts_)
        available = self.actions_.available(context.options)[None]
        choice = self.batch_.choose(np.array([scene]), available)
        solution = self.actions_[int(choice.action[0])]
        representation = self.batch_.representations[int(choice.representation[0])]
        symbols = self.batch_.symbols_of_cell(int(choice.cell[0]))
        explanation = explain_evidence(
            solution,
            representation,
            symbols,
            successes=int(choice.successes[0]),
            tries=int(choice.tries[0]),
            untried=bool(choice.untried[0]),
            exploring=bool(choice.exploring[0]),
        )
        return Decision(solution, explanation, cell_name(representation, symbols))

    def learn(self, context: FailureContext, decision: Decision, reward: float) -> None:
        scene = self._scene(context)
        action = self.actions_.index(decision.solution)
        self.batch_.learn(np.array([scene]), np.array([action]), np.array([float(reward)]))
        self.attempts_ += 1
        for representation in range(len(self.batch_.representations)):
            cell = self.batch_.cell_of(scene, representation)
            totals = self.rewards_.setdefault((cell, action), [0, 0.0, 0.0])
            totals[0] += 1
            totals[1] += float(reward)
            totals[2] += float(reward) ** 2

    def evidence(self, state: str, solution: str) -> tuple[int, int]:
        """Successes and tries of ``solution`` in the cell ``state`` names
        (``Decision.state``); (0, 0) for a cell never met."""
        name, _, joined = state.partition(":")
        index = [r.name for r in self.batch_.representations].index(name)
        key = (index, tuple(sorted(joined.split("+"))))
        if key not in self.batch_.cell_ids_ or solution not in list(self._names()):
            return 0, 0
        cell, action = self.batch_.cell_ids_[key], self.actions_.index(solution)
        successes = int(self.batch_.success_[0, cell, action])
        return successes, successes + int(self.batch_.failure_[0, cell, action])

    def statistics(self) -> list[tuple[str, str, int, float, float]]:
        """Per ``representation:symbols`` cell and solution tried in it: count, mean, std."""
        rows = []
        for (cell, action), (n, total, squares) in sorted(self.rewards_.items()):
            index, symbols = self.batch_.cells_[cell]
            mean = total / n
            var = (squares - n * mean**2) / max(n - 1, 1)
            std = float(np.sqrt(max(var, 0.0))) if n > 1 else 0.0
            name = cell_name(self.batch_.representations[index], symbols)
            rows.append((name, self.actions_[action], int(n), float(mean), std))
        return rows

    def _names(self) -> list[str]:
        return [self.actions_[i] for i in range(len(self.actions_))]

    def _scene(self, context: FailureContext) -> int:
        return self.batch_.add_scene(to_concepts(context.observation, self.ontology_))
