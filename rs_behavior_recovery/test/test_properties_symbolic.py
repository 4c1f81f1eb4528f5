"""Any formula text, any representations file, any method string: a value, or one error of
the documented type naming what is wrong, never another exception or a recursion crash.

Properties over generated inputs (Hypothesis, 1,000 examples each: see conftest.py):
formulas from the grammar's tokens and from random characters, nested up to thousands
deep; representation entries of wrong kinds, wrong types and negative depths; files with
control characters; method strings with overrides of any type.
"""

import functools
import tempfile
from pathlib import Path

import yaml
from hypothesis import given
from hypothesis import strategies as st

from rs_behavior_recovery.methods import parse_method, robot_method
from rs_behavior_recovery.symbolic.config import SymbolicConfig, build
from rs_behavior_recovery.symbolic.errors import FormulaError, RepresentationError
from rs_behavior_recovery.symbolic.files import ONTOLOGY_FILE
from rs_behavior_recovery.symbolic.formulas import describe, load_formulas, parse_formula
from rs_behavior_recovery.symbolic.representations import build_representation, load_representations
from rs_util.cli import one_line
from rs_util.concepts import Colour, Concept, ConceptType, Distance, Location
from rs_util.ontology import Ontology, OntologyError


@functools.cache
def ontology() -> Ontology:
    return Ontology.from_file(ONTOLOGY_FILE)


CONCEPTS = st.builds(
    Concept,
    st.sampled_from(ConceptType),
    st.none() | st.sampled_from(Colour),
    st.none() | st.sampled_from(Location),
    st.none() | st.sampled_from(Distance),
)
SCENES = st.lists(CONCEPTS, max_size=4)
TOKENS = st.sampled_from(
    [
        "∃x",
        "∀y",
        "exists x.",
        "forall y",
        "x",
        "y",
        "(",
        ")",
        "∧",
        "∨",
        "¬",
        "and",
        "or",
        "not",
        "&",
        "|",
        "~",
        "!",
        ".",
        "Box(x)",
        "Blue(y)",
        "Side(x)",
        "Nearby",
        "Thing",
        "Foo(x)",
        "exists",
    ]
)
NESTERS = st.sampled_from(["(", "¬", "∃x", "exists x.", "not ", "∀y("])


@st.composite
def formula_texts(draw) -> str:
    """Tokens of the grammar in any order, random characters, or a formula nested deep."""
    kind = draw(st.integers(0, 2))
    if kind == 0:
        return " ".join(draw(st.lists(TOKENS, max_size=14)))
    if kind == 1:
        return draw(st.text(max_size=20))
    opener, depth = draw(NESTERS), draw(st.integers(0, 3000))
    closer = ")" * depth if "(" in opener else ""
    return "∃x " + opener * depth + "Box(x)" + closer


def _is_one_line(error: Exception) -> None:
    assert str(error) and "\n" not in one_line(error)


@given(formula_texts(), SCENES)
def test_any_formula_text_parses_and_evaluates_or_is_one_formula_error(text, scene):
    try:
        formula = parse_formula(text, ontology())
    except FormulaError as error:
        _is_one_line(error)
        assert error.position is None or 0 <= error.position <= len(text)
        return
    assert formula.holds(scene) in (True, False)
    assert isinstance(describe(formula), str)
    try:
        formula.condition()
    except FormulaError:
        return
    assert all(formula.satisfied_by(concept) in (True, False) for concept in scene)


ENTRIES = st.fixed_dictionaries(
    {},
    optional={
        "name": st.one_of(st.text(max_size=6), st.integers(), st.none()),
        "kind": st.one_of(
            st.sampled_from(["original", "ontology", "selection", "label", "other"]),
            st.integers(),
            st.lists(st.integers(), max_size=2),
        ),
        "concept_depth": st.one_of(
            st.integers(-5, 5), st.integers(), st.floats(), st.text(max_size=3), st.booleans()
        ),
        "property_depth": st.one_of(st.integers(-5, 5), st.floats(), st.none()),
        "formula": st.one_of(
            st.sampled_from(["nearby_middle", "blue_or_green", "missing"]), formula_texts()
        ),
        "other": st.integers(),
    },
)


@given(ENTRIES, SCENES)
def test_any_representation_entry_is_a_representation_or_one_representation_error(entry, scene):
    formulas = load_formulas(None, ontology())
    try:
        made = build_representation(entry, ontology(), formulas, where="representations.yaml")
    except RepresentationError as error:
        _is_one_line(error)
        assert "representations.yaml" in str(error)
        return
    symbols = made.transform(scene)
    assert symbols and all(isinstance(symbol, str) for symbol in symbols)
    for symbol in symbols:
        assert isinstance(made.describe(symbol), str)


FILE_TEXTS = st.one_of(
    st.lists(ENTRIES, max_size=3).map(lambda entries: yaml.safe_dump({"representations": entries})),
    st.lists(ENTRIES, max_size=2).map(lambda entries: yaml.safe_dump(entries)),
    st.text(max_size=30),
    st.sampled_from(["representations:\n  - {kind: original}\n\x00", "representations: [\x07]"]),
)


@given(FILE_TEXTS)
def test_any_representations_file_is_read_or_refused_naming_the_file(text):
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "representations.yaml"
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        try:
            made = load_representations(path, ontology())
        except RepresentationError as error:
            _is_one_line(error)
            assert str(path) in str(error)
        else:
            assert made


@given(st.dictionaries(st.text(max_size=8), formula_texts(), max_size=3) | st.text(max_size=20))
def test_any_formulas_file_is_read_or_refused_naming_the_file(data):
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "formulas.yaml"
        path.write_text(
            data if isinstance(data, str) else yaml.safe_dump(data), errors="surrogatepass"
        )
        try:
            load_formulas(path, ontology())
        except FormulaError as error:
            _is_one_line(error)
            assert str(path) in str(error)


PATHS = st.sampled_from(
    [
        "ontology.yaml",
        "formulas.yaml",
        "representations.yaml",
        "/nonexistent/file.yaml",
        "",
        ".",
        "~/no_such_file.yaml",
        "\x00",
        "config",
    ]
)


@given(PATHS, PATHS, PATHS)
def test_any_data_file_paths_of_the_symbolic_config_build_or_name_the_setting(
    ontology_file, formulas_file, representations_file
):
    config = SymbolicConfig(
        ontology=ontology_file, formulas=formulas_file, representations=representations_file
    )
    try:
        built_ontology, representations = build(config)
    except (OntologyError, FormulaError, RepresentationError) as error:
        _is_one_line(error)
        assert any(key in str(error) for key in ("ontology", "formulas", "representations"))
    else:
        assert representations and built_ontology.nodes


PIECES = st.sampled_from(
    [
        "symbolic",
        "non_symbolic",
        "ground_truth",
        "oracle",
        "/",
        ",",
        "=",
        "+sp",
        "dynamic",
        "calibrated",
        "epsilon",
        "0.1",
        "-1",
        "nan",
        "1e309",
        "[1]",
        "{",
        "\x00",
        "dataset",
        "k",
        "k50",
        "views",
        "learner",
        "ontology",
        "naive25",
        "é",
        " ",
    ]
)


@given(st.lists(PIECES, max_size=8).map("".join))
def test_any_method_string_is_a_method_or_one_value_error(text):
    for parse in (parse_method, robot_method):
        try:
            choice = parse(text)
        except ValueError as error:  # rs_util.config.ConfigError is one too
            _is_one_line(error)
        else:
            assert isinstance(choice.config, dict)
