"""Recorded real frames as perception's input: organised labelled PCD files as images.

PCL's segmentation benchmarks store a Kinect frame as an organised cloud with a label per
point (fields ``x y z rgb(a) label``), without the camera's intrinsics. `load_labelled_frame`
gives the depth and colour images `perception.segment` takes, the labels, and intrinsics
fitted to the points (x / z = (u - cx) / fx, y / z = (v - cy) / fy, by least squares).
"""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path

import numpy as np

from . import _core
from .perception import Intrinsics

MIN_POINTS = 100
"""A frame with fewer points with depth cannot give its intrinsics."""


@dataclasses.dataclass(frozen=True)
class LabelledFrame:
    """One labelled recording: what the camera gave and what is in it."""

    name: str
    depth: np.ndarray
    """float32 H x W, metres along the optical axis; NaN without depth."""
    rgb: np.ndarray
    """uint8 H x W x 3."""
    labels: np.ndarray
    """uint32 H x W, the file's label of each point."""
    intrinsics: Intrinsics


class UnorganisedCloudError(ValueError):
    """A readable cloud that is no image (height 1): it cannot be a camera's frame."""


def load_labelled_frame(path: str | os.PathLike) -> LabelledFrame:
    """The frame of an organised labelled PCD file (any of PCL's encodings). Raises
    `ValueError` naming the file when it cannot be read or has fewer than `MIN_POINTS`
    points with depth, `UnorganisedCloudError` when it is not organised."""
    xyz, rgb, labels = _core._load_labelled_pcd(path=str(path))
    if xyz.shape[0] == 1:
        raise UnorganisedCloudError(f"{path}: an unorganised cloud ({xyz.shape[1]} points)")
    z = xyz[..., 2]
    valid = np.isfinite(z) & (z > 0)
    if int(valid.sum()) < MIN_POINTS:
        raise ValueError(f"{path}: fewer than {MIN_POINTS} points with depth")
    rows, cols = np.nonzero(valid)
    fx, cx = np.polyfit(xyz[rows, cols, 0] / z[rows, cols], cols, 1)
    fy, cy = np.polyfit(xyz[rows, cols, 1] / z[rows, cols], rows, 1)
    depth = np.where(valid, z, np.nan).astype(np.float32)
    intrinsics = Intrinsics(float(fx), float(fy), float(cx), float(cy))
    return LabelledFrame(Path(path).stem, depth, rgb, labels, intrinsics)
