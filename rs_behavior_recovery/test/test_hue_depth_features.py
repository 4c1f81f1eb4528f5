"""The heading-invariant hue x depth features: layout, invariance, refused input."""

import numpy as np
import pytest

from rs_behavior_recovery.methods import method_config
from rs_behavior_recovery.non_symbolic import SnapshotError, snapshot_features
from rs_behavior_recovery.non_symbolic.config import load_non_symbolic_config
from rs_behavior_recovery.non_symbolic.features import FeatureConfig, FeatureSet, as_feature_vector
from rs_behavior_recovery.non_symbolic.hue_depth import HueDepthConfig

HUE_DEPTH = FeatureConfig(FeatureSet.HUE_DEPTH)
LAYOUT = HUE_DEPTH.hue_depth
RED_CLASS, LIGHT_GREY = 0, LAYOUT.hue_bins + 1


def scene(height=48, width=64, column=10):
    """A light grey floor 4 m away (beyond near_max) and a red block 1.6 m away."""
    colour = np.full((height, width, 3), 200, dtype=np.uint8)
    depth = np.full((height, width), 4.0, dtype=np.float32)
    colour[20:36, column : column + 12] = (220, 20, 20)
    depth[20:36, column : column + 12] = 1.6
    return colour, depth


def index(cls, metres):
    return cls * LAYOUT.depth_bins + int(metres / LAYOUT.near_max * LAYOUT.depth_bins)


def test_the_layout_counts_near_pixels_by_colour_class_and_depth():
    colour, depth = scene()
    features = snapshot_features(colour, depth, HUE_DEPTH)
    assert features.shape == (HUE_DEPTH.n_features,) == (40,)
    # Every 2nd row and column: 24 x 32 looked at, of them 8 x 6 red block pixels.
    expected = np.zeros(40)
    expected[index(RED_CLASS, 1.6)] = np.sqrt(48 / (24 * 32))
    np.testing.assert_allclose(features, expected)


def test_grey_near_pixels_are_grey_and_far_ones_do_not_count():
    colour, depth = scene()
    depth[:4] = 2.2  # a near light-grey strip
    features = snapshot_features(
        colour, depth, FeatureConfig("hue_depth", hue_depth=HueDepthConfig(stride=1))
    )
    assert features[index(LIGHT_GREY, 2.2)] == pytest.approx(np.sqrt(4 * 64 / (48 * 64)))
    assert np.count_nonzero(features) == 2


def test_the_features_do_not_move_with_the_heading():
    # The block anywhere in the image: the same vector (the grid histograms differ).
    a, b = scene(column=4), scene(column=46)
    assert np.array_equal(snapshot_features(*a, HUE_DEPTH), snapshot_features(*b, HUE_DEPTH))
    assert not np.array_equal(snapshot_features(*a), snapshot_features(*b))


def test_missing_depth_is_no_reading():
    colour, depth = scene()
    with_gaps = depth.copy()
    with_gaps[:10] = np.nan
    with_gaps[10:12] = np.inf
    np.testing.assert_allclose(
        snapshot_features(colour, with_gaps, HUE_DEPTH), snapshot_features(colour, depth, HUE_DEPTH)
    )


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda c, d: (c, np.full_like(d, np.nan)), "no finite depth pixel"),
        (lambda c, d: (c, np.full_like(d, np.inf)), "no finite depth pixel"),
        (lambda c, d: (c, -d), "negative depths"),
        (lambda c, d: (c, d[:, :-1]), "colour image's size"),
        (lambda c, d: (c[:, :, :2], d), "three channels"),
        (lambda c, d: (c.astype(np.float32), d), "uint8"),
        (lambda c, d: (c, (d * 1000).astype(np.uint16)), "float32"),
    ],
)
@pytest.mark.parametrize("kind", ["hue_depth", "hue_depth_doorway"])
def test_bad_snapshots_are_refused_in_one_line(change, message, kind):
    colour, depth = change(*scene())
    with pytest.raises(SnapshotError, match=message) as error:
        snapshot_features(colour, depth, FeatureConfig(kind))
    assert "\n" not in str(error.value)


def test_a_ready_vector_must_have_the_feature_set_s_length():
    as_feature_vector(np.zeros(40), HUE_DEPTH)
    as_feature_vector(np.zeros(80), FeatureConfig("hue_depth_doorway"))
    with pytest.raises(SnapshotError, match="80 numbers"):
        as_feature_vector(np.zeros(40), FeatureConfig("hue_depth_doorway"))
    with pytest.raises(SnapshotError, match="40 numbers"):
        as_feature_vector(np.zeros(450), HUE_DEPTH)
    with pytest.raises(SnapshotError, match="NaN or infinite"):
        as_feature_vector(np.full(40, np.nan), HUE_DEPTH)


def test_the_preset_and_the_yaml_name_the_feature_set():
    config = load_non_symbolic_config(method_config("non_symbolic/discovery"))
    assert config.features.kind is FeatureSet.HUE_DEPTH
    views = load_non_symbolic_config(method_config("non_symbolic/views"))
    assert views.features.kind is FeatureSet.HUE_DEPTH_DOORWAY
    assert views.features.n_features == 80 and views.features.hue_depth_blocks == 2
    assert load_non_symbolic_config({"features.kind": "grid450"}).features.n_features == 450
    with pytest.raises(ValueError, match="near_max"):
        HueDepthConfig(near_max=0.0)
