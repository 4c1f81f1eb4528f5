"""The simulator builds the planned failure situations of the dataset (thesis 3.8)."""

import dataclasses
import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # without devel/setup.bash

from en_sim import Entrance, Layout, SimConfig, Simulator, load_config  # noqa: E402
from en_sim.situation_scene import scene_from_situation  # noqa: E402
from rs_exp.situations import Layout as PlannedLayout  # noqa: E402
from rs_exp.situations import build_situations  # noqa: E402

LAYOUT = Layout(SimConfig().arena, SimConfig().layout)


def test_the_situation_plan_and_the_simulator_share_the_layout_of_figure_3_5():
    planned = dataclasses.asdict(PlannedLayout())
    simulated = dataclasses.asdict(SimConfig().layout)
    assert planned == {key: simulated[key] for key in planned}


def test_every_planned_situation_becomes_a_valid_scene():
    situations = build_situations()
    scenes = [scene_from_situation(s, LAYOUT, Entrance(s.index % 3)) for s in situations]
    assert len(scenes) == 2340
    assert sum(len(scene.objects) for scene in scenes) == sum(len(s.concepts) for s in situations)


@pytest.mark.parametrize("entrance", list(Entrance))
def test_a_situations_poses_are_kept_relative_to_the_entrance_stand_pose(entrance):
    situation = next(s for s in build_situations() if s.blocking and s.has_distractors)
    scene = scene_from_situation(situation, LAYOUT, entrance)
    stand = LAYOUT.stand_pose(entrance)
    for planned, placed in zip(situation.placed, scene.objects, strict=True):
        assert placed.concept == planned.concept  # with its location and distance
        dx, dy = placed.pose.x - stand.x, placed.pose.y - stand.y
        c, s = math.cos(stand.yaw), math.sin(stand.yaw)
        assert (c * dx + s * dy, -s * dx + c * dy) == pytest.approx(
            (planned.pose.x, planned.pose.y), abs=1e-9
        )
    assert scene.robot.x - stand.x == pytest.approx(
        math.cos(stand.yaw) * situation.robot.x - math.sin(stand.yaw) * situation.robot.y
    )


def test_the_blocking_concept_of_a_situation_is_seen_where_its_pose_projects():
    situation = next(s for s in build_situations() if s.blocking and not s.has_distractors)
    config = load_config(overrides={"camera.shadows": False})
    with Simulator(config) as sim:
        sim.build(scene_from_situation(situation, LAYOUT, Entrance.SOUTH))
        frame = sim.render()
        name = situation.blocking.type.value
        body, pose = sim.obstacles[name].body, sim.object_poses()[name]
    seen = frame.labels == body
    assert seen.sum() > 2000
    u, _ = frame.info.project(frame.world_to_optical(np.array([[pose.x, pose.y, 0.2]])))[0]
    columns = np.nonzero(seen.any(axis=0))[0]
    assert columns.min() <= u <= columns.max()
