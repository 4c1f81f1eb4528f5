"""What stands in front of the doorway: the opening found in depth, the distractors dropped."""

import numpy as np
import pytest

from rs_behavior_recovery.non_symbolic import snapshot_features
from rs_behavior_recovery.non_symbolic.doorway import DoorwayConfig, column_focal, find_doorway
from rs_behavior_recovery.non_symbolic.features import FeatureConfig

DOORWAY = FeatureConfig("hue_depth_doorway")
RED, BLUE, GREY = (220, 20, 20), (25, 50, 220), (200, 198, 190)
RED_CLASS, BLUE_CLASS = 0, 5  # hue sectors of 45 degrees: red at 0, blue at 225-236


def entrance(yaw=0.0, offset=0.0, blocking=True, beside=True, height=120, width=160):
    """A wall 3.8 m away with a 1 m opening (no reading through it), the camera turned by
    ``yaw`` and ``offset`` metres beside the door's centre; a red box 0.5 m wide 1.8 m
    away in front of the door, a blue one 0.85 m beside it (its edge 0.6 m out), on the
    side in view. Above row 40 only the wall; the boxes below it, the floor (2.5 m) in
    the bottom rows."""
    t = (np.arange(width) - (width - 1) / 2.0) / column_focal(width, DoorwayConfig())
    facing = t * np.sin(yaw) + np.cos(yaw)  # the ray's component along the wall's normal
    lateral = (t * np.cos(yaw) - np.sin(yaw)) / facing  # along the wall per metre ahead
    colour = np.empty((height, width, 3), dtype=np.uint8)
    colour[:] = GREY
    depth = np.repeat((3.8 / facing)[None, :], height, axis=0).astype(np.float32)
    depth[:, np.abs(3.8 * lateral - offset) < 0.5] = np.nan
    for present, centre, rgb in ((blocking, 0.0, RED), (beside, 0.85 if yaw <= 0 else -0.85, BLUE)):
        hit = present & (np.abs(1.8 * lateral - offset - centre) < 0.25)
        depth[50:100, hit] = (1.8 / facing)[hit]
        colour[50:100, hit] = rgb
    depth[100:] = 2.5
    return colour, depth


def shares(vector, cls):
    return float((vector[cls * 4 : cls * 4 + 4] ** 2).sum())


@pytest.mark.parametrize("yaw", [-0.45, -0.2, 0.0, 0.3, 0.45])
@pytest.mark.parametrize("offset", [-0.25, 0.0, 0.25])
def test_the_doorway_half_keeps_what_blocks_and_drops_what_stands_beside(yaw, offset):
    features = snapshot_features(*entrance(yaw, offset), DOORWAY)
    whole, door = features[:40], features[40:]
    assert shares(whole, RED_CLASS) > 0 and shares(whole, BLUE_CLASS) > 0
    assert shares(door, RED_CLASS) > 0.5 * shares(whole, RED_CLASS)
    assert shares(door, BLUE_CLASS) == 0.0


def test_the_door_is_found_where_it_is_and_the_first_half_is_hue_depth():
    colour, depth = entrance(0.3, 0.1)
    doorway = find_doorway(depth[::2, ::2])
    assert doorway is not None
    # The door's centre: 0.1 m to the right along the wall, 3.8 m out, seen turned by 0.3.
    along = np.array([np.cos(0.3), -np.sin(0.3)])
    normal = np.array([np.sin(0.3), np.cos(0.3)])
    np.testing.assert_allclose(doorway.centre, 0.1 * along + 3.8 * normal, atol=0.08)
    np.testing.assert_allclose(doorway.along, along, atol=0.05)
    first = snapshot_features(colour, depth, FeatureConfig("hue_depth"))
    np.testing.assert_array_equal(snapshot_features(colour, depth, DOORWAY)[:40], first)


def test_without_a_doorway_nothing_stands_in_front_of_one():
    colour, depth = entrance(blocking=False, beside=False)
    depth[np.isnan(depth)] = 3.8  # a plain wall
    door = snapshot_features(colour, depth, DOORWAY)[40:]
    assert not door.any()
    assert find_doorway(depth) is None


def test_bad_doorway_settings_are_refused():
    with pytest.raises(ValueError, match="band_top"):
        DoorwayConfig(band_top=0.5, band_bottom=0.2)
    with pytest.raises(ValueError, match="wall_min"):
        DoorwayConfig(wall_min=5.0)
