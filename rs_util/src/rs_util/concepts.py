"""The vocabulary of concepts, one record for every layer (thesis 3.6, 6.1; SPEC 3, 7).

A concept is one thing in front of an entrance: a type with a colour, a location and a
distance (figure 3.5), each an ``str`` enum (``Colour.RED == "red"``). The dataset's truth
*has* a concept beside its pose (rs_exp), perception reports concepts (rs_symbol_grounding)
and the symbolic recoverer reads them (rs_behavior_recovery), where a property may be
unknown (``None``). A concept reads as text in three ways, each what is stored already:

- its ``label``, ``distance-location-colour-type`` (``nearby-middle-red-ball``): the
  ground-truth labels of the dataset (index.json, bags) and of scenario 3's states; a
  scene's label sorts and joins them (`label_of`);
- its ``observation``, ``distance-colour-location-type`` (``nearby-red-middle-ball``): the
  symbolic recoverer's observation strings (SPEC 7), kept in the experience store; a
  scene's observation is its concepts' strings, each once (`symbols_of`);
- its ``phrase`` in a sentence, ``a red ball nearby in the middle`` (`sentence_of`).

The two word orders stay as they are: files and stores hold them, and the learners break
ties in sorted symbols. Each word belongs to one facet, so `Concept.from_text` reads either
order, and the words by facet (`Concept.to_text`) that files and messages carry.
"""

from __future__ import annotations

import dataclasses
import enum
import functools
import typing
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any


class ConceptType(enum.StrEnum):
    """What may stand in front of an entrance."""

    BOX = "box"
    """A heavy box."""
    BALL = "ball"
    """A light ball."""
    PERSON = "person"
    """A person."""


class Colour(enum.StrEnum):
    """The colour of a concept (thesis 3.6.3)."""

    RED = "red"
    """Red."""
    GREEN = "green"
    """Green."""
    BLUE = "blue"
    """Blue."""
    YELLOW = "yellow"
    """Yellow."""


class Location(enum.StrEnum):
    """Lateral position as the robot faces the entrance (figure 3.5)."""

    LEFT = "left"
    """Left of the line from the robot through the entrance."""
    MIDDLE = "middle"
    """On that line."""
    RIGHT = "right"
    """Right of it."""


class Distance(enum.StrEnum):
    """Row of the position, seen from the robot (figure 3.5)."""

    NEARBY = "nearby"
    """The row close to the robot."""
    DISTANT = "distant"
    """The row close to the entrance."""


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


Word = ConceptType | Colour | Location | Distance
WORDS: Mapping[Facet, type[Word]] = {
    Facet.TYPE: ConceptType,
    Facet.COLOUR: Colour,
    Facet.LOCATION: Location,
    Facet.DISTANCE: Distance,
}
"""The words of each facet."""
PROPERTIES: tuple[Facet, ...] = (Facet.COLOUR, Facet.LOCATION, Facet.DISTANCE)
"""The property facets, in the order of a concept's fields."""
LABEL_ORDER: tuple[Facet, ...] = (Facet.DISTANCE, Facet.LOCATION, Facet.COLOUR, Facet.TYPE)
"""The order of the words in a label: ``nearby-middle-red-ball``."""
OBSERVATION_ORDER: tuple[Facet, ...] = (Facet.DISTANCE, Facet.COLOUR, Facet.LOCATION, Facet.TYPE)
"""The order of the words in an observation string: ``nearby-red-middle-ball``."""

NOTHING = "nothing"
"""The label and the observation of an empty scene, and the blocking 'type' when nothing
blocks."""
BLOCKING_POSITION = (Distance.NEARBY, Location.MIDDLE)
"""The only position that blocks the entrance (the red cross of figure 3.5)."""
POSITIONS: tuple[tuple[Distance, Location], ...] = tuple(
    (distance, location) for distance in Distance for location in Location
)
"""The six concept positions of figure 3.5."""


class VocabularyError(ValueError):
    """A word that is not one of its facet's; ``word`` and ``facet`` (None: no facet has it)
    say which."""

    def __init__(self, message: str, word: object = None, facet: Facet | None = None) -> None:
        super().__init__(message)
        self.word = word
        self.facet = facet


def word_of(facet: Facet, text: object) -> Word:
    """The word of ``facet`` that ``text`` names (a member, or its text in any case)."""
    kind = WORDS[facet]
    if isinstance(text, kind):
        return typing.cast(Word, text)
    word = str(getattr(text, "value", text)).lower()
    try:
        return kind(word)
    except ValueError:
        pass
    known = ", ".join(member.value for member in kind)
    other = facet_of(word)
    if text is None:
        message = f"a concept needs a {facet.value} (known: {known})"
    elif other is not None:
        message = f"'{word}' is a {other.value}, not a {facet.value} (known: {known})"
    else:
        message = f"unknown {facet.value} {_shown(word)} (known: {known})"
    raise VocabularyError(message, text, facet)


SHOWN_CHARACTERS = 40
"""How much of an unknown word an error shows."""


def _shown(word: str) -> str:
    """``word`` quoted for a one-line message: control characters escaped, long ones cut."""
    if len(word) > SHOWN_CHARACTERS:
        return repr(word[:SHOWN_CHARACTERS]) + "..."
    return repr(word)


def facet_of(word: str) -> Facet | None:
    """The facet whose words include ``word``, None if none does."""
    return _FACET_OF.get(word)


def symbol_of(words: Mapping[Facet, str], order: Sequence[Facet] = OBSERVATION_ORDER) -> str:
    """The words joined by hyphens in ``order``; a facet without a word is left out."""
    return "-".join(words[facet] for facet in order if facet in words)


def read_symbol(
    symbol: str, facet_of_word: Callable[[str], Facet | None] = facet_of
) -> dict[Facet, str]:
    """The words by facet of a hyphenated symbol in any word order; ``facet_of_word`` gives
    a word's facet or None (default: the vocabulary's). A symbol names a type."""
    words: dict[Facet, str] = {}
    for word in symbol.lower().split("-"):
        facet = facet_of_word(word)
        if facet is None:
            raise VocabularyError(
                f"unknown word '{word}' in '{symbol}': no facet has it "
                f"({', '.join(f.value for f in Facet)})",
                word,
            )
        if facet in words:
            raise VocabularyError(
                f"'{symbol}' has two words for its {facet.value}: '{words[facet]}' and '{word}'",
                word,
                facet,
            )
        words[facet] = word
    if Facet.TYPE not in words:
        raise VocabularyError(f"'{symbol}' names no type of concept", symbol, Facet.TYPE)
    return words


@functools.total_ordering
@dataclasses.dataclass(frozen=True)
class Concept:
    """One concept: its type and the properties known of it (``None``: unknown).

    Text is read into the facets' enums once, here, so that a misspelt word fails where
    the concept is made (`VocabularyError`, naming the word and its facet).
    """

    type: ConceptType
    colour: Colour | None = None
    location: Location | None = None
    distance: Distance | None = None

    def __post_init__(self) -> None:
        for facet in Facet:
            text = getattr(self, facet.value)
            if text is not None or facet is Facet.TYPE:
                object.__setattr__(self, facet.value, word_of(facet, text))

    # -- as text ---------------------------------------------------------------------------
    @classmethod
    def from_text(cls, text: str | Mapping[str, object]) -> Concept:
        """The concept of a label or an observation string (``nearby-middle-red-ball``,
        ``nearby-red-middle-ball``), or of its words by facet name (`to_text`; a missing or
        None word is unknown)."""
        words: dict[str, Any]
        if isinstance(text, str):
            words = {facet.value: word for facet, word in read_symbol(text).items()}
            return cls(**words)
        names = [facet.value for facet in Facet]
        unknown = sorted(str(key) for key in text if key not in names)
        if unknown:
            raise VocabularyError(
                f"a concept has no facet '{unknown[0]}' (facets: {', '.join(names)})", unknown[0]
            )
        words = {"type": None, **{str(key): value for key, value in text.items()}}
        return cls(**words)

    def to_text(self) -> dict[str, str]:
        """The known words by facet name: ``{"type": "ball", "colour": "red", ...}``."""
        return {facet.value: word.value for facet, word in self.words().items()}

    @property
    def label(self) -> str:
        """``distance-location-colour-type``, e.g. ``nearby-middle-red-ball``."""
        return symbol_of(self.words(), LABEL_ORDER)

    @property
    def observation(self) -> str:
        """``distance-colour-location-type``, e.g. ``distant-blue-right-box``; an unknown
        property is left out (``blue-box``)."""
        return symbol_of(self.words(), OBSERVATION_ORDER)

    @property
    def phrase(self) -> str:
        """How a sentence names it: ``a distant red box on the left``."""
        return ENGLISH.noun_phrase(self.words())

    # -- words -----------------------------------------------------------------------------
    def word(self, facet: Facet) -> Word | None:
        return getattr(self, facet.value)

    def words(self) -> dict[Facet, Word]:
        """The known words by facet, type first."""
        return {facet: word for facet in Facet if (word := self.word(facet)) is not None}

    @property
    def blocks(self) -> bool:
        """Whether it stands at the blocking position."""
        return (self.distance, self.location) == BLOCKING_POSITION

    def replace(self, **words: object) -> Concept:
        return dataclasses.replace(self, **words)

    def __lt__(self, other: object) -> bool:
        """By type, colour, location and distance; an unknown word first."""
        if not isinstance(other, Concept):
            return NotImplemented
        return self._key() < other._key()

    def _key(self) -> tuple[str, ...]:
        return tuple("" if (w := self.word(facet)) is None else w.value for facet in Facet)


def label_of(concepts: Iterable[Concept]) -> str:
    """The label of a scene: its concepts' labels sorted and joined by spaces, or
    ``nothing``."""
    return " ".join(sorted(concept.label for concept in concepts)) or NOTHING


def symbols_of(concepts: Iterable[Concept]) -> tuple[str, ...]:
    """The observation of a scene (6.2: ``O``, SPEC 7): its concepts' observation strings,
    each once, ``("nothing",)`` for an empty scene, so that "nothing is in the way" carries
    evidence too."""
    return unique_symbols(concept.observation for concept in concepts)


def unique_symbols(symbols: Iterable[str]) -> tuple[str, ...]:
    """Each symbol once, in order of first appearance; ``(nothing,)`` if there is none."""
    return tuple(dict.fromkeys(symbols)) or (NOTHING,)


def scene_key(concepts: Iterable[Concept]) -> tuple[str, ...]:
    """A hashable key of a scene, independent of the order of its concepts."""
    return tuple(sorted(concept.observation for concept in concepts))


def sentence_of(concepts: Sequence[Concept]) -> str:
    """What the robot is told (thesis 3.6): ``There is nothing.`` or ``There is A, B and
    C.``, e.g. "There is a red ball nearby on the left and a distant person in the middle."."""
    if not concepts:
        return f"There is {NOTHING}."
    phrases = [concept.phrase for concept in concepts]
    listed = phrases[0] if len(phrases) == 1 else ", ".join(phrases[:-1]) + " and " + phrases[-1]
    return f"There is {listed}."


# -- the English of the words ----------------------------------------------------------------
class Side(enum.Enum):
    """Where a property word stands in a sentence, relative to the noun."""

    BEFORE = "before"
    """An adjective before the noun: "a *red* ball"."""
    AFTER = "after"
    """An adverb or phrase after the noun: "a ball *on the left*"."""


SENTENCE_ORDER: tuple[Facet, ...] = (Facet.DISTANCE, Facet.COLOUR, Facet.LOCATION)
"""The order of the property words on either side of the noun."""


@dataclasses.dataclass(frozen=True)
class SentenceForms:
    """How words read in a sentence: the sides of the noun each property's words may take,
    the side a word prefers where its property allows several (default: the first), and
    the phrase of a word that reads as several words."""

    sides: Mapping[Facet, tuple[Side, ...]]
    preferred: Mapping[str, Side]
    phrases: Mapping[str, str]

    def side(self, word: str, facet: Facet) -> Side:
        return self.preferred.get(word, self.sides[facet][0])

    def phrase(self, word: str) -> str:
        """How ``word`` reads (``left`` -> ``on the left``)."""
        return self.phrases.get(word, word)

    def split(self, words: Mapping[Facet, str]) -> tuple[list[str], list[str]]:
        """The phrases of the property words before and after the noun."""
        before: list[str] = []
        after: list[str] = []
        for facet in SENTENCE_ORDER:
            if facet in words:
                side = before if self.side(words[facet], facet) is Side.BEFORE else after
                side.append(self.phrase(words[facet]))
        return before, after

    def noun_phrase(self, words: Mapping[Facet, str]) -> str:
        """``a distant red box on the left``: article, words before, noun, words after."""
        before, after = self.split(words)
        return " ".join([subject(words[Facet.TYPE], before), *after])

    def extended(self, preferred: Mapping[str, Side], phrases: Mapping[str, str]) -> SentenceForms:
        """These forms with those of more words (an ontology's generalisations)."""
        return SentenceForms(
            self.sides, {**self.preferred, **preferred}, {**self.phrases, **phrases}
        )


ENGLISH = SentenceForms(
    sides={
        Facet.COLOUR: (Side.BEFORE,),
        Facet.LOCATION: (Side.AFTER,),
        Facet.DISTANCE: (Side.BEFORE, Side.AFTER),
    },
    preferred={Distance.NEARBY: Side.AFTER, Distance.DISTANT: Side.BEFORE},
    phrases={
        Location.MIDDLE: "in the middle",
        Location.LEFT: "on the left",
        Location.RIGHT: "on the right",
    },
)
"""The sentence forms of the vocabulary: "a red ball nearby on the left", "a distant box"."""


def subject(noun: str, before: Sequence[str] = ()) -> str:
    """The article, the words before the noun and the noun: ``an object``, ``a red ball``."""
    first = before[0] if before else noun
    return " ".join(["an" if first[:1] in "aeiou" else "a", *before, noun])


_FACET_OF: dict[str, Facet] = {word.value: f for f, kind in WORDS.items() for word in kind}
