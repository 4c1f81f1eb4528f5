"""The dataset's plan: 2340 failure situations and 720 training samples (SPEC 8, 9)."""

import collections
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # without devel/setup.bash

from rs_exp.dataset.plan import (  # noqa: E402
    Place,
    SampleKind,
    bag_plans,
    failure_samples,
    spread,
    training_samples,
)
from rs_exp.situations import (  # noqa: E402
    ORIENTATION_NOISE,
    POSITION_NOISE,
    Layout,
    PoseNoise,
    redraw_poses,
)


def test_the_dataset_plans_2340_failures_and_720_training_samples():
    failures, training = failure_samples(), training_samples()
    assert len(failures) == 2340 and {s.kind for s in failures} == {SampleKind.FAILURE}
    assert len(training) == 720 and {s.kind for s in training} == {SampleKind.TRAINING}


def test_every_training_configuration_has_ten_samples_of_one_concept_in_the_empty_place():
    training = training_samples()
    assert all(len(s.situation.concepts) == 1 and s.place is Place.EMPTY for s in training)
    counts = collections.Counter(s.situation.concepts[0].label for s in training)
    assert len(counts) == 3 * 4 * 3 * 2 and set(counts.values()) == {10}


def test_training_poses_carry_the_noise_of_spec_3_on_the_concept_and_the_robot():
    layout = Layout()
    for sample in training_samples():
        placed, robot = sample.situation.placed[0], sample.situation.robot
        x, y = layout.nominal(placed.concept.distance, placed.concept.location)
        assert max(abs(placed.pose.x - x), abs(placed.pose.y - y)) <= POSITION_NOISE
        assert abs(robot.x) <= POSITION_NOISE and abs(robot.yaw) <= ORIENTATION_NOISE
    yaws = [s.situation.robot.yaw for s in training_samples()]
    assert max(yaws) - min(yaws) > 0.9  # the noise is really there


def test_failures_rotate_over_the_three_entrances_and_all_stamps_and_seeds_are_unique():
    samples = failure_samples() + training_samples()
    assert collections.Counter(s.place for s in failure_samples()) == {
        Place.WEST: 780,
        Place.SOUTH: 780,
        Place.EAST: 780,
    }
    assert len({s.stamp for s in samples}) == len({s.noise_seed for s in samples}) == 3060


def test_the_plan_is_the_same_for_a_seed_and_another_for_another_seed():
    assert training_samples(5) == training_samples(5)
    assert training_samples(5) != training_samples(6)


def test_bags_hold_a_blocking_configuration_each_and_the_training_samples_in_four():
    plans = bag_plans(failure_samples(), training_samples())
    assert [p.name for p in plans][:2] == ["failures_000.bag", "failures_001.bag"]
    assert len(plans) == 13 + 4 and {len(p.samples) for p in plans} == {180}
    for plan in plans[:13]:
        assert len({s.situation.blocking and s.situation.blocking.label for s in plan.samples}) == 1


@pytest.mark.parametrize("limit", [0, 1, 13, 100])
def test_a_limited_plan_spreads_over_the_whole_plan(limit):
    picked = spread(failure_samples(), limit)
    assert len(picked) == limit
    if limit >= 13:
        assert len({s.situation.blocking and s.situation.blocking.label for s in picked}) == 13


def test_pose_noise_changes_the_poses_only_and_keeps_stamps_and_sensor_seeds():
    facing = failure_samples(noise=PoseNoise(robot_yaw=0.0))
    for a, b in zip(failure_samples(), facing, strict=True):
        assert (a.place, a.stamp, a.noise_seed) == (b.place, b.stamp, b.noise_seed)
        assert a.situation.concepts == b.situation.concepts and b.situation.robot.yaw == 0.0
    still = training_samples(noise=PoseNoise(robot_position=0.0))
    assert {(s.situation.robot.x, s.situation.robot.y) for s in still} == {(0.0, 0.0)}
    assert [s.situation.concepts for s in still] == [
        s.situation.concepts for s in training_samples()
    ]


def test_failures_may_all_be_recorded_at_one_entrance_with_nothing_else_changed():
    west = failure_samples(entrances=("west",))
    assert {s.place for s in west} == {Place.WEST}
    for a, b in zip(failure_samples(), west, strict=True):
        assert (a.situation, a.stamp, a.noise_seed) == (b.situation, b.stamp, b.noise_seed)
    with pytest.raises(ValueError, match="entrances"):
        failure_samples(entrances=("empty",))
    with pytest.raises(ValueError, match="entrances"):
        failure_samples(entrances=())


def test_redrawn_poses_keep_the_scene_and_stay_within_the_noise_of_the_nominal_ones():
    import numpy as np

    layout, rng = Layout(), np.random.default_rng(3)
    for planned in failure_samples()[1000:1060] + training_samples()[::60]:
        before = planned.situation
        after = redraw_poses(before, rng)
        assert (after.index, after.label) == (before.index, before.label)
        assert after.robot != before.robot
        assert max(abs(after.robot.x), abs(after.robot.y)) <= POSITION_NOISE
        assert abs(after.robot.yaw) <= ORIENTATION_NOISE
        for placed in after.placed:
            x, y = layout.nominal(placed.concept.distance, placed.concept.location)
            assert max(abs(placed.pose.x - x), abs(placed.pose.y - y)) <= POSITION_NOISE
            assert abs(placed.pose.yaw) <= ORIENTATION_NOISE
    still = redraw_poses(failure_samples()[1000].situation, rng, noise=PoseNoise(robot_yaw=0))
    assert still.robot.yaw == 0.0
