"""The eight representations of thesis 6.3.4 and the ontology generalisations of 6.3.1."""

import pytest

from rs_behavior_recovery.symbolic.errors import RepresentationError
from rs_behavior_recovery.symbolic.files import ONTOLOGY_FILE
from rs_behavior_recovery.symbolic.representations import (
    RepresentationKind,
    build_representation,
    load_representations,
)
from rs_util.ontology import Ontology, OntologyError
from rs_util.sentence import parse_sentence

ONTOLOGY = Ontology.from_file(ONTOLOGY_FILE)
SCENE = parse_sentence(
    "There is a red ball nearby on the left, a distant person in the "
    "middle and a green box nearby in the middle.",
    ONTOLOGY,
)


def transforms():
    return {r.name: r.transform(SCENE) for r in load_representations(ontology=ONTOLOGY)}


def test_the_default_configuration_holds_the_eight_representations_of_the_thesis():
    kinds = [r.kind for r in load_representations(ontology=ONTOLOGY)]
    assert (
        kinds
        == [RepresentationKind.ORIGINAL]
        + [RepresentationKind.ONTOLOGY] * 4
        + [RepresentationKind.SELECTION]
        + [RepresentationKind.LABEL] * 2
    )


def test_the_ontology_generalisations_cut_words_to_a_depth():
    assert ONTOLOGY.generalise("box", 0) == "thing"
    assert ONTOLOGY.generalise("box", 1) == "object"
    assert ONTOLOGY.generalise("person", 1) == "person"
    assert ONTOLOGY.generalise("left", 1) == "side"
    assert ONTOLOGY.generalise("middle", 1) == "middle"
    assert ONTOLOGY.generalise("red", 2) == "red"
    got = transforms()
    assert got["thing_side"] == (
        "nearby-red-side-thing",
        "distant-middle-thing",
        "nearby-green-middle-thing",
    )
    assert got["object"] == (
        "nearby-red-left-object",
        "distant-middle-person",
        "nearby-green-middle-object",
    )


def test_generalised_symbols_merge_into_one_set_of_unique_symbols():
    scene = parse_sentence(
        "There is a red ball nearby on the left and a red box nearby on the right.", ONTOLOGY
    )
    thing_side = load_representations(ontology=ONTOLOGY)[2]
    assert thing_side.transform(scene) == ("nearby-red-side-thing",)


def test_the_selection_keeps_only_the_concept_nearby_in_the_middle():
    assert transforms()["nearby_middle"] == ("nearby-green-middle-box",)


def test_a_formula_label_is_negated_when_the_formula_does_not_hold():
    got = transforms()
    assert got["blue_or_green"] == ("blue_or_green",)
    assert got["red_or_yellow"] == ("red_or_yellow",)
    nothing = [r.transform([]) for r in load_representations(ontology=ONTOLOGY)]
    assert nothing == [("nothing",)] * 6 + [("not_blue_or_green",), ("not_red_or_yellow",)]


def test_a_representation_explains_its_symbol_in_words():
    representations = {r.name: r for r in load_representations(ontology=ONTOLOGY)}
    assert (
        representations["nearby_middle"].describe("nearby-green-middle-box")
        == "a green box is nearby in the middle"
    )
    assert (
        representations["nearby_middle"].describe("nothing")
        == "nothing is nearby and in the middle"
    )
    assert (
        representations["thing_side"].describe("distant-side-thing")
        == "a distant thing is on the side"
    )
    assert (
        representations["red_or_yellow"].describe("not_red_or_yellow") == "nothing is red or yellow"
    )


def test_a_formula_given_as_text_makes_a_representation_without_the_formulas_file():
    label = build_representation(
        {"name": "ball_left", "kind": "label", "formula": "exists x (Ball(x) and Left(x))"},
        ONTOLOGY,
        {},
    )
    assert label.transform(SCENE) == ("ball_left",)


@pytest.mark.parametrize(
    "entry, message",
    [
        ({"kind": "magic"}, "unknown kind 'magic'"),
        ({"kind": "ontology", "concept_depth": 0}, "takes the fields"),
        ({"kind": "label", "formula": "exists x Purple(x)"}, "unknown predicate 'Purple'"),
        ({"kind": "selection", "formula": "not exists x Ball(x)"}, "needs the form"),
    ],
)
def test_a_bad_representation_entry_is_refused_with_a_reason(entry, message):
    with pytest.raises(RepresentationError, match=message):
        build_representation(entry, ONTOLOGY, {})


def test_a_bad_ontology_file_is_refused_with_a_reason(tmp_path):
    path = tmp_path / "ontology.yaml"
    path.write_text(
        "concepts: {Thing: {Box: , Ball: }}\nproperties:\n  colour: {Colour: {Red: , Box: }}\n"
    )
    with pytest.raises(OntologyError, match="the word 'box' appears twice"):
        Ontology.from_file(path)
    path.write_text("concepts: {Thing: {Box: }}\nproperties: {size: {Size: {Big: }}}\n")
    with pytest.raises(OntologyError, match="unknown property 'size'"):
        Ontology.from_file(path)
