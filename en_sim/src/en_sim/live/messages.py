"""Simulator data as ROS messages: conversions only, no `rospy` (genpy time stamps).

Depth images are `32FC1` in metres with NaN where nothing valid is seen (REP 118), the
colour image `rgb8`, the cloud an organised `PointCloud2` in PCL's XYZRGB layout
(x, y, z, rgb float32 each, rgb packed 0x00RRGGBB), in the camera's optical frame.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING, Any

import genpy
import numpy as np
from geometry_msgs.msg import Quaternion, TransformStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, JointState, LaserScan, PointCloud2, PointField

from en_sim import LaserScan as SimScan
from en_sim import Pose2D
from en_sim.camera import CameraInfo as SimCameraInfo

if TYPE_CHECKING:
    import rs_util.concepts
    from rs_msgs.msg import SymbolicRepresentation


def stamp(seconds: float) -> genpy.Time:
    return genpy.Time.from_sec(max(0.0, seconds))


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


def image(array: np.ndarray, encoding: str, frame: str, now: float) -> Image:
    """`rgb8` (H x W x 3 uint8) or `32FC1` (H x W float32) as sensor_msgs/Image."""
    array = np.ascontiguousarray(array)
    channels = 1 if array.ndim == 2 else array.shape[2]
    message = Image(
        height=array.shape[0],
        width=array.shape[1],
        encoding=encoding,
        is_bigendian=0,
        step=array.shape[1] * channels * array.itemsize,
        data=array.tobytes(),
    )
    message.header.stamp, message.header.frame_id = stamp(now), frame
    return message


def camera_info(info: SimCameraInfo, now: float) -> CameraInfo:
    message = CameraInfo(
        height=info.height,
        width=info.width,
        distortion_model=info.distortion_model,
        D=list(info.D),
        K=list(info.K),
        R=list(info.R),
        P=list(info.P),
    )
    message.header.stamp, message.header.frame_id = stamp(now), info.frame_id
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


def symbolic_representation(
    concepts: Sequence[rs_util.concepts.Concept], seconds: float, frame_id: str = "base_link"
) -> SymbolicRepresentation:
    """The ground-truth symbols of a scene as ``rs_msgs/SymbolicRepresentation`` (SPEC 7):
    one concept per object with its colour, location and distance, and the sentence."""
    from rs_msgs.msg import Concept, ConceptProperty, SymbolicRepresentation
    from rs_util.concepts import Facet, sentence_of

    message = SymbolicRepresentation(sentence=sentence_of(concepts))
    message.header.stamp = stamp(seconds)
    message.header.frame_id = frame_id
    for concept in concepts:
        words = concept.to_text()
        message.concepts.append(
            Concept(
                type=words.pop(Facet.TYPE.value),
                confidence=1.0,
                properties=[ConceptProperty(kind, value) for kind, value in words.items()],
            )
        )
        message.concepts[-1].pose.orientation.w = 1.0
    return message
