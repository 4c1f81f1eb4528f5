"""Bad input to perception's Python API: a `ValueError` whose one-line message names the field.

A camera pose that is not a rigid transform, a depth image without one usable pixel and an
inconsistent configuration are refused before the core runs; the node drops a frame whose
depth lies outside the filter's range (`depth_problem`), which the library itself accepts.
"""

import numpy as np
import pytest

from rs_symbol_grounding.config import ConfigError, PerceptionConfig, load_config
from rs_symbol_grounding.perception import (
    DepthImageError,
    DepthProblem,
    Intrinsics,
    depth_problem,
    segment,
)

H, W = 60, 80
K = Intrinsics(fx=70.0, fy=70.0, cx=W / 2, cy=H / 2)
GREY = np.full((H, W, 3), 128, np.uint8)


def depth(value=2.0):
    return np.full((H, W), value, np.float32)


def pose(rotation=None, translation=(0.0, 0.0, 1.2), last=(0.0, 0.0, 0.0, 1.0)):
    matrix = np.eye(4)
    if rotation is not None:
        matrix[:3, :3] = rotation
    matrix[:3, 3] = translation
    matrix[3] = last
    return matrix


POSES = {
    "scaled": (pose(2.0 * np.eye(3)), "not a rigid transform"),
    "sheared": (pose(np.array([[1, 0.5, 0], [0, 1, 0], [0, 0, 1]])), "not a rigid transform"),
    "mirrored": (pose(np.diag([1.0, 1.0, -1.0])), "det R = -1"),
    "zero": (pose(np.zeros((3, 3))), "not a rigid transform"),
    "projective": (pose(last=(0.0, 0.0, 1.0, 1.0)), "last row"),
    "not_finite": (pose(translation=(np.nan, 0.0, 0.0)), "finite 4 x 4"),
    "three_by_three": (np.eye(3), "finite 4 x 4"),
}


@pytest.mark.parametrize("case", POSES)
def test_a_camera_pose_that_is_not_rigid_is_refused(case):
    camera_pose, words = POSES[case]
    with pytest.raises(ValueError, match="camera_pose") as error:
        segment(depth(), GREY, K, camera_pose=camera_pose)
    assert words in str(error.value) and "\n" not in str(error.value)


DEPTHS = {
    "all_negative": (depth(-3.0), DepthProblem.NOT_POSITIVE),
    "all_zero": (depth(0.0), DepthProblem.NOT_POSITIVE),
    "all_infinite": (depth(np.inf), DepthProblem.NOT_FINITE),
    "all_nan": (depth(np.nan), DepthProblem.NOT_FINITE),
    "negative_or_nan": (
        np.where(np.eye(H, W) > 0, np.nan, -1.0).astype(np.float32),
        DepthProblem.NOT_POSITIVE,
    ),
}


@pytest.mark.parametrize("case", DEPTHS)
def test_a_depth_image_without_a_usable_pixel_is_refused_with_its_reason(case):
    image, problem = DEPTHS[case]
    with pytest.raises(DepthImageError, match="no valid pixel") as error:
        segment(image, GREY, K)
    assert error.value.problem is problem


@pytest.mark.parametrize("value", [1e30, 100.0, 0.1])
def test_depth_outside_the_filter_range_is_a_problem_for_the_node(value):
    assert depth_problem(depth(value), PerceptionConfig()) is DepthProblem.OUT_OF_RANGE
    assert depth_problem(depth(2.0), PerceptionConfig()) is None


CONFIGS = {
    "neighbours_zero": ({"segmentation.neighbours": 0}, "segmentation.neighbours"),
    "window_one": ({"segmentation.window": 1}, "segmentation.window"),
    "window_even": ({"segmentation.window": 8}, "segmentation.window' must be odd"),
    "knn_zero": ({"templates.neighbours": 0}, "templates.neighbours"),
    "min_above_max": ({"filter.min_depth": 5.0, "filter.max_depth": 1.0}, "filter.max_depth"),
    "negative_min_depth": ({"filter.min_depth": -1.0}, "filter.min_depth"),
    "stride_zero": ({"filter.stride": 0}, "filter.stride"),
    "bandwidth_zero": ({"templates.bandwidth": 0.0}, "templates.bandwidth"),
    "iterations_zero": ({"features.max_iterations": 0}, "features.max_iterations"),
    "iterations_beyond_the_limit": (
        {"features.max_iterations": 2**31 - 1},
        "'features.max_iterations' must be at most 100000",
    ),
    "negative_instances": ({"templates.max_instances": -1}, "templates.max_instances"),
}


@pytest.mark.parametrize("case", CONFIGS)
def test_an_inconsistent_configuration_is_refused_naming_the_key(case):
    overrides, key = CONFIGS[case]
    with pytest.raises(ConfigError, match=key) as error:
        load_config(overrides=overrides)
    assert "\n" not in str(error.value)
