"""Concept templates (thesis 7.5, 7.6) on synthetic feature vectors with known structure."""

import numpy as np
import pytest

from rs_symbol_grounding.template_io import FORMAT
from rs_symbol_grounding.templates import ConceptTemplates
from rs_symbol_grounding.weights import overlap_weights

CLASSES = ("ball", "box", "person")
CENTRES = {"ball": 0.0, "box": 5.0, "person": 10.0}
SURFACES = {"ball": 1, "box": 2, "person": 3}


def observation(concept, colour, rng):
    """SURFACES[concept] vectors: feature 0 says the concept, 8 the colour;
    the centroid (20-22) is shared."""
    rows = rng.normal(0.0, 0.3, (SURFACES[concept], 28))
    rows[:, 0] += CENTRES[concept]
    rows[:, 8] += 4.0 if colour == "red" else -4.0
    rows[:, 20:23] = rng.normal(0.0, 0.05, 3)  # the surfaces of one concept lie together
    return rows


def training_set(n=20, seed=0):
    rng = np.random.default_rng(seed)
    observations, concepts, properties = [], [], []
    for concept in CLASSES:
        for i in range(n):
            colour = ("red", "blue")[i % 2]
            observations.append(observation(concept, colour, rng))
            concepts.append(concept)
            properties.append({"colour": colour, "location": "middle", "distance": "nearby"})
    return observations, concepts, properties


def test_a_feature_that_separates_the_classes_weighs_more_than_one_that_does_not():
    rng = np.random.default_rng(0)
    labels = np.repeat(["a", "b"], 200)
    separating = np.r_[rng.normal(0, 1, 200), rng.normal(10, 1, 200)]
    shared = rng.normal(0, 1, 400)
    weights = overlap_weights(np.c_[separating, shared, np.ones(400)], labels, ["a", "b"], 0.05)
    assert weights.shape == (2, 3)
    assert (weights[:, 0] > 0.95).all()
    assert (weights[:, 1] < 0.2).all()
    assert (weights[:, 2] == 0).all()  # a constant feature says nothing


def test_fit_returns_self_and_learns_a_prototype_per_expected_surface():
    templates = ConceptTemplates(random_state=0)
    assert templates.fit(*training_set()) is templates
    assert templates.classes_ == CLASSES
    assert [len(p) for p in templates.prototypes_] == [1, 2, 3]
    assert templates.count_mean_ == pytest.approx([1, 2, 3])


def test_new_observations_are_classified_with_their_properties():
    templates = ConceptTemplates(random_state=0).fit(*training_set())
    rng = np.random.default_rng(5)
    for concept in CLASSES:
        (detection,) = templates.classify(observation(concept, "blue", rng))
        assert detection.concept.type == concept
        assert detection.concept.colour == "blue"


def test_surfaces_far_from_every_prototype_are_background():
    templates = ConceptTemplates(random_state=0).fit(*training_set())
    background = np.full((4, 28), 50.0)
    assert templates.classify(background) == []
    assert templates.surface_classes(background) == [None] * 4


def test_a_concept_needs_about_its_expected_number_of_matching_surfaces():
    templates = ConceptTemplates(presence_sigma=0.0, random_state=0).fit(*training_set())
    person = observation("person", "red", np.random.default_rng(2))
    assert templates.classify(person[:1]) == []  # 1 of the 3 surfaces a person shows
    assert [d.concept.type for d in templates.classify(person)] == ["person"]


def test_saved_templates_load_and_classify_the_same(tmp_path):
    templates = ConceptTemplates(random_state=0).fit(*training_set())
    path = tmp_path / "templates.npz"
    templates.save(path)
    loaded = ConceptTemplates.load(path)
    test = np.concatenate([observation(c, "red", np.random.default_rng(3)) for c in CLASSES])
    assert loaded.classify(test) == templates.classify(test)


def test_a_file_of_another_format_is_refused(tmp_path):
    path = tmp_path / "other.npz"
    np.savez(path, header=np.array('{"format": "something/9"}'))
    with pytest.raises(ValueError, match=FORMAT):
        ConceptTemplates.load(path)


def test_fit_validates_its_input():
    observations, concepts, properties = training_set()
    with pytest.raises(ValueError, match="observations but"):
        ConceptTemplates().fit(observations, concepts[:-1], properties)
    with pytest.raises(ValueError, match="no training observation"):
        ConceptTemplates().fit([np.zeros((0, 28))], ["box"])
    with pytest.raises(RuntimeError, match="not fitted"):
        ConceptTemplates().classify(np.zeros((1, 28)))


def test_the_same_random_state_gives_the_same_templates():
    a = ConceptTemplates(random_state=3).fit(*training_set())
    b = ConceptTemplates(random_state=3).fit(*training_set())
    for pa, pb in zip(a.prototypes_, b.prototypes_, strict=True):
        assert np.array_equal(pa, pb)


def test_a_surface_among_the_parts_of_another_concept_is_taken_for_a_part_of_it():
    templates = ConceptTemplates(random_state=0).fit(*training_set())
    rng = np.random.default_rng(7)
    person = observation("person", "red", rng)
    ball_like_part = observation("ball", "red", rng)
    ball_like_part[:, 20:23] = person[0, 20:23]  # it stands where the person stands
    frame = np.concatenate([person, ball_like_part])
    assert [d.concept.type for d in templates.classify(frame)] == ["person"]
    templates.vote_radius = 0.0  # without the vote the part is a ball of its own
    assert [d.concept.type for d in templates.classify(frame)] == ["ball", "person"]


def test_a_frame_holds_at_most_max_instances_of_a_type():
    templates = ConceptTemplates(instance_radius=0.001, random_state=0).fit(*training_set())
    rng = np.random.default_rng(8)
    near, far = observation("ball", "red", rng), observation("ball", "blue", rng)
    far[:, 20:23] = near[0, 20:23] + 0.01  # another ball, beyond the instance radius
    assert len(templates.classify(np.concatenate([near, far]))) == 1  # SPEC 3: one a type
    templates.max_instances = 0
    assert len(templates.classify(np.concatenate([near, far]))) == 2
