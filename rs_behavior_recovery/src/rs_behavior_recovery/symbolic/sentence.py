"""Sentences about a scene, both ways (thesis 3.6: "There is a red ball nearby on the left
and a distant person in the middle.").

The grammar (words are case-insensitive; docs/symbolic.md explains it)::

    sentence  = "there" ("is" | "are") scene ["."]
    scene     = "nothing" | phrase { separator phrase }
    separator = "," | "and" | "," "and"
    phrase    = ("a" | "an") { before } noun { after }
    before    = a property word whose property may stand before the noun
    after     = a property word or phrase whose property may stand after the noun

The nouns and property words, the positions a property may take and the phrases of
several words ("on the left") come from the ontology data file. A concept gives each
property at most once. The generator writes ``There is A, B and C.``, each property in
its preferred position: distance, colour before the noun, then distance, location after.
"""

from __future__ import annotations

from collections.abc import Sequence

from rs_behavior_recovery.symbolic.concepts import NOTHING, Concept
from rs_behavior_recovery.symbolic.errors import SentenceError
from rs_behavior_recovery.symbolic.ontology import Facet, Ontology, Position

_ARTICLES = ("a", "an")
_WORD_ORDER = (Facet.DISTANCE, Facet.COLOUR, Facet.LOCATION)
"""Order of the property words on either side of the noun."""


def generate_sentence(concepts: Sequence[Concept], ontology: Ontology) -> str:
    """The sentence of a scene: ``There is nothing.`` or ``There is A, B and C.``"""
    if not concepts:
        return f"There is {NOTHING}."
    phrases = [noun_phrase(concept, ontology) for concept in concepts]
    listed = phrases[0] if len(phrases) == 1 else ", ".join(phrases[:-1]) + " and " + phrases[-1]
    return f"There is {listed}."


def noun_phrase(concept: Concept, ontology: Ontology) -> str:
    """``a distant red box on the left``: article, words before, noun, words after."""
    before, after = _split(concept, ontology)
    return " ".join(
        [_article(before[0] if before else concept.type), *before, concept.type, *after]
    )


def clause(concept: Concept, ontology: Ontology) -> str:
    """``a red ball is nearby on the left``; ``there is a red ball`` with nothing after."""
    before, after = _split(concept, ontology)
    subject = " ".join([_article(before[0] if before else concept.type), *before, concept.type])
    return f"{subject} is {' '.join(after)}" if after else f"there is {subject}"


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
        self.lexicon.update({tuple(p.split()): word for word, p in ontology.phrases.items()})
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
                words["type"] = word
                break
            self._take(words, word, facet, Position.BEFORE)
        while self.i < len(self.words) and self._peek() not in (",", "and"):
            word = self._property_or_noun("a property word")
            facet = self.ontology.facet(word)
            if facet is Facet.TYPE:
                self._fail(f"a second noun '{word}' in one phrase (missing 'and a'?)", self.i - 1)
            self._take(words, word, facet, Position.AFTER)
        return Concept(**words)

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

    def _take(self, words: dict[str, str], word: str, facet: Facet, position: Position) -> None:
        if position not in self.ontology.positions[facet]:
            where = "before" if position is Position.BEFORE else "after"
            self._fail(f"'{word}' ({facet.value}) cannot stand {where} the noun", self.start)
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


def _split(concept: Concept, ontology: Ontology) -> tuple[list[str], list[str]]:
    before: list[str] = []
    after: list[str] = []
    for facet in _WORD_ORDER:
        word = concept.word(facet)
        if word is not None:
            side = before if ontology.position(word) is Position.BEFORE else after
            side.append(ontology.phrase(word))
    return before, after


def _article(word: str) -> str:
    return "an" if word[:1] in "aeiou" else "a"


def _common_prefix(a: Sequence[str], b: Sequence[str]) -> int:
    n = 0
    while n < len(a) and n < len(b) and a[n] == b[n]:
        n += 1
    return n
