"""Sentences about a scene, as the robot hears them (thesis 3.6: "There is a red ball nearby
on the left and a distant person in the middle."), and observations read as concepts.

The grammar (words are case-insensitive; docs/symbolic.md explains it)::

    sentence  = "there" ("is" | "are") scene ["."]
    scene     = "nothing" | phrase { separator phrase }
    separator = "," | "and" | "," "and"
    phrase    = ("a" | "an") { before } noun { after }
    before    = a property word whose property may stand before the noun
    after     = a property word or phrase whose property may stand after the noun

The nouns and property words are the vocabulary's (`rs_util.concepts`), as are the sides of
the noun a property may take and the phrases of several words ("on the left"); the
ontology adds its inner nodes, which explanations say (`clause`) but no concept is seen as.
A concept gives each property at most once. `rs_util.concepts.sentence_of` writes the
sentences: ``There is A, B and C.``, each property on its preferred side. `to_concepts`
reads whatever an observation is: a sentence, observation strings or words by facet.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from rs_util.concepts import NOTHING, WORDS, Concept, Facet, Side, subject
from rs_util.ontology import Ontology, OntologyError

_ARTICLES = ("a", "an")


class SentenceError(ValueError):
    """A sentence does not follow the grammar above (docs/symbolic.md).

    ``word`` is the offending word (``None`` at the end of the sentence) and ``index`` its
    position among the sentence's words, counted from 0.
    """

    def __init__(self, message: str, word: str | None = None, index: int | None = None) -> None:
        super().__init__(message)
        self.word = word
        self.index = index


def to_concepts(observation: Any, ontology: Ontology) -> list[Concept]:
    """The concepts of an observation (thesis 6.2, SPEC 7): ``None``, a sentence, or a list
    of concepts, mappings or strings.

    A string in the list is an observation string (``nothing`` stands for no concept); a
    mapping holds the words by facet name (`Concept.from_text`); a single string is a
    sentence (`parse_sentence`).
    """
    if observation is None:
        return []
    if isinstance(observation, str):
        return parse_sentence(observation, ontology)
    if isinstance(observation, Mapping) or not isinstance(observation, Iterable):
        raise OntologyError(
            f"cannot read {observation!r} as an observation: a sentence or a list of concepts"
        )
    concepts = []
    for item in observation:
        if isinstance(item, Concept):
            concepts.append(item)
        elif isinstance(item, Mapping) or (isinstance(item, str) and item.lower() != NOTHING):
            concepts.append(Concept.from_text(item))
        elif not isinstance(item, str):
            raise OntologyError(f"cannot read {item!r} as a concept")
    return concepts


def clause(words: Mapping[Facet, str], ontology: Ontology) -> str:
    """``a red ball is nearby on the left``; ``there is a red ball`` with nothing after;
    the words are the ontology's (``a distant thing is on the side``)."""
    before, after = ontology.forms.split(words)
    said = subject(words[Facet.TYPE], before)
    return f"{said} is {' '.join(after)}" if after else f"there is {said}"


def parse_sentence(sentence: str, ontology: Ontology) -> list[Concept]:
    """The concepts of a sentence, in its order; :class:`SentenceError` if it is broken."""
    return _Parser(sentence, ontology).parse()


class _Parser:
    def __init__(self, sentence: str, ontology: Ontology) -> None:
        text = sentence.strip().lower()
        if text.endswith("."):
            text = text[:-1]
        self.words = text.replace(",", " , ").split()
        self.i = 0
        self.ontology = ontology
        # Every word and multi-word phrase of the ontology, keyed by its words.
        self.lexicon: dict[tuple[str, ...], str] = {(word,): word for word in ontology.nodes}
        self.lexicon.update({tuple(p.split()): w for w, p in ontology.forms.phrases.items()})
        self.lexicon.update({tuple(s.split()): w for s, w in ontology.synonyms.items()})
        self.longest = max(len(key) for key in self.lexicon)

    def parse(self) -> list[Concept]:
        self._expect("there")
        self._expect("is", "are")
        if self._peek() is None:
            self._fail(f"the sentence ends where '{NOTHING}' or 'a ...' should come", None)
        if self._peek() == NOTHING:
            self.i += 1
            self._expect_end()
            return []
        concepts = [self._phrase()]
        while self.i < len(self.words):
            self._separator()
            concepts.append(self._phrase())
        return concepts

    def _phrase(self) -> Concept:
        self._expect(*_ARTICLES)
        words: dict[str, str] = {}
        while True:  # the words before the noun, up to and including the noun
            word = self._property_or_noun(
                "a noun (" + ", ".join(self.ontology.words(Facet.TYPE, leaves_only=False)) + ")"
            )
            facet = self.ontology.facet(word)
            if facet is Facet.TYPE:
                self._seen_as(word, facet)
                words["type"] = word
                break
            self._take(words, word, facet, Side.BEFORE)
        while self.i < len(self.words) and self._peek() not in (",", "and"):
            word = self._property_or_noun("a property word")
            facet = self.ontology.facet(word)
            if facet is Facet.TYPE:
                self._fail(f"a second noun '{word}' in one phrase (missing 'and a'?)", self.i - 1)
            self._take(words, word, facet, Side.AFTER)
        return Concept.from_text(words)

    def _seen_as(self, word: str, facet: Facet) -> None:
        """A concept is seen as the vocabulary's words, not as the ontology's inner nodes."""
        known = [w.value for w in WORDS[facet]]
        if word not in known:
            self._fail(
                f"'{word}' generalises a {facet.value}; a concept is seen as one of "
                f"{', '.join(known)}",
                self.start,
            )

    def _property_or_noun(self, expected: str) -> str:
        if self.i >= len(self.words):
            self._fail(f"the sentence ends where {expected} should come", None)
        for length in range(min(self.longest, len(self.words) - self.i), 0, -1):
            key = tuple(self.words[self.i : self.i + length])
            if key in self.lexicon:
                self.start = self.i
                self.i += length
                return self.lexicon[key]
        word = self.words[self.i]
        started = [key for key in self.lexicon if len(key) > 1 and key[0] == word]
        if started:  # the beginning of a phrase of several words: name where it breaks
            agree = max(_common_prefix(key, self.words[self.i :]) for key in started)
            listed = ", ".join(f"'{' '.join(key)}'" for key in started)
            self._fail(
                f"a broken phrase '{' '.join(self.words[self.i : self.i + agree + 1])}' "
                f"(expected {listed})",
                min(self.i + agree, len(self.words) - 1),
            )
        if word in (",", "and", *_ARTICLES, "there", "is", "are", NOTHING):
            self._fail(f"expected {expected}, found '{word}'", self.i)
        self._fail(f"unknown word '{word}'", self.i)
        raise AssertionError  # unreachable: _fail raises

    def _take(self, words: dict[str, str], word: str, facet: Facet, side: Side) -> None:
        if side not in self.ontology.forms.sides[facet]:
            self._fail(f"'{word}' ({facet.value}) cannot stand {side.value} the noun", self.start)
        self._seen_as(word, facet)
        if facet.value in words:
            self._fail(
                f"a second {facet.value} '{word}' for one concept "
                f"(it is already '{words[facet.value]}')",
                self.start,
            )
        words[facet.value] = word

    def _separator(self) -> None:
        if self._peek() == ",":
            self.i += 1
            if self._peek() == "and":
                self.i += 1
        else:
            self._expect("and")

    def _expect(self, *options: str) -> None:
        if self._peek() not in options:
            found = f"'{self._peek()}'" if self._peek() is not None else "the end"
            self._fail(
                f"expected {' or '.join(repr(o) for o in options)}, found {found}",
                self.i if self.i < len(self.words) else None,
            )
        self.i += 1

    def _expect_end(self) -> None:
        if self.i < len(self.words):
            self._fail(f"unexpected '{self.words[self.i]}' after the end of the scene", self.i)

    def _peek(self) -> str | None:
        return self.words[self.i] if self.i < len(self.words) else None

    def _fail(self, message: str, index: int | None) -> None:
        word = self.words[index] if index is not None else None
        where = f" (word {index + 1})" if index is not None else ""
        raise SentenceError(f'{message}{where} in "{" ".join(self.words)}"', word, index)


def _common_prefix(a: Sequence[str], b: Sequence[str]) -> int:
    n = 0
    while n < len(a) and n < len(b) and a[n] == b[n]:
        n += 1
    return n
