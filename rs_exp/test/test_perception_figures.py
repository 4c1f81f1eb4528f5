"""The pictures of an evaluation: one panel per concept and property, counts as given."""

import numpy as np

from rs_exp.perception.figures import draw_confusion, example_positions


def test_the_confusion_figure_has_a_panel_per_concept_and_property_with_its_counts():
    evaluation = {
        "samples": 3,
        "exact": 2,
        "exact_match": 2 / 3,
        "concept_confusion": {
            "ball": {"rows_truth_absent_present": [[1, 0], [1, 1]]},
            "box": {"rows_truth_absent_present": [[2, 1], [0, 0]]},
        },
        "property_confusion": {
            "colour": [
                {"truth": "red", "predicted": "red", "count": 5},
                {"truth": "red", "predicted": "blue", "count": 2},
            ]
        },
    }
    figure = draw_confusion(evaluation)
    titles = [axis.get_title() for axis in figure.axes]
    assert titles == ["ball", "box", "colour"]
    colour = figure.axes[2]
    assert colour.images[0].get_array().shape == (2, 2)  # blue, red
    assert sorted(t.get_text() for t in colour.texts) == ["0", "0", "2", "5"]
    np.testing.assert_allclose(colour.images[0].get_array()[1], [2 / 7, 5 / 7])


def test_examples_are_spread_over_the_whole_dataset():
    assert example_positions(4, 2340) == [0, 780, 1559, 2339]
    assert example_positions(3, 2) == [0, 1]
