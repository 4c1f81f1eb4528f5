"""The bound PCL core through rs_symbol_grounding.perception, on synthetic depth images."""

import numpy as np
import pytest

from rs_symbol_grounding import _core
from rs_symbol_grounding.config import load_config
from rs_symbol_grounding.perception import (
    FEATURE_NAMES,
    Intrinsics,
    extract_features,
    nominal_camera_pose,
    segment,
)

K = Intrinsics(fx=285.0, fy=285.0, cx=159.5, cy=119.5)
H, W = 240, 320
CONFIG = load_config(
    overrides={
        "filter.stride": 1,
        "filter.floor_tolerance": 0.0,
        "segmentation.min_cluster_pixels": 100,
    }
)


def rays():
    v, u = np.mgrid[0:H, 0:W]
    return (u - K.cx) / K.fx, (v - K.cy) / K.fy


def plane_depth(z=2.0):
    x, y = rays()
    return np.where((abs(x) < 0.4) & (abs(y) < 0.3), z, np.nan).astype(np.float32)


def sphere_depth(centre=(0.0, 0.0, 2.0), radius=0.3):
    x, y = rays()
    c = np.asarray(centre)
    a = x * x + y * y + 1
    b = -2 * (x * c[0] + y * c[1] + c[2])
    disc = b * b - 4 * a * (c @ c - radius**2)
    with np.errstate(invalid="ignore"):
        return np.where(disc >= 0, (-b - np.sqrt(disc)) / (2 * a), np.nan).astype(np.float32)


def grey(value=200):
    return np.full((H, W, 3), value, np.uint8)


OPTICAL = np.eye(4)
"""A camera pose that makes the optical frame the reference frame."""


def turned(yaw):
    """The nominal mounting on a robot turned by `yaw` (radians, to the left)."""
    c, s = np.cos(yaw), np.sin(yaw)
    turn = np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    return turn @ nominal_camera_pose()


def test_a_plane_is_one_surface_that_the_plane_model_explains():
    surfaces = segment(plane_depth(), grey(), K, CONFIG, camera_pose=OPTICAL)
    assert len(surfaces) == 1
    features = dict(zip(FEATURE_NAMES, surfaces[0].features, strict=True))
    assert features["plane_ratio"] > 0.95
    assert features["normal_z"] == pytest.approx(-1.0, abs=1e-3)
    assert features["centroid_z"] == pytest.approx(2.0, abs=1e-3)


def test_without_a_camera_pose_centroids_are_in_the_frame_of_the_nominal_mounting():
    # 2 m along the optical axis of a camera 1.19 m up, pitched 10 degrees down.
    (surface,) = segment(plane_depth(), grey(), K, CONFIG)
    x, y, z = surface.features[20:23]
    pitch = np.radians(10.0)
    assert x == pytest.approx(2.0 * np.cos(pitch), abs=1e-2)
    assert y == pytest.approx(0.0, abs=1e-2)
    assert z == pytest.approx(1.19 - 2.0 * np.sin(pitch), abs=1e-2)


def test_a_sphere_seen_with_the_robot_turned_has_the_same_centroid_in_the_reference_frame():
    centre = np.array([2.2, 0.4, 0.8, 1.0])  # reference frame: ahead, a little left, low
    centroids, in_image = [], []
    for yaw in (0.0, 0.3, -0.25):
        pose = turned(yaw)
        in_camera = np.linalg.inv(pose) @ centre
        depth = sphere_depth(centre=tuple(in_camera[:3]), radius=0.25)
        (surface,) = segment(depth, grey(), K, CONFIG, camera_pose=pose)
        (optical,) = segment(depth, grey(), K, CONFIG, camera_pose=OPTICAL)
        centroids.append(surface.features[20:23])
        in_image.append(optical.features[20])
    # The camera turns about a vertical axis through itself and sees the same cap, which
    # moves across the image by more than half a metre; in the reference frame it stays
    # put up to the pixel grid.
    assert np.ptp(in_image) > 0.5
    assert np.ptp(centroids, axis=0) == pytest.approx(np.zeros(3), abs=0.04)
    assert centroids[0][1] > 0.3  # on the left, whatever the image column


def test_points_beyond_the_forward_limit_of_the_reference_frame_are_dropped():
    far = load_config(
        overrides={
            "filter.stride": 1,
            "filter.floor_tolerance": 0.0,
            "segmentation.min_cluster_pixels": 100,
            "filter.max_forward": 1.5,
        }
    )
    assert segment(plane_depth(2.0), grey(), K, far) == []
    assert len(segment(plane_depth(1.2), grey(), K, far)) == 1


def test_a_camera_pose_that_is_not_a_4_by_4_transform_is_refused():
    with pytest.raises(ValueError, match="camera_pose"):
        segment(plane_depth(), grey(), K, CONFIG, camera_pose=np.eye(3))


def test_a_sphere_is_explained_best_by_the_sphere_model():
    surfaces = segment(sphere_depth(), grey(), K, CONFIG)
    largest = max(surfaces, key=lambda s: len(s.pixels))
    features = dict(zip(FEATURE_NAMES, largest.features, strict=True))
    assert features["sphere_ratio"] > 0.9
    assert features["sphere_ratio"] > features["plane_ratio"]


def test_surface_pixels_index_the_full_image_at_any_stride():
    depth = plane_depth()
    for stride in (1, 2, 3):
        config = load_config(
            overrides={
                "filter.stride": stride,
                "filter.floor_tolerance": 0.0,
                "segmentation.min_cluster_pixels": 100,
            }
        )
        (surface,) = segment(depth, grey(), K, config)
        assert np.isfinite(depth.ravel()[surface.pixels]).all()


def test_colour_histograms_sum_to_one_per_channel():
    rgb = np.random.default_rng(0).integers(0, 256, (H, W, 3), dtype=np.uint8)
    features = extract_features(plane_depth(), rgb, K, CONFIG)
    assert features.shape == (1, 28) and features.dtype == np.float32
    for channel in range(3):
        assert features[0, 8 + 4 * channel : 12 + 4 * channel].sum() == pytest.approx(1.0)


def test_features_are_the_same_on_every_run():
    depth = plane_depth() + np.random.default_rng(1).normal(0, 0.005, (H, W)).astype(np.float32)
    first = extract_features(depth, grey(), K, CONFIG)
    assert np.array_equal(first, extract_features(depth, grey(), K, CONFIG))


def test_the_floor_is_removed_by_the_pre_filter():
    # A horizontal plane 1.19 m below a camera pitched 10 degrees down.
    x, y = rays()
    pitch = np.radians(10.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        z = 1.19 / (y * np.cos(pitch) + np.sin(pitch))
    depth = np.where((z > 0.5) & (z < 4.5), z, np.nan).astype(np.float32)
    assert len(segment(depth, grey(), K, CONFIG)) >= 1
    floor_removed = load_config(overrides={"filter.stride": 1})
    assert segment(depth, grey(), K, floor_removed) == []
    # Turned, the camera sees the same floor: the reference frame's floor is z = 0.
    assert segment(depth, grey(), K, floor_removed, camera_pose=turned(0.4)) == []
    # Mounted 0.5 m higher, the same plane is 0.5 m above the reference frame's floor.
    raised = turned(0.4)
    raised[2, 3] += 0.5
    assert len(segment(depth, grey(), K, floor_removed, camera_pose=raised)) >= 1


@pytest.mark.parametrize(
    "depth, rgb, message",
    [
        (np.zeros((0, 0), np.float32), np.zeros((0, 0, 3), np.uint8), "empty depth image"),
        (np.full((H, W), np.nan, np.float32), grey(), "no valid"),
        (plane_depth(), np.zeros((H // 2, W, 3), np.uint8), "colour image is 120x320"),
        (plane_depth().astype(np.float64), grey(), "float32"),
        (plane_depth(), np.zeros((H, W), np.uint8), "H x W x 3"),
        (plane_depth(), np.zeros((H, W, 4), np.uint8), "H x W x 3"),
        (plane_depth(), grey().astype(np.float32), "uint8"),
    ],
)
def test_bad_input_raises_a_value_error_naming_the_problem(depth, rgb, message):
    with pytest.raises(ValueError, match=message):
        segment(depth, rgb, K, CONFIG)


def test_the_core_itself_raises_value_error_for_mismatched_images():
    config = _core._PerceptionConfig()
    with pytest.raises(ValueError, match="colour image is 120x320 but depth image is 240x320"):
        _core._perceive(
            depth=plane_depth(),
            rgb=np.zeros((H // 2, W, 3), np.uint8),
            intrinsics=_core._Intrinsics(),
            config=config,
            camera_pose=np.eye(4),
        )


def test_intrinsics_come_from_a_camera_info():
    class Info:
        K = (570.3, 0.0, 319.5, 0.0, 570.3, 239.5, 0.0, 0.0, 1.0)

    assert Intrinsics.from_camera_info(Info()) == Intrinsics(570.3, 570.3, 319.5, 239.5)
    assert Intrinsics.coerce((1, 2, 3, 4)) == Intrinsics(1.0, 2.0, 3.0, 4.0)
