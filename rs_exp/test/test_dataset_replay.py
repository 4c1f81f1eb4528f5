"""A dataset sample replayed as a camera driver publishes it: raw images, one stamp."""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # without devel/setup.bash

from rs_exp.dataset import Dataset  # noqa: E402
from rs_exp.dataset.generate import GenerationOptions, generate  # noqa: E402
from rs_exp.dataset.replay import REPLAY_TYPES, replay_messages  # noqa: E402
from rs_exp.dataset.topics import ReplayTopic  # noqa: E402

FAILURES = 2


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    out = tmp_path_factory.mktemp("dataset")
    generate(GenerationOptions(out, jobs=1, failure_limit=FAILURES, training_limit=1))
    with Dataset.open(out) as dataset:
        yield dataset


def test_a_replayed_sample_has_raw_images_on_the_camera_topics(dataset):
    sample = dataset.sample(FAILURES - 1)
    messages = replay_messages(sample)
    assert {topic: m._type for topic, m in messages.items()} == REPLAY_TYPES
    rgb, depth = messages[ReplayTopic.RGB], messages[ReplayTopic.DEPTH]
    assert (rgb.encoding, depth.encoding) == ("rgb8", "16UC1")
    assert np.array_equal(np.frombuffer(rgb.data, np.uint8).reshape(480, 640, 3), sample.rgb)
    mm = np.frombuffer(depth.data, "<u2").reshape(480, 640)
    assert np.array_equal(mm == 0, np.isnan(sample.depth))
    assert {m.header.stamp for m in messages.values()} == {sample.info.header.stamp}
    assert messages[ReplayTopic.GROUND_TRUTH].sentence == sample.sentence


def test_a_live_replay_stamps_every_message_with_the_time_it_is_given(dataset):
    import rospy

    now = rospy.Time(1234, 5)
    messages = replay_messages(dataset.sample(0), stamp=now)
    assert {m.header.stamp for m in messages.values()} == {now}
    assert {m.header.frame_id for m in messages.values()} == {"top_camera_rgb_optical_frame"}
