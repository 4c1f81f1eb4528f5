"""The robot's explanation of a symbolic decision (thesis 1.3, 6.3.3).

The winning representation of equation 6.9 and its strongest symbol say why: "I will
ask, because a person is nearby in the middle." The calibrated learner says the counts
that decided: "I will ask, because when a red person is nearby in the middle, asking
worked 9 of 10 times (representation nearby_middle)."
"""

from __future__ import annotations

from collections.abc import Sequence

from rs_behavior_recovery.solutions import Solution
from rs_behavior_recovery.symbolic.representations import Representation

VERBS = {
    Solution.CONTINUE.value: "continue",
    Solution.PUSH.value: "push",
    Solution.ASK.value: "ask",
    Solution.ALTERNATIVE_ROUTE.value: "take an alternative route",
}
"""How an explanation says each solution; another name reads with its underscores as spaces."""
GERUNDS = {
    Solution.CONTINUE.value: "continuing",
    Solution.PUSH.value: "pushing",
    Solution.ASK.value: "asking",
    Solution.ALTERNATIVE_ROUTE.value: "taking an alternative route",
}
"""How the calibrated learner's explanations name a solution's tries."""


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


def explain_evidence(
    solution: str,
    representation: Representation,
    symbols: Sequence[str],
    successes: int,
    tries: int,
    untried: bool = False,
    exploring: bool = False,
) -> str:
    """The calibrated learner's sentence: the representation, the scene as it sees it and
    the counts that decided, e.g. "I will ask, because when a red person is nearby in the
    middle, asking worked 9 of 10 times (representation nearby_middle)."

    ``untried``: chosen because it was tried too rarely in that cell; ``exploring``: chosen
    for its upper bound although another solution has the higher mean.
    """
    verb = VERBS.get(solution, solution.replace("_", " "))
    gerund = GERUNDS.get(solution, solution.replace("_", " "))
    scene = " and ".join(representation.describe(symbol) for symbol in symbols)
    where = f"(representation {representation.name})"
    if untried and tries == 0:
        return f"I will {verb}, because I have not tried {gerund} yet when {scene} {where}."
    counts = f"{gerund} worked {successes} of {tries} time{'' if tries == 1 else 's'}"
    if untried:
        return f"I will {verb}, to try it again: when {scene}, {counts} {where}."
    if exploring:
        return f"I will {verb}, to learn more: when {scene}, {counts} {where}."
    return f"I will {verb}, because when {scene}, {counts} {where}."


def cell_name(representation: Representation, symbols: Sequence[str]) -> str:
    """``nearby_middle:nearby-red-middle-person``; several symbols joined by ``+``."""
    return f"{representation.name}:{'+'.join(symbols)}"
