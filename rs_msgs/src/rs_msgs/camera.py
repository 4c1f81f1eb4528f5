"""Camera frames as ``sensor_msgs`` messages (no rospy): what the simulator publishes and the
dataset records, written once.

The way back, a camera driver's images into perception's arrays, is symbol perception's
(`rs_symbol_grounding.messages`), which reads every encoding a driver may send.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from sensor_msgs.msg import CameraInfo, Image


def image_msg(array: np.ndarray, encoding: str, header: Any) -> Image:
    """``sensor_msgs/Image`` of an H x W (one channel) or H x W x C array, its bytes as they
    are, little-endian: ``rgb8`` of uint8, ``32FC1`` of float32 metres, ``16UC1`` of
    little-endian uint16 millimetres."""
    array = np.ascontiguousarray(array)
    channels = 1 if array.ndim == 2 else array.shape[2]
    return Image(
        header=header,
        height=array.shape[0],
        width=array.shape[1],
        encoding=encoding,
        is_bigendian=0,
        step=array.shape[1] * channels * array.itemsize,
        data=array.tobytes(),
    )


def camera_info_msg(info: Any, header: Any) -> CameraInfo:
    """``sensor_msgs/CameraInfo`` of anything with its fields (width, height,
    distortion_model, D, K, R, P), such as the simulator's camera info."""
    return CameraInfo(
        header=header,
        width=info.width,
        height=info.height,
        distortion_model=info.distortion_model,
        D=list(info.D),
        K=list(info.K),
        R=list(info.R),
        P=list(info.P),
    )
