"""The concept vocabulary: labels, observation strings, sentences and text (SPEC 3, 7)."""

import itertools

import pytest

from rs_util.concepts import (
    NOTHING,
    WORDS,
    Colour,
    Concept,
    ConceptType,
    Distance,
    Facet,
    Location,
    VocabularyError,
    label_of,
    sentence_of,
    word_of,
)

BALL = Concept(ConceptType.BALL, Colour.RED, Location.MIDDLE, Distance.NEARBY)
PERSON = Concept(ConceptType.PERSON, None, Location.MIDDLE, Distance.DISTANT)


def every_concept():
    """Every concept, with each property known or unknown."""
    for kind in ConceptType:
        for colour, location, distance in itertools.product(
            (None, *Colour), (None, *Location), (None, *Distance)
        ):
            yield Concept(kind, colour, location, distance)


def test_a_label_joins_distance_location_colour_and_type():
    assert BALL.label == "nearby-middle-red-ball"
    assert label_of([PERSON, BALL]) == "distant-middle-person nearby-middle-red-ball"
    assert label_of([]) == NOTHING


def test_an_observation_joins_distance_colour_location_and_type_leaving_out_the_unknown():
    assert BALL.observation == "nearby-red-middle-ball"
    assert PERSON.observation == "distant-middle-person"
    assert Concept(ConceptType.BOX, Colour.BLUE).observation == "blue-box"


def test_the_sentence_of_the_thesis_is_written_word_for_word():
    left = Concept(ConceptType.BALL, Colour.RED, Location.LEFT, Distance.NEARBY)
    assert (
        sentence_of([left, PERSON])
        == "There is a red ball nearby on the left and a distant person in the middle."
    )
    assert sentence_of([]) == "There is nothing."
    assert sentence_of([Concept(ConceptType.BOX), PERSON, BALL]) == (
        "There is a box, a distant person in the middle and a red ball nearby in the middle."
    )
    assert Concept(ConceptType.PERSON, Colour.YELLOW).phrase == "a yellow person"


def test_words_given_as_text_become_the_facets_enums():
    concept = Concept("BALL", "red", "middle", "nearby")
    assert concept == BALL and concept.colour is Colour.RED


def test_every_concept_survives_the_round_trip_through_its_text():
    count = 0
    for concept in every_concept():
        assert Concept.from_text(concept.to_text()) == concept
        assert Concept.from_text(concept.observation) == concept
        assert Concept.from_text(concept.label) == concept
        count += 1
    assert count == 3 * 5 * 4 * 3


def test_the_text_of_a_concept_is_its_words_by_facet_in_field_order():
    assert BALL.to_text() == {
        "type": "ball",
        "colour": "red",
        "location": "middle",
        "distance": "nearby",
    }
    assert list(BALL.to_text()) == [facet.value for facet in Facet]
    assert PERSON.to_text() == {"type": "person", "location": "middle", "distance": "distant"}
    assert all(type(word) is str for word in BALL.to_text().values())


def test_both_word_orders_read_as_the_same_concept():
    assert Concept.from_text("nearby-middle-red-ball") == BALL
    assert Concept.from_text("nearby-red-middle-ball") == BALL


@pytest.mark.parametrize(
    "text, word, facet, message",
    [
        ({"type": "ball", "colour": "purple"}, "purple", Facet.COLOUR, "unknown colour 'purple'"),
        ({"type": "ball", "location": "red"}, "red", Facet.LOCATION, "'red' is a colour, not a"),
        ({"type": "chair"}, "chair", Facet.TYPE, r"unknown type 'chair' \(known: box, ball"),
        ({"colour": "red"}, None, Facet.TYPE, "a concept needs a type"),
        ({"type": "ball", "size": "big"}, "size", None, "a concept has no facet 'size'"),
        ("nearby-purple-left-ball", "purple", None, "unknown word 'purple' in 'nearby-purple"),
        ("red-blue-ball", "blue", Facet.COLOUR, "two words for its colour: 'red' and 'blue'"),
        ("red-left", "red-left", Facet.TYPE, "'red-left' names no type"),
    ],
)
def test_an_unknown_word_is_refused_naming_the_word_and_its_facet(text, word, facet, message):
    with pytest.raises(VocabularyError, match=message) as caught:
        Concept.from_text(text)
    assert (caught.value.word, caught.value.facet) == (word, facet)


def test_concepts_sort_by_type_colour_location_and_distance_unknown_first():
    box, ball = Concept(ConceptType.BOX), Concept(ConceptType.BALL)
    assert sorted([box, BALL, ball, PERSON]) == [ball, BALL, box, PERSON]


def test_only_nearby_middle_blocks():
    assert BALL.blocks and not PERSON.blocks
    assert (
        sum(Concept(ConceptType.BOX, None, loc, d).blocks for loc in Location for d in Distance)
        == 1
    )


def test_every_word_belongs_to_one_facet():
    words = [word.value for kind in WORDS.values() for word in kind]
    assert len(words) == len(set(words)) and NOTHING not in words


@pytest.mark.parametrize("word", ["\n", "a\x00b", "x" * 5000, "it's"])
def test_an_unknown_word_is_shown_on_one_short_line(word):
    with pytest.raises(VocabularyError) as refusal:
        word_of(Facet.TYPE, word)
    message = str(refusal.value)
    assert "\n" not in message and "\x00" not in message
    assert len(message) < 120
    assert message.startswith("unknown type ")
