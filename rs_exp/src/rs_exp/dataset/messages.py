"""Plain samples to ROS messages and back (genpy messages need no ROS master).

Every message of a sample has the same header: the sample's stamp and the camera's optical
frame, so that a synchroniser pairs them and the reader finds them by stamp.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
import rospy
from geometry_msgs.msg import Point, Pose, Quaternion
from sensor_msgs.msg import CameraInfo as CameraInfoMsg
from sensor_msgs.msg import CompressedImage, Image
from std_msgs.msg import Header

from rs_msgs.msg import Concept as ConceptMsg
from rs_msgs.msg import ConceptProperty
from rs_msgs.msg import GroundTruth as GroundTruthMsg
from rs_util.concepts import Concept, Facet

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
    camera = camera_info_msg(info, head)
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


def camera_info_msg(info: Any, head: Header) -> CameraInfoMsg:
    """A sensor_msgs/CameraInfo of anything with its fields (the simulator's CameraInfo)."""
    return CameraInfoMsg(
        header=head,
        width=info.width,
        height=info.height,
        distortion_model=info.distortion_model,
        D=list(info.D),
        K=list(info.K),
        R=list(info.R),
        P=list(info.P),
    )


def rgb_image_msg(rgb: np.ndarray, head: Header) -> Image:
    """sensor_msgs/Image rgb8."""
    rgb = np.ascontiguousarray(rgb, dtype=np.uint8)
    return Image(
        header=head,
        height=rgb.shape[0],
        width=rgb.shape[1],
        encoding="rgb8",
        is_bigendian=0,
        step=rgb.shape[1] * 3,
        data=rgb.tobytes(),
    )


def depth_image_msg(millimetres: np.ndarray, head: Header) -> Image:
    """sensor_msgs/Image 16UC1 (millimetres, 0 without a return), little-endian."""
    mm = np.ascontiguousarray(millimetres, dtype="<u2")
    return Image(
        header=head,
        height=mm.shape[0],
        width=mm.shape[1],
        encoding="16UC1",
        is_bigendian=0,
        step=mm.shape[1] * 2,
        data=mm.tobytes(),
    )


def truth_msg(truth: GroundTruth, head: Header) -> GroundTruthMsg:
    """Each concept's words as text (`rs_util.concepts.Concept.to_text`): the type, then a
    ConceptProperty per property facet (colour, location, distance)."""
    concepts = []
    for placed in truth.placed:
        words = placed.concept.to_text()
        concepts.append(
            ConceptMsg(
                type=words.pop(Facet.TYPE.value),
                confidence=1.0,
                pose=_pose_msg(placed.pose),
                properties=[ConceptProperty(kind=k, value=v) for k, v in words.items()],
            )
        )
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
        words = {"type": concept.type, **{p.kind: p.value for p in concept.properties}}
        concepts.append(ConceptTruth(Concept.from_text(words), _pose(concept.pose), int(pixels)))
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
