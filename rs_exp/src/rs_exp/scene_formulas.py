"""Formulas over the scene in scenario files: the symbolic recoverer's own language.

A scenario field that takes a formula (``situations``, ``state``, ``decisive``,
``best[i].when``) holds either the name of a formula of the symbolic package's
``config/formulas.yaml`` (``nearby_middle``) or a formula's text
(``∃x(Person(x) ∧ Middle(x))``), parsed and evaluated by
`rs_behavior_recovery.symbolic.formulas` over the ontology of ``config/ontology.yaml``
(`rs_util.ontology`).
An error is one line naming the file, the field and the character offset.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

import numpy as np

from rs_behavior_recovery.symbolic.errors import FormulaError, SymbolicError
from rs_behavior_recovery.symbolic.files import ONTOLOGY_FILE
from rs_behavior_recovery.symbolic.formulas import Formula, load_formulas, parse_formula
from rs_util.concepts import Concept, label_of
from rs_util.ontology import Ontology


@functools.cache
def ontology() -> Ontology:
    """The ontology the formulas' predicates name (``config/ontology.yaml``)."""
    return Ontology.from_file(ONTOLOGY_FILE)


@functools.cache
def named_formulas() -> dict[str, Formula]:
    """The named formulas of ``config/formulas.yaml``."""
    return load_formulas(None, ontology())


@dataclasses.dataclass(frozen=True)
class SceneFormula:
    """A formula of a scenario field: as written (a name or a text) and parsed."""

    source: str
    """What the file says: a formula name or the formula's text."""
    formula: Formula = dataclasses.field(repr=False, compare=False)

    def __str__(self) -> str:
        return self.source

    def holds(self, concepts: Sequence[Concept]) -> bool:
        """Truth of the closed formula over the concepts of one scene."""
        return self.formula.holds(concepts)

    def select(self, concepts: Sequence[Concept]) -> tuple[Concept, ...]:
        """The concepts ``c`` with ``φ(c)``, for a formula ``∃x φ(x)``."""
        return tuple(c for c in concepts if self.formula.satisfied_by(c))

    def label(self, concepts: Sequence[Concept]) -> str:
        """The label of the selected concepts (``nothing`` if none is selected)."""
        return label_of(self.select(concepts))

    def truth(self, scenes: Sequence[Sequence[Concept]]) -> np.ndarray:
        """``holds`` of every scene, once per distinct scene: a boolean array."""
        memo: dict[tuple[Concept, ...], bool] = {}
        return np.array([_memo(memo, tuple(s), self.holds) for s in scenes], dtype=bool)


_Key = TypeVar("_Key")
_Value = TypeVar("_Value")


def _memo(memo: dict[_Key, _Value], key: _Key, compute: Callable[[_Key], _Value]) -> _Value:
    if key not in memo:
        memo[key] = compute(key)
    return memo[key]


def formula_error(where: str, field: str, error: SymbolicError) -> str:
    """One line: file, field, what is wrong and at which character offset."""
    message = str(error).splitlines()[0]
    if isinstance(error, FormulaError) and error.position is None:
        message = f"{message} at position 0"
    return f"{where}: field '{field}': {message}"


def parse_scene_formula(value: Any, where: str, field: str, selects: bool = False) -> SceneFormula:
    """The formula a field names or writes; :class:`ScenarioError` in one line if none.

    ``selects``: the formula must have the form ``∃x φ(x)`` (a selection of concepts).
    """
    from rs_exp.scenario import ScenarioError  # the error of the whole file

    if not isinstance(value, str) or not value.strip():
        raise ScenarioError(f"{where}: field '{field}' must be a formula or a formula's name")
    named = named_formulas()
    try:
        formula = named[value] if value in named else parse_formula(value, ontology())
        if selects:
            formula.condition()
    except SymbolicError as error:
        raise ScenarioError(formula_error(where, field, error)) from None
    return SceneFormula(value, formula)


def looks_like_name(value: Any) -> bool:
    """A bare word (``blocking_type``), not a formula's text."""
    return isinstance(value, str) and value.replace("_", "").isalnum()
