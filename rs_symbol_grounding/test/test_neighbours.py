"""The property kNN's vote agrees with scikit-learn's KNeighborsClassifier."""

import numpy as np
import pytest
from sklearn.neighbors import KNeighborsClassifier

from rs_symbol_grounding.neighbours import NeighbourVote


def test_the_vote_counts_what_scikit_learns_probabilities_sum_to():
    rng = np.random.default_rng(3)
    for _ in range(200):
        n = int(rng.integers(1, 120))
        x, values = rng.normal(size=(n, 28)), rng.choice(["near", "far", "mid"], n)
        queries = rng.normal(size=(int(rng.integers(1, 6)), 28))
        k = min(3, n)
        reference = KNeighborsClassifier(n_neighbors=k).fit(x, values)
        proba = reference.predict_proba(queries).sum(axis=0)
        vote = NeighbourVote(3).fit(x, values)
        assert list(vote.classes_) == list(reference.classes_)
        assert np.allclose(vote.counts(queries) / k, proba)


def test_the_nearest_row_wins_with_one_neighbour_and_ties_take_the_first_label():
    x = np.array([[0.0, 0.0], [10.0, 0.0]])
    vote = NeighbourVote(1).fit(x, ["left", "right"])
    assert vote.predict([[9.0, 1.0]]) == "right"
    assert vote.predict([[0.0, 0.0], [10.0, 0.0]]) == "left"  # one vote each


def test_bad_training_data_is_refused():
    with pytest.raises(ValueError, match="non-empty"):
        NeighbourVote().fit(np.zeros((0, 3)), [])
    with pytest.raises(ValueError, match="3 training rows but 2 values"):
        NeighbourVote().fit(np.zeros((3, 2)), ["a", "b"])
