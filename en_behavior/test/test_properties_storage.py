"""Any CSV, any store URL, any brain parameters: records, a location or a recoverer, or one
error of the documented type naming the line, column or key, never another exception.

Properties over generated inputs (Hypothesis, 1,000 examples each: see conftest.py): CSV
files written by the store with one cell replaced by anything (NUL, unicode, huge and
negative numbers, JSON nested thousands deep), rows too long or short, random text; store
URLs and paths with passwords, bad ports, NUL and home folders of nobody; the brain's
parameters with data files that do not exist.
"""

import io
import json

from hypothesis import given
from hypothesis import strategies as st

from en_behavior.brain_recoverer import make_brain_recoverer
from en_behavior.config import load_config
from en_behavior.experience import Experience
from en_behavior.storage.csv_io import COLUMNS, read_csv, write_csv
from en_behavior.storage.errors import StoreError
from en_behavior.storage.location import Location, parse_location
from en_behavior.storage.records import Record
from rs_util.cli import one_line


def read_config(parameters, where):
    """The brain's reading of its parameters at start (``brain_node.read_config``)."""
    return make_brain_recoverer(load_config(parameters, where=where))


EXPERIENCE = Experience(
    attempt=3,
    behaviour="enter_room",
    parameters={"entrance": 2},
    observation="red-ball-middle-nearby",
    state="ball",
    solution="push",
    technique="push",
    success=True,
    duration=4.5,
    d_o=1.0,
    d_a=2.0,
    reward=0.5,
    stamp=12.0,
    advised=False,
)
CSV = io.StringIO()
write_csv(CSV, [Record("rita", EXPERIENCE)] * 2)
ROWS = CSV.getvalue().splitlines()
CELLS = st.one_of(
    st.text(max_size=10),
    st.sampled_from(
        [
            "",
            "\x00",
            "nan",
            "inf",
            "-1",
            "1e309",
            "9" * 5000,
            "2147483648",
            "true",
            "FALSE",
            "ü",
            "{}",
            "[]",
            '{"a": 1',
            "[" * 3000 + "]" * 3000,
            '{"a":' * 3000 + "1" + "}" * 3000,
            "x" * 200,
            '"',
            "a,b",
            "\n",
            "\r",
        ]
    ),
    st.integers().map(str),
    st.floats().map(repr),
)


@st.composite
def csv_texts(draw) -> str:
    """The store's own CSV with cells replaced, cells added or removed, or random text."""
    if draw(st.integers(0, 5)) == 0:
        return draw(st.text(max_size=60))
    rows = [row.split(",") for row in ROWS]
    for _ in range(draw(st.integers(1, 3))):
        row = rows[draw(st.integers(0, len(rows) - 1))]
        column = draw(st.integers(0, len(row)))
        action = draw(st.integers(0, 3))
        if action == 0 and column < len(row):
            del row[column]
        elif action == 1:
            row.insert(column, draw(CELLS))
        elif column < len(row):
            row[column] = draw(CELLS)
    return "\n".join(",".join(row) for row in rows) + "\n"


@given(csv_texts())
def test_any_csv_is_records_or_one_value_error_naming_the_line(text):
    try:
        records = read_csv(io.StringIO(text, newline=""), "import.csv")
    except ValueError as error:
        line = one_line(error)
        assert line.startswith("import.csv") and "\n" not in line
    else:
        buffer = io.StringIO()
        write_csv(buffer, records)
        assert read_csv(io.StringIO(buffer.getvalue(), newline="")) == records


def test_the_stores_own_csv_reads_back():
    assert [record.robot for record in read_csv(io.StringIO(CSV.getvalue()))] == ["rita"] * 2
    assert ROWS[0].split(",") == list(COLUMNS)


URL_PARTS = st.sampled_from(
    [
        "postgresql",
        "postgresql+psycopg2",
        "sqlite",
        "mysql",
        "postgre-sql",
        "://",
        ":///",
        "//",
        "/",
        "user",
        ":",
        ":s3cr3tpw@",
        "@",
        "host",
        ":5432",
        ":99999",
        ":port",
        "/db",
        "?",
        "a=b",
        "~",
        "~nobody_here",
        "\x00",
        " ",
        "memory",
        "é",
        ".",
        "..",
        "[::1]",
        "%",
        "#",
    ]
)


URLS = st.builds(
    "{}://{}{}{}{}".format,
    st.sampled_from(
        ["postgresql", "postgresql+psycopg2", "sqlite", "sqlite+pysqlite", "mysql", ""]
    ),
    st.sampled_from(["", "user@", "user:s3cr3tpw@", ":s3cr3tpw@", "user:@", "@"]),
    st.sampled_from(["", "host", "[::1]", "h\x00", "é", "/"]),
    st.sampled_from(["", ":5432", ":0", ":99999", ":port", ":-1", ":"]),
    st.sampled_from(["", "/db", "/", "//abs/x.db", "/~nobody_here/x", "/a\x00b", "/db?sslmode=x"]),
)


@given(st.lists(URL_PARTS, max_size=8).map("".join) | st.text(max_size=20))
def test_any_store_text_is_a_location_or_one_store_error(text):
    try:
        location = parse_location(text)
    except StoreError as error:
        assert "\n" not in one_line(error)
    else:
        assert isinstance(location, Location)


@given(URLS)
def test_any_store_url_is_a_location_or_one_store_error_without_its_password(text):
    try:
        location = parse_location(text)
    except StoreError as error:
        line = one_line(error)
        assert "\n" not in line and "s3cr3tpw" not in line
    else:
        assert isinstance(location, Location) and "s3cr3tpw" not in str(location)


FILES = st.sampled_from(
    ["/nonexistent/ontology.yaml", "", "\x00", "ontology.yaml", "~nobody/x.yaml"]
)
PARAMETERS = st.fixed_dictionaries(
    {
        "recoverer": st.sampled_from(
            ["symbolic", "symbolic/calibrated", "ground_truth", "symbolic/x"]
        )
    },
    optional={
        "recoverer_config": st.fixed_dictionaries(
            {}, optional={"ontology": FILES, "formulas": FILES, "representations": FILES}
        ),
        "seed": st.one_of(st.integers(-5, 5), st.text(max_size=2)),
        "perception": st.lists(
            st.dictionaries(st.sampled_from(["topic", "type", "key"]), st.text(max_size=4)),
            max_size=2,
        ),
    },
)


@given(PARAMETERS)
def test_any_brain_parameters_give_a_recoverer_or_one_value_error_naming_the_key(parameters):
    try:
        built = read_config(parameters, "/brain")
    except ValueError as error:  # ConfigError and the recoverers' file errors are ones
        assert "\n" not in one_line(error)
    else:
        assert built.recoverer is not None


def test_a_brain_given_an_ontology_that_does_not_exist_names_the_setting():
    parameters = {"recoverer": "symbolic", "recoverer_config": {"ontology": "/nonexistent/o.yaml"}}
    try:
        read_config(parameters, "/brain")
    except ValueError as error:
        assert "ontology" in str(error) and "/nonexistent/o.yaml" in str(error)
    else:
        raise AssertionError("a brain started without its ontology")


def test_json_parameters_nested_thousands_deep_are_refused_in_one_line():
    text = json.dumps({"a": 1})[:-1] + ', "b": ' + "[" * 5000 + "]" * 5000 + "}"
    row = ROWS[1].split(",")
    row[COLUMNS.index("parameters")] = '"' + text.replace('"', '""') + '"'
    try:
        read_csv(io.StringIO(ROWS[0] + "\n" + ",".join(row) + "\n"), "deep.csv")
    except ValueError as error:
        assert "deep.csv, line 2" in str(error) and "parameters" in str(error)
    else:
        raise AssertionError("parameters nested 5000 deep were read")
