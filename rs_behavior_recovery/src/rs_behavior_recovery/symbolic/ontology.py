"""The ontology of concepts and their properties (thesis 6.3.1, figure 6.2, SPEC 7).

One tree for the concept level (``Thing -> {Object -> {Box, Ball}, Person}``) and one per
property (colour, location, distance). The words of the symbolic representation are the
node names in lower case; the ontology generalisations of 6.3.1 replace a word by its
ancestor at a given depth (root = 0). The vocabulary lives in ``config/ontology.yaml``.
"""

from __future__ import annotations

import dataclasses
import enum
import os
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from rs_behavior_recovery.symbolic.errors import OntologyError

CONFIG_DIR = Path(__file__).resolve().parents[3] / "config"
"""The package's ``config`` folder, where the default data files live."""


class Facet(enum.Enum):
    """What a word says about a concept: its type or one of its properties."""

    TYPE = "type"
    """The concept level: box, ball, person (and their generalisations)."""
    COLOUR = "colour"
    """Red, green, blue or yellow."""
    LOCATION = "location"
    """Left, middle or right of the entrance (left and right are on the side)."""
    DISTANCE = "distance"
    """Nearby or distant."""


PROPERTIES: tuple[Facet, ...] = (Facet.COLOUR, Facet.LOCATION, Facet.DISTANCE)
"""The property level of the ontology, in the order of a concept's fields."""


class Position(enum.Enum):
    """Where a property word stands in a sentence, relative to the noun."""

    BEFORE = "before"
    """An adjective before the noun: "a *red* ball"."""
    AFTER = "after"
    """An adverb or phrase after the noun: "a ball *on the left*"."""


@dataclasses.dataclass(frozen=True)
class Node:
    """One word of the ontology."""

    name: str
    """The name as written in the ontology (``Box``), also the formula predicate."""
    facet: Facet
    parent: str | None
    """The parent's word, ``None`` at a root."""
    depth: int
    """Distance to the root of the tree (root = 0)."""
    is_leaf: bool

    @property
    def word(self) -> str:
        return self.name.lower()


_NAME = re.compile(r"[A-Za-z][A-Za-z_]*\Z")


class Ontology:
    """Concept and property trees with the sentence forms of their words."""

    def __init__(
        self,
        nodes: Mapping[str, Node],
        positions: Mapping[Facet, tuple[Position, ...]],
        preferred: Mapping[str, Position],
        phrases: Mapping[str, str],
    ) -> None:
        self.nodes = dict(nodes)
        self.positions = dict(positions)
        self.preferred = dict(preferred)
        self.phrases = dict(phrases)
        self._ancestors = {word: self._path(word) for word in self.nodes}

    # -- loading ---------------------------------------------------------------------------
    @classmethod
    def from_file(cls, path: str | os.PathLike | None = None) -> Ontology:
        """The ontology of a data file (default: ``config/ontology.yaml``)."""
        path = Path(path) if path is not None else CONFIG_DIR / "ontology.yaml"
        with open(path, encoding="utf-8") as stream:
            data = yaml.safe_load(stream)
        try:
            return cls.from_mapping(data)
        except OntologyError as error:
            raise OntologyError(f"{path}: {error}") from None

    @classmethod
    def from_mapping(cls, data: Any) -> Ontology:
        if not isinstance(data, Mapping) or "concepts" not in data or "properties" not in data:
            raise OntologyError("expected the mappings 'concepts' and 'properties'")
        nodes: dict[str, Node] = {}
        _add_tree(data["concepts"], Facet.TYPE, None, 0, nodes)
        properties = data["properties"]
        if not isinstance(properties, Mapping):
            raise OntologyError("'properties' must map each property to its tree")
        for key, tree in properties.items():
            _add_tree(tree, _facet(key), None, 0, nodes)
        for facet in Facet:
            if not any(node.facet is facet for node in nodes.values()):
                raise OntologyError(f"no tree for '{facet.value}'")
        sentence = data.get("sentence") or {}
        positions: dict[Facet, tuple[Position, ...]] = {
            facet: (Position.BEFORE,) for facet in PROPERTIES
        }
        for key, listed in (sentence.get("positions") or {}).items():
            listed = [listed] if isinstance(listed, str) else list(listed)
            positions[_facet(key)] = tuple(_position(value) for value in listed)
        preferred = {}
        for word, value in (sentence.get("preferred") or {}).items():
            if word not in nodes:
                raise OntologyError(f"sentence.preferred names the unknown word '{word}'")
            preferred[word] = _position(value)
        phrases = {}
        for word, phrase in (sentence.get("phrases") or {}).items():
            if word not in nodes:
                raise OntologyError(f"sentence.phrases names the unknown word '{word}'")
            phrases[word] = " ".join(str(phrase).lower().split())
        return cls(nodes, positions, preferred, phrases)

    # -- the trees -------------------------------------------------------------------------
    def node(self, word: str) -> Node:
        """The node of ``word``; :class:`OntologyError` if the ontology does not know it."""
        try:
            return self.nodes[word]
        except KeyError:
            raise OntologyError(f"unknown word '{word}'") from None

    def facet(self, word: str) -> Facet:
        return self.node(word).facet

    def words(self, facet: Facet, leaves_only: bool = True) -> list[str]:
        """The words of one tree in file order (by default only its leaves)."""
        return [
            word
            for word, node in self.nodes.items()
            if node.facet is facet and (node.is_leaf or not leaves_only)
        ]

    def ancestors(self, word: str) -> tuple[str, ...]:
        """``word`` and every node above it, up to the root: what ``word`` *is a*."""
        try:
            return self._ancestors[word]
        except KeyError:
            raise OntologyError(f"unknown word '{word}'") from None

    def generalise(self, word: str, depth: int) -> str:
        """The ancestor of ``word`` at ``depth`` (root = 0), or ``word`` if it is shallower."""
        path = self.ancestors(word)
        return path[max(0, len(path) - 1 - depth)]

    def predicate(self, name: str) -> str | None:
        """The word a formula predicate names (case-insensitive), ``None`` if none."""
        word = name.lower()
        return word if word in self.nodes else None

    # -- sentence forms --------------------------------------------------------------------
    def phrase(self, word: str) -> str:
        """How ``word`` reads in a sentence (``left`` -> ``on the left``)."""
        return self.phrases.get(word, word)

    def position(self, word: str) -> Position:
        """Where the generator puts a property ``word`` relative to the noun."""
        if word in self.preferred:
            return self.preferred[word]
        return self.positions[self.facet(word)][0]

    def _path(self, word: str) -> tuple[str, ...]:
        path = [word]
        while (parent := self.nodes[path[-1]].parent) is not None:
            path.append(parent)
        return tuple(path)


def _add_tree(
    tree: Any, facet: Facet, parent: str | None, depth: int, nodes: dict[str, Node]
) -> None:
    if not isinstance(tree, Mapping) or (depth == 0 and len(tree) != 1):
        raise OntologyError(f"the '{facet.value}' tree must be a mapping with one root")
    for name, children in tree.items():
        if not isinstance(name, str) or not _NAME.match(name):
            raise OntologyError(f"'{name}' is not a name of one word")
        word = name.lower()
        if word in nodes or word == "nothing":
            raise OntologyError(f"the word '{word}' appears twice (or is reserved)")
        nodes[word] = Node(name, facet, parent, depth, is_leaf=not children)
        if children:
            _add_tree(children, facet, word, depth + 1, nodes)


def _facet(key: Any) -> Facet:
    try:
        facet = Facet(key)
    except ValueError:
        raise OntologyError(
            f"unknown property '{key}'; known: colour, location, distance"
        ) from None
    if facet is Facet.TYPE:
        raise OntologyError("'type' is the concept level, not a property")
    return facet


def _position(value: Any) -> Position:
    try:
        return Position(value)
    except ValueError:
        raise OntologyError(f"unknown sentence position '{value}'; known: before, after") from None
