"""Plain samples to ROS messages and back (genpy messages need no ROS master).

Every message of a sample has the same header: the sample's stamp and the camera's optical
frame, so that a synchroniser pairs them and the reader finds them by stamp.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
import rospy
from geometry_msgs.msg import Point, Pose, Quaternion
from sensor_msgs.msg import CompressedImage, Image
from std_msgs.msg import Header

from rs_msgs.camera import camera_info_msg, image_msg
from rs_msgs.concepts import concept_msg, concept_of
from rs_msgs.msg import GroundTruth as GroundTruthMsg

from . import encoding
from .topics import BagTopic
from .truth import ConceptTruth, GroundTruth, Pose3D

if TYPE_CHECKING:
    from en_sim import CameraInfo as SimCameraInfo


def header(stamp: float, frame_id: str) -> Header:
    return Header(stamp=rospy.Time.from_sec(stamp), frame_id=frame_id)


def bag_messages(
    rgb: np.ndarray, depth: np.ndarray, info: SimCameraInfo, truth: GroundTruth, stamp: float
) -> dict[BagTopic, Any]:
    """The messages of one sample in a bag (`BagTopic`), colour and depth PNG-encoded.

    ``info`` is anything with sensor_msgs/CameraInfo's fields (the simulator's CameraInfo).
    """
    head = header(stamp, info.frame_id)
    camera = camera_info_msg(info, head)  # info: anything with sensor_msgs/CameraInfo's fields
    return {
        BagTopic.RGB: CompressedImage(
            header=head, format=encoding.RGB_FORMAT, data=encoding.encode_rgb(rgb)
        ),
        BagTopic.DEPTH: CompressedImage(
            header=head, format=encoding.DEPTH_FORMAT, data=encoding.encode_depth(depth)
        ),
        BagTopic.RGB_INFO: camera,
        BagTopic.DEPTH_INFO: camera,
        BagTopic.GROUND_TRUTH: truth_msg(truth, head),
    }


def rgb_image_msg(rgb: np.ndarray, head: Header) -> Image:
    """sensor_msgs/Image rgb8."""
    return image_msg(np.ascontiguousarray(rgb, dtype=np.uint8), "rgb8", head)


def depth_image_msg(millimetres: np.ndarray, head: Header) -> Image:
    """sensor_msgs/Image 16UC1 (millimetres, 0 without a return), little-endian."""
    return image_msg(np.ascontiguousarray(millimetres, dtype="<u2"), "16UC1", head)


def truth_msg(truth: GroundTruth, head: Header) -> GroundTruthMsg:
    """Each concept as `rs_msgs.concepts.concept_msg` writes it (the type, then a
    ConceptProperty per property facet: colour, location, distance), at its exact pose."""
    concepts = [concept_msg(placed.concept, _pose_msg(placed.pose)) for placed in truth.placed]
    return GroundTruthMsg(
        header=head,
        kind=truth.kind,
        index=truth.index,
        place=truth.place,
        label=truth.label,
        sentence=truth.sentence,
        concepts=concepts,
        pixels=[placed.pixels for placed in truth.placed],
        robot_pose=_pose_msg(truth.robot_pose),
        camera_pose=_pose_msg(truth.camera_pose),
        overlap=truth.overlap,
        redraws=truth.redraws,
    )


def truth_from_msg(msg: GroundTruthMsg) -> GroundTruth:
    """The plain ground truth of a message (its label and sentence follow from the concepts)."""
    concepts = []
    for concept, pixels in zip(msg.concepts, msg.pixels, strict=True):
        concepts.append(ConceptTruth(concept_of(concept), _pose(concept.pose), int(pixels)))
    return GroundTruth(
        msg.kind,
        int(msg.index),
        msg.place,
        tuple(concepts),
        _pose(msg.robot_pose),
        _pose(msg.camera_pose),
        msg.header.frame_id,
        float(msg.overlap),
        int(getattr(msg, "redraws", 0)),
    )


def _pose_msg(pose: Pose3D) -> Pose:
    return Pose(position=Point(*pose.position), orientation=Quaternion(*pose.orientation))


def _pose(msg: Pose) -> Pose3D:
    p, q = msg.position, msg.orientation
    return Pose3D((p.x, p.y, p.z), (q.x, q.y, q.z, q.w))
