"""Recovery solutions and the techniques that carry them out (thesis 3.6.1, 4.1)."""

from __future__ import annotations

import enum


class Technique(enum.Enum):
    """How the architecture resolves a failure (thesis 4.1)."""

    CONTINUE = "continue"
    """Run the failing behaviour again: the failure may have resolved itself."""
    HALT_AND_RESUME = "halt_and_resume"
    """Halt the failing behaviour, run a recovery behaviour, then resume it."""
    CANCEL_AND_REPLACE = "cancel_and_replace"
    """Cancel the failing behaviour and start an alternative behaviour instead."""
    GIVE_UP = "give_up"
    """Fail for good: the parent behaviour handles the failure."""


class Solution(enum.Enum):
    """The recovery solutions of the thesis experiments (SPEC 2)."""

    CONTINUE = "continue"
    """Try the original behaviour again."""
    PUSH = "push"
    """Push against the obstacle, then resume."""
    ASK = "ask"
    """Ask the obstacle to give way, then resume."""
    ALTERNATIVE_ROUTE = "alternative_route"
    """Give up this entrance and drive to another one."""

    @property
    def technique(self) -> Technique:
        return SOLUTION_TECHNIQUE[self]


SOLUTION_TECHNIQUE = {
    Solution.CONTINUE: Technique.CONTINUE,
    Solution.PUSH: Technique.HALT_AND_RESUME,
    Solution.ASK: Technique.HALT_AND_RESUME,
    Solution.ALTERNATIVE_ROUTE: Technique.CANCEL_AND_REPLACE,
}

# The order of solutions in every table and array of the experiments.
SOLUTIONS: tuple[Solution, ...] = tuple(Solution)
