"""Representations ``r(O)`` of an observation (thesis 6.3, 6.3.4, SPEC 7).

Each representation turns the concepts of a scene into a set of symbols; a set without
symbols becomes ``(nothing,)``, so every representation always carries evidence. The
default eight (``config/representations.yaml``): the original (6.2), four ontology
generalisations (6.3.1), the concepts selected by ∃x(Nearby(x) ∧ Middle(x)) and the two
formula labels ∃x(Blue(x) ∨ Green(x)) and ∃x(Red(x) ∨ Yellow(x)) (6.3.2).
"""

from __future__ import annotations

import abc
import enum
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from rs_behavior_recovery.symbolic.errors import FormulaError, RepresentationError
from rs_behavior_recovery.symbolic.files import CONFIG_DIR, ONTOLOGY_FILE
from rs_behavior_recovery.symbolic.formulas import Formula, describe, load_formulas, parse_formula
from rs_util.concepts import (
    NOTHING,
    PROPERTIES,
    Concept,
    Facet,
    symbol_of,
    symbols_of,
    unique_symbols,
)
from rs_util.input_files import InputFileError, load_yaml
from rs_util.ontology import Ontology
from rs_util.sentence import clause


class RepresentationKind(enum.Enum):
    """The ways of forming a new representation of the observation (thesis 6.3)."""

    ORIGINAL = "original"
    """One observation string per concept, as in the plain Bayesian approach (6.2)."""
    ONTOLOGY = "ontology"
    """Every word replaced by its ontology ancestor at a concept and a property depth (6.3.1)."""
    SELECTION = "selection"
    """The observation strings of the concepts that satisfy the condition of ∃x φ(x) (6.3.4)."""
    LABEL = "label"
    """One symbol: the formula's name if it holds, ``not_`` and the name if not (6.3.2)."""


class Representation(abc.ABC):
    """A transformation ``r`` of the concepts of a scene into a set of symbols."""

    kind: RepresentationKind

    def __init__(self, name: str, ontology: Ontology) -> None:
        self.name = name
        self.ontology = ontology

    @abc.abstractmethod
    def transform(self, concepts: Sequence[Concept]) -> tuple[str, ...]:
        """``r(O)``: the unique symbols of the scene, ``(nothing,)`` if none."""

    def describe(self, symbol: str) -> str:
        """What ``symbol`` says, as a clause: ``a red ball is nearby on the left``."""
        if symbol == NOTHING:
            return "there is nothing"
        return clause(self.ontology.words_of_symbol(symbol), self.ontology)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.name!r})"


class Original(Representation):
    kind = RepresentationKind.ORIGINAL

    def transform(self, concepts: Sequence[Concept]) -> tuple[str, ...]:
        return symbols_of(concepts)


class OntologyGeneralisation(Representation):
    """Types cut to ``concept_depth``, properties to ``property_depth`` (root = 0)."""

    kind = RepresentationKind.ONTOLOGY

    def __init__(
        self, name: str, ontology: Ontology, concept_depth: int, property_depth: int
    ) -> None:
        super().__init__(name, ontology)
        self.concept_depth = concept_depth
        self.property_depth = property_depth

    def transform(self, concepts: Sequence[Concept]) -> tuple[str, ...]:
        return unique_symbols(symbol_of(self.generalise(concept)) for concept in concepts)

    def generalise(self, concept: Concept) -> dict[Facet, str]:
        """The concept's words, each replaced by its ancestor at its level's depth.

        A property cut to depth 0 is its tree's root (``colour``), which says nothing of
        the concept: it is left out, as an unknown property is (``property_depth: 0``
        keeps the types alone)."""
        words = {Facet.TYPE: self.ontology.generalise(concept.type, self.concept_depth)}
        for facet in PROPERTIES:
            word = concept.word(facet)
            if word is not None and self.property_depth > 0:
                words[facet] = self.ontology.generalise(word, self.property_depth)
        return words


class FormulaSelection(Representation):
    """The original symbols of the concepts ``c`` with ``φ(c)``, for a formula ∃x φ(x)."""

    kind = RepresentationKind.SELECTION

    def __init__(self, name: str, ontology: Ontology, formula: Formula) -> None:
        super().__init__(name, ontology)
        formula.condition()  # fails early for a formula that selects nothing
        self.formula = formula

    def transform(self, concepts: Sequence[Concept]) -> tuple[str, ...]:
        return symbols_of(c for c in concepts if self.formula.satisfied_by(c))

    def describe(self, symbol: str) -> str:
        if symbol == NOTHING:
            return describe(self.formula, holds=False)
        return super().describe(symbol)


class FormulaLabel(Representation):
    """The formula's label when it holds, the negated label (``not_<name>``) when not."""

    kind = RepresentationKind.LABEL

    def __init__(self, name: str, ontology: Ontology, formula: Formula, label: str) -> None:
        super().__init__(name, ontology)
        self.formula = formula
        self.label = label
        self.negated = f"not_{label}"

    def transform(self, concepts: Sequence[Concept]) -> tuple[str, ...]:
        return (self.label,) if self.formula.holds(concepts) else (self.negated,)

    def describe(self, symbol: str) -> str:
        return describe(self.formula, holds=symbol == self.label)


def load_representations(
    path: str | os.PathLike | None = None,
    ontology: Ontology | None = None,
    formulas: Mapping[str, Formula] | str | os.PathLike | None = None,
) -> list[Representation]:
    """The representations of a data file (default ``config/representations.yaml``).

    Entries name a ``kind`` (see :class:`RepresentationKind`) and its fields; a ``formula``
    is a name in the formulas file (default ``config/formulas.yaml``) or a formula's text.
    """
    ontology = ontology if ontology is not None else Ontology.from_file(ONTOLOGY_FILE)
    if formulas is None or isinstance(formulas, (str, os.PathLike)):
        formulas = load_formulas(formulas, ontology)
    path = Path(path) if path is not None else CONFIG_DIR / "representations.yaml"
    try:
        data = load_yaml(path) or {}
    except InputFileError as error:
        raise RepresentationError(str(error)) from None
    entries = data.get("representations") if isinstance(data, Mapping) else None
    if not isinstance(entries, list) or not entries:
        raise RepresentationError(f"{path}: expected a non-empty list 'representations'")
    made = [build_representation(entry, ontology, formulas, where=str(path)) for entry in entries]
    names = [r.name for r in made]
    if len(set(names)) != len(names):
        raise RepresentationError(f"{path}: two representations share a name in {names}")
    return made


def build_representation(
    entry: Any, ontology: Ontology, formulas: Mapping[str, Formula], where: str = "representations"
) -> Representation:
    """One representation from its mapping ``{name, kind, ...}``."""
    if not isinstance(entry, Mapping) or "kind" not in entry:
        raise RepresentationError(f"{where}: {entry!r} needs at least a 'kind'")
    try:
        kind = RepresentationKind(entry["kind"])
    except ValueError:
        known = ", ".join(k.value for k in RepresentationKind)
        raise RepresentationError(
            f"{where}: unknown kind {entry['kind']!r}; known: {known}"
        ) from None
    name = str(entry.get("name", kind.value))
    allowed = {"name", "kind", *_FIELDS[kind]}
    if set(entry) - allowed or set(_FIELDS[kind]) - set(entry):
        given = sorted(set(entry) - {"name", "kind"})
        raise RepresentationError(
            f"{where}: representation '{name}' ({kind.value}) takes the "
            f"fields {sorted(_FIELDS[kind])}, got {given}"
        )
    if kind is RepresentationKind.ORIGINAL:
        return Original(name, ontology)
    if kind is RepresentationKind.ONTOLOGY:
        depths = [_depth(entry, key, name, where) for key in _FIELDS[kind]]
        return OntologyGeneralisation(name, ontology, *depths)
    key = str(entry["formula"])
    try:
        formula = formulas[key] if key in formulas else parse_formula(key, ontology)
        if kind is RepresentationKind.SELECTION:
            return FormulaSelection(name, ontology, formula)
    except FormulaError as error:
        raise RepresentationError(f"{where}: representation '{name}': {error}") from None
    return FormulaLabel(name, ontology, formula, label=key if key in formulas else name)


_FIELDS = {
    RepresentationKind.ORIGINAL: (),
    RepresentationKind.ONTOLOGY: ("concept_depth", "property_depth"),
    RepresentationKind.SELECTION: ("formula",),
    RepresentationKind.LABEL: ("formula",),
}


def _depth(entry: Mapping[str, Any], key: str, name: str, where: str) -> int:
    """A depth of the ontology trees (root = 0): a whole number of at least 0."""
    value = entry[key]
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise RepresentationError(
            f"{where}: representation '{name}': field '{key}' must be an integer of at "
            f"least 0 (root = 0), got {value!r}"
        )
    return value
