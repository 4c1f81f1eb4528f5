"""`python -m rs_exp.live_demo --recoverer`: which recoverers it runs, and the rows' names."""

import argparse

import pytest
from hypothesis import given
from hypothesis import strategies as st

from rs_exp.live_demo import RECOVERERS, metric_prefix, recoverer_method


@pytest.mark.parametrize(
    "text", ["ground_truth", "symbolic", "non_symbolic/objects", "non_symbolic/views,radius=0.05"]
)
def test_a_recoverer_of_arena_launch_with_a_robot_preset_is_taken_as_written(text):
    assert recoverer_method(text) == text


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("oracle", "arena.launch takes ground_truth, symbolic, non_symbolic"),
        ("peer/vw", "arena.launch takes"),
        ("non_symbolic/wizard", "unknown non_symbolic preset 'wizard'"),
        ("non_symbolic/views,radius=x", "'radius' must be a number"),
        ("symbolic/dynamic+sp", "the robot has its own perception"),
    ],
)
def test_anything_else_is_refused_with_why(text, words):
    with pytest.raises(argparse.ArgumentTypeError, match=words):
        recoverer_method(text)


def test_the_rows_are_named_after_the_recoverer_and_its_preset():
    assert metric_prefix("ground_truth") == "demo."
    assert metric_prefix("non_symbolic") == "demo.non_symbolic."
    assert metric_prefix("non_symbolic/objects") == "demo.non_symbolic.objects."
    assert metric_prefix("non_symbolic/views,radius=0.05") == "demo.non_symbolic.views_radius_0.05."


METHOD_PARTS = st.sampled_from(
    ["ground_truth", "symbolic", "non_symbolic", "oracle", "peer", "objects", "views", "calibrated"]
)
METHOD_TEXTS = st.one_of(
    st.text(max_size=60),
    st.builds(
        lambda family, preset, overrides: "/".join([family, preset]) + overrides,
        METHOD_PARTS,
        st.one_of(METHOD_PARTS, st.text(max_size=12)),
        st.one_of(st.just(""), st.text(max_size=20).map(lambda text: "," + text)),
    ),
)


@given(METHOD_TEXTS)
def test_any_text_is_a_recoverer_taken_as_written_or_one_refusal(text):
    try:
        taken = recoverer_method(text)
    except argparse.ArgumentTypeError as error:
        assert str(error) and "\n" not in str(error)
    else:
        assert taken == text and taken.partition("/")[0] in RECOVERERS
        assert metric_prefix(taken).startswith("demo.")
