"""Ground truth and perceived symbols in one form, labelled as the dataset labels them."""

from rs_symbol_grounding.pipeline import concepts_of
from rs_util.concepts import label_of


def test_ground_truth_reads_from_dicts_and_labels_as_the_dataset():
    truth = [{"type": "ball", "colour": "red", "location": "left", "distance": "nearby"}]
    assert label_of(concepts_of(truth)) == "nearby-left-red-ball"
    assert label_of([]) == "nothing"
