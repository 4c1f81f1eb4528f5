"""Any scenario file, scenario formula or sweep grid: a scenario or grid, or one error of
the documented type naming the file and the field, never another exception.

Properties over generated inputs (Hypothesis, 1,000 examples each: see conftest.py): the
shipped scenarios with one field replaced by a value of any type (formulas nested
thousands deep, NUL, unknown names, negative and huge counts) or removed, an unknown field
added; scenario texts of random characters; grids built the same way around a real one.
"""

import copy
import tempfile
from pathlib import Path

import yaml
from hypothesis import given
from hypothesis import strategies as st

from rs_exp.scenario import SCENARIO_DIR, Scenario, ScenarioError, load_scenario
from rs_exp.scenario_schema import parse_scenario
from rs_exp.scene_formulas import parse_scene_formula
from rs_exp.sweep.grid import Grid, GridError, load_grid, parse_grid
from rs_util.cli import one_line

SHIPPED = {
    path.stem: yaml.safe_load(path.read_text()) for path in sorted(SCENARIO_DIR.glob("*.yaml"))
}
NESTED = st.builds(
    lambda opener, depth: (
        "∃x " + opener * depth + "Box(x)" + (")" * depth if "(" in opener else "")
    ),
    st.sampled_from(["(", "¬", "∃y", "not "]),
    st.integers(0, 3000),
)
FORMULAS = st.one_of(
    NESTED,
    st.sampled_from(
        [
            "∃x(Person(x) ∧ Middle(x))",
            "∃x Box(x)",
            "Box(x)",
            "∃x(",
            "nearby_middle",
            "blocking",
            "blocking_type",
            "∀x ¬Ball(x)",
            "∃x Foo(x)",
            "",
            " ",
            "\x00",
            "exists x. Red(x) or Blue(x)",
        ]
    ),
)
ANY_VALUE = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(2**40), 2**40),
    st.floats(),
    st.text(max_size=8),
    FORMULAS,
    st.sampled_from(
        [
            "push",
            "ask",
            "continue",
            "alternative_route",
            "by_type",
            "by_colour",
            "random_per_run",
            "when",
            "situation",
            "d",
            "alpha",
            "p",
        ]
    ),
    st.lists(st.integers(), max_size=2),
    st.dictionaries(
        st.sampled_from(["d", "alpha", "p", "push", "rule", "when", "x"]),
        st.one_of(st.integers(-2, 3), st.floats(), st.text(max_size=3)),
        max_size=3,
    ),
)
FIELDS = st.sampled_from(
    [
        "name",
        "description",
        "situations",
        "state",
        "decisive",
        "best",
        "attempts",
        "draw",
        "introduce_every",
        "rewards",
        "best.rule",
        "best.solutions",
        "best.nothing",
        "best.choices",
        "best.0.when",
        "best.0.solution",
        "rewards.push",
        "unknown_field",
    ]
)


def _mutated(data: dict, field: str, value, remove: bool) -> dict:
    """A copy of ``data`` with the (dotted) ``field`` set to ``value`` or removed."""
    data = copy.deepcopy(data)
    *parents, last = field.split(".")
    node = data
    for part in parents:
        child = (
            node[int(part)]
            if isinstance(node, list) and part.isdigit() and int(part) < len(node)
            else (node.get(part) if isinstance(node, dict) else None)
        )
        if not isinstance(child, (dict, list)):
            return data
        node = child
    if isinstance(node, dict):
        if remove:
            node.pop(last, None)
        else:
            node[last] = value
    return data


def _is_one_line_naming(error: Exception, where: str) -> None:
    line = one_line(error)
    assert where in line and "\n" not in line, line


@given(
    st.sampled_from(sorted(SHIPPED)),
    st.lists(st.tuples(FIELDS, ANY_VALUE, st.booleans()), min_size=1, max_size=3),
)
def test_any_change_to_a_scenario_gives_a_scenario_or_one_scenario_error(name, changes):
    data = SHIPPED[name]
    for field, value, remove in changes:
        data = _mutated(data, field, value, remove)
    try:
        scenario = parse_scenario(data, Path(f"/scenarios/{name}.yaml"))
    except ScenarioError as error:
        _is_one_line_naming(error, f"{name}.yaml")
    else:
        assert isinstance(scenario, Scenario) and scenario.pool and scenario.n_states >= 1


SCENARIO_TEXTS = st.one_of(
    st.text(max_size=40),
    st.sampled_from(sorted(SHIPPED))
    .flatmap(
        lambda name: st.tuples(
            st.just(yaml.safe_dump(SHIPPED[name], allow_unicode=True)),
            st.integers(0, 400),
            st.sampled_from(["\x00", "\x07", ":", "\n  - ", "[", "\ufeff"]),
        )
    )
    .map(lambda cut: cut[0][: cut[1]] + cut[2] + cut[0][cut[1] :]),
)


@given(SCENARIO_TEXTS)
def test_any_scenario_file_gives_a_scenario_or_one_scenario_error(text):
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "mine.yaml"
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        try:
            load_scenario(path)
        except ScenarioError as error:
            _is_one_line_naming(error, str(path))


@given(st.one_of(FORMULAS, ANY_VALUE), st.booleans())
def test_any_scene_formula_is_a_formula_or_one_scenario_error_naming_the_field(value, selects):
    try:
        formula = parse_scene_formula(value, "s.yaml", "best[0].when", selects=selects)
    except ScenarioError as error:
        _is_one_line_naming(error, "s.yaml: field 'best[0].when'")
    else:
        assert formula.holds([]) in (True, False)


GRID = {
    "name": "study",
    "runs": 10,
    "seeds": [0, 1],
    "scenarios": ["scenario1"],
    "parameters": {"epsilon": [0.05, 0.1]},
    "methods": [
        "ground_truth/egreedy",
        {"method": "ground_truth/naive25", "parameters": {"n": [10]}},
    ],
}
GRID_FIELDS = st.sampled_from(
    [
        "name",
        "runs",
        "attempts",
        "seeds",
        "scenarios",
        "methods",
        "parameters",
        "rewards",
        "parameters.epsilon",
        "parameters.",
        "methods.1",
        "other",
    ]
)
GRID_VALUES = st.one_of(
    ANY_VALUE,
    st.sampled_from(
        [
            ["scenario1", "nope"],
            ["../x.yaml"],
            ["\x00"],
            [-1, 2],
            [0.5],
            "a/b",
            ".hidden",
            ["symbolic/bayes,epsilon=2"],
            [{"method": 3}],
            {"epsilon": [None]},
            {"k=": [1]},
        ]
    ),
)


@given(st.lists(st.tuples(GRID_FIELDS, GRID_VALUES, st.booleans()), min_size=1, max_size=3))
def test_any_change_to_a_grid_gives_a_grid_or_one_grid_error(changes):
    data = GRID
    for field, value, remove in changes:
        data = _mutated(data, field, value, remove)
    try:
        grid = parse_grid(data, Path("/sweeps/study.yaml"))
    except GridError as error:
        _is_one_line_naming(error, "study.yaml")
    else:
        assert isinstance(grid, Grid) and grid.seeds and grid.scenarios


@given(st.text(max_size=40) | st.binary(max_size=40).map(lambda b: b.decode("latin-1")))
def test_any_grid_file_gives_a_grid_or_one_grid_error(text):
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "grid.yaml"
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        try:
            load_grid(path)
        except GridError as error:
            _is_one_line_naming(error, str(path))


def test_a_missing_grid_file_is_one_grid_error_naming_it():
    try:
        load_grid("/nonexistent/grid.yaml")
    except GridError as error:
        _is_one_line_naming(error, "/nonexistent/grid.yaml")
    else:
        raise AssertionError("a missing grid was read")
