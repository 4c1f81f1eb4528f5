"""Property tests of the lessons file a teacher writes (`rs_symbol_grounding.teaching`):
any file is lessons or one error line that names the file: `LessonError` for a lesson,
`rs_util.cli.InputError` for a file that is not YAML the project reads."""

import tempfile
from pathlib import Path

import yaml
from hypothesis import given
from hypothesis import strategies as st

from rs_exp.perception import teach
from rs_symbol_grounding.teaching import LessonError, load_lessons
from rs_util.cli import InputError

ONTOLOGY = teach.ontology()
WORDS = st.sampled_from(
    ["box", "ball", "person", "red", "blue", "left", "nearby", "purple", "", "Box", "x" * 300]
)
SAY = st.one_of(
    st.lists(WORDS, max_size=8).map(lambda w: "this is a " + " ".join(w)),
    st.sampled_from(["there is a red box", "here is a ball on the left", "this is"]),
    st.text(max_size=40),
)
PATHS = st.one_of(
    st.sampled_from(["frame.pcd", "absent.pcd", ".", "..", "/", "frame.pcd/", "a" * 5000]),
    st.text(max_size=30),
)
SCALARS = st.one_of(st.none(), st.booleans(), st.integers(-(2**70), 2**70), st.floats(), WORDS)
POINTS = st.one_of(st.lists(SCALARS, max_size=3), SCALARS)
CONCEPTS = st.one_of(
    st.dictionaries(st.sampled_from(["type", "colour", "location", "shade"]), SCALARS, max_size=4),
    SCALARS,
)
LESSONS = st.fixed_dictionaries(
    {},
    optional={
        "frame": st.one_of(PATHS, SCALARS),
        "point": POINTS,
        "say": st.one_of(SAY, SCALARS),
        "concept": CONCEPTS,
        "colour": SCALARS,
    },
)
FILES = st.one_of(
    st.fixed_dictionaries(
        {"lessons": st.one_of(st.lists(st.one_of(LESSONS, SCALARS), max_size=4), SCALARS)},
        optional={"frames": st.one_of(PATHS, SCALARS), "other": SCALARS},
    ),
    st.lists(SCALARS, max_size=3),
    SCALARS,
)


def _read(text: str) -> None:
    with tempfile.TemporaryDirectory() as folder:
        (Path(folder) / "frame.pcd").write_text("")
        path = Path(folder) / "lessons.yaml"
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        try:
            lessons = load_lessons(path, ONTOLOGY)
        except (LessonError, InputError) as error:
            message = str(error)
            assert message.startswith(str(path)), message
            assert "\n" not in message and "Traceback" not in message, message
        else:
            assert lessons and all(lesson.frame.is_file() for lesson in lessons)


@given(FILES)
def test_any_lessons_mapping_is_lessons_or_one_lesson_error(data):
    _read(yaml.safe_dump(data, allow_unicode=True))


@given(st.text(max_size=200))
def test_any_lessons_text_is_lessons_or_one_lesson_error(text):
    _read(text)
