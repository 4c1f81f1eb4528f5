"""Input files within bounds: size limit, safe YAML (no aliases, no duplicate keys), nesting."""

import pytest

from rs_util.input_files import InputFileError, load_json, load_yaml, parse_json, parse_yaml


@pytest.mark.parametrize(
    "text, words",
    [
        ("a: 1\na: 2\n", "f.yaml:2: key 'a' is given twice (first on line 1)"),
        ("a: &x [1]\nb: *x\n", "f.yaml:1: anchor '&x' refused"),
        ("a: [1, 2\n", "f.yaml: not valid YAML"),
        ("a: " + "[" * 40 + "]" * 40, "nested more than 32 deep (max_depth)"),
        ("? [1, 2]\n: x\n", "a key must be a scalar"),
    ],
)
def test_yaml_that_could_mislead_or_explode_is_refused_by_line(text, words):
    with pytest.raises(InputFileError, match=words.replace("(", r"\(").replace(")", r"\)")):
        parse_yaml(text, "f.yaml")


def test_plain_yaml_reads_as_yaml_does():
    assert parse_yaml("a: [1, {b: c}]\nd: 2.5\n") == {"a": [1, {"b": "c"}], "d": 2.5}


def test_a_file_over_the_size_limit_is_refused_before_it_is_read(tmp_path):
    path = tmp_path / "big.yaml"
    path.write_text("a: 1\n" + "# padding\n" * 100)
    assert load_yaml(path, max_bytes=5000) == {"a": 1}
    with pytest.raises(InputFileError, match="more than the limit of 100 bytes"):
        load_yaml(path, max_bytes=100)


def test_json_is_refused_nested_deeper_than_the_limit_without_recursion(tmp_path):
    path = tmp_path / "index.json"
    path.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(InputFileError, match="nested 100000 deep"):
        load_json(path)
    assert parse_json('{"a": "[[[[["}', max_depth=1) == {"a": "[[[[["}
