"""Observations as concepts and their symbols (thesis 6.2, SPEC 7).

A concept is the vocabulary's (`rs_util.concepts.Concept`): a type with a colour, location
and distance, any property unknown. Its observation string joins the words in the order
distance, colour, location, type, e.g. ``distant-blue-right-box``; an unknown property is
left out (``blue-box``). An observation with no concepts is the single symbol ``nothing``,
so that "nothing is in the way" carries evidence too. The symbols of a representation may
hold the ontology's inner nodes (``distant-side-thing``): `words_of_symbol` reads them.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from rs_behavior_recovery.symbolic.errors import OntologyError
from rs_behavior_recovery.symbolic.ontology import Ontology
from rs_util.concepts import NOTHING, Concept, Facet, read_symbol


def to_concepts(observation: Any, ontology: Ontology) -> list[Concept]:
    """Concepts of an observation: ``None``, a list of concepts, mappings or strings.

    A string in the list is an observation string (``nothing`` stands for no concept); a
    mapping holds the words by facet name (`Concept.from_text`); a single string is a
    sentence (see :mod:`.sentence`).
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
        elif isinstance(item, Mapping) or (isinstance(item, str) and item.lower() != NOTHING):
            concepts.append(Concept.from_text(item))
        elif not isinstance(item, str):
            raise OntologyError(f"cannot read {item!r} as a concept")
    return concepts


def words_of_symbol(symbol: str, ontology: Ontology) -> dict[Facet, str]:
    """The ontology words by facet of a symbol such as ``distant-side-thing``."""
    return read_symbol(
        symbol, lambda word: ontology.nodes[word].facet if word in ontology.nodes else None
    )


def symbols(concepts: Iterable[Concept]) -> tuple[str, ...]:
    """The set of unique observation strings (6.2: ``O``), ``(nothing,)`` if empty."""
    return unique_symbols(concept.observation for concept in concepts)


def unique_symbols(symbols: Iterable[str]) -> tuple[str, ...]:
    """Each symbol once, in order of first appearance; ``(nothing,)`` if there is none."""
    return tuple(dict.fromkeys(symbols)) or (NOTHING,)


def scene_key(concepts: Sequence[Concept]) -> tuple[str, ...]:
    """A hashable key of a scene, independent of the order of its concepts."""
    return tuple(sorted(concept.observation for concept in concepts))
