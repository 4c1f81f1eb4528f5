"""The point cloud of a sample, rebuilt from its depth image, colour image and camera info.

The bags store no cloud: an organised cloud is a pure function of what they store, exactly
as a ROS depth_image_proc ``point_cloud_xyzrgb`` nodelet makes it from the same topics.
Organised (H x W), in the camera's optical frame (z forward, x right, y down), NaN
coordinates where the depth is NaN, colour on every pixel. Only numpy: no simulator needed.
"""

from __future__ import annotations

import dataclasses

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


def rebuild_cloud(depth: np.ndarray, rgb: np.ndarray, info, frame_id: str = "") -> OrganisedCloud:
    """Back-project every pixel (u, v) with depth z: x = (u - cx) z / fx, y = (v - cy) z / fy.

    ``info`` is a sensor_msgs/CameraInfo (or anything with its ``K``, ``width``, ``height``);
    the images are undistorted (D = 0), as the simulator's are.
    """
    shape = (int(info.height), int(info.width))
    if depth.shape != shape or rgb.shape != (*shape, 3):
        raise ValueError(f"depth {depth.shape} and rgb {rgb.shape} must be "
                         f"{shape[0]} x {shape[1]} as the camera info says")
    fx, cx, fy, cy = info.K[0], info.K[2], info.K[4], info.K[5]
    v, u = np.indices(shape, dtype=np.float32)
    z = np.asarray(depth, dtype=np.float32)
    xyz = np.stack(((u - np.float32(cx)) * z / np.float32(fx),
                    (v - np.float32(cy)) * z / np.float32(fy), z), axis=-1)
    frame = frame_id or getattr(getattr(info, "header", None), "frame_id", "") or \
        getattr(info, "frame_id", "")
    return OrganisedCloud(xyz.astype(np.float32), np.asarray(rgb, np.uint8), frame)
