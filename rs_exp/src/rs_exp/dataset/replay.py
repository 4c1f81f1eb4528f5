"""The messages that replay one dataset sample on the usual camera topics (no ROS master).

`rosbag play` replays whole bags with image_transport's compressed topics; a recoverer's
memory wants one failure's raw images, camera info and ground truth, as a camera driver
would publish them (`ReplayTopic`). This builds those messages; `replay_node` publishes
them with rospy.
"""

from __future__ import annotations

import rospy

from rs_msgs.camera import camera_info_msg

from . import encoding
from .messages import depth_image_msg, header, rgb_image_msg, truth_msg
from .reader import Sample
from .topics import ReplayTopic


def replay_messages(sample: Sample, stamp: rospy.Time | None = None) -> dict[ReplayTopic, object]:
    """One message per `ReplayTopic`, all with one header: the sample's own stamp, or
    ``stamp`` (a live replay uses the current time so that the memory counts it as new)."""
    head = header(0.0, sample.info.header.frame_id)
    head.stamp = stamp if stamp is not None else sample.info.header.stamp
    info = camera_info_msg(sample.info, head)
    return {
        ReplayTopic.RGB: rgb_image_msg(sample.rgb, head),
        ReplayTopic.DEPTH: depth_image_msg(encoding.depth_to_millimetres(sample.depth), head),
        ReplayTopic.RGB_INFO: info,
        ReplayTopic.DEPTH_INFO: info,
        ReplayTopic.GROUND_TRUTH: truth_msg(sample.ground_truth, head),
    }


REPLAY_TYPES = {
    ReplayTopic.RGB: "sensor_msgs/Image",
    ReplayTopic.DEPTH: "sensor_msgs/Image",
    ReplayTopic.RGB_INFO: "sensor_msgs/CameraInfo",
    ReplayTopic.DEPTH_INFO: "sensor_msgs/CameraInfo",
    ReplayTopic.GROUND_TRUTH: "rs_msgs/GroundTruth",
}
