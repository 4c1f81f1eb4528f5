"""Concepts and their observation strings (thesis 6.2, SPEC 7).

A concept is one thing the robot sees: a type with a colour, location and distance. Its
observation string joins the words in the order distance, colour, location, type, e.g.
``distant-blue-right-box``; a property that is unknown is left out (``blue-box``). An
observation with no concepts is the single symbol ``nothing``, so that "nothing is in the
way" carries evidence too.
"""

from __future__ import annotations

import dataclasses
import enum
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from rs_behavior_recovery.symbolic.errors import OntologyError
from rs_behavior_recovery.symbolic.ontology import Facet, Ontology

NOTHING = "nothing"
"""The symbol of an observation (or a representation of one) without concepts."""

SYMBOL_ORDER: tuple[Facet, ...] = (Facet.DISTANCE, Facet.COLOUR, Facet.LOCATION, Facet.TYPE)
"""The order of the words in an observation string."""


@dataclasses.dataclass(frozen=True)
class Concept:
    """One observed concept; the words are ontology words in lower case."""

    type: str
    colour: str | None = None
    location: str | None = None
    distance: str | None = None

    def word(self, facet: Facet) -> str | None:
        return getattr(self, facet.value)

    def words(self) -> tuple[str, ...]:
        """The known words in observation-string order."""
        return tuple(w for w in (self.word(f) for f in SYMBOL_ORDER) if w is not None)

    @property
    def symbol(self) -> str:
        """The observation string, e.g. ``distant-blue-right-box``."""
        return "-".join(self.words())

    def replace(self, **words: str | None) -> Concept:
        return dataclasses.replace(self, **words)


def concept_from_symbol(symbol: str, ontology: Ontology) -> Concept:
    """The concept of an observation string; every word is looked up in the ontology."""
    words: dict[str, str] = {}
    for word in symbol.lower().split("-"):
        try:
            facet = ontology.facet(word)
        except OntologyError:
            raise OntologyError(f"unknown word '{word}' in the observation '{symbol}'") from None
        if facet.value in words:
            raise OntologyError(
                f"the observation '{symbol}' has two words for its "
                f"{facet.value}: '{words[facet.value]}' and '{word}'"
            )
        words[facet.value] = word
    if "type" not in words:
        raise OntologyError(f"the observation '{symbol}' names no type of concept")
    return Concept(**words)


def concept_from_mapping(data: Mapping[str, Any], ontology: Ontology) -> Concept:
    """The concept of a ``{type, colour, location, distance}`` mapping (missing = unknown)."""
    words: dict[str, str] = {}
    for facet in SYMBOL_ORDER:
        value = data.get(facet.value)
        if value is None:
            continue
        word = str(value.value if isinstance(value, enum.Enum) else value).lower()
        if ontology.facet(word) is not facet:
            raise OntologyError(f"'{word}' is a {ontology.facet(word).value}, not a {facet.value}")
        words[facet.value] = word
    unknown = set(data) - {facet.value for facet in Facet}
    if unknown:
        raise OntologyError(f"a concept has no field {sorted(unknown)[0]!r}")
    if "type" not in words:
        raise OntologyError(f"the concept {dict(data)!r} has no type")
    return Concept(**words)


def to_concepts(observation: Any, ontology: Ontology) -> list[Concept]:
    """Concepts of an observation: ``None``, a list of concepts, mappings or strings.

    A string in the list is an observation string (``nothing`` stands for no concept);
    a single string is a sentence (see :mod:`.sentence`). Any other item with the
    attributes ``type``, ``colour``, ``location`` and ``distance`` (words or enums of
    words, such as the ground truth of a dataset situation) is read as a mapping.
    """
    if observation is None:
        return []
    if isinstance(observation, str):
        from rs_behavior_recovery.symbolic.sentence import parse_sentence

        return parse_sentence(observation, ontology)
    concepts = []
    for item in observation:
        if isinstance(item, Concept):
            concepts.append(item)
        elif isinstance(item, Mapping):
            concepts.append(concept_from_mapping(item, ontology))
        elif isinstance(item, str):
            if item.lower() != NOTHING:
                concepts.append(concept_from_symbol(item, ontology))
        elif hasattr(item, "type"):
            concepts.append(
                concept_from_mapping(
                    {f.value: getattr(item, f.value, None) for f in SYMBOL_ORDER}, ontology
                )
            )
        else:
            raise OntologyError(f"cannot read {item!r} as a concept")
    return concepts


def symbols(concepts: Iterable[Concept]) -> tuple[str, ...]:
    """The set of unique observation strings (6.2: ``O``), ``(nothing,)`` if empty."""
    unique = tuple(dict.fromkeys(concept.symbol for concept in concepts))
    return unique or (NOTHING,)


def scene_key(concepts: Sequence[Concept]) -> tuple[str, ...]:
    """A hashable key of a scene, independent of the order of its concepts."""
    return tuple(sorted(concept.symbol for concept in concepts))
