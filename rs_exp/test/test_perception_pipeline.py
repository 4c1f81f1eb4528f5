"""Training and evaluation end to end on frames rendered by the simulator (en_sim).

72 training renders (one per configuration) and 13 failure situations spread over the
2340, cached under /tmp between runs: about 20 s of rendering the first time.
"""

import numpy as np
import pytest

pytest.importorskip("pybullet")

from rs_exp.perception import samples  # noqa: E402
from rs_symbol_grounding.config import load_config  # noqa: E402
from rs_symbol_grounding.pipeline import SymbolPerception, evaluate, train  # noqa: E402
from rs_util.concepts import Concept  # noqa: E402


@pytest.fixture(scope="session")
def training():
    return list(samples.rendered_samples(samples.training_plan(1)))


@pytest.fixture(scope="session")
def failures():
    return list(samples.rendered_samples(samples.failure_plan(13)))


@pytest.fixture(scope="session")
def perception(training):
    return train(training, load_config())


def test_training_learns_a_template_for_every_concept_type(perception):
    assert perception.templates.classes_ == ("ball", "box", "person")


def test_perceive_names_concepts_with_their_properties(perception, training):
    seen = [s for s in training if np.isfinite(s[1]).sum() > 5000]
    found = [
        perception.perceive(rgb, depth, k, camera_pose=pose) for rgb, depth, k, _, pose in seen
    ]
    assert all(isinstance(c, Concept) for concepts in found for c in concepts)
    right = sum(
        truth[0].type in {c.type for c in concepts}
        for concepts, (_, _, _, truth, _) in zip(found, seen, strict=True)
    )
    assert right / len(seen) > 0.6  # its own training frames: most types are found again


def test_evaluation_counts_exact_matches_and_confusions(perception, failures):
    result = evaluate(perception, failures)
    assert result.samples == len(failures) == 13
    assert 0.0 <= result.exact_match <= 1.0
    assert sum(m.sum() for m in result.concept_confusion.values()) == 13 * 3
    for counts in result.property_confusion.values():
        assert all(v > 0 for v in counts.values())
    assert all(0.0 <= a <= 1.0 for a in result.property_accuracy().values())


def test_saved_perception_loads_and_perceives_the_same(perception, failures, tmp_path):
    perception.save(tmp_path / "templates.npz")
    loaded = SymbolPerception.load(tmp_path / "templates.npz", perception.config)
    for rgb, depth, k, _, pose in failures[:4]:
        assert loaded.perceive(rgb, depth, k, camera_pose=pose) == perception.perceive(
            rgb, depth, k, camera_pose=pose
        )


def test_a_frame_without_depth_returns_no_concepts(perception):
    depth = np.full((480, 640), np.nan, np.float32)
    assert (
        perception.perceive(np.zeros((480, 640, 3), np.uint8), depth, (570.3, 570.3, 319.5, 239.5))
        == []
    )
