"""Overview pictures of a situation, like figure 7.4: a top view and a side view, and PNGs.

These are an onlooker's cameras, not the robot's sensors: they look at the stretch between
the robot and what it faces, from high above (robot at the bottom, looking up the image)
and from the robot's right-hand side.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pybullet as pb

from .types import Pose2D

OVERVIEW_SIZE = (640, 480)
"""Width and height of the overview pictures."""


def top_view(
    client: int, robot: Pose2D, ahead: float, size: tuple[int, int] = OVERVIEW_SIZE
) -> np.ndarray:
    """Looking straight down on the stretch from behind the robot to `ahead` metres on."""
    centre = robot.compose(Pose2D(ahead / 2.0, 0.0))
    height, span = 20.0, ahead + 2.0
    # The image is wider than tall: the robot's heading runs up the shorter, vertical side.
    fov = math.degrees(2.0 * math.atan(span / 2.0 / height))
    up = (math.cos(robot.yaw), math.sin(robot.yaw), 0.0)
    return _render(client, (centre.x, centre.y, height), (centre.x, centre.y, 0.0), up, fov, size)


def side_view(
    client: int, robot: Pose2D, ahead: float, size: tuple[int, int] = OVERVIEW_SIZE
) -> np.ndarray:
    """Looking across the stretch from the robot's right, at about eye height."""
    centre = robot.compose(Pose2D(ahead / 2.0, 0.0))
    distance = 3.0 * ahead  # far off, so that the perspective flattens out
    eye = robot.compose(Pose2D(ahead / 2.0, -distance))
    span = (ahead + 2.5) * size[1] / size[0]
    fov = math.degrees(2.0 * math.atan(span / 2.0 / distance))
    return _render(client, (eye.x, eye.y, 1.0), (centre.x, centre.y, 0.9), (0, 0, 1), fov, size)


def save_png(path: str | Path, rgb: np.ndarray) -> Path:
    """Write an H x W x 3 uint8 image as PNG (folders made as needed)."""
    import matplotlib.image  # imported here: only picture-writing code needs matplotlib

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    matplotlib.image.imsave(path, np.asarray(rgb, np.uint8))
    return path


def _render(
    client: int,
    eye: Sequence[float],
    target: Sequence[float],
    up: Sequence[float],
    fov: float,
    size: tuple[int, int],
) -> np.ndarray:
    width, height = size
    view = pb.computeViewMatrix(eye, target, up, physicsClientId=client)
    projection = pb.computeProjectionMatrixFOV(
        fov, width / height, 0.5, 60.0, physicsClientId=client
    )
    _, _, rgba, _, _ = pb.getCameraImage(
        width,
        height,
        view,
        projection,
        renderer=pb.ER_TINY_RENDERER,
        lightDirection=(0.4, -0.3, 1.0),
        shadow=0,
        physicsClientId=client,
    )
    return np.reshape(rgba, (height, width, 4))[:, :, :3].astype(np.uint8)
