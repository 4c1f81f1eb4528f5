"""Formulas in first-order logic: parsing, evaluation and errors (thesis 6.3.2)."""

import pytest

from rs_behavior_recovery.symbolic.errors import FormulaError
from rs_behavior_recovery.symbolic.files import ONTOLOGY_FILE
from rs_behavior_recovery.symbolic.formulas import (
    And,
    Exists,
    Or,
    Predicate,
    describe,
    load_formulas,
    parse_formula,
)
from rs_util.ontology import Ontology
from rs_util.sentence import parse_sentence

ONTOLOGY = Ontology.from_file(ONTOLOGY_FILE)


def scene(sentence):
    return parse_sentence(sentence, ONTOLOGY)


def holds(text, sentence):
    return parse_formula(text, ONTOLOGY).holds(scene(sentence))


def test_the_unicode_and_ascii_forms_parse_to_the_same_tree():
    tree = Exists("x", Or((Predicate("blue", "x"), Predicate("green", "x"))))
    for text in (
        "∃x(Blue(x) ∨ Green(x))",
        "exists x (Blue(x) or Green(x))",
        "exists x. blue(x) | GREEN(x)",
    ):
        assert parse_formula(text, ONTOLOGY).root == tree


def test_and_binds_tighter_than_or_and_a_quantifier_reaches_to_the_right():
    root = parse_formula("exists x Ball(x) or Box(x) and Red(x)", ONTOLOGY).root
    assert root == Exists(
        "x", Or((Predicate("ball", "x"), And((Predicate("box", "x"), Predicate("red", "x")))))
    )


def test_the_default_formulas_file_holds_the_three_formulas_of_the_thesis():
    assert sorted(load_formulas(None, ONTOLOGY)) == [
        "blue_or_green",
        "nearby_middle",
        "red_or_yellow",
    ]


def test_nearby_and_middle_must_hold_for_the_same_concept():
    text = "∃x(Nearby(x) ∧ Middle(x))"
    assert holds(text, "There is a red ball nearby in the middle.")
    assert not holds(
        text, "There is a red ball nearby on the left and a distant box in the middle."
    )
    assert not holds(text, "There is nothing.")


def test_predicates_of_inner_ontology_nodes_hold_for_the_words_below_them():
    assert holds("exists x (Object(x) and Side(x))", "There is a box on the right.")
    assert not holds("exists x (Object(x))", "There is a person on the right.")
    assert holds("exists x Thing(x)", "There is a person on the right.")


def test_negation_and_the_universal_quantifier_evaluate_over_the_scene():
    two = "There is a red ball on the left and a blue box on the right."
    assert holds("forall x (Ball(x) or Box(x))", two)
    assert not holds("forall x Red(x)", two)
    assert holds("not exists x Person(x)", two)
    assert holds("∀x ¬Person(x)", "There is nothing.")
    assert holds("exists x exists y (Red(x) and Blue(y))", two)
    assert not holds("exists x (Red(x) and Blue(x))", two)


def test_a_formula_reads_as_english_for_the_explanations():
    formula = parse_formula("∃x(Nearby(x) ∧ Middle(x))", ONTOLOGY)
    assert describe(formula) == "something is nearby and in the middle"
    assert describe(formula, holds=False) == "nothing is nearby and in the middle"
    assert (
        describe(parse_formula("exists x (Ball(x) and Left(x))", ONTOLOGY))
        == "something is a ball and on the left"
    )


@pytest.mark.parametrize(
    "text, position, message",
    [
        ("exists x (Purple(x))", 10, "unknown predicate 'Purple'"),
        ("exists x (Ball(y))", 15, "the variable 'y' is not bound"),
        ("Ball(x)", 5, "the variable 'x' is not bound"),
        ("exists x (Ball(x)", 17, r"expected '\)' to close the '\(' at position 9"),
        ("exists x Ball(x) Red(x)", 17, "unexpected 'Red' after a complete formula"),
        ("exists x (Ball(x) # Red(x))", 18, "unexpected character '#'"),
        ("exists x (and)", 10, "expected a predicate"),
        ("exists Ball (Ball(x))", 7, "expected a variable, found 'Ball'"),
        ("exists x Ball x", 14, r"expected '\(' after the predicate 'Ball'"),
        ("", 0, "the formula is empty"),
    ],
)
def test_a_broken_formula_raises_an_error_naming_the_position(text, position, message):
    with pytest.raises(FormulaError, match=message) as caught:
        parse_formula(text, ONTOLOGY)
    assert caught.value.position == position
