"""The ontology of concepts and their properties (thesis 6.3.1, figure 6.2, SPEC 7).

One tree for the concept level (``Thing -> {Object -> {Box, Ball}, Person}``) and one per
property (colour, location, distance). The words of the symbolic representation are the
node names in lower case; the ontology generalisations of 6.3.1 replace a word by its
ancestor at a given depth (root = 0). The trees live in a data file (the symbolic
recoverer's ``config/ontology.yaml`` of rs_behavior_recovery); their leaves are the words of
the concept vocabulary (`rs_util.concepts`), which is what a concept is seen as, and the
inner nodes are the generalisations. How a word reads in a sentence is the vocabulary's
(`rs_util.concepts.ENGLISH`); the file adds the forms of the inner nodes and the synonyms a
person may say for any word ("human" for ``person``), which a sentence reads as that word.
Sentences are read with it by `rs_util.sentence`.
"""

from __future__ import annotations

import dataclasses
import os
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from rs_util.concepts import ENGLISH, NOTHING, WORDS, Facet, SentenceForms, Side, read_symbol
from rs_util.input_files import MAX_DEPTH, InputFileError, load_yaml


class OntologyError(ValueError):
    """The ontology data file is malformed, or a word is not in the ontology."""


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
        forms: SentenceForms = ENGLISH,
        synonyms: Mapping[str, str] | None = None,
    ) -> None:
        self.nodes = dict(nodes)
        self.forms = forms
        """How the words read in a sentence: the vocabulary's and the inner nodes'."""
        self.synonyms = dict(synonyms or {})
        """Other words or phrases for a word, each read as that word (``human`` -> ``person``)."""
        self._ancestors = {word: self._path(word) for word in self.nodes}

    # -- loading ---------------------------------------------------------------------------
    @classmethod
    def from_file(cls, path: str | os.PathLike) -> Ontology:
        """The ontology of a data file, e.g. the symbolic recoverer's ``config/ontology.yaml``
        (found with `rs_util.files.package_path`)."""
        path = Path(path)
        try:
            data = load_yaml(path)
        except InputFileError as error:
            raise OntologyError(str(error)) from None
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
            _check_leaves(facet, nodes)
        sentence = data.get("sentence") or {}
        unknown = sorted(set(sentence) - {"preferred", "phrases", "synonyms"})
        if unknown:
            raise OntologyError(
                f"sentence.{unknown[0]}: the sentence forms of the vocabulary are "
                "rs_util.concepts.ENGLISH; the file gives only the 'preferred' sides and "
                "'phrases' of its inner nodes and the 'synonyms' of any word"
            )
        preferred = {
            word: _position(value)
            for word, value in _own_forms(sentence, "preferred", nodes).items()
        }
        phrases = {
            word: " ".join(str(phrase).lower().split())
            for word, phrase in _own_forms(sentence, "phrases", nodes).items()
        }
        forms = ENGLISH.extended(preferred, phrases)
        _check_phrases(phrases, forms, nodes)
        return cls(nodes, forms, _synonyms(sentence.get("synonyms") or {}, nodes, forms))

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
        if depth < 0:
            raise OntologyError(f"depth {depth} of '{word}': depths count from the root, 0")
        path = self.ancestors(word)
        return path[max(0, len(path) - 1 - depth)]

    def predicate(self, name: str) -> str | None:
        """The word a formula predicate names (case-insensitive), ``None`` if none."""
        word = name.lower()
        return word if word in self.nodes else None

    # -- sentence forms --------------------------------------------------------------------
    def phrase(self, word: str) -> str:
        """How ``word`` reads in a sentence (``left`` -> ``on the left``)."""
        return self.forms.phrase(word)

    def position(self, word: str) -> Side:
        """Where a sentence puts a property ``word`` relative to the noun."""
        return self.forms.side(word, self.facet(word))

    def words_of_symbol(self, symbol: str) -> dict[Facet, str]:
        """The words by facet of a symbol that may hold inner nodes (``distant-side-thing``)."""
        return read_symbol(
            symbol, lambda word: self.nodes[word].facet if word in self.nodes else None
        )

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
    if depth >= MAX_DEPTH:  # a mapping not read from a file has no nesting limit yet
        raise OntologyError(f"the '{facet.value}' tree is more than {MAX_DEPTH} deep")
    for name, children in tree.items():
        if not isinstance(name, str) or not _NAME.match(name):
            raise OntologyError(f"'{name}' is not a name of one word")
        word = name.lower()
        if word in nodes or word == NOTHING:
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


def _check_leaves(facet: Facet, nodes: Mapping[str, Node]) -> None:
    """The leaves of a facet's tree are its words in the vocabulary, every one of them."""
    known = [word.value for word in WORDS[facet]]
    words = {word for word, node in nodes.items() if node.facet is facet}
    for word, node in nodes.items():
        if node.facet is facet and node.is_leaf and word not in known:
            raise OntologyError(
                f"the {facet.value} '{word}' is a leaf but no word of the vocabulary "
                f"({', '.join(known)}): a concept is never seen as it"
            )
    missing = [word for word in known if word not in words]
    if missing:
        raise OntologyError(f"the {facet.value} tree lacks the vocabulary's '{missing[0]}'")


def _own_forms(sentence: Mapping[str, Any], key: str, nodes: Mapping[str, Node]) -> dict:
    """The sentence forms ``sentence[key]`` gives, each of an inner node of the ontology."""
    forms = dict(sentence.get(key) or {})
    for word in forms:
        if word not in nodes:
            raise OntologyError(f"sentence.{key} names the unknown word '{word}'")
        if nodes[word].is_leaf:
            raise OntologyError(
                f"sentence.{key} names '{word}', a word of the vocabulary, which reads as "
                "rs_util.concepts.ENGLISH says"
            )
    return forms


def _check_phrases(
    phrases: Mapping[str, str], forms: SentenceForms, nodes: Mapping[str, Node]
) -> None:
    """A phrase names its own word only: none reads as another word or holds one (a
    phrase ``on the left`` for ``side`` would make a sentence say what was not seen)."""
    for word, phrase in phrases.items():
        if not phrase:
            raise OntologyError(f"sentence.phrases.{word}: the phrase is empty")
        for other in nodes:
            if other == word:
                continue
            if phrase == forms.phrase(other) or other in phrase.split():
                raise OntologyError(
                    f"sentence.phrases.{word}: the phrase {phrase!r} names the word "
                    f"'{other}' (it reads as {forms.phrase(other)!r})"
                )


def _synonyms(data: Any, nodes: Mapping[str, Node], forms: SentenceForms) -> dict[str, str]:
    """``{word: [synonym, ...]}`` of the file as ``{synonym: word}``; a synonym is no word
    or phrase of the ontology already, nor another word's synonym."""
    if not isinstance(data, Mapping):
        raise OntologyError("sentence.synonyms must map each word to a list of synonyms")
    taken = set(nodes) | {forms.phrase(word) for word in nodes}
    synonyms: dict[str, str] = {}
    for word, said in data.items():
        word = str(word).lower()
        if word not in nodes:
            raise OntologyError(f"sentence.synonyms names the unknown word '{word}'")
        for text in [said] if isinstance(said, str) else list(said or []):
            synonym = " ".join(str(text).lower().split())
            if not synonym or synonym in taken or synonym in synonyms:
                raise OntologyError(
                    f"sentence.synonyms: '{synonym}' (for '{word}') is empty or already "
                    "a word, phrase or synonym of the ontology"
                )
            synonyms[synonym] = word
    return synonyms


def _position(value: Any) -> Side:
    try:
        return Side(value)
    except ValueError:
        raise OntologyError(f"unknown sentence position '{value}'; known: before, after") from None
