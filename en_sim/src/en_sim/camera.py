"""An RGBD camera like the Kinect / Xtion of the thesis's era, rendered with pybullet.

Conventions (REP 103 / sensor_msgs): the camera looks along +z of its optical frame, x to
the right, y down; pixel (u, v) = (column, row) with its centre at integer coordinates, so
that u = fx * x / z + cx. Depth is the z coordinate in metres (not the range along the ray),
float32, NaN where the sensor would give no return (outside [min_depth, max_depth] or on
the empty background). Noise, when enabled, is Gaussian with sigma = k * z^2, the shape of a
structured-light sensor's error (Khoshelham and Elberink, 2012).

The renderer's projection matrix is built from the intrinsics, not from a field of view, so
the images and `CameraInfo` agree exactly.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import cast

import numpy as np
import pybullet as pb

from .bodies import Quat, Vec3
from .config import CameraConfig


@dataclass(frozen=True)
class CameraInfo:
    """What sensor_msgs/CameraInfo carries, as plain tuples (row-major)."""

    width: int
    height: int
    K: tuple[float, ...]
    D: tuple[float, ...]
    R: tuple[float, ...]
    P: tuple[float, ...]
    frame_id: str
    distortion_model: str = "plumb_bob"

    @classmethod
    def from_config(cls, config: CameraConfig) -> CameraInfo:
        fx, fy, cx, cy = config.fx, config.fy, config.cx, config.cy
        return cls(
            width=config.width,
            height=config.height,
            K=(fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0),
            D=(0.0, 0.0, 0.0, 0.0, 0.0),
            R=(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
            P=(fx, 0.0, cx, 0.0, 0.0, fy, cy, 0.0, 0.0, 0.0, 1.0, 0.0),
            frame_id=config.frame_id,
        )

    @property
    def matrix(self) -> np.ndarray:
        """K as a 3x3 array."""
        return np.asarray(self.K, dtype=float).reshape(3, 3)

    def project(self, points: np.ndarray) -> np.ndarray:
        """Pixel coordinates (u, v) of points (N x 3) in the optical frame."""
        points = np.atleast_2d(np.asarray(points, dtype=float))
        uvw = points @ self.matrix.T
        return uvw[:, :2] / uvw[:, 2:3]


@dataclass(frozen=True)
class RgbdFrame:
    """One snapshot of an RGBD camera."""

    rgb: np.ndarray
    """H x W x 3 uint8."""
    depth: np.ndarray
    """H x W float32 metres along the optical axis, NaN without a return."""
    labels: np.ndarray
    """H x W int32 pybullet body id seen at each pixel, -1 for the background (ground truth,
    not a sensor output)."""
    info: CameraInfo
    position: Vec3
    """World position of the optical frame."""
    orientation: Quat
    """World orientation of the optical frame (x, y, z, w)."""
    stamp: float
    """Simulated time in seconds."""

    def world_to_optical(self, points: np.ndarray) -> np.ndarray:
        """World points (N x 3) in this frame's optical frame."""
        rotation = np.asarray(pb.getMatrixFromQuaternion(self.orientation)).reshape(3, 3)
        return (np.atleast_2d(points) - np.asarray(self.position)) @ rotation


class RgbdCamera:
    """Renders colour and depth from a pose; `seed` fixes the depth noise."""

    def __init__(self, config: CameraConfig, seed: int = 0) -> None:
        self.config = config
        self.info = CameraInfo.from_config(config)
        self.projection = opengl_projection(config)
        self._rng = np.random.default_rng(seed)

    def reseed(self, seed: int) -> None:
        """Restart the depth noise from `seed`."""
        self._rng = np.random.default_rng(seed)

    def render(
        self, client: int, position: Vec3, orientation: Quat, stamp: float = 0.0
    ) -> RgbdFrame:
        """Render from an optical frame at `position`, `orientation` (world)."""
        c = self.config
        _, _, rgba, buffer, labels = pb.getCameraImage(
            c.width,
            c.height,
            viewMatrix=view_matrix(position, orientation),
            projectionMatrix=self.projection,
            renderer=pb.ER_TINY_RENDERER,
            lightDirection=c.light_direction,
            shadow=int(c.shadows),
            physicsClientId=client,
        )
        rgb = np.ascontiguousarray(np.reshape(rgba, (c.height, c.width, 4))[:, :, :3], np.uint8)
        labels = np.reshape(labels, (c.height, c.width)).astype(np.int32)
        depth = metric_depth(np.reshape(buffer, (c.height, c.width)), c.near_clip, c.far_clip)
        depth[labels < 0] = np.nan  # nothing there: no return
        if c.depth_noise_k > 0.0:
            depth += (self._rng.standard_normal(depth.shape) * c.depth_noise_k * depth**2).astype(
                np.float32
            )
        depth[~((depth >= c.min_depth) & (depth <= c.max_depth))] = np.nan
        # As tuples (the caller's may be lists); a 3-vector and a quaternion still.
        position, orientation = cast(Vec3, tuple(position)), cast(Quat, tuple(orientation))
        return RgbdFrame(rgb, depth, labels, self.info, position, orientation, stamp)


def metric_depth(buffer: np.ndarray, near: float, far: float) -> np.ndarray:
    """z in metres from OpenGL's non-linear depth buffer d in [0, 1]:
    z = far * near / (far - (far - near) * d)."""
    buffer = np.asarray(buffer, dtype=np.float64)
    return (far * near / (far - (far - near) * buffer)).astype(np.float32)


def opengl_projection(config: CameraConfig) -> tuple[float, ...]:
    """The OpenGL projection matrix (column-major, as pybullet wants it) of the intrinsics.

    OpenGL's normalised x runs over pixel edges, so pixel u's centre is at
    x_ndc = 2 (u + 0.5) / W - 1; likewise for rows, with y_ndc up and rows down.
    """
    w, h, n, f = config.width, config.height, config.near_clip, config.far_clip
    matrix = np.array(
        [
            [2.0 * config.fx / w, 0.0, 1.0 - 2.0 * (config.cx + 0.5) / w, 0.0],
            [0.0, 2.0 * config.fy / h, 2.0 * (config.cy + 0.5) / h - 1.0, 0.0],
            [0.0, 0.0, -(f + n) / (f - n), -2.0 * f * n / (f - n)],
            [0.0, 0.0, -1.0, 0.0],
        ]
    )
    return tuple(matrix.T.ravel())


def view_matrix(position: Vec3, orientation: Quat) -> tuple[float, ...]:
    """OpenGL view matrix (column-major) of an optical frame (z forward, y down).

    OpenGL's camera looks along -z with y up: the optical frame turned half a turn about x.
    """
    rotation = np.asarray(pb.getMatrixFromQuaternion(orientation)).reshape(3, 3)
    gl_rotation = rotation @ np.diag([1.0, -1.0, -1.0])
    view = np.eye(4)
    view[:3, :3] = gl_rotation.T
    view[:3, 3] = -gl_rotation.T @ np.asarray(position)
    return tuple(view.T.ravel())
