"""The situation plan has the split of SPEC 9 and the scene rules of thesis 3.6."""

from collections import Counter

import numpy as np
import pytest

from rs_exp.situations import Layout, PoseNoise, build_situations
from rs_util.concepts import BLOCKING_POSITION, NOTHING


def test_there_are_2340_situations_780_of_them_without_distractors():
    situations = build_situations()
    assert len(situations) == 2340
    plain = [s for s in situations if not s.has_distractors]
    assert len(plain) == 780
    configurations = Counter(
        (s.blocking.type, s.blocking.colour) if s.blocking else None for s in plain
    )
    assert len(configurations) == 13 and set(configurations.values()) == {60}


def test_each_configuration_has_120_situations_with_distractors():
    with_distractors = [s for s in build_situations() if s.has_distractors]
    configurations = Counter(
        (s.blocking.type, s.blocking.colour) if s.blocking else None for s in with_distractors
    )
    assert len(configurations) == 13 and set(configurations.values()) == {120}


def test_a_scene_has_at_most_one_concept_per_type_and_one_per_position():
    for situation in build_situations():
        types = [c.type for c in situation.concepts]
        positions = [(c.distance, c.location) for c in situation.concepts]
        assert len(types) == len(set(types)) <= 3
        assert len(positions) == len(set(positions))
        assert sum(p == BLOCKING_POSITION for p in positions) <= 1


def test_poses_carry_the_thesis_noise_around_the_nominal_positions():
    layout = Layout()
    for situation in build_situations()[::7]:
        assert abs(situation.robot.x) <= 0.25 and abs(situation.robot.y) <= 0.25
        for placed in situation.placed:
            x, y = layout.nominal(placed.concept.distance, placed.concept.location)
            assert abs(placed.pose.x - x) <= 0.25 and abs(placed.pose.y - y) <= 0.25
            assert abs(placed.pose.yaw) <= 0.5


def test_the_plan_is_deterministic_and_labels_are_sorted_scene_symbols():
    a, b = build_situations(seed=1), build_situations(seed=1)
    assert [s.label for s in a] == [s.label for s in b]
    assert a[0].label == NOTHING
    for situation in a[::11]:
        symbols = situation.label.split(" ")
        assert symbols == sorted(symbols) or symbols == [NOTHING]
    other = build_situations(seed=2)
    assert np.mean([s.label == t.label for s, t in zip(other, a, strict=True)]) < 1


def test_each_distractor_scene_is_recorded_twice_with_its_own_noise():
    with_distractors = [s for s in build_situations() if s.has_distractors]
    for first, second in zip(with_distractors[::2], with_distractors[1::2], strict=True):
        assert first.label == second.label
        assert first.placed[0].pose != second.placed[0].pose


def test_the_full_scenes_number_about_what_the_thesis_counts():
    # The thesis counts 741 states in scenario 3; 60 uniform draws of distractor sets per
    # configuration give 13 x (1 + about 56).
    assert 700 <= len({s.label for s in build_situations()}) <= 780


def test_the_default_pose_noise_is_the_thesis_on_the_robot_and_the_concepts():
    assert PoseNoise().to_dict() == {
        "robot_position": 0.25,
        "robot_yaw": 0.5,
        "concept_position": 0.25,
        "concept_yaw": 0.5,
    }
    assert build_situations(noise=PoseNoise()) == build_situations()


def test_a_robot_without_heading_noise_sees_the_same_scenes_from_the_same_positions():
    noisy, facing = build_situations(), build_situations(noise=PoseNoise(robot_yaw=0))
    assert {abs(s.robot.yaw) for s in facing} == {0.0}
    for a, b in zip(noisy, facing, strict=True):
        assert a.label == b.label and a.concepts == b.concepts
        assert (a.robot.x, a.robot.y) == (b.robot.x, b.robot.y)


def test_each_width_scales_only_its_own_poses():
    base = build_situations()
    still = build_situations(noise=PoseNoise(concept_position=0, concept_yaw=0))
    layout = Layout()
    for a, b in zip(base[::5], still[::5], strict=True):
        assert a.robot == b.robot
        for placed in b.placed:
            assert (placed.pose.x, placed.pose.y) == layout.nominal(
                placed.concept.distance, placed.concept.location
            )
            assert placed.pose.yaw == 0.0


@pytest.mark.parametrize(
    "settings",
    [
        {"robot_yaw": -0.1},
        {"robot_yaw": float("inf")},
        {"robot_heading": 0.0},
        {"concept_yaw": "0.5"},
    ],
)
def test_impossible_pose_noise_is_refused_with_its_name(settings):
    with pytest.raises(ValueError, match="pose noise"):
        PoseNoise.from_settings(settings)
