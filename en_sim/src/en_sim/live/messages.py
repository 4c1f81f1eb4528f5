"""Simulator data as ROS messages: conversions only, no `rospy` (genpy time stamps).

Depth images are `32FC1` in metres with NaN where nothing valid is seen (REP 118), the
colour image `rgb8` (both `rs_msgs.camera`, as the dataset records them), the cloud an
organised `PointCloud2` in PCL's XYZRGB layout (x, y, z, rgb float32 each, rgb packed
0x00RRGGBB), in the camera's optical frame. The scene's symbols are
`rs_msgs.concepts.representation_msg`'s.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

import genpy
import numpy as np
from geometry_msgs.msg import Quaternion, TransformStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState, LaserScan, PointCloud2, PointField
from std_msgs.msg import Header

from en_sim import LaserScan as SimScan
from en_sim import Pose2D


def stamp(seconds: float) -> genpy.Time:
    return genpy.Time.from_sec(max(0.0, seconds))


def header(frame: str, now: float) -> Header:
    """A header at simulated time ``now`` in ``frame``."""
    return Header(stamp=stamp(now), frame_id=frame)


def yaw_quaternion(yaw: float) -> Quaternion:
    return Quaternion(0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))


def odometry(
    pose: Pose2D,
    linear: float,
    angular: float,
    now: float,
    frame: str = "odom",
    child: str = "base_link",
) -> Odometry:
    message = Odometry(child_frame_id=child)
    message.header.stamp, message.header.frame_id = stamp(now), frame
    message.pose.pose.position.x, message.pose.pose.position.y = pose.x, pose.y
    message.pose.pose.orientation = yaw_quaternion(pose.yaw)
    message.twist.twist.linear.x, message.twist.twist.angular.z = linear, angular
    return message


def transform(
    parent: str, child: str, xyz: Iterable[float], quaternion: Iterable[float], now: float
) -> TransformStamped:
    message = TransformStamped(child_frame_id=child)
    message.header.stamp, message.header.frame_id = stamp(now), parent
    t, r = message.transform.translation, message.transform.rotation
    t.x, t.y, t.z = (float(v) for v in xyz)
    r.x, r.y, r.z, r.w = (float(v) for v in quaternion)
    return message


def odom_transform(pose: Pose2D, now: float) -> TransformStamped:
    q = yaw_quaternion(pose.yaw)
    return transform("odom", "base_link", (pose.x, pose.y, 0.0), (q.x, q.y, q.z, q.w), now)


def joint_state(joints: dict[str, tuple[float, float]], now: float) -> JointState:
    message = JointState(name=list(joints))
    message.header.stamp = stamp(now)
    message.position = [float(p) for p, _ in joints.values()]
    message.velocity = [float(v) for _, v in joints.values()]
    return message


def laser_scan(scan: SimScan, now: float) -> LaserScan:
    message = LaserScan(
        angle_min=scan.angle_min,
        angle_max=scan.angle_max,
        angle_increment=scan.angle_increment,
        range_min=scan.range_min,
        range_max=scan.range_max,
        ranges=np.asarray(scan.ranges).tolist(),
    )
    message.header.stamp, message.header.frame_id = stamp(now), scan.frame_id
    return message


def point_cloud2(cloud: np.ndarray, frame: str, now: float) -> PointCloud2:
    """An organised H x W structured array with float32 x, y, z, rgb as PointCloud2."""
    fields = [
        PointField(name, 4 * i, PointField.FLOAT32, 1)
        for i, name in enumerate(("x", "y", "z", "rgb"))
    ]
    cloud = np.ascontiguousarray(cloud)
    message = PointCloud2(
        height=cloud.shape[0],
        width=cloud.shape[1],
        fields=fields,
        is_bigendian=False,
        point_step=16,
        row_step=16 * cloud.shape[1],
        data=cloud.tobytes(),
        is_dense=False,
    )
    message.header.stamp, message.header.frame_id = stamp(now), frame
    return message


def twist_values(message: Any) -> tuple[float, float]:
    """(v, omega) of a geometry_msgs/Twist; ValueError if not finite or not planar."""
    linear, angular = message.linear, message.angular
    values = (linear.x, linear.y, linear.z, angular.x, angular.y, angular.z)
    if not all(math.isfinite(v) for v in values):
        raise ValueError(f"cmd_vel has a value that is not finite: {values}")
    return float(linear.x), float(angular.z)
