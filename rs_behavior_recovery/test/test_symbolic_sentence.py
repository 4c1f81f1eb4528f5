"""Observation strings and sentences, both ways (thesis 3.6, 6.2; SPEC 7): the vocabulary
(`rs_util.concepts`) writes them, the symbolic recoverer reads them back."""

import itertools

import pytest

from rs_behavior_recovery.symbolic.files import ONTOLOGY_FILE
from rs_behavior_recovery.symbolic.formulas import parse_formula
from rs_util.concepts import NOTHING, Concept, Facet, VocabularyError, sentence_of, symbols_of
from rs_util.ontology import Ontology, OntologyError
from rs_util.sentence import SentenceError, parse_sentence, to_concepts

ONTOLOGY = Ontology.from_file(ONTOLOGY_FILE)
THESIS = "There is a red ball nearby on the left and a distant person in the middle."


def all_scenes_of_up_to_three_concepts():
    """Every scene of at most one concept per type with all three properties."""
    configurations = [
        dict(colour=c, location=loc, distance=d)
        for c in ONTOLOGY.words(Facet.COLOUR)
        for loc in ONTOLOGY.words(Facet.LOCATION)
        for d in ONTOLOGY.words(Facet.DISTANCE)
    ]
    types = ONTOLOGY.words(Facet.TYPE)
    for n in range(len(types) + 1):
        for chosen in itertools.combinations(types, n):
            for properties in itertools.product(configurations, repeat=n):
                yield [Concept(t, **p) for t, p in zip(chosen, properties, strict=True)]


def test_the_vocabulary_comes_from_the_ontology_file():
    assert ONTOLOGY.words(Facet.TYPE) == ["box", "ball", "person"]
    assert ONTOLOGY.words(Facet.COLOUR) == ["red", "green", "blue", "yellow"]
    assert ONTOLOGY.words(Facet.LOCATION) == ["middle", "left", "right"]
    assert ONTOLOGY.words(Facet.DISTANCE) == ["nearby", "distant"]


def test_an_observation_string_joins_distance_colour_location_and_type():
    box = Concept("box", colour="blue", location="right", distance="distant")
    assert box.observation == "distant-blue-right-box"
    assert to_concepts(["distant-blue-right-box"], ONTOLOGY) == [box]


def test_an_empty_observation_is_the_single_symbol_nothing():
    assert symbols_of([]) == (NOTHING,)
    assert to_concepts([NOTHING], ONTOLOGY) == []
    assert to_concepts("There is nothing.", ONTOLOGY) == []


def test_observations_read_as_mappings_strings_or_sentences_agree():
    mapping = {"type": "ball", "colour": "red", "location": "left", "distance": "nearby"}
    [from_mapping] = to_concepts([mapping], ONTOLOGY)
    assert to_concepts(["nearby-red-left-ball"], ONTOLOGY) == [from_mapping]
    assert to_concepts(THESIS, ONTOLOGY)[0] == from_mapping


def test_the_thesis_sentence_is_parsed_and_generated_back_verbatim():
    concepts = parse_sentence(THESIS, ONTOLOGY)
    assert concepts == [
        Concept("ball", "red", "left", "nearby"),
        Concept("person", None, "middle", "distant"),
    ]
    assert sentence_of(concepts) == THESIS


def test_every_scene_of_up_to_three_concepts_survives_the_round_trip():
    count = 0
    for scene in all_scenes_of_up_to_three_concepts():
        sentence = sentence_of(scene)
        assert parse_sentence(sentence, ONTOLOGY) == scene, sentence
        count += 1
    assert count == 1 + 3 * 24 + 3 * 24**2 + 24**3


def test_every_subset_of_properties_survives_the_round_trip():
    full = Concept("person", "green", "right", "distant")
    for mask in itertools.product([False, True], repeat=3):
        words = {
            f: (w if keep else None)
            for f, w, keep in zip(
                ("colour", "location", "distance"), ("green", "right", "distant"), mask, strict=True
            )
        }
        concept = full.replace(**words)
        assert parse_sentence(sentence_of([concept]), ONTOLOGY) == [concept]


def test_the_parser_accepts_the_variants_the_grammar_allows():
    expected = [
        Concept("box", "blue", None, "nearby"),
        Concept("ball", None, "left", None),
        Concept("person"),
    ]
    for sentence in (
        "There are a nearby blue box, a ball on the left, and a person",
        "there is a blue box nearby and a ball on the left and a person.",
        "THERE IS A BLUE BOX NEARBY, A BALL ON THE LEFT AND A PERSON.",
    ):
        assert parse_sentence(sentence, ONTOLOGY) == expected


@pytest.mark.parametrize(
    "sentence, word, message",
    [
        ("There is a purple ball.", "purple", "unknown word 'purple'"),
        ("There is a red ball on the top.", "top", "a broken phrase 'on the top'"),
        ("There is a red.", None, "ends where a noun"),
        ("There is a ball red.", "red", r"'red' \(colour\) cannot stand after the noun"),
        ("There is a ball nearby distant.", "distant", "a second distance 'distant'"),
        ("There is a ball box.", "box", "a second noun 'box'"),
        ("There is a ball a box.", "a", "expected a property word, found 'a'"),
        ("Here is a ball.", "here", "expected 'there'"),
        ("There is nothing and a ball.", "and", "after the end of the scene"),
        ("There is an object on the left.", "object", "'object' generalises a type; a concept"),
        ("There is a ball on the side.", "on", "'side' generalises a location"),
        ("There is a ball and.", None, "expected 'a' or 'an', found the end"),
        ("There is.", None, "ends where 'nothing' or 'a ...' should come"),
    ],
)
def test_a_broken_sentence_raises_an_error_naming_the_word(sentence, word, message):
    with pytest.raises(SentenceError, match=message) as caught:
        parse_sentence(sentence, ONTOLOGY)
    assert caught.value.word == word


def test_an_unknown_word_in_an_observation_string_is_named():
    with pytest.raises(VocabularyError, match="unknown word 'purple'"):
        to_concepts(["nearby-purple-left-ball"], ONTOLOGY)
    with pytest.raises(VocabularyError, match="'red' is a colour, not a location"):
        to_concepts([{"type": "ball", "location": "red"}], ONTOLOGY)


def test_a_generalised_symbol_reads_as_the_ontology_words_of_its_facets():
    assert ONTOLOGY.words_of_symbol("distant-side-thing") == {
        Facet.DISTANCE: "distant",
        Facet.LOCATION: "side",
        Facet.TYPE: "thing",
    }
    with pytest.raises(VocabularyError, match="unknown word 'purple'"):
        ONTOLOGY.words_of_symbol("purple-thing")


def ontology_with(tmp_path, old, new):
    text = ONTOLOGY_FILE.read_text()
    assert old in text
    path = tmp_path / "ontology.yaml"
    path.write_text(text.replace(old, new))
    return Ontology.from_file(path)


def test_a_generalisation_added_to_the_ontology_file_is_understood_without_code_changes(
    tmp_path,
):
    ontology = ontology_with(
        tmp_path,
        "      Red:\n      Green:\n      Blue:\n      Yellow:\n",
        "      Warm:\n        Red:\n        Yellow:\n      Green:\n      Blue:\n",
    )
    scene = parse_sentence("There is a red ball nearby on the left.", ontology)
    assert scene == [Concept("ball", "red", "left", "nearby")]
    assert parse_formula("exists x Warm(x)", ontology).holds(scene)
    assert ontology.generalise("yellow", 1) == "warm"


def test_an_ontology_leaf_outside_the_vocabulary_is_refused_naming_it(tmp_path):
    with pytest.raises(OntologyError, match="the colour 'purple' is a leaf but no word"):
        ontology_with(tmp_path, "      Yellow:\n", "      Yellow:\n      Purple:\n")
    with pytest.raises(OntologyError, match="the colour tree lacks the vocabulary's 'yellow'"):
        ontology_with(tmp_path, "      Yellow:\n", "")


def test_the_sentence_forms_of_the_vocabulary_are_not_the_ontology_files(tmp_path):
    with pytest.raises(OntologyError, match="sentence.phrases names 'left', a word of the"):
        ontology_with(tmp_path, "    side: on the side\n", "    left: to the left\n")
    with pytest.raises(OntologyError, match="sentence.positions: the sentence forms"):
        ontology_with(tmp_path, "sentence:\n", "sentence:\n  positions: {colour: [after]}\n")


def test_a_synonym_in_the_ontology_file_reads_as_its_word(tmp_path):
    ontology = ontology_with(
        tmp_path, "  synonyms: {}\n", "  synonyms: {person: [human], left: on the port side}\n"
    )
    assert ontology.synonyms == {"human": "person", "on the port side": "left"}
    scene = parse_sentence("There is a red human nearby on the port side.", ontology)
    assert scene == [Concept("person", "red", "left", "nearby")]


def test_a_synonym_that_is_already_a_word_or_of_no_word_is_refused(tmp_path):
    with pytest.raises(OntologyError, match="'ball' \\(for 'person'\\) is empty or already"):
        ontology_with(tmp_path, "  synonyms: {}\n", "  synonyms: {person: [ball]}\n")
    with pytest.raises(OntologyError, match="synonyms names the unknown word 'purple'"):
        ontology_with(tmp_path, "  synonyms: {}\n", "  synonyms: {purple: [violet]}\n")
