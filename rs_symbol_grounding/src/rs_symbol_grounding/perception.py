"""Surfaces and their 28 features from one RGBD frame (thesis 7.4): the typed face of the core.

```python
surfaces = segment(depth, rgb, Intrinsics.from_camera_info(info), camera_pose=T)
features = extract_features(depth, rgb, intrinsics)        # (n_surfaces, 28) float32
```
The centroid features are in a reference frame (x forward, y left, z up, on the floor):
``camera_pose`` is the 4 x 4 pose of the camera's optical frame in it (from tf on the
robot). Without one, the reference is the camera's nominal mounting: the floor under the
camera, ``filter.camera_height`` below it, pitched ``filter.camera_pitch_deg`` down, so
that the frame is the robot's own. The other features do not depend on the frame (sizes)
or stay in the optical frame (the normal: how the surface faces the camera).
Bad input raises `ValueError` naming the problem: an empty image, images of different
sizes, a depth image that is not float32 H x W, a colour image that is not uint8 H x W x 3,
a depth image without one valid pixel (`DepthImageError`: every pixel NaN or infinite, or
none above 0 m), a frame with fewer rows or columns than the normals' window
(`FrameTooSmallError`: a single row or column, a single pixel), a setting or intrinsics out of
range, and a camera pose that is not a rigid transform (a rotation and a translation, last
row ``0 0 0 1``). The core checks the frame, the settings and the pose again itself
(``validation.hpp``), so that no input reaches a stage that cannot work on it.
"""

from __future__ import annotations

import dataclasses
import enum
import functools
import os
from collections.abc import Callable, Sequence
from typing import Protocol, TypeVar

import numpy as np

from . import _core
from .config import PerceptionConfig, to_core

FEATURE_NAMES: tuple[str, ...] = (
    "normal_x",
    "normal_y",
    "normal_z",
    "curvature",  # 7.4.2 item 1
    "plane_ratio",
    "cylinder_ratio",
    "sphere_ratio",
    "line_ratio",  # item 2
    *(f"{channel}_bin{b}" for channel in "rgb" for b in range(4)),  # item 3
    "centroid_x",
    "centroid_y",
    "centroid_z",  # item 4
    "surface_size",
    "cubic_size",
    "width",
    "height",
    "depth",
)
"""The 28 features in the core's order (``features.hpp``; docs/perception.md)."""
assert len(FEATURE_NAMES) == _core._FEATURE_COUNT

# MLESAC reports each degenerate sample of a small surface on the console; that is expected
# here, so PCL's messages are off unless RS_SYMBOL_GROUNDING_PCL_MESSAGES=1.
_core._set_pcl_messages(on=os.environ.get("RS_SYMBOL_GROUNDING_PCL_MESSAGES") == "1")


RIGID_TOLERANCE = 1e-3
"""How far a camera pose's rotation may be from orthonormal (``|R^T R - I|``, ``|det R - 1|``)."""


class DepthProblem(enum.Enum):
    """Why a depth image holds nothing perception can use."""

    NOT_FINITE = "no finite depth: every pixel is NaN or infinite"
    NOT_POSITIVE = "no depth above 0 m: every finite pixel is zero or negative"
    OUT_OF_RANGE = "no depth within filter.min_depth .. filter.max_depth"
    """Readable, but nothing in the range the filter keeps (the node drops such frames)."""


class DepthImageError(ValueError):
    """A depth image without one valid pixel; ``problem`` says why."""

    def __init__(self, problem: DepthProblem) -> None:
        super().__init__(f"depth image has no valid pixel ({problem.value})")
        self.problem = problem


def depth_problem(depth: np.ndarray, config: PerceptionConfig | None = None) -> DepthProblem | None:
    """Why ``depth`` (metres) holds no pixel perception can use with ``config``, or None."""
    depth = np.asarray(depth)
    limits = (config or PerceptionConfig()).filter
    # The usual frame has a pixel in range: one pass finds it (NaN compares false).
    lower = depth > 0.0 if limits.min_depth <= 0.0 else depth >= limits.min_depth
    upper = depth <= limits.max_depth if np.isfinite(limits.max_depth) else depth < np.inf
    if np.logical_and(lower, upper, out=lower).any():
        return None
    finite = np.isfinite(depth)
    if not finite.any():
        return DepthProblem.NOT_FINITE
    values = depth[finite]
    if not (values > 0).any():
        return DepthProblem.NOT_POSITIVE
    if not ((values >= limits.min_depth) & (values <= limits.max_depth)).any():
        return DepthProblem.OUT_OF_RANGE
    return None


FrameTooSmallError = _core._FrameTooSmallError
"""A `ValueError`: the frame has fewer rows or columns than the integral-image normals need
(``2 * (normal_smoothing / stride) * stride + 1`` pixels a side), so no surface can have a
normal; the message names the size, the least size and the two settings."""


class CameraInfoLike(Protocol):
    """What carries a camera's intrinsics: sensor_msgs/CameraInfo, en_sim's CameraInfo."""

    @property
    def K(self) -> Sequence[float]:  # noqa: N802 (CameraInfo's field)
        """The row-major 3 x 3 camera matrix."""


@dataclasses.dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics of the depth-registered colour camera."""

    fx: float
    fy: float
    cx: float
    cy: float

    def __post_init__(self) -> None:
        # The core refuses focal lengths of 0 or less; NaN or infinity would pass it and
        # place every point nowhere, a frame answered with "nothing" and no warning.
        values = (self.fx, self.fy, self.cx, self.cy)
        if not all(np.isfinite(value) for value in values):
            raise ValueError(f"intrinsics (fx, fy, cx, cy) must be finite, got {values}")

    @classmethod
    def from_camera_info(cls, info: CameraInfoLike) -> Intrinsics:
        """From anything with a row-major 3 x 3 ``K`` (sensor_msgs/CameraInfo, en_sim)."""
        k = list(info.K)
        return cls(fx=float(k[0]), fy=float(k[4]), cx=float(k[2]), cy=float(k[5]))

    @classmethod
    def coerce(cls, value: IntrinsicsLike) -> Intrinsics:
        """An `Intrinsics`, a CameraInfo, or a sequence (fx, fy, cx, cy)."""
        if isinstance(value, Intrinsics):
            return value
        if hasattr(value, "K"):
            return cls.from_camera_info(value)
        values = [float(v) for v in value]
        if len(values) != 4:
            raise ValueError(f"intrinsics are four numbers (fx, fy, cx, cy), got {len(values)}")
        return cls(*values)


IntrinsicsLike = Intrinsics | CameraInfoLike | Sequence[float]
"""What `Intrinsics.coerce` takes: intrinsics, a camera info, or (fx, fy, cx, cy)."""


@dataclasses.dataclass(frozen=True)
class Surface:
    """One region of the segmentation."""

    pixels: np.ndarray
    """Flat indices (row * width + column) of its pixels in the full-resolution image."""
    features: np.ndarray
    """The 28 features (float32), in `FEATURE_NAMES` order."""
    object: int = -1
    """The object it belongs to (0, 1, ... in a frame) with ``objects.stage: objects``;
    -1 from region growing, which knows surfaces only."""


def segment(
    depth: np.ndarray,
    rgb: np.ndarray,
    intrinsics: IntrinsicsLike,
    config: PerceptionConfig | None = None,
    camera_pose: np.ndarray | None = None,
) -> list[Surface]:
    """Filter, region growing and the features of each surface (7.4.1, 7.4.2), centroids
    in the reference frame of `camera_pose` (the nominal mounting when None)."""
    return segment_timed(depth, rgb, intrinsics, config, camera_pose)[0]


def extract_features(
    depth: np.ndarray,
    rgb: np.ndarray,
    intrinsics: IntrinsicsLike,
    config: PerceptionConfig | None = None,
    camera_pose: np.ndarray | None = None,
) -> np.ndarray:
    """The (n_surfaces, 28) feature matrix of one frame: what the templates see."""
    return _run(_core._perceive, depth, rgb, intrinsics, config, camera_pose)[0]


def segment_timed(
    depth: np.ndarray,
    rgb: np.ndarray,
    intrinsics: IntrinsicsLike,
    config: PerceptionConfig | None = None,
    camera_pose: np.ndarray | None = None,
) -> tuple[list[Surface], dict[str, float]]:
    """`segment`, and the milliseconds of the core's stages (``conversion``, ``normals``,
    ``region_growing`` (the whole object stage when it is on), ``features``): the
    benchmark's profile."""
    features, pixels, objects, times = _run(
        _core._perceive_objects, depth, rgb, intrinsics, config, camera_pose
    )
    surfaces = [Surface(p, f, int(o)) for p, f, o in zip(pixels, features, objects, strict=True)]
    return surfaces, dict(times)


def nominal_camera_pose(config: PerceptionConfig | None = None) -> np.ndarray:
    """The optical frame (x right, y down, z forward) in the frame on the floor under the
    camera (x forward, y left, z up): the camera's mounting of ``config.filter``."""
    return _core._nominal_camera_pose(filter=to_core(config or PerceptionConfig()).filter)


_Result = TypeVar("_Result")


def _run(
    perceive: Callable[..., _Result],
    depth: np.ndarray,
    rgb: np.ndarray,
    intrinsics: IntrinsicsLike,
    config: PerceptionConfig | None,
    camera_pose: np.ndarray | None,
) -> _Result:
    """``perceive`` (``_core._perceive`` or ``_perceive_objects``) on checked input."""
    depth, rgb = _checked(depth, rgb)
    core = core_config(config or PerceptionConfig())
    pose = (
        _core._nominal_camera_pose(filter=core.filter)
        if camera_pose is None
        else _checked_pose(camera_pose)
    )
    k = Intrinsics.coerce(intrinsics)
    core_intrinsics = _core._Intrinsics()
    core_intrinsics.fx, core_intrinsics.fy = k.fx, k.fy
    core_intrinsics.cx, core_intrinsics.cy = k.cx, k.cy
    return perceive(depth=depth, rgb=rgb, intrinsics=core_intrinsics, config=core, camera_pose=pose)


@functools.lru_cache(maxsize=16)
def core_config(config: PerceptionConfig) -> _core._PerceptionConfig:
    """`to_core` of a config, built once: the struct is read, never changed, by the core, and
    rebuilding it took 0.5 ms of a frame's CPU (mOSD, the Kinect profile)."""
    return to_core(config)


def _checked_pose(camera_pose: np.ndarray) -> np.ndarray:
    pose = np.asarray(camera_pose, dtype=float)
    if pose.shape != (4, 4) or not np.all(np.isfinite(pose)):
        raise ValueError(f"camera_pose must be a finite 4 x 4 transform, not of shape {pose.shape}")
    rotation = pose[:3, :3]
    skew = float(np.abs(rotation.T @ rotation - np.eye(3)).max())
    det = float(np.linalg.det(rotation))
    if skew > RIGID_TOLERANCE or abs(det - 1.0) > RIGID_TOLERANCE:
        raise ValueError(
            "camera_pose is not a rigid transform: its rotation is not orthonormal with "
            f"determinant 1 (|R^T R - I| = {skew:.3g}, det R = {det:.3g})"
        )
    if np.abs(pose[3] - (0.0, 0.0, 0.0, 1.0)).max() > RIGID_TOLERANCE:
        raise ValueError(f"camera_pose is not a rigid transform: last row {pose[3].tolist()}")
    return pose


def _checked(depth: np.ndarray, rgb: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    depth = np.asarray(depth)
    rgb = np.asarray(rgb)
    if depth.size == 0:
        raise ValueError("empty depth image")
    if rgb.size == 0:
        raise ValueError("empty colour image")
    if depth.ndim != 2:
        raise ValueError(f"depth image must be H x W, not of shape {depth.shape}")
    if depth.dtype != np.float32:
        raise ValueError(f"depth image must be float32 metres, not {depth.dtype}")
    if rgb.ndim != 3 or rgb.shape[2] != 3:
        raise ValueError(f"colour image must be H x W x 3, not of shape {rgb.shape}")
    if rgb.dtype != np.uint8:
        raise ValueError(f"colour image must be uint8, not {rgb.dtype}")
    if rgb.shape[:2] != depth.shape:
        raise ValueError(
            f"colour image is {rgb.shape[0]}x{rgb.shape[1]} but depth image is "
            f"{depth.shape[0]}x{depth.shape[1]}"
        )
    problem = depth_problem(depth, PerceptionConfig().plain())
    if problem is not None:
        raise DepthImageError(problem)
    return np.ascontiguousarray(depth), np.ascontiguousarray(rgb)
