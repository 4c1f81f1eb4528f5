"""A small generated dataset read back from its bags: index, samples, projection, cloud."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pybullet as pb
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # without devel/setup.bash

from en_sim import Simulator  # noqa: E402
from en_sim.cloud import point_cloud  # noqa: E402
from rs_exp.dataset import Dataset, SampleKind, rebuild_cloud  # noqa: E402
from rs_exp.dataset.generate import GenerationOptions, generate, plan_bags  # noqa: E402
from rs_exp.dataset.render import dataset_config, render_sample  # noqa: E402

FAILURES, TRAINING = 8, 4
CENTRE_HEIGHT = {"box": 0.25, "ball": 0.2, "person": 1.16}
"""Height of each model's centre (of the person's torso) above its origin on the floor."""
FRONT = {"box": 0.36, "ball": 0.2, "person": 0.14}
"""How far a model's visible surface may be nearer than its centre (the box's half diagonal)."""
HALF_WIDTH = {"box": 0.36, "ball": 0.2, "person": 0.35}
"""How far beside its centre a model may show (the box's half diagonal, a person's arm)."""


@pytest.fixture(scope="module")
def options(tmp_path_factory):
    out = tmp_path_factory.mktemp("dataset")
    options = GenerationOptions(
        out, jobs=1, failure_limit=FAILURES, training_limit=TRAINING, per_bag=4
    )
    generate(options)
    return options


@pytest.fixture(scope="module")
def dataset(options):
    with Dataset.open(options.out) as dataset:
        yield dataset


def test_the_index_lists_failures_then_training_samples_with_labels_and_sentences(dataset):
    kinds = [entry.kind for entry in dataset.entries]
    assert len(dataset) == FAILURES + TRAINING
    assert kinds == [SampleKind.FAILURE] * FAILURES + [SampleKind.TRAINING] * TRAINING
    assert dataset.entries[0].label == "nothing"
    assert dataset.entries[0].sentence == "There is nothing."
    training = dataset.entries[FAILURES]
    assert training.sentence == "There is a red box nearby on the left."
    assert training.label == "nearby-left-red-box"
    assert len(dataset.failures()) == FAILURES and len(dataset.training()) == TRAINING


def test_a_sample_read_back_has_its_images_camera_info_and_ground_truth(dataset):
    for position, entry in enumerate(dataset.entries):
        sample = dataset.sample(position)
        assert sample.rgb.shape == (480, 640, 3) and sample.rgb.dtype == np.uint8
        assert sample.depth.shape == (480, 640) and sample.depth.dtype == np.float32
        assert sample.info.K[0] == pytest.approx(570.3) and sample.info.width == 640
        assert sample.info.header.stamp.to_nsec() == entry.stamp_ns
        assert sample.ground_truth.label == entry.label
        assert sample.ground_truth.concepts == entry.truth.concepts


def test_training_samples_show_no_floor_or_walls(dataset):
    for sample in dataset.iter_training():
        seen = sum(c.pixels for c in sample.ground_truth.placed)
        assert np.count_nonzero(np.isfinite(sample.depth)) <= seen


def test_every_ground_truth_concept_projects_onto_itself_in_the_depth_image(dataset):
    checked = 0
    for sample in list(dataset.iter_failures()) + list(dataset.iter_training()):
        camera = sample.ground_truth.camera_pose
        to_optical = pb.invertTransform(camera.position, camera.orientation)
        single = len(sample.ground_truth.concepts) == 1
        for truth in sample.ground_truth.placed:
            concept = truth.concept
            centre, _ = pb.multiplyTransforms(
                *to_optical,
                (truth.pose.position[0], truth.pose.position[1], CENTRE_HEIGHT[concept.type]),
                (0, 0, 0, 1),
            )
            intrinsics = np.asarray(sample.info.K).reshape(3, 3)
            u, v, w = intrinsics @ np.asarray(centre)
            u, v = round(u / w), round(v / w)
            inside = w > 0 and 2 <= u < 638 and 2 <= v < 478
            if truth.pixels == 0 and single:  # nothing hides it: out of view
                assert not inside, f"{concept.label} unseen but projects into the image"
            if truth.pixels < 500:  # hidden in part
                continue
            margin = intrinsics[0, 0] * HALF_WIDTH[concept.type] / w if w > 0 else 0.0
            assert -margin <= u < 640 + margin, (
                f"{concept.label} seen on {truth.pixels} pixels projects {u} px across"
            )
            if not inside:  # at the edge of the view: part of it shows
                continue
            window = sample.depth[v - 2 : v + 3, u - 2 : u + 3]
            depth = float(np.nanmedian(window))
            # Its own surface, or (with other concepts) something in front of it.
            lowest = centre[2] - FRONT[concept.type] - 0.1 if single else 0.0
            assert lowest <= depth <= centre[2] + 0.1, (concept.label, depth, centre[2])
            checked += 1
    assert checked >= 12, checked


def test_the_cloud_rebuilt_from_the_bag_is_the_simulator_s_own_cloud(options, dataset):
    planned = plan_bags(options)[1].samples[0]  # a failure situation with concepts
    with Simulator(dataset_config()) as sim:
        rendered = render_sample(sim, planned)
    own = point_cloud(rendered.depth, rendered.rgb, rendered.info)
    position = next(i for i, e in enumerate(dataset.entries) if e.index == planned.index)
    rebuilt = dataset.sample(position).point_cloud()
    assert rebuilt.frame_id == own.frame_id == "top_camera_rgb_optical_frame"
    assert np.array_equal(rebuilt.valid, own.valid)
    assert np.nanmax(np.abs(rebuilt.xyz - own.xyz)) < 0.0005 * 4.5 / 1.0 + 1e-5
    assert np.array_equal(rebuilt.rgb, own.rgb)
    assert rebuilt.to_structured().shape == (480, 640)


def test_a_cloud_needs_images_of_the_camera_info_s_size(dataset):
    sample = dataset.sample(0)
    with pytest.raises(ValueError, match="480 x 640"):
        rebuild_cloud(sample.depth[:10], sample.rgb, sample.info)


def test_any_sample_reads_the_same_in_any_order(dataset):
    # Random access by stamp: the reading order does not change what a sample holds.
    forward = [dataset.sample(p) for p in range(len(dataset))]
    for position in reversed(range(len(dataset))):
        again = dataset.sample(position)
        assert again.ground_truth == forward[position].ground_truth
        assert np.array_equal(again.rgb, forward[position].rgb)
        assert np.array_equal(again.depth, forward[position].depth, equal_nan=True)


def test_samples_are_small_enough_for_2340_failures_and_720_training_samples_in_1_gb(dataset):
    def per_sample(prefix):
        bags = [bag for bag in dataset.index.bags if bag.name.startswith(prefix)]
        return sum(b.size for b in bags) / sum(b.samples for b in bags)

    failure, training = per_sample("failures"), per_sample("training")
    assert failure < 0.4e6 and training < failure
    assert 2340 * failure + 720 * training < 0.9e9  # with a margin for the index


def test_rosbag_info_reads_a_generated_bag(options):
    bag = Path(options.out) / "failures_000.bag"
    result = subprocess.run(
        ["rosbag", "info", str(bag)], capture_output=True, text=True, timeout=60, check=False
    )
    assert result.returncode == 0, result.stderr
    for topic in (
        "/camera/rgb/image_raw/compressed",
        "/camera/depth/image_raw/compressedDepth",
        "/camera/rgb/camera_info",
        "/ground_truth",
    ):
        assert topic in result.stdout
    assert "4 msgs" in result.stdout
