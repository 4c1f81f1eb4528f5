"""The 450-value feature vector of thesis 5.1 and the errors for snapshots it cannot read."""

import numpy as np
import pytest

from rs_behavior_recovery.non_symbolic.errors import SnapshotError
from rs_behavior_recovery.non_symbolic.features import (
    N_FEATURES,
    EmptyArea,
    FeatureConfig,
    as_feature_vector,
    feature_slices,
    snapshot_features,
)

H, W = 48, 63  # not divisible by 3 in width: areas differ by at most one column


def snapshot(seed=0, height=H, width=W):
    rng = np.random.default_rng(seed)
    colour = rng.integers(0, 256, (height, width, 3), dtype=np.uint8)
    depth = rng.uniform(0.3, 6.0, (height, width)).astype(np.float32)
    return colour, depth


def histograms(vector):
    return {key: vector[where] for key, where in feature_slices().items()}


# -- properties ------------------------------------------------------------------------------
def test_the_vector_has_450_values_in_nine_areas_of_one_depth_and_three_colour_histograms():
    vector = snapshot_features(*snapshot())
    assert N_FEATURES == 450 and vector.shape == (450,) and vector.dtype == np.float64
    assert len(feature_slices()) == 9 * 4
    assert sorted(s.start for s in feature_slices().values()) == sorted(
        [50 * a for a in range(9)] + [50 * a + 20 + 10 * c for a in range(9) for c in range(3)]
    )


def test_each_histogram_sums_to_one():
    for seed in range(5):
        for (area, channel), values in histograms(snapshot_features(*snapshot(seed))).items():
            assert values.sum() == pytest.approx(1.0), (area, channel)
            assert (values >= 0).all()


def test_a_known_image_gives_known_bins():
    colour = np.zeros((30, 30, 3), dtype=np.uint8)
    depth = np.full((30, 30), 4.9, dtype=np.float32)
    colour[:10, :10] = (255, 0, 128)  # area 0: R bin 9, G bin 0, B bin 128*10//256 = 5
    depth[:10, :10] = 0.3  # area 0: depth bin 1 (0.25-0.5 m)
    depth[20:, 20:] = 12.0  # area 8: beyond 5 m: the last bin
    depth[10:20, 10:15] = 1.0  # area 4: half at bin 4 (1.00-1.25 m)
    h = histograms(snapshot_features(colour, depth))
    assert np.flatnonzero(h[0, "red"]).tolist() == [9]
    assert np.flatnonzero(h[0, "green"]).tolist() == [0]
    assert np.flatnonzero(h[0, "blue"]).tolist() == [5]
    assert np.flatnonzero(h[0, "depth"]).tolist() == [1]
    assert h[8, "depth"][19] == 1.0
    assert h[1, "depth"][19] == 1.0  # 4.9 m is in the last bin, [4.75, 5)
    assert h[4, "depth"][4] == 0.5 and h[4, "depth"][19] == 0.5
    assert h[5, "red"][0] == 1.0


def test_areas_follow_the_row_major_three_by_three_grid():
    colour = np.zeros((9, 9, 3), dtype=np.uint8)
    for a in range(9):
        row, col = divmod(a, 3)
        colour[3 * row : 3 * row + 3, 3 * col : 3 * col + 3, 0] = 26 * a  # R bin = a
    h = histograms(snapshot_features(colour, np.ones((9, 9), np.float32)))
    assert [int(np.argmax(h[a, "red"])) for a in range(9)] == list(range(9))


def test_nan_and_infinite_depths_are_left_out_of_their_area():
    colour, depth = snapshot()
    clean = snapshot_features(colour, depth)
    holed = depth.copy()
    holed[:8, :8] = np.nan
    holed[0, 30] = np.inf
    holed[1, 30] = -np.inf
    vector = snapshot_features(colour, holed)
    h = histograms(vector)
    assert h[0, "depth"].sum() == pytest.approx(1.0) and h[1, "depth"].sum() == pytest.approx(1)
    area0 = depth[:16, :21][np.isfinite(holed[:16, :21])]
    expected = np.bincount(np.minimum((area0 / 0.25).astype(int), 19), minlength=20)
    assert np.allclose(h[0, "depth"], expected / expected.sum())
    assert np.array_equal(vector[feature_slices()[0, "red"]], clean[feature_slices()[0, "red"]])


def test_float64_depth_gives_the_same_vector_as_float32():
    colour, depth = snapshot(2)
    assert np.array_equal(
        snapshot_features(colour, depth), snapshot_features(colour, depth.astype(np.float64))
    )


# -- bad input -------------------------------------------------------------------------------
def test_an_area_without_finite_depth_is_empty_unless_told_to_raise():
    colour, depth = snapshot()
    depth[32:, 42:] = np.nan  # all of area 8
    h = histograms(snapshot_features(colour, depth))
    assert h[8, "depth"].sum() == 0.0 and h[7, "depth"].sum() == pytest.approx(1.0)
    with pytest.raises(SnapshotError, match=r"areas \[8\]") as error:
        snapshot_features(colour, depth, FeatureConfig(empty_area=EmptyArea.RAISE))
    assert error.value.image == "depth" and error.value.shape == (H, W)


@pytest.mark.parametrize("invalid", [np.nan, np.inf])
def test_a_depth_image_without_one_finite_pixel_raises(invalid):
    colour, depth = snapshot()
    depth[:] = invalid
    with pytest.raises(SnapshotError, match="no finite depth pixel"):
        snapshot_features(colour, depth)


def test_a_snapshot_error_survives_pickling_with_its_message():
    import pickle

    error = SnapshotError("bad", "depth", (2, 3), "float32")
    copy = pickle.loads(pickle.dumps(error))
    assert str(copy) == str(error) and copy.image == "depth"


def test_a_negative_depth_raises():
    colour, depth = snapshot()
    depth[3, 3] = -0.1
    with pytest.raises(SnapshotError, match="negative"):
        snapshot_features(colour, depth)


@pytest.mark.parametrize("dtype", [np.uint16, np.int32, np.float16])
def test_depth_of_the_wrong_dtype_raises_naming_it(dtype):
    colour, depth = snapshot()
    with pytest.raises(SnapshotError, match=f"dtype {np.dtype(dtype).name}"):
        snapshot_features(colour, (depth * 1000).astype(dtype))


def test_colour_of_the_wrong_dtype_raises_naming_it():
    colour, depth = snapshot()
    with pytest.raises(SnapshotError, match="uint8 RGB.*dtype float32") as error:
        snapshot_features(colour.astype(np.float32), depth)
    assert error.value.image == "colour"


@pytest.mark.parametrize("shape", [(H, W), (H, W, 4), (H, W, 1), (3, H, W)])
def test_a_colour_image_without_three_channels_raises_with_its_shape(shape):
    _, depth = snapshot()
    with pytest.raises(SnapshotError, match=r"\(H, W, 3\)") as error:
        snapshot_features(np.zeros(shape, np.uint8), depth)
    assert error.value.shape == shape


def test_images_of_different_sizes_raise():
    colour, depth = snapshot()
    with pytest.raises(SnapshotError, match=r"size \(48, 63\).*shape \(47, 63\)"):
        snapshot_features(colour, depth[1:])
    with pytest.raises(SnapshotError, match=r"shape \(H, W\)"):
        snapshot_features(colour, depth[:, :, None])


def test_an_image_smaller_than_the_grid_raises():
    colour, depth = snapshot(height=2, width=5)
    with pytest.raises(SnapshotError, match="at least 3 x 3"):
        snapshot_features(colour, depth)


def test_observations_may_be_vectors_pairs_or_mappings():
    colour, depth = snapshot()
    vector = snapshot_features(colour, depth)
    assert np.array_equal(as_feature_vector((colour, depth)), vector)
    assert np.array_equal(as_feature_vector({"colour": colour, "depth": depth}), vector)
    assert np.array_equal(as_feature_vector({"color": colour, "depth": depth}), vector)
    assert np.array_equal(as_feature_vector(vector.tolist()), vector)
    with pytest.raises(SnapshotError, match=r"450 numbers.*shape \(449,\)"):
        as_feature_vector(vector[:-1])
    with pytest.raises(SnapshotError, match="NaN"):
        as_feature_vector(np.full(450, np.nan))
    with pytest.raises(SnapshotError, match="'colour' and 'depth'"):
        as_feature_vector({"depth": depth})


def test_snapshot_errors_are_value_errors():
    assert issubclass(SnapshotError, ValueError)


_COLOUR = np.zeros((48, 64, 3), np.uint8)
_DEPTH = np.ones((48, 64), np.float32)
BAD_SNAPSHOTS = {
    "depth_of_another_size": (_COLOUR[:10], _DEPTH, "depth: the depth image must have"),
    "colour_not_uint8": (_COLOUR.astype(float), _DEPTH, "colour: the colour image must be uint8"),
    "colour_one_channel": (_COLOUR[..., 0], _DEPTH, "colour: the colour image must have shape"),
    "negative_depth": (_COLOUR, -3 * _DEPTH, "depth: the depth image holds negative depths"),
    "infinite_depth": (_COLOUR, _DEPTH * np.inf, "depth: the depth image has no finite depth"),
    "nan_depth": (_COLOUR, _DEPTH * np.nan, "depth: the depth image has no finite depth"),
    "empty": (_COLOUR[:0], _DEPTH[:0], "at least 3 x 3 pixels"),
}


@pytest.mark.parametrize("case", BAD_SNAPSHOTS)
def test_a_bad_snapshot_is_refused_naming_the_image(case):
    colour, depth, words = BAD_SNAPSHOTS[case]
    with pytest.raises(SnapshotError, match=words) as error:
        snapshot_features(colour, depth)
    assert "\n" not in str(error.value)


def test_a_depth_of_1e30_metres_joins_the_last_bin_instead_of_overflowing():
    features = snapshot_features(_COLOUR, _DEPTH * 1e30)
    assert np.isfinite(features).all()
    np.testing.assert_array_equal(features, snapshot_features(_COLOUR, _DEPTH * 99.0))
