"""The live demo's failures: a scenario's seeded draw over the dataset's situations.

``rs_exp.arena_failures:ScenarioFailures`` is the failure plan (`en_sim.live.failures`)
that ``arena.launch`` gives the ``rita_sim`` node: attempt ``n`` stages the situation and
state the scenario drew for it, as the batch experiments draw them (thesis 3.6, 3.8).
"""

from __future__ import annotations

import numpy as np

from en_sim.live.failures import StagedFailure
from rs_behavior_recovery.solutions import SOLUTIONS
from rs_exp.scenario import load_scenario
from rs_exp.situations import build_situations


class ScenarioFailures:
    """The failures of one run of ``scenario``, drawn with ``seed`` for ``attempts``."""

    def __init__(self, scenario: str, seed: int, attempts: int) -> None:
        self.situations = build_situations()
        self.runs = load_scenario(scenario).draw_runs(
            1, np.random.default_rng(seed), attempts=attempts
        )

    def __len__(self) -> int:
        assert self.runs.state is not None  # a scenario's draw has the states
        return int(self.runs.state.shape[1])

    def __getitem__(self, attempt: int) -> StagedFailure:
        assert self.runs.state is not None  # a scenario's draw has the states
        index = int(self.runs.situation[0, attempt])
        situation = self.situations[index]
        return StagedFailure(
            situation,
            index,
            self.runs.labels[int(self.runs.state[0, attempt])],
            SOLUTIONS[int(self.runs.best[0, attempt])].value,
            situation.concepts,
        )
