"""Every concept of the vocabulary, and random words, through the messages and back."""

import itertools
import string

import numpy as np
from std_msgs.msg import Header

from rs_msgs.concepts import concept_msg, concept_of, concepts_of, representation_msg
from rs_msgs.msg import Concept as ConceptMsg
from rs_msgs.msg import ConceptProperty
from rs_util.concepts import Colour, Concept, ConceptType, Distance, Location, VocabularyError

EVERY_CONCEPT = [
    Concept(kind, colour, location, distance)
    for kind, colour, location, distance in itertools.product(
        ConceptType, [None, *Colour], [None, *Location], [None, *Distance]
    )
]


def test_every_concept_of_the_vocabulary_comes_back_from_its_message_unchanged():
    assert len(EVERY_CONCEPT) > 100
    for concept in EVERY_CONCEPT:
        assert concept_of(concept_msg(concept)) == concept


def test_scenes_of_any_size_and_order_come_back_unchanged():
    rng = np.random.default_rng(7)
    for size in [0, 1, 2, 3, 5, 8, 13, 40]:
        scene = [EVERY_CONCEPT[i] for i in rng.integers(len(EVERY_CONCEPT), size=size)]
        assert concepts_of(representation_msg(scene, Header())) == scene


def test_random_words_in_a_concept_message_are_a_concept_or_one_vocabulary_error():
    rng = np.random.default_rng(11)
    alphabet = string.ascii_letters + string.digits + " -_\t\x00é"
    words = [w.value for w in [*ConceptType, *Colour, *Location, *Distance]] + ["", " "]
    kinds = ["colour", "location", "distance", "size", "", "COLOUR"]

    def word():
        if rng.random() < 0.5:
            return str(rng.choice(words))
        return "".join(rng.choice(list(alphabet), size=int(rng.integers(0, 12))))

    accepted = refused = 0
    for _ in range(2000):
        message = ConceptMsg(type=word())
        for _ in range(int(rng.integers(0, 4))):
            message.properties.append(ConceptProperty(kind=str(rng.choice(kinds)), value=word()))
        try:
            concept = concept_of(message)
        except VocabularyError as error:
            assert "\n" not in str(error) and str(error)
            refused += 1
        else:
            assert concept_of(concept_msg(concept)) == concept
            accepted += 1
    assert accepted and refused
