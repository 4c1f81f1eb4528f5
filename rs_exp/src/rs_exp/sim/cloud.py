"""An organised XYZRGB point cloud from a depth image, a colour image and the intrinsics.

Organised like a Kinect's cloud: one point per pixel (H x W), in the camera's optical frame
(z forward, x right, y down), NaN coordinates where the depth is NaN; the colour stays on
every pixel. `to_structured` gives the x, y, z, rgb layout of PCL's PointXYZRGB (rgb packed
into a float32), which is what a sensor_msgs/PointCloud2 from a ROS camera driver carries.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .camera import CameraInfo, RgbdFrame

POINT_XYZRGB = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("rgb", "<f4")])
"""PCL's PointXYZRGB fields (without padding)."""


@dataclass(frozen=True)
class PointCloud:
    """H x W points in the optical frame `frame_id`."""

    xyz: np.ndarray
    """H x W x 3 float32 metres, NaN where invalid."""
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


def point_cloud(depth: np.ndarray, rgb: np.ndarray, info: CameraInfo) -> PointCloud:
    """Back-project every pixel: x = (u - cx) z / fx, y = (v - cy) z / fy."""
    if depth.shape != (info.height, info.width) or rgb.shape != (info.height, info.width, 3):
        raise ValueError(
            f"depth {depth.shape} and rgb {rgb.shape} must be {info.height} x {info.width}"
        )
    fx, cx, fy, cy = info.K[0], info.K[2], info.K[4], info.K[5]
    v, u = np.indices(depth.shape, dtype=np.float32)
    z = depth.astype(np.float32)
    xyz = np.stack(((u - cx) * z / fx, (v - cy) * z / fy, z), axis=-1)
    return PointCloud(xyz.astype(np.float32), np.asarray(rgb, np.uint8), info.frame_id)


def frame_cloud(frame: RgbdFrame) -> PointCloud:
    """The point cloud of an RGBD frame."""
    return point_cloud(frame.depth, frame.rgb, frame.info)
