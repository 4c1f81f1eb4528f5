"""The point cloud of a sample, rebuilt from its depth image, colour image and camera info.

The bags store no cloud: an organised cloud is a pure function of what they store, exactly
as a ROS depth_image_proc ``point_cloud_xyzrgb`` nodelet makes it from the same topics
(`en_sim.organised_cloud`). Only numpy: no simulator needed.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from en_sim.organised_cloud import POINT_XYZRGB, OrganisedCloud, back_project

__all__ = ["POINT_XYZRGB", "OrganisedCloud", "rebuild_cloud"]


def rebuild_cloud(
    depth: np.ndarray, rgb: np.ndarray, info: Any, frame_id: str = ""
) -> OrganisedCloud:
    """The organised cloud of a sample; ``info`` is a sensor_msgs/CameraInfo (or anything
    with its ``K``, ``width``, ``height``); the frame is ``frame_id`` or the info's."""
    frame = (
        frame_id
        or getattr(getattr(info, "header", None), "frame_id", "")
        or getattr(info, "frame_id", "")
    )
    return back_project(depth, rgb, info.K, info.width, info.height, frame)
