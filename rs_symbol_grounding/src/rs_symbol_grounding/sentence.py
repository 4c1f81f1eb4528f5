"""Perceived concepts as a sentence: "There is a red ball nearby on the left." (3.6, 7.6).

The words, their order and the grammar are the concept vocabulary's (`rs_util.concepts`),
so that what perception says reads as what the ground truth says.
"""

from __future__ import annotations

from collections.abc import Iterable

from rs_util.concepts import Concept
from rs_util.concepts import sentence_of as scene_sentence

from .symbols import PerceivedConcept


def sentence_of(concepts: Iterable[PerceivedConcept]) -> str:
    """``There is nothing.`` or ``There is A, B and C.``"""
    return scene_sentence([Concept(c.type, c.colour, c.location, c.distance) for c in concepts])
