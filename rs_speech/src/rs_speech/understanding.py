"""What a heard sentence means: a scene (its concepts), a command, or nothing understood."""

from __future__ import annotations

import dataclasses
import enum
from collections.abc import Mapping

from rs_speech.commands import Command, normalise
from rs_speech.recognition import Recognition
from rs_util.concepts import Concept, VocabularyError
from rs_util.ontology import Ontology, OntologyError
from rs_util.sentence import SentenceError, parse_sentence


class Meaning(enum.Enum):
    """What kind of utterance was heard."""

    SCENE = "scene"
    """A sentence about what is in front of the robot: its concepts."""
    COMMAND = "command"
    """A recovery command."""
    NOT_UNDERSTOOD = "not_understood"
    """Nothing heard, a sentence that does not parse, or too low a confidence."""


@dataclasses.dataclass(frozen=True)
class Understood:
    """A heard sentence and what it means."""

    meaning: Meaning
    sentence: str
    confidence: float
    concepts: tuple[Concept, ...] = ()
    command: Command | None = None
    reason: str = ""
    """Why it was not understood."""


def understand(
    heard: Recognition,
    ontology: Ontology,
    commands: Mapping[str, Command],
    min_confidence: float,
) -> Understood:
    """The meaning of ``heard``: a command if it is one, else the concepts of a scene
    sentence; not understood under ``min_confidence`` or when it does not parse."""
    text = normalise(heard.sentence)

    def meaning(kind: Meaning, **what: object) -> Understood:
        return dataclasses.replace(Understood(kind, text, heard.confidence), **what)

    if not text:
        return meaning(Meaning.NOT_UNDERSTOOD, reason="nothing was heard")
    if heard.confidence < min_confidence:
        reason = f"confidence {heard.confidence:.3f} under {min_confidence:.3f}"
        return meaning(Meaning.NOT_UNDERSTOOD, reason=reason)
    if text in commands:
        return meaning(Meaning.COMMAND, command=commands[text])
    try:
        concepts = parse_sentence(text, ontology)
    except (SentenceError, OntologyError, VocabularyError) as error:
        return meaning(Meaning.NOT_UNDERSTOOD, reason=str(error))
    return meaning(Meaning.SCENE, concepts=tuple(concepts))
