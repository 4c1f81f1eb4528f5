"""The topics of a dataset bag and of the replay, with their message types.

A bag holds what a recording of RITA's top camera through image_transport would: the
``compressed`` colour and ``compressedDepth`` depth images, the camera info beside each, and
the ground truth. The replay publishes the raw images on the usual topics of an OpenNI
camera driver (``image_raw``: rgb8 colour, 16UC1 millimetre depth).
"""

from __future__ import annotations

import enum


class BagTopic(enum.StrEnum):
    """The topics of every dataset bag, one message each per sample, all with one stamp."""

    RGB = "/camera/rgb/image_raw/compressed"
    """sensor_msgs/CompressedImage, PNG (`rs_exp.dataset.encoding.RGB_FORMAT`)."""
    DEPTH = "/camera/depth/image_raw/compressedDepth"
    """sensor_msgs/CompressedImage, 16UC1 PNG (`rs_exp.dataset.encoding.DEPTH_FORMAT`)."""
    RGB_INFO = "/camera/rgb/camera_info"
    """sensor_msgs/CameraInfo of the colour image."""
    DEPTH_INFO = "/camera/depth/camera_info"
    """sensor_msgs/CameraInfo of the depth image (registered: the same camera)."""
    GROUND_TRUTH = "/ground_truth"
    """rs_msgs/GroundTruth."""


BAG_TYPES = {
    BagTopic.RGB: "sensor_msgs/CompressedImage",
    BagTopic.DEPTH: "sensor_msgs/CompressedImage",
    BagTopic.RGB_INFO: "sensor_msgs/CameraInfo",
    BagTopic.DEPTH_INFO: "sensor_msgs/CameraInfo",
    BagTopic.GROUND_TRUTH: "rs_msgs/GroundTruth",
}


class ReplayTopic(enum.StrEnum):
    """What `rs_exp.dataset.replay` publishes (relative names: they follow the namespace)."""

    RGB = "camera/rgb/image_raw"
    """sensor_msgs/Image rgb8."""
    DEPTH = "camera/depth/image_raw"
    """sensor_msgs/Image 16UC1, millimetres, 0 without a return."""
    RGB_INFO = "camera/rgb/camera_info"
    """sensor_msgs/CameraInfo."""
    DEPTH_INFO = "camera/depth/camera_info"
    """sensor_msgs/CameraInfo."""
    GROUND_TRUTH = "ground_truth"
    """rs_msgs/GroundTruth."""
