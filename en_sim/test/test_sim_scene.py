"""Building scenes: the arena of figure 3.5, the empty place, ground truth and bad names."""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # without devel/setup.bash

from en_sim import (  # noqa: E402
    ArenaMode,
    Colour,
    Concept,
    Distance,
    Entrance,
    Layout,
    Location,
    Pose2D,
    Scene,
    SceneObject,
    SimConfig,
    Simulator,
    load_config,
)
from rs_util.concepts import VocabularyError  # noqa: E402

FAST = load_config(overrides={"camera.shadows": False})
"""Shadows change colours only; these tests look at geometry."""

VISIBLE_HEIGHT = {"box": 0.25, "ball": 0.2, "person": 1.16}
"""Height of a point on each model's axis that the top camera sees (box and ball centres,
the person's chest)."""
DEPTH_OF_BODY = {"box": 0.36, "ball": 0.2, "person": 0.15}
"""How far in front of that point the visible surface may be (half-diagonal, radius, chest)."""


LAYOUT = Layout(SimConfig().arena, SimConfig().layout)
SIX = [(location, distance) for distance in Distance for location in Location]


def jitter(rng, pose, yaw_noise=0.5):
    """The thesis's noise (3.8): +-0.25 m in x and y, +-0.5 rad in yaw."""
    return Pose2D(
        pose.x + rng.uniform(-0.25, 0.25),
        pose.y + rng.uniform(-0.25, 0.25),
        pose.yaw + rng.uniform(-yaw_noise, yaw_noise),
    )


def seen_where_projected(frame, name, pose, body):
    """Whether `body` is at the pixel its pose projects to, at about the right depth; None
    when that pixel is out of the image."""
    point = frame.world_to_optical(np.array([[pose.x, pose.y, VISIBLE_HEIGHT[name]]]))
    u, v = np.round(frame.info.project(point)[0]).astype(int)
    if not (0 <= u < frame.info.width and 0 <= v < frame.info.height):
        return None
    expected, measured = point[0, 2], frame.depth[v, u]
    near_enough = expected - DEPTH_OF_BODY[name] - 0.05 < measured < expected + 0.05
    return bool(frame.labels[v, u] == body and near_enough)


@pytest.mark.parametrize("mode", [ArenaMode.ARENA, ArenaMode.EMPTY])
def test_every_object_alone_at_any_noisy_position_is_seen_where_its_pose_projects(mode):
    rng = np.random.default_rng(5)
    checked, total = 0, 0
    with Simulator(FAST, seed=1) as sim:
        for kind in ("box", "ball", "person"):
            for index, (location, distance) in enumerate(SIX):
                entrance = Entrance(index % 3)
                stand = LAYOUT.stand_pose(entrance) if mode is ArenaMode.ARENA else Pose2D(0, 0)
                pose = jitter(rng, LAYOUT.concept_position(location, distance, stand))
                colour = list(Colour)[rng.integers(4)]
                obstacle = SceneObject(Concept(kind, colour), pose)
                sim.build(Scene((obstacle,), jitter(rng, stand), mode))
                seen = seen_where_projected(
                    sim.render(), kind, sim.object_poses()[kind], sim.obstacles[kind].body
                )
                total += 1
                if seen is not None:  # the robot's +-0.5 rad may turn it out of view
                    checked += 1
                    assert seen, f"{kind} at {location.value}-{distance.value} not seen"
    print(f"{checked} of {total} objects in view")
    assert checked >= total // 2


@pytest.mark.parametrize("entrance", list(Entrance))
def test_every_object_of_a_full_scene_is_seen_where_its_pose_projects(entrance):
    """Three objects in three different columns, so that none hides another."""
    rng = np.random.default_rng(20 + entrance)
    stand = LAYOUT.stand_pose(entrance)
    with Simulator(FAST, seed=2) as sim:
        for _ in range(2):
            locations = [list(Location)[i] for i in rng.permutation(3)]
            colours = [list(Colour)[i] for i in rng.permutation(4)[:3]]
            objects = []
            for kind, location, colour in zip(
                ("box", "ball", "person"), locations, colours, strict=True
            ):
                distance = list(Distance)[rng.integers(2)]
                pose = jitter(rng, LAYOUT.concept_position(location, distance, stand))
                objects.append(SceneObject(Concept(kind, colour), pose))
            sim.build(Scene(tuple(objects), jitter(rng, stand, yaw_noise=0.1)))
            frame, poses = sim.render(), sim.object_poses()
            for name, pose in poses.items():
                assert seen_where_projected(frame, name, pose, sim.obstacles[name].body), name


def test_the_empty_place_shows_only_the_objects():
    scene = Scene(
        (SceneObject(Concept("ball", "blue"), Pose2D(2.0, 0.0)),), Pose2D(0.0, 0.0, 0.0), "empty"
    )
    with Simulator() as sim:
        sim.build(scene)
        frame = sim.render()
        ball = sim.obstacles["ball"].body
    seen = set(np.unique(frame.labels)) - {-1}
    assert seen == {ball}
    assert (frame.rgb[frame.labels < 0] == 255).all()


def test_in_the_arena_the_robot_sees_floor_wall_and_the_door_opening():
    with Simulator(FAST) as sim:
        stand = sim.layout.stand_pose(Entrance.SOUTH)
        sim.build(Scene((), stand))
        frame = sim.render()
        names = sim.body_names
    seen = np.vectorize(lambda body: names.get(body, "nothing"))(frame.labels)
    # Floor at the bottom of the image, the wall 3.6 m ahead above it, the door in between.
    assert (seen[-1] == "floor").all() and np.isfinite(frame.depth[-1]).all()
    assert (seen[150, :100] == "wall").all()
    assert np.nanmedian(frame.depth[150, :100]) == pytest.approx(3.6, abs=0.3)
    # Through the door, the room's far wall is out of range: no depth in the middle.
    assert (seen[200, 300:340] == "wall").all() and np.isnan(frame.depth[200, 300:340]).all()


def test_the_blocking_position_lies_nearby_in_the_middle_between_robot_and_entrance():
    with Simulator() as sim:
        layout = sim.layout
    for entrance in Entrance:
        stand, door = layout.stand_pose(entrance), layout.entrance_frame(entrance)
        block = layout.blocking_position(entrance)
        to_door = np.array([door.x - stand.x, door.y - stand.y])
        to_block = np.array([block.x - stand.x, block.y - stand.y])
        assert np.cross(to_door, to_block) == pytest.approx(0.0, abs=1e-9)
        assert 0.0 < to_block @ to_door / (to_door @ to_door) < 1.0
        left = layout.concept_position(Location.LEFT, Distance.NEARBY, stand)
        heading = np.array([np.cos(stand.yaw), np.sin(stand.yaw)])
        assert np.cross(heading, [left.x - stand.x, left.y - stand.y]) > 0.0


@pytest.mark.parametrize(
    "kind, colour, named",
    [("chair", "red", "chair"), ("ball", "purple", "purple"), ("ball", None, "needs a colour")],
)
def test_a_scene_object_of_an_unknown_word_or_without_a_colour_is_refused_naming_it(
    kind, colour, named
):
    with pytest.raises(VocabularyError, match=named) as error:
        SceneObject(Concept(kind, colour), Pose2D(1.0, 0.0))
    assert "known:" in str(error.value)


def test_a_scene_object_is_its_concept_at_its_pose():
    ball = Concept("ball", "red", "left", "nearby")
    placed = SceneObject(ball, Pose2D(1.0, 0.5, 0.1))
    assert (placed.type, placed.colour, placed.name) == ("ball", "red", "ball")
    assert placed.concept.label == "nearby-left-red-ball" and placed.pose.y == 0.5
    with pytest.raises(ValueError, match="unknown arena mode 'upstairs'"):
        Scene((placed,), mode="upstairs")


def test_scene_object_names_must_be_unique():
    ball = SceneObject(Concept("ball", "red"), Pose2D(1.0, 0.0))
    with pytest.raises(ValueError, match="ball"):
        Scene((ball, ball))


def test_overlapping_objects_are_reported_with_their_depth():
    apart = (
        SceneObject(Concept("box", "red"), Pose2D(2.0, 0.0)),
        SceneObject(Concept("ball", "blue"), Pose2D(2.0, 1.0)),
    )
    into = (
        SceneObject(Concept("box", "red"), Pose2D(2.0, 0.0)),
        SceneObject(Concept("ball", "blue"), Pose2D(2.0, 0.35)),
    )
    with Simulator() as sim:
        sim.build(Scene(apart, mode="empty"))
        assert sim.overlaps() == []
        sim.build(Scene(into, mode="empty"))
        ((first, second, depth),) = sim.overlaps()
    assert {first, second} == {"box", "ball"}
    assert depth == pytest.approx(0.25 + 0.2 - 0.35, abs=0.01)
