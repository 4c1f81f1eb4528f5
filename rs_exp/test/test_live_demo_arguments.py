"""`python -m rs_exp.live_demo --recoverer`: which recoverers it runs, and the rows' names."""

import argparse

import pytest

from rs_exp.live_demo import metric_prefix, recoverer_method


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
