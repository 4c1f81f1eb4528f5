"""The vocabulary's ontology and sentences (thesis 6.3.1, 3.6) read from a file of their own.

The symbolic recoverer's own ontology file is tested with it in rs_behavior_recovery; here a
small one, written by the test, so that the reader is tested where it lives.
"""

import pytest

from rs_util.concepts import Concept, Facet, sentence_of, symbols_of
from rs_util.ontology import Ontology, OntologyError
from rs_util.sentence import SentenceError, clause, parse_sentence, to_concepts

ONTOLOGY = """
concepts:
  Thing: {Object: {Box: null, Ball: null}, Person: null}
properties:
  colour: {Colour: {Red: null, Green: null, Blue: null, Yellow: null}}
  location: {Location: {Middle: null, Side: {Left: null, Right: null}}}
  distance: {Distance: {Nearby: null, Distant: null}}
sentence:
  phrases: {side: on the side}
  synonyms: {person: [human, a man]}
"""


@pytest.fixture
def ontology(tmp_path):
    path = tmp_path / "ontology.yaml"
    path.write_text(ONTOLOGY)
    return Ontology.from_file(path)


def test_a_word_generalises_to_its_ancestor_at_a_depth(ontology):
    assert ontology.ancestors("left") == ("left", "side", "location")
    assert ontology.generalise("ball", 1) == "object"
    assert ontology.generalise("person", 2) == "person"  # shallower than the depth
    assert ontology.words(Facet.TYPE) == ["box", "ball", "person"]


def test_a_symbol_of_inner_nodes_reads_as_words_by_facet(ontology):
    words = ontology.words_of_symbol("distant-side-thing")
    assert words == {Facet.DISTANCE: "distant", Facet.LOCATION: "side", Facet.TYPE: "thing"}
    assert clause(words, ontology) == "a distant thing is on the side"


def test_a_written_sentence_reads_back_as_its_concepts(ontology):
    scene = [Concept("ball", "red", "left", "nearby"), Concept("person", None, "middle")]
    assert parse_sentence(sentence_of(scene), ontology) == scene
    assert parse_sentence("There is a human in the middle.", ontology) == [scene[1]]


def test_an_observation_is_read_whatever_form_it_takes(ontology):
    ball = Concept("ball", "red", "left", "nearby")
    told = "There is a red ball nearby on the left."
    assert to_concepts(told, ontology) == to_concepts([ball.observation], ontology) == [ball]
    assert to_concepts([ball.to_text()], ontology) == [ball]
    assert to_concepts(["nothing"], ontology) == to_concepts(None, ontology) == []
    assert symbols_of(to_concepts([ball, ball], ontology)) == ("nearby-red-left-ball",)
    assert symbols_of([]) == ("nothing",)


def test_a_broken_sentence_names_the_word_and_where_it_stands(ontology):
    with pytest.raises(SentenceError, match=r"unknown word 'purple' \(word 4\)") as caught:
        parse_sentence("There is a purple ball.", ontology)
    assert (caught.value.word, caught.value.index) == ("purple", 3)


def test_an_ontology_without_a_word_of_the_vocabulary_is_refused(tmp_path):
    path = tmp_path / "ontology.yaml"
    path.write_text(ONTOLOGY.replace(", Yellow: null", ""))
    with pytest.raises(OntologyError, match="the colour tree lacks the vocabulary's 'yellow'"):
        Ontology.from_file(path)
