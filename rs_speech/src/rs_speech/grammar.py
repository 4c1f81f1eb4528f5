"""The grammar of what the robot understands, made from the ontology (thesis 3.4, 6.1).

Two kinds of utterance: a scene sentence as the symbolic recoverer reads it
(`rs_util.sentence`: "there is a red ball nearby on the left and a
distant person in the middle") and a recovery command ("push it"). The nouns and property
words are the leaves of the ontology's trees and their synonyms, each property on the
sides of the noun its facet allows, read as the ontology's phrases ("on the left"), with
the article the words call for. A word added to the ontology file is in the grammar.

`Grammar.jsgf` writes it for the recogniser (JSGF); `Grammar.sample` draws sentences of it.
The grammar is written factored by default: the words before a noun as one optional choice
per facet and then the noun (``a ( distant | nearby | <NULL> ) ( blue | ... | <NULL> ) ( ball
| ... )``) rather than every head listed on its own. Both grammars say the same sentences,
each with the same probability (each of a placement's N heads 1/N), but the factored one has
a few states where the listed one has a branch per head: pocketsphinx's lattice has a node
per word, start frame and grammar state, and building it is quadratic in its nodes, so a
noisy utterance's best path costs several times less (`rs_speech.recognition`). (Alternatives
that begin alike, ``on the ( left | right )``, are left listed: as a tree they saved little
more and changed more of what was heard in noise.)
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from collections.abc import Mapping, Sequence

import numpy as np

from rs_speech.commands import Command
from rs_util.concepts import NOTHING, SENTENCE_ORDER, Facet, Side, subject
from rs_util.ontology import Ontology

SCENE_START = ("there is", "there are")


@dataclasses.dataclass(frozen=True)
class Grammar:
    """The spoken words of each facet (phrase -> word), the sides of the noun each
    property may take, the commands, and how many concepts a scene sentence names."""

    nouns: Mapping[str, str]
    properties: Mapping[Facet, Mapping[str, str]]
    sides: Mapping[Facet, tuple[Side, ...]]
    commands: Mapping[str, Command]
    max_phrases: int = 3

    @classmethod
    def from_ontology(
        cls, ontology: Ontology, commands: Mapping[str, Command], max_phrases: int = 3
    ) -> Grammar:
        """The words a concept is seen as (the trees' leaves) as the ontology says them,
        and each synonym of one of them."""
        if max_phrases < 1:
            raise ValueError(f"max_phrases must be at least 1, got {max_phrases}")
        spoken: dict[Facet, dict[str, str]] = {facet: {} for facet in Facet}
        for facet in Facet:
            for word in ontology.words(facet):
                spoken[facet][ontology.phrase(word)] = word
        for synonym, word in ontology.synonyms.items():
            node = ontology.node(word)
            if node.is_leaf:
                spoken[node.facet][synonym] = word
        properties = {facet: spoken[facet] for facet in SENTENCE_ORDER}
        sides = {facet: tuple(ontology.forms.sides[facet]) for facet in SENTENCE_ORDER}
        return cls(spoken[Facet.TYPE], properties, sides, dict(commands), max_phrases)

    # -- the words -------------------------------------------------------------------------
    def words(self) -> set[str]:
        """Every word the grammar may say (the recogniser's dictionary must know them)."""
        texts = [*SCENE_START, NOTHING, "and", "a", "an", *self.nouns, *self.commands]
        for spoken in self.properties.values():
            texts.extend(spoken)
        return {word for text in texts for word in text.split()}

    # -- JSGF ------------------------------------------------------------------------------
    def jsgf(self, name: str = "robot", *, factored: bool = True) -> str:
        """The grammar in JSGF: ``public <utterance> = <scene> | <command>;``; ``factored``
        (default): the words before the noun one choice per facet, else every head listed."""
        rules = ["public <utterance> = <scene> | <command>;"]
        rules.append(f"<command> = {_alternatives(sorted(self.commands))};")
        nested = "<phrase>"
        for _ in range(self.max_phrases - 1):
            nested = f"<phrase> [ and {nested} ]"
        rules.append(f"<scene> = ( {_alternatives(SCENE_START)} ) ( {NOTHING} | {nested} );")
        placements = self._placements()
        rules.append(f"<phrase> = {' | '.join(f'<phrase_{i}>' for i in range(len(placements)))};")
        for i, placement in enumerate(placements):
            before = [facet for facet in SENTENCE_ORDER if placement.get(facet) is Side.BEFORE]
            after = [facet for facet in SENTENCE_ORDER if placement.get(facet) is Side.AFTER]
            head = self._factored_heads(before) if factored else self._listed_heads(before)
            tail = " ".join(f"[ {_alternatives(sorted(self.properties[f]))} ]" for f in after)
            rules.append(f"<phrase_{i}> = {head} {tail};".replace(" ;", ";"))
        return "#JSGF V1.0;\n" + f"grammar {name};\n" + "\n".join(rules) + "\n"

    def _placements(self) -> list[dict[Facet, Side]]:
        """One side per property for each way the properties of several sides may stand."""
        choices = [[(facet, side) for side in self.sides[facet]] for facet in SENTENCE_ORDER]
        return [dict(choice) for choice in itertools.product(*choices)]

    def _listed_heads(self, before: Sequence[Facet]) -> str:
        """Every head of the placement an alternative of its own."""
        return f"( {_alternatives(sorted(set(self._heads(before))))} )"

    def _factored_heads(self, before: Sequence[Facet]) -> str:
        """The heads as the article, one optional word of each facet in ``before`` and the
        noun, so that each of the N heads keeps probability 1/N. The article goes with the
        first word said: where not every first word takes the same one, a branch per
        article and facet said first, weighted by the number of heads it says."""
        options = [sorted(self.properties[facet]) for facet in before]
        nouns = sorted(self.nouns)
        articles = {subject(word).split()[0] for words in [*options, nouns] for word in words}
        if len(articles) == 1:
            choices = [f"( {_alternatives(words)} | <NULL> )" for words in options]
            return " ".join([articles.pop(), *choices, f"( {_alternatives(nouns)} )"])
        branches = []
        for first, words in enumerate([*options, nouns]):
            later = options[first + 1 :]
            rest = [f"( {_alternatives(w)} | <NULL> )" for w in later]
            follows = math.prod(len(w) + 1 for w in later)  # the heads after each first word
            if first < len(options):
                rest.append(f"( {_alternatives(nouns)} )")
                follows *= len(nouns)
            for article in sorted(articles):
                taking = [w for w in words if subject(w).split()[0] == article]
                if taking:
                    said = " ".join([f"( {_alternatives(taking)} )", *rest])
                    branches.append(f"/{len(taking) * follows}/ {article} {said}")
        return f"( {_alternatives(branches)} )"

    def _heads(self, before: Sequence[Facet]) -> list[str]:
        """Article, words before the noun (each facet's optional) and the noun."""
        options = [[None, *sorted(self.properties[facet])] for facet in before]
        return [
            subject(noun, [word for word in words if word is not None])
            for words in itertools.product(*options)
            for noun in sorted(self.nouns)
        ]

    # -- sampling --------------------------------------------------------------------------
    def sample(self, rng: np.random.Generator, commands: float = 0.2) -> str:
        """One sentence of the grammar: a command with probability ``commands``, else a
        scene of one to ``max_phrases`` concepts (each property said with probability
        3/4, on a side its facet allows), or now and then a scene of nothing."""
        if rng.random() < commands:
            return str(rng.choice(sorted(self.commands)))
        if rng.random() < 0.05:
            return f"there is {NOTHING}"
        count = int(rng.integers(1, self.max_phrases + 1))
        phrases = [self._sample_phrase(rng) for _ in range(count)]
        return f"there is {' and '.join(phrases)}"

    def _sample_phrase(self, rng: np.random.Generator) -> str:
        before: list[str] = []
        after: list[str] = []
        for facet in SENTENCE_ORDER:
            if rng.random() < 0.75:
                word = str(rng.choice(sorted(self.properties[facet])))
                side = self.sides[facet][int(rng.integers(len(self.sides[facet])))]
                (before if side is Side.BEFORE else after).append(word)
        return " ".join([subject(str(rng.choice(sorted(self.nouns))), before), *after])


def _alternatives(texts: Sequence[str]) -> str:
    return " | ".join(texts)
