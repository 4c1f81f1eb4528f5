"""The simulator's data as ROS messages (no master needed)."""

import math
import struct

import numpy as np
import pytest
from geometry_msgs.msg import Twist, Vector3

from en_sim import Pose2D
from en_sim.camera import CameraInfo
from en_sim.cloud import POINT_XYZRGB
from en_sim.live import messages
from rs_msgs.camera import camera_info_msg, image_msg
from rs_msgs.concepts import representation_msg


def test_depth_is_32fc1_metres_with_nan_kept():
    depth = np.array([[1.5, np.nan], [0.5, 4.0]], dtype=np.float32)
    message = image_msg(depth, "32FC1", messages.header("cam", 2.5))
    assert (message.encoding, message.step, message.header.stamp.to_sec()) == ("32FC1", 8, 2.5)
    back = np.frombuffer(message.data, dtype=np.float32).reshape(2, 2)
    assert back[0, 0] == 1.5 and math.isnan(back[0, 1])


def test_the_cloud_is_organised_xyzrgb():
    cloud = np.zeros((2, 3), dtype=POINT_XYZRGB)
    orange = np.array([0x00FF8000], np.uint32).view(np.float32)[0]
    cloud["x"][1, 2], cloud["rgb"][0, 0] = 1.25, orange
    message = messages.point_cloud2(cloud, "cam", 1.0)
    assert (message.height, message.width, message.point_step, message.row_step) == (2, 3, 16, 48)
    assert [f.name for f in message.fields] == ["x", "y", "z", "rgb"]
    assert struct.unpack_from("<f", message.data, 16 * 5)[0] == 1.25
    assert struct.unpack_from("<I", message.data, 12)[0] == 0x00FF8000


def test_odometry_and_its_transform_carry_the_pose():
    odom = messages.odometry(Pose2D(1.0, 2.0, math.pi / 2), 0.3, 0.1, 4.0)
    q = odom.pose.pose.orientation
    assert 2 * math.atan2(q.z, q.w) == pytest.approx(math.pi / 2)
    tf = messages.odom_transform(Pose2D(1.0, 2.0, 0.0), 4.0)
    assert (tf.header.frame_id, tf.child_frame_id) == ("odom", "base_link")
    assert tf.transform.translation.y == 2.0


def test_camera_info_keeps_the_intrinsics():
    k = (570.3, 0, 319.5, 0, 570.3, 239.5, 0, 0, 1)
    p = (570.3, 0, 319.5, 0, 0, 570.3, 239.5, 0, 0, 0, 1, 0)
    info = CameraInfo(
        640, 480, k, (0,) * 5, (1, 0, 0, 0, 1, 0, 0, 0, 1), p, "top_camera_rgb_optical_frame"
    )
    message = camera_info_msg(info, messages.header(info.frame_id, 0.0))
    assert message.K[0] == 570.3 and message.header.frame_id == "top_camera_rgb_optical_frame"


def test_a_twist_with_nan_is_refused():
    assert messages.twist_values(Twist(Vector3(0.2, 0, 0), Vector3(0, 0, 0.5))) == (0.2, 0.5)
    with pytest.raises(ValueError, match="not finite"):
        messages.twist_values(Twist(Vector3(math.nan, 0, 0), Vector3()))


def test_the_ground_truth_symbols_read_back_as_the_observation_strings_of_the_scene():
    from en_behavior.ros_perception import symbols
    from rs_exp.situations import build_situations

    situation = next(s for s in build_situations() if len(s.concepts) == 2)
    message = representation_msg(situation.concepts, messages.header("base_link", 12.5))
    assert message.header.stamp.to_sec() == 12.5
    assert message.sentence.startswith("There is ") and " and " in message.sentence
    # SPEC 7's observation strings: distance-colour-location-type.
    expected = [f"{c.distance}-{c.colour}-{c.location}-{c.type}" for c in situation.concepts]
    assert sorted(symbols(message)) == sorted(expected)


def test_an_empty_scene_reads_as_nothing():
    from en_behavior.ros_perception import symbols

    message = representation_msg((), messages.header("base_link", 1.0))
    assert message.sentence == "There is nothing." and symbols(message) == ("nothing",)
