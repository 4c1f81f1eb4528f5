"""Validation of scenario files: every field checked, errors naming file and field."""

from __future__ import annotations

import enum
import re
from pathlib import Path
from typing import Any, TypeVar

from rs_behavior_recovery.solutions import Solution
from rs_exp import reward
from rs_exp.scenario import (
    BestRule,
    BestSolution,
    DecisiveLabel,
    Draw,
    Scenario,
    ScenarioError,
    SituationSet,
    StateLabel,
    When,
    in_set,
)
from rs_exp.scene_formulas import SceneFormula, looks_like_name, named_formulas, parse_scene_formula
from rs_exp.situations import build_situations
from rs_util.concepts import NOTHING, Colour, ConceptType

FIELDS = {
    "name",
    "description",
    "thesis",
    "situations",
    "state",
    "best",
    "attempts",
    "draw",
    "introduce_every",
    "rewards",
    "decisive",
}
REQUIRED = ("situations", "state", "best", "attempts")
NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]{0,99}")
"""A scenario name: it becomes part of file names in the output folder."""
BEST_FIELDS = {"rule", "solutions", "choices", "nothing"}


def parse_scenario(data: Any, path: Path) -> Scenario:
    """A :class:`Scenario` from the parsed YAML ``data`` of the file at ``path``."""
    where = str(path)
    if not isinstance(data, dict):
        raise ScenarioError(f"{where}: expected a mapping of fields")
    for key in data:
        if key not in FIELDS:
            raise ScenarioError(
                f"{where}: field '{key}' is unknown (known: {', '.join(sorted(FIELDS))})"
            )
    for key in REQUIRED:
        if key not in data:
            raise ScenarioError(f"{where}: missing field '{key}'")
    situations = _enum_or_formula(SituationSet, data["situations"], where, "situations")
    attempts = _positive(data["attempts"], where, "attempts")
    every = data.get("introduce_every")
    scenario = Scenario(
        name=_name(data.get("name", path.stem), where),
        situations=situations,
        state=_enum_or_formula(StateLabel, data["state"], where, "state", selects=True),
        best=_best(data["best"], situations, where),
        attempts=attempts,
        draw=_enum(Draw, data.get("draw", Draw.SITUATION.value), where, "draw"),
        introduce_every=None if every is None else _positive(every, where, "introduce_every"),
        description=_string(data.get("description", ""), where, "description"),
        path=where,
        rewards=_rewards(data.get("rewards", {}), where),
        decisive=_decisive(data.get("decisive"), where),
    )
    if scenario.decisive is DecisiveLabel.RULE and scenario.best.rule is not BestRule.WHEN:
        raise ScenarioError(
            f"{where}: field 'decisive' is 'rule', which needs 'best' as a list of "
            "{when: formula, solution: name} rules"
        )
    if not scenario.pool:
        raise ScenarioError(f"{where}: field 'situations' selects none of the dataset situations")
    undecided = None if scenario.decisive is None else scenario.undecided_state()
    if undecided is not None:
        raise ScenarioError(
            f"{where}: field 'decisive' does not decide the best solution: the situations "
            f"of state {undecided!r} have different ones"
        )
    return scenario


def _decisive(value: Any, where: str) -> StateLabel | SceneFormula | DecisiveLabel | None:
    """``decisive``: a state labelling, or ``rule``, the branch of the ``best`` list."""
    if value is None:
        return None
    if value == DecisiveLabel.RULE.value:
        return DecisiveLabel.RULE
    return _enum_or_formula(StateLabel, value, where, "decisive", selects=True)


def _best(block: Any, situations: SituationSet | SceneFormula, where: str) -> BestSolution:
    if isinstance(block, list):
        return _when_rules(block, where)
    if not isinstance(block, dict):
        raise ScenarioError(
            f"{where}: field 'best' must be a mapping with a 'rule' or a list of "
            "{when: formula, solution: name} ending with {otherwise: name}"
        )
    for key in block:
        if key not in BEST_FIELDS:
            raise ScenarioError(
                f"{where}: field 'best.{key}' is unknown (known: {', '.join(sorted(BEST_FIELDS))})"
            )
    if "rule" not in block:
        raise ScenarioError(f"{where}: missing field 'best.rule'")
    rule = _enum(BestRule, block["rule"], where, "best.rule")
    needs_nothing = any(s.blocking is None for s in build_situations() if in_set(s, situations))
    nothing = None
    if "nothing" in block:
        nothing = _solution(block["nothing"], where, "best.nothing")

    if rule is BestRule.RANDOM_PER_RUN:
        choices = block.get("choices")
        if not isinstance(choices, list) or not choices:
            raise ScenarioError(f"{where}: field 'best.choices' must be a non-empty list")
        parsed = tuple(_solution(c, where, f"best.choices[{i}]") for i, c in enumerate(choices))
        if needs_nothing and nothing is None:
            raise ScenarioError(f"{where}: missing field 'best.nothing'")
        return BestSolution(rule, choices=parsed, nothing=nothing)

    keys = (
        [kind.value for kind in ConceptType]
        if rule is BestRule.BY_TYPE
        else [colour.value for colour in Colour]
    )
    mapping = block.get("solutions")
    if not isinstance(mapping, dict):
        raise ScenarioError(f"{where}: field 'best.solutions' must be a mapping")
    allowed = set(keys) | ({NOTHING} if rule is BestRule.BY_TYPE else set())
    for key in mapping:
        if key not in allowed:
            raise ScenarioError(
                f"{where}: field 'best.solutions.{key}' is unknown "
                f"(known: {', '.join(sorted(allowed))})"
            )
    if rule is BestRule.BY_TYPE and needs_nothing and nothing is None:
        keys = keys + [NOTHING]
    solutions = {}
    for key in keys:
        if key not in mapping:
            raise ScenarioError(f"{where}: missing field 'best.solutions.{key}'")
        solutions[key] = _solution(mapping[key], where, f"best.solutions.{key}")
    field = f"best.solutions.{NOTHING}"
    if (
        nothing is not None
        and NOTHING in mapping
        and _solution(mapping[NOTHING], where, field) != nothing
    ):
        raise ScenarioError(
            f"{where}: fields 'best.nothing' ({nothing.value}) and 'best.solutions.{NOTHING}' "
            f"({mapping[NOTHING]}) name two different solutions for {NOTHING}"
        )
    if NOTHING in mapping and NOTHING not in solutions:
        solutions[NOTHING] = _solution(mapping[NOTHING], where, f"best.solutions.{NOTHING}")
    if rule is BestRule.BY_COLOUR and needs_nothing and nothing is None:
        raise ScenarioError(f"{where}: missing field 'best.nothing'")
    return BestSolution(rule, solutions=solutions, nothing=nothing)


def _when_rules(block: list, where: str) -> BestSolution:
    """``[{when: F, solution: S}, ..., {otherwise: S}]``: the first rule that holds wins."""
    rules, otherwise = [], None
    for i, entry in enumerate(block):
        field = f"best[{i}]"
        if otherwise is not None:
            raise ScenarioError(f"{where}: field '{field}' follows 'otherwise', which is last")
        if isinstance(entry, dict) and set(entry) == {"otherwise"}:
            otherwise = _solution(entry["otherwise"], where, f"{field}.otherwise")
            continue
        if not isinstance(entry, dict) or set(entry) != {"when", "solution"}:
            raise ScenarioError(
                f"{where}: field '{field}' must be {{when: formula, solution: name}} "
                "or, last, {otherwise: name}"
            )
        formula = parse_scene_formula(entry["when"], where, f"{field}.when")
        rules.append(When(formula, _solution(entry["solution"], where, f"{field}.solution")))
    if not rules:
        raise ScenarioError(f"{where}: field 'best' lists no {{when, solution}} rule")
    if otherwise is None:
        raise ScenarioError(f"{where}: field 'best' needs a last entry {{otherwise: name}}")
    return BestSolution(BestRule.WHEN, nothing=otherwise, when=tuple(rules))


_Enum = TypeVar("_Enum", bound=enum.Enum)


def _enum_or_formula(
    kind: type[_Enum], value: Any, where: str, field: str, selects: bool = False
) -> _Enum | SceneFormula:
    """A member of ``kind`` by value, or else a formula (a name of formulas.yaml or a text)."""
    try:
        return kind(value)
    except ValueError:
        pass
    if looks_like_name(value) and value not in named_formulas():
        known = ", ".join(member.value for member in kind)
        raise ScenarioError(
            f"{where}: field '{field}' is {value!r}, expected one of {known}, a formula of "
            f"formulas.yaml ({', '.join(named_formulas())}) or a formula's text"
        )
    return parse_scene_formula(value, where, field, selects=selects)


def _rewards(block: Any, where: str) -> dict[Solution, dict[str, float]]:
    """``{solution: {d, alpha, p}}`` overrides of the reward table (any of the three)."""
    if not isinstance(block, dict):
        raise ScenarioError(f"{where}: field 'rewards' must map solutions to {{d, alpha, p}}")
    overrides = {}
    for name, row in block.items():
        solution = _solution(name, where, f"rewards.{name}")
        if not isinstance(row, dict) or not row:
            raise ScenarioError(
                f"{where}: field 'rewards.{name}' must map d, alpha or p to numbers"
            )
        values = {}
        for key, value in row.items():
            field = f"rewards.{name}.{key}"
            if key not in reward.FIELDS:
                known = ", ".join(reward.FIELDS)
                raise ScenarioError(f"{where}: field '{field}' is unknown (known: {known})")
            if isinstance(value, bool) or not isinstance(value, (int, float)) or value < 0:
                raise ScenarioError(f"{where}: field '{field}' must be a number >= 0")
            if key == "p" and value > 1:
                raise ScenarioError(f"{where}: field '{field}' is a probability, at most 1")
            values[key] = float(value)
        overrides[solution] = values
    try:
        reward.RewardModel.from_file().with_overrides(overrides, where)
    except reward.RewardModelError as error:
        raise ScenarioError(str(error)) from None
    return overrides


def _enum(kind: type[_Enum], value: Any, where: str, field: str) -> _Enum:
    try:
        return kind(value)
    except ValueError:
        known = ", ".join(member.value for member in kind)
        raise ScenarioError(
            f"{where}: field '{field}' is {value!r}, expected one of {known}"
        ) from None


def _solution(value: Any, where: str, field: str) -> Solution:
    try:
        return Solution(value)
    except ValueError:
        known = ", ".join(s.value for s in Solution)
        raise ScenarioError(
            f"{where}: field '{field}' names unknown solution {value!r} (known: {known})"
        ) from None


def _positive(value: Any, where: str, field: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise ScenarioError(f"{where}: field '{field}' must be a positive integer, got {value!r}")
    return value


def _name(value: Any, where: str) -> str:
    """A scenario name: it names output files, so it is a plain file name, no path."""
    name = _string(value, where, "name")
    if not NAME.fullmatch(name):
        raise ScenarioError(
            f"{where}: field 'name' is {name!r}, expected a plain name of letters, digits, "
            "'_', '-' and '.' (not starting with '.'), no path"
        )
    return name


def _string(value: Any, where: str, field: str) -> str:
    if not isinstance(value, str):
        raise ScenarioError(f"{where}: field '{field}' must be a string")
    return value
