"""Camera messages into perception's arrays (no rospy); the perceived concepts go out as
`rs_msgs.concepts.representation_msg` says.

```python
frame = frame_from_images(rgb_msg, depth_msg, info_msg)   # or frame_from_cloud(cloud, info)
concepts = perception.perceive(frame.rgb, frame.depth, frame.intrinsics, camera_pose=T)
publisher.publish(representation_msg(concepts, frame.header))
```
What a camera driver publishes: colour ``rgb8``/``bgr8`` (``rgba8``/``bgra8``), depth
``16UC1`` millimetres (0: no return) or ``32FC1`` metres (NaN or 0: no return), and an
organised ``sensor_msgs/PointCloud2`` with float32 ``x y z`` and a packed ``rgb`` or ``rgba``
field in the camera's optical frame (``depth_image_proc/point_cloud_xyzrgb``). Anything else
raises `FrameError` naming the message and what is wrong with it.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from .config import PerceptionConfig
from .perception import DepthImageError, DepthProblem, Intrinsics, depth_problem


class FrameError(ValueError):
    """A camera message perception cannot read; the message says which and why."""


class DepthFrameError(FrameError):
    """A depth image without one valid pixel; ``problem`` says why."""

    def __init__(self, problem: DepthProblem) -> None:
        super().__init__(str(DepthImageError(problem)))
        self.problem = problem


@dataclasses.dataclass(frozen=True)
class Frame:
    """One RGBD frame as perception takes it."""

    rgb: np.ndarray
    """H x W x 3 uint8."""
    depth: np.ndarray
    """H x W float32 metres along the optical axis, NaN without a return."""
    intrinsics: Intrinsics
    header: Any
    """The std_msgs/Header of the depth image (or cloud): its stamp and optical frame."""


_COLOUR_ORDER = {
    "rgb8": (0, 1, 2, 3),
    "bgr8": (2, 1, 0, 3),
    "rgba8": (0, 1, 2, 4),
    "bgra8": (2, 1, 0, 4),
}
"""Colour encodings: the channel of R, G and B, and the bytes per pixel."""


def frame_from_images(rgb_msg: Any, depth_msg: Any, info_msg: Any) -> Frame:
    """A frame of a registered colour and depth image and the colour camera's info."""
    intrinsics = intrinsics_of(info_msg)
    rgb = colour_image(rgb_msg)
    depth = depth_image(depth_msg)
    if rgb.shape[:2] != depth.shape:
        raise FrameError(
            f"colour image is {rgb.shape[1]}x{rgb.shape[0]} but depth image is "
            f"{depth.shape[1]}x{depth.shape[0]} (width x height): not registered"
        )
    _check_info_size(info_msg, depth.shape)
    return Frame(rgb, depth, intrinsics, depth_msg.header)


def frame_from_cloud(cloud_msg: Any, info_msg: Any | None) -> Frame:
    """A frame of an organised XYZRGB cloud in the optical frame and the camera's info:
    depth is the cloud's z, colour its packed rgb field. The cloud is checked first, so
    that a bad cloud is named as such even before any camera info (None) has come."""
    height, width = int(cloud_msg.height), int(cloud_msg.width)
    if height * width == 0:
        raise FrameError("point cloud is empty (0 points)")
    if height == 1:
        raise FrameError(
            f"point cloud is not organised (height 1, width {width}): perception "
            "needs the camera's pixel grid"
        )
    fields = {f.name: f for f in cloud_msg.fields}
    colour = "rgb" if "rgb" in fields else "rgba" if "rgba" in fields else None
    missing = [n for n in ("x", "y", "z") if n not in fields] + ([] if colour else ["rgb"])
    if missing:
        raise FrameError(
            f"point cloud has no field {', '.join(missing)} (fields: "
            f"{', '.join(sorted(fields)) or 'none'})"
        )
    assert colour is not None  # else "rgb" is missing
    for name in ("x", "y", "z", colour):
        if fields[name].datatype != 7 or fields[name].count not in (0, 1):  # FLOAT32
            raise FrameError(
                f"point cloud field {name!r} must be one FLOAT32 (datatype 7), "
                f"not datatype {fields[name].datatype} x {fields[name].count}"
            )
    step, row_step = int(cloud_msg.point_step), int(cloud_msg.row_step)
    if any(fields[n].offset + 4 > step for n in ("x", "y", "z", colour)):
        raise FrameError(f"point cloud fields do not fit its point_step {step}")
    if row_step < width * step or len(cloud_msg.data) < height * row_step:
        raise FrameError(
            f"point cloud has {len(cloud_msg.data)} bytes of data, but "
            f"{height} rows of {row_step} bytes ({width} points of {step})"
        )
    order: Literal[">", "<"] = ">" if cloud_msg.is_bigendian else "<"
    rows = np.frombuffer(cloud_msg.data, dtype=np.uint8, count=height * row_step)
    rows = rows.reshape(height, row_step)[:, : width * step].reshape(height, width, step)

    def channel(name: str, dtype: str) -> np.ndarray:
        offset = fields[name].offset
        return np.ascontiguousarray(rows[:, :, offset : offset + 4]).view(order + dtype)[..., 0]

    z = channel("z", "f4").astype(np.float32)
    z[~np.isfinite(z) | (z <= 0)] = np.nan
    if not np.isfinite(z).any():
        raise FrameError(
            f"point cloud has no valid point ({height * width} points, all NaN or infinite)"
        )
    packed = channel(colour, "u4")
    rgb = np.stack([(packed >> 16) & 255, (packed >> 8) & 255, packed & 255], axis=-1)
    if info_msg is None:
        raise FrameError(
            "no camera info received yet on camera/rgb/camera_info: the "
            "cloud's intrinsics are unknown"
        )
    intrinsics = intrinsics_of(info_msg)
    _check_info_size(info_msg, z.shape)
    return Frame(rgb.astype(np.uint8), z, intrinsics, cloud_msg.header)


def colour_image(msg: Any) -> np.ndarray:
    """An H x W x 3 uint8 RGB array of a ``rgb8``/``bgr8``/``rgba8``/``bgra8`` image."""
    encoding = msg.encoding.lower()
    if encoding not in _COLOUR_ORDER:
        raise FrameError(
            f"colour image has encoding {msg.encoding!r}; expected one of "
            f"{', '.join(_COLOUR_ORDER)}"
        )
    r, g, b, channels = _COLOUR_ORDER[encoding]
    pixels = _pixels(msg, "colour", channels, np.uint8)
    if (r, g, b, channels) == (0, 1, 2, 3):
        return pixels  # rgb8: the message's own bytes, without a copy
    return np.ascontiguousarray(pixels[:, :, [r, g, b]])


def depth_image(msg: Any) -> np.ndarray:
    """An H x W float32 array in metres, NaN without a return, of a ``16UC1`` (mm) or
    ``32FC1`` (m) image."""
    encoding = msg.encoding.upper()
    if encoding in ("16UC1", "MONO16"):
        millimetres = _pixels(msg, "depth", 1, np.uint16)[:, :, 0]
        none = millimetres == 0
        if none.all():  # every pixel 0, no return
            raise DepthFrameError(DepthProblem.NOT_POSITIVE)
        depth = np.divide(millimetres, np.float32(1000.0), dtype=np.float32)
        depth[none] = np.nan
        return depth
    if encoding != "32FC1":
        raise FrameError(
            f"depth image has encoding {msg.encoding!r}; expected 16UC1 "
            "(millimetres) or 32FC1 (metres)"
        )
    depth = _pixels(msg, "depth", 1, np.float32)[:, :, 0].astype(np.float32)
    problem = depth_problem(depth, PerceptionConfig().plain())
    if problem is not None:
        raise DepthFrameError(problem)
    depth[~np.isfinite(depth) | (depth <= 0)] = np.nan
    return depth


def intrinsics_of(info_msg: Any) -> Intrinsics:
    """The pinhole intrinsics of a sensor_msgs/CameraInfo; an uncalibrated one (fx or fy 0,
    or not finite) is an error."""
    k = np.asarray(list(info_msg.K), dtype=float)
    if k.size != 9 or not np.isfinite(k).all() or k[0] <= 0 or k[4] <= 0:
        raise FrameError(f"camera info has no calibration (K = {k.tolist()})")
    return Intrinsics.from_camera_info(info_msg)


def transform_matrix(transform: Any) -> np.ndarray:
    """A geometry_msgs/Transform as a 4 x 4 homogeneous matrix."""
    t, q = transform.translation, transform.rotation
    return homogeneous((t.x, t.y, t.z), (q.x, q.y, q.z, q.w))


def homogeneous(translation: Iterable[float], quaternion: Iterable[float]) -> np.ndarray:
    """The 4 x 4 transform of a translation (x, y, z) and a quaternion (x, y, z, w),
    normalised; a zero or non-finite quaternion is a `FrameError`."""
    x, y, z, w = (float(v) for v in quaternion)
    norm = x * x + y * y + z * z + w * w
    if not np.isfinite(norm) or norm < 1e-12:
        raise FrameError(f"transform has an invalid rotation ({x}, {y}, {z}, {w})")
    s = 2.0 / norm
    matrix = np.eye(4)
    matrix[:3, :3] = [
        [1 - s * (y * y + z * z), s * (x * y - z * w), s * (x * z + y * w)],
        [s * (x * y + z * w), 1 - s * (x * x + z * z), s * (y * z - x * w)],
        [s * (x * z - y * w), s * (y * z + x * w), 1 - s * (x * x + y * y)],
    ]
    matrix[:3, 3] = [float(v) for v in translation]
    return matrix


def _pixels(msg: Any, what: str, channels: int, dtype: npt.DTypeLike) -> np.ndarray:
    height, width, step = int(msg.height), int(msg.width), int(msg.step)
    if height * width == 0:
        raise FrameError(f"{what} image is empty ({width}x{height})")
    itemsize = np.dtype(dtype).itemsize
    row = width * channels * itemsize
    if step < row or len(msg.data) < height * step:
        raise FrameError(
            f"{what} image {width}x{height} {msg.encoding} needs {height} rows of "
            f"{row} bytes, but has step {step} and {len(msg.data)} bytes of data"
        )
    data = np.frombuffer(msg.data, dtype=np.uint8, count=height * step)
    rows = data.reshape(height, step)[:, :row]
    order: Literal[">", "<"] = ">" if msg.is_bigendian else "<"
    values = np.ascontiguousarray(rows).view(
        np.dtype(dtype).newbyteorder(order) if itemsize > 1 else dtype
    )
    return values.reshape(height, width, channels).astype(dtype, copy=False)


def _check_info_size(info_msg: Any, shape: tuple[int, ...]) -> None:
    width, height = int(info_msg.width), int(info_msg.height)
    if (width, height) != (0, 0) and (height, width) != tuple(shape):
        raise FrameError(
            f"camera info is for {width}x{height} images but the frame is {shape[1]}x{shape[0]}"
        )
