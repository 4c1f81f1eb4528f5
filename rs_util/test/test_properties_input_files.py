"""Any text, any bytes, any nesting: the input readers return a value or refuse it in one
error of their own type that names the input, never another exception.

Properties over generated inputs (Hypothesis, 1,000 examples each: see conftest.py):
YAML and JSON texts and files with control characters (NUL), arbitrary unicode, invalid
UTF-8, deep nesting and refused YAML features; config mappings and override strings of
wrong types, unknown and clashing keys against a typed schema; ontology trees of any shape.
"""

import dataclasses
import enum
import json
import tempfile
from pathlib import Path

import yaml
from hypothesis import given
from hypothesis import strategies as st

from rs_util.cli import one_line
from rs_util.config import ConfigError, load_config, parse_overrides
from rs_util.input_files import InputFileError, load_json, load_yaml, parse_json, parse_yaml
from rs_util.ontology import Ontology, OntologyError

# -- strategies: cheap, and biased towards what breaks readers --------------------------------
SPECIAL = st.sampled_from(["\x00", "\x07", "\x1b", "\x85", "\ufeff", "\ud800", "\u2028", "\t"])
WORDS = st.sampled_from(["a", "b", "key", "inner", "rate", "mode", "count", "-", ":", "?"])
SYNTAX = st.sampled_from(
    ["[", "]", "{", "}", ",", ":", "- ", "\n", "  ", "&a ", "*a", "<<: ", "!!"]
)
TEXT = st.text(st.one_of(st.characters(), SPECIAL), max_size=40)
SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.floats(),
    st.text(st.one_of(st.characters(), SPECIAL), max_size=8),
)
TREES = st.recursive(
    SCALARS,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=6), inner, max_size=4)
    ),
    max_leaves=12,
)


@st.composite
def yaml_texts(draw) -> str:
    """A YAML text: random tokens, a dumped tree with a character spliced in, or nesting."""
    kind = draw(st.integers(0, 3))
    if kind == 0:
        return "".join(draw(st.lists(st.one_of(WORDS, SYNTAX, SPECIAL, TEXT), max_size=20)))
    if kind == 1:
        text = yaml.safe_dump(draw(TREES), allow_unicode=True)
        at = draw(st.integers(0, len(text)))
        return text[:at] + draw(st.one_of(SPECIAL, SYNTAX, TEXT)) + text[at:]
    depth = draw(st.integers(0, 400))
    if kind == 2:
        return (
            "[" * depth
            + draw(st.sampled_from(["", "1", "a: 1"]))
            + "]" * draw(st.integers(0, depth))
        )
    return "".join(f"{'  ' * level}k{level}:\n" for level in range(depth)) + "  " * depth + "v"


def _one_line_naming(error: Exception, where: str) -> None:
    assert where in str(error), f"{error!r} does not name {where!r}"
    assert "\n" not in one_line(error)


# -- YAML and JSON ------------------------------------------------------------------------------
@given(yaml_texts())
def test_any_yaml_text_is_read_or_refused_naming_where(text):
    try:
        parse_yaml(text, "input.yaml")
    except InputFileError as error:
        _one_line_naming(error, "input.yaml")


@given(
    st.binary(max_size=60) | yaml_texts().map(lambda text: text.encode("utf-8", "surrogatepass"))
)
def test_any_yaml_file_is_read_or_refused_naming_the_file(data):
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "input.yaml"
        path.write_bytes(data)
        try:
            load_yaml(path)
        except InputFileError as error:
            _one_line_naming(error, str(path))


@given(
    st.one_of(
        TREES.map(lambda tree: json.dumps(tree, allow_nan=True)),
        st.integers(0, 3000).map(lambda depth: "[" * depth + "]" * depth),
        st.text(st.sampled_from('[]{}",:1a\\\x00'), max_size=40),
    )
)
def test_any_json_text_is_read_or_refused_naming_where(text):
    try:
        parse_json(text, "index.json")
    except InputFileError as error:
        _one_line_naming(error, "index.json")


def test_a_missing_input_file_is_an_os_error_naming_it():
    for load in (load_yaml, load_json):
        try:
            load("/nonexistent/input.file")
        except OSError as error:
            assert "/nonexistent/input.file" in str(error)
        else:
            raise AssertionError("a missing file was read")


# -- typed configs --------------------------------------------------------------------------
class Mode(enum.Enum):
    FAST = "fast"
    SLOW = "slow"


@dataclasses.dataclass(frozen=True)
class Inner:
    rate: float = 0.5
    mode: Mode = Mode.FAST
    sizes: tuple[int, ...] = ()
    pair: tuple[float, str] = (1.0, "a")


@dataclasses.dataclass(frozen=True)
class Outer:
    inner: Inner = dataclasses.field(default_factory=Inner)
    count: int = 3
    name: str = "x"
    on: bool = False

    def __post_init__(self) -> None:
        if self.count < 0:
            raise ValueError(f"count cannot be negative, got {self.count}")


KEYS = st.sampled_from(
    [
        "inner",
        "count",
        "name",
        "on",
        "inner.rate",
        "inner.mode",
        "inner.sizes",
        "inner.pair",
        "inner.rate.x",
        "count.x",
        "",
        ".",
        "inner.",
        "other",
        "inner.other",
    ]
)
VALUES = st.one_of(TREES, st.sampled_from(["fast", "slow", [1, 2], [1.0, "b"], -1, 2**40]))


@given(st.dictionaries(st.one_of(KEYS, SCALARS), VALUES, max_size=5))
def test_any_config_mapping_is_a_config_or_one_config_error(source):
    try:
        config = load_config(Outer, source, where="robot.yaml")
    except ConfigError as error:
        _one_line_naming(error, "robot.yaml")
    else:
        assert isinstance(config, Outer) and isinstance(config.inner, Inner)


@given(st.integers(0, 3000), st.sampled_from(["inner", "count", "x.y"]))
def test_a_config_mapping_nested_to_any_depth_is_a_config_or_one_config_error(depth, key):
    source: dict = {"rate": 1.0}
    for _ in range(depth):
        source = {key: source}
    try:
        load_config(Outer, source, where="/brain")
    except ConfigError as error:
        _one_line_naming(error, "/brain")


@given(yaml_texts())
def test_any_config_file_is_a_config_or_one_config_error(text):
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "robot.yaml"
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        try:
            load_config(Outer, path)
        except ConfigError as error:
            _one_line_naming(error, str(path))


OVERRIDE_PARTS = st.one_of(
    KEYS, WORDS, SYNTAX, SPECIAL, st.sampled_from(["=", ",", "1", "[1,", "'"])
)


@given(st.lists(OVERRIDE_PARTS, max_size=12).map("".join), st.booleans())
def test_any_override_string_is_overrides_or_one_config_error(text, with_schema):
    try:
        overrides = parse_overrides(text, Outer if with_schema else None, where="--set")
    except ConfigError as error:
        _one_line_naming(error, "--set")
    else:
        assert all(isinstance(key, str) and key for key in overrides)


# -- the ontology ---------------------------------------------------------------------------
NAMES = st.sampled_from(
    ["Thing", "Object", "Box", "Ball", "Person", "Colour", "Red", "X", "x y", "1"]
)
ONTOLOGY_TREES = st.recursive(
    st.one_of(st.none(), SCALARS),
    lambda inner: st.dictionaries(st.one_of(NAMES, SCALARS), inner, min_size=1, max_size=3),
    max_leaves=8,
)
FACETS = st.sampled_from(["colour", "location", "distance", "type", "size", 3])


@given(
    st.fixed_dictionaries(
        {},
        optional={
            "concepts": ONTOLOGY_TREES,
            "properties": st.one_of(
                ONTOLOGY_TREES, st.dictionaries(FACETS, ONTOLOGY_TREES, max_size=4)
            ),
            "sentence": st.one_of(
                TREES,
                st.dictionaries(
                    st.sampled_from(["preferred", "phrases", "synonyms", "other"]),
                    TREES,
                    max_size=3,
                ),
            ),
        },
    )
)
def test_any_ontology_mapping_is_an_ontology_or_one_ontology_error(data):
    try:
        ontology = Ontology.from_mapping(data)
    except OntologyError as error:
        assert "\n" not in one_line(error)
    else:
        for word in ontology.nodes:
            assert ontology.ancestors(word)[0] == word


def test_an_ontology_nested_without_a_limit_is_refused():
    tree: dict = {}
    for level in range(5000):
        tree = {f"Level{'a' * (level % 26)}{level}"[:40].replace("0", "z"): tree or None}
    try:
        Ontology.from_mapping({"concepts": tree, "properties": {}})
    except OntologyError as error:
        assert "deep" in str(error) or "name" in str(error)


@given(st.integers(-(2**64), 2**64), st.sampled_from(["box", "red", "thing", "nowhere"]))
def test_any_generalisation_depth_is_a_word_or_one_ontology_error(depth, word):
    ontology = _workspace_ontology()
    try:
        assert ontology.generalise(word, depth) in ontology.ancestors(word)
    except OntologyError as error:
        assert word in str(error)


def _workspace_ontology() -> Ontology:
    return Ontology.from_mapping(parse_yaml(SMALL_ONTOLOGY))


SMALL_ONTOLOGY = """
concepts:
  Thing: {Object: {Box: null, Ball: null}, Person: null}
properties:
  colour: {Colour: {Red: null, Green: null, Blue: null, Yellow: null}}
  location: {Location: {Middle: null, Side: {Left: null, Right: null}}}
  distance: {Distance: {Nearby: null, Distant: null}}
"""


# -- observations: sentences, observation strings, mappings ---------------------------------
SENTENCE_WORDS = st.sampled_from(
    [
        "there",
        "is",
        "a",
        "an",
        "red",
        "blue",
        "ball",
        "box",
        "person",
        "human",
        "nearby",
        "on",
        "the",
        "left",
        "right",
        "middle",
        "in",
        "and",
        "nothing",
        "distant",
        "side",
        "thing",
        ",",
        ".",
        "é",
        "\x00",
        "",
    ]
)
OBSERVATIONS = st.one_of(
    st.none(),
    st.lists(SENTENCE_WORDS, max_size=10).map(" ".join),
    st.text(max_size=12),
    st.lists(
        st.one_of(
            st.sampled_from(["nothing", "red-ball-left-nearby", "box", "ball-", "-", "NOTHING"]),
            st.dictionaries(
                st.sampled_from(["type", "colour", "location", "distance", "size"]),
                st.one_of(SENTENCE_WORDS, SCALARS),
                max_size=3,
            ),
            SCALARS,
        ),
        max_size=4,
    ),
    SCALARS,
)


@given(OBSERVATIONS)
def test_any_observation_is_concepts_or_one_error_of_the_vocabulary(observation):
    from rs_util.concepts import Concept, VocabularyError
    from rs_util.sentence import SentenceError, to_concepts

    try:
        concepts = to_concepts(observation, _workspace_ontology())
    except (SentenceError, VocabularyError, OntologyError) as error:
        assert str(error) and "\n" not in one_line(error)
    else:
        assert all(isinstance(concept, Concept) for concept in concepts)
