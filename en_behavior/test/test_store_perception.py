"""The perception dataset of figure 7.2: observation -> feature sets -> feature vectors."""

import numpy as np
import pytest
from store_fixtures import make_experience, make_observation

from en_behavior.storage import FeatureSet, Observation, SqlExperienceStore


@pytest.fixture
def store(tmp_path):
    with SqlExperienceStore(tmp_path / "experience.db", robot="r1") as store:
        yield store


def test_an_observation_comes_back_with_its_feature_sets_and_vectors(store):
    observation = make_observation(seed=1, surfaces=4, label="distant-green-left-ball")
    identifier = store.add_observation(observation)
    (stored,) = store.observations()
    assert (stored.id, stored.robot, stored.experience_id) == (identifier, "r1", None)
    assert stored.observation == observation
    surfaces, histogram = stored.observation.feature_sets
    assert (surfaces.kind, surfaces.vectors.shape, surfaces.labels[3]) == (
        "surface",
        (4, 28),
        "segment-3",
    )
    assert histogram.vectors.shape == (1, 450) and histogram.labels == ("",)


def test_vectors_are_float32_and_come_back_bit_for_bit(store):
    values = np.array([[0.1, -1e-30, 3.4e38, np.inf, np.nan, 7.0]])
    store.add_observation(Observation(0.0, (FeatureSet("raw", values),)))
    (back,) = store.observations()[0].observation.feature_sets
    assert back.vectors.dtype == np.float32
    assert back.vectors.tobytes() == values.astype("<f4").tobytes()


def test_an_observation_added_with_an_experience_belongs_to_it(store):
    store.add(make_experience(1), observation=make_observation(seed=2))
    store.add_observation(make_observation(seed=3, label="training"))
    (record,) = store.records()
    (taken,) = store.observations(training=False)
    assert taken.experience_id == record.id
    assert [o.observation.label for o in store.observations(training=True)] == ["training"]
    assert [o.observation.label for o in store.observations(label="training")] == ["training"]


def test_an_observation_may_have_no_vectors_in_a_set(store):
    empty = Observation(1.0, (FeatureSet("surface", np.empty((0, 28))),), label="nothing")
    store.add_observation(empty)
    assert store.observations()[0].observation == empty


def test_a_feature_set_needs_one_label_per_vector():
    with pytest.raises(ValueError, match="2 labels for 3"):
        FeatureSet("surface", np.zeros((3, 28)), ("a", "b"))


def test_observations_are_read_back_in_bulk_and_in_order(store):
    for seed in range(30):
        store.add_observation(make_observation(seed=seed, surfaces=seed % 5 + 1))
    back = store.observations()
    assert [o.observation for o in back] == [
        make_observation(seed=seed, surfaces=seed % 5 + 1) for seed in range(30)
    ]
