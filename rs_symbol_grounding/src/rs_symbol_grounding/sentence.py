"""Perceived concepts as a sentence: "There is a red ball nearby on the left." (3.6, 7.6).

The words, their order and the grammar are the symbolic recoverer's (its ontology data
file and `rs_behavior_recovery.symbolic.sentence`), so that what perception says reads as
what the ground truth says.
"""

from __future__ import annotations

import functools
from collections.abc import Iterable

from .symbols import PerceivedConcept


def sentence_of(concepts: Iterable[PerceivedConcept]) -> str:
    """``There is nothing.`` or ``There is A, B and C.``"""
    from rs_behavior_recovery.symbolic.concepts import Concept
    from rs_behavior_recovery.symbolic.sentence import generate_sentence

    return generate_sentence(
        [Concept(c.type, c.colour, c.location, c.distance) for c in concepts], _ontology()
    )


@functools.cache
def _ontology():
    from rs_behavior_recovery.symbolic.ontology import Ontology

    return Ontology.from_file()
