"""The top RGBD camera: metric depth, intrinsics, noise and determinism."""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # without devel/setup.bash

from en_sim import (  # noqa: E402
    ArenaMode,
    Concept,
    Pose2D,
    Scene,
    SceneObject,
    Simulator,
    load_config,
    metric_depth,
)

NOISELESS = load_config(overrides={"camera.depth_noise_k": 0.0})


def box_ahead(distance: float) -> Scene:
    """The empty place with a box whose front face is `distance` m ahead of the robot."""
    box = SceneObject(Concept("box", "green"), Pose2D(distance + 0.25, 0.0, 0.0))
    return Scene((box,), Pose2D(0.0, 0.0, 0.0), ArenaMode.EMPTY)


def depth_at(frame, world_point):
    """The optical z of a world point and the depth image at the pixel it projects to."""
    optical = frame.world_to_optical(np.asarray([world_point]))
    u, v = np.round(frame.info.project(optical)[0]).astype(int)
    return float(optical[0, 2]), float(frame.depth[v, u])


@pytest.mark.parametrize("distance", [1.5, 2.5, 3.5])
def test_depth_of_a_box_face_at_a_known_distance_is_right_within_5_mm(distance):
    with Simulator(NOISELESS) as sim:
        sim.build(box_ahead(distance))
        frame = sim.render()
    expected, measured = depth_at(frame, (distance, 0.0, 0.4))
    assert measured == pytest.approx(expected, abs=0.005)


def test_depth_noise_grows_with_the_square_of_the_distance_as_configured():
    config = load_config(overrides={"camera.depth_noise_k": 0.01})
    with Simulator(config, seed=4) as noisy, Simulator(NOISELESS) as clean:
        for sim in (noisy, clean):
            sim.build(box_ahead(2.0))
        difference = noisy.render().depth - clean.render().depth
        face = clean.render().depth
    patch = np.isfinite(difference) & (np.abs(face - np.nanmedian(face)) < 0.3)
    errors = difference[patch] / face[patch] ** 2
    assert abs(errors.mean()) < 0.001
    assert errors.std() == pytest.approx(0.01, rel=0.1)


def test_metric_depth_inverts_the_opengl_depth_buffer():
    near, far = 0.05, 25.0
    z = np.array([0.5, 1.0, 2.5, 4.5, 10.0])
    buffer = (far - far * near / z) / (far - near)
    assert metric_depth(buffer, near, far) == pytest.approx(z, rel=1e-5)


def test_depth_outside_the_sensor_range_or_on_the_background_is_nan():
    short_range = load_config(overrides={"camera.depth_noise_k": 0.0, "camera.min_depth": 3.5})
    with Simulator(short_range) as sim:
        sim.build(box_ahead(2.0))  # nearer than the minimum
        near = sim.render()
        sim.build(box_ahead(5.0))  # beyond the 4.5 m maximum
        far = sim.render()
    for frame in (near, far):
        assert np.isnan(frame.depth).all()
        assert (frame.labels >= 0).any()  # the box is in view, the sensor just cannot range it
    with Simulator(NOISELESS) as sim:
        sim.build(box_ahead(2.0))
        frame = sim.render()
    assert np.isnan(frame.depth[frame.labels < 0]).all()
    assert np.isfinite(frame.depth[frame.labels >= 0]).all()


def test_camera_info_matches_a_kinect_like_sensor():
    with Simulator() as sim:
        sim.build(box_ahead(2.0))
        frame = sim.render()
    info = frame.info
    assert (info.width, info.height) == (640, 480) == frame.depth.shape[::-1]
    assert frame.rgb.shape == (480, 640, 3) and frame.rgb.dtype == np.uint8
    assert frame.depth.dtype == np.float32
    fov = np.degrees(2 * np.arctan(info.width / 2 / info.K[0]))
    assert 57.0 < fov < 60.0
    assert info.P[:3] == info.K[:3] and info.D == (0.0,) * 5
    assert info.frame_id == "top_camera_rgb_optical_frame"


def test_rendering_is_deterministic_for_a_seed():
    frames = []
    for seed in (7, 7, 8):
        with Simulator(seed=seed) as sim:
            sim.build(box_ahead(2.0))
            frames.append(sim.render())
    same, other = frames[1], frames[2]
    assert np.array_equal(frames[0].rgb, same.rgb)
    assert np.array_equal(frames[0].depth, same.depth, equal_nan=True)
    assert np.array_equal(frames[0].rgb, other.rgb)  # colour has no noise
    assert not np.array_equal(frames[0].depth, other.depth, equal_nan=True)


def test_a_scene_built_with_a_seed_renders_the_same_whatever_came_before():
    with Simulator(seed=1) as fresh:
        fresh.build(box_ahead(2.0), seed=42)
        first = fresh.render()
    with Simulator(seed=2) as used:
        used.build(box_ahead(3.0))
        used.render()
        used.build(box_ahead(2.0), seed=42)
        again = used.render()
    assert np.array_equal(first.depth, again.depth, equal_nan=True)


def test_moving_the_principal_point_shifts_the_image_by_as_many_pixels():
    centroids = []
    for cx, cy in [(319.5, 239.5), (289.5, 259.5)]:
        config = load_config(overrides={"camera.cx": cx, "camera.cy": cy, "camera.shadows": False})
        with Simulator(config) as sim:
            sim.build(box_ahead(2.0))
            frame = sim.render()
            rows, columns = np.nonzero(frame.labels == sim.obstacles["box"].body)
        centroids.append((columns.mean(), rows.mean()))
    (u0, v0), (u1, v1) = centroids
    assert (u1 - u0, v1 - v0) == pytest.approx((-30.0, 20.0), abs=0.5)
