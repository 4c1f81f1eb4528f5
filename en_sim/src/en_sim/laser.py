"""A planar laser range finder by ray casting (what sensor_msgs/LaserScan carries).

Beams fan out in the x-y plane of the laser link, counter-clockwise from `angle_min`
(REP 103: 0 straight ahead, positive to the left). They start at `range_min` so that the
robot's own (visual-only) laser housing is not seen; a beam without a hit reads +inf.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet as pb

from .bodies import Quat, Vec3
from .config import LaserConfig


@dataclass(frozen=True)
class LaserScan:
    angle_min: float
    angle_max: float
    angle_increment: float
    range_min: float
    range_max: float
    ranges: np.ndarray
    """float32 metres per beam, +inf where nothing is within range_max."""
    frame_id: str
    stamp: float


class LaserScanner:
    def __init__(self, config: LaserConfig) -> None:
        self.config = config
        self.angles = np.linspace(config.angle_min, config.angle_max, config.beams)

    def scan(self, client: int, position: Vec3, orientation: Quat, stamp: float = 0.0) -> LaserScan:
        c = self.config
        rotation = np.asarray(pb.getMatrixFromQuaternion(orientation)).reshape(3, 3)
        directions = np.stack([np.cos(self.angles), np.sin(self.angles), 0 * self.angles], 1)
        directions = directions @ rotation.T
        starts = np.asarray(position) + directions * c.range_min
        ends = np.asarray(position) + directions * c.range_max
        hits = pb.rayTestBatch(starts.tolist(), ends.tolist(), physicsClientId=client)
        fractions = np.array([hit[2] if hit[0] >= 0 else np.inf for hit in hits])
        ranges = c.range_min + fractions * (c.range_max - c.range_min)
        increment = (c.angle_max - c.angle_min) / max(c.beams - 1, 1)
        return LaserScan(
            c.angle_min,
            c.angle_max,
            increment,
            c.range_min,
            c.range_max,
            ranges.astype(np.float32),
            c.frame_id,
            stamp,
        )
