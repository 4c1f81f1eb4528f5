"""Organised XYZRGB point clouds from a depth image, a colour image and pinhole intrinsics.

Organised like a Kinect's cloud: one point per pixel (H x W), in the camera's optical frame
(z forward, x right, y down), NaN coordinates where the depth is NaN; the colour stays on
every pixel. `to_structured` gives the x, y, z, rgb layout of PCL's PointXYZRGB (rgb packed
into a float32), which is what a sensor_msgs/PointCloud2 from a ROS camera driver carries.
The simulator's clouds and the clouds rebuilt from the dataset's images are both made here
(numpy only), as depth_image_proc's ``point_cloud_xyzrgb`` makes them from the same topics.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np

POINT_XYZRGB = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("rgb", "<f4")])
"""PCL's PointXYZRGB fields (without padding), as a sensor_msgs/PointCloud2 carries them."""


@dataclasses.dataclass(frozen=True)
class OrganisedCloud:
    """H x W points in the optical frame ``frame_id``."""

    xyz: np.ndarray
    """H x W x 3 float32 metres, NaN where the depth image has no return."""
    rgb: np.ndarray
    """H x W x 3 uint8."""
    frame_id: str

    @property
    def valid(self) -> np.ndarray:
        """H x W bool: the points with coordinates."""
        return ~np.isnan(self.xyz[:, :, 2])

    def to_structured(self) -> np.ndarray:
        """H x W array of POINT_XYZRGB, rgb packed as PCL does (0x00RRGGBB in a float)."""
        cloud = np.empty(self.xyz.shape[:2], dtype=POINT_XYZRGB)
        cloud["x"], cloud["y"], cloud["z"] = (self.xyz[:, :, i] for i in range(3))
        r, g, b = (self.rgb[:, :, i].astype(np.uint32) for i in range(3))
        cloud["rgb"] = ((r << 16) | (g << 8) | b).view(np.float32)
        return cloud


def back_project(
    depth: np.ndarray, rgb: np.ndarray, k: Sequence[float], width: int, height: int, frame_id: str
) -> OrganisedCloud:
    """Every pixel (u, v) with depth z: x = (u - cx) z / fx, y = (v - cy) z / fy.

    ``k`` is the row-major 3 x 3 camera matrix (CameraInfo's K); the images are undistorted.
    """
    shape = (int(height), int(width))
    if depth.shape != shape or rgb.shape != (*shape, 3):
        raise ValueError(
            f"depth {depth.shape} and rgb {rgb.shape} must be "
            f"{shape[0]} x {shape[1]} as the camera info says"
        )
    fx, cx, fy, cy = (np.float32(k[i]) for i in (0, 2, 4, 5))
    v, u = np.indices(shape, dtype=np.float32)
    z = np.asarray(depth, dtype=np.float32)
    xyz = np.stack(((u - cx) * z / fx, (v - cy) * z / fy, z), axis=-1)
    return OrganisedCloud(xyz.astype(np.float32), np.asarray(rgb, np.uint8), frame_id)
