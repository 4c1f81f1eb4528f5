"""The simulator's organised XYZRGB point clouds: `en_sim.organised_cloud` applied to its frames."""

from __future__ import annotations

import numpy as np

from en_sim.organised_cloud import POINT_XYZRGB, back_project
from en_sim.organised_cloud import OrganisedCloud as PointCloud

from .camera import CameraInfo, RgbdFrame

__all__ = ["POINT_XYZRGB", "PointCloud", "frame_cloud", "point_cloud"]


def point_cloud(depth: np.ndarray, rgb: np.ndarray, info: CameraInfo) -> PointCloud:
    """Back-project every pixel: x = (u - cx) z / fx, y = (v - cy) z / fy."""
    return back_project(depth, rgb, info.K, info.width, info.height, info.frame_id)


def frame_cloud(frame: RgbdFrame) -> PointCloud:
    """The point cloud of an RGBD frame."""
    return point_cloud(frame.depth, frame.rgb, frame.info)
