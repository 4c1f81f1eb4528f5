"""The robot's explanation of a symbolic decision (thesis 1.3, 6.3.3).

The winning representation of equation 6.9 and its strongest symbol say why: "I will
ask, because a person is nearby in the middle."
"""

from __future__ import annotations

from rs_behavior_recovery.solutions import Solution
from rs_behavior_recovery.symbolic.representations import Representation

VERBS = {
    Solution.CONTINUE.value: "continue",
    Solution.PUSH.value: "push",
    Solution.ASK.value: "ask",
    Solution.ALTERNATIVE_ROUTE.value: "take an alternative route",
}
"""How an explanation says each solution; another name reads with its underscores as spaces."""


def explain(
    solution: str, representation: Representation, symbol: str, tried: bool, explored: bool = False
) -> str:
    """One sentence; ``tried`` says whether ``solution`` was ever tried with ``symbol``."""
    verb = VERBS.get(solution, solution.replace("_", " "))
    if explored:
        return f"I will {verb}, to explore: a random choice."
    reason = representation.describe(symbol)
    if not tried:
        return f"I will {verb}, because I have not tried it yet when {reason}."
    return f"I will {verb}, because {reason}."


def state_name(representation: Representation, symbol: str) -> str:
    """``nearby_middle:nearby-red-middle-person``: the representation and its symbol."""
    return f"{representation.name}:{symbol}"
