"""Driving along a path and seeing the doorway blocked: the geometry of the behaviours.

Pure functions and a small path follower over `en_sim` poses and laser scans; no
pybullet, no ROS. The follower is pure pursuit on a polyline (a point `lookahead` ahead
along the current leg, turning in place first when it lies more than `_TURN_IN_PLACE` off the
heading), which keeps RITA on an entrance's axis through the 1.0 m door.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from en_nav.navigation import corridor_distance as nav_corridor_distance
from en_sim import LaserScan, Pose2D

_TURN_IN_PLACE = 0.6
"""Heading error (rad) above which the robot turns on the spot instead of driving."""
_GOAL_TOLERANCE = 0.08
_CORNER_RADIUS = 0.3
"""A waypoint between legs counts as passed this close (m)."""


def corridor_distance(scan: LaserScan, half_width: float) -> float:
    """Distance ahead (laser x) of the nearest return within `half_width` of the centre
    line; +inf when the corridor is free up to the laser's range. The blocked rule's
    measure, the same as en_nav's move_base sees on the `scan` topic."""
    return nav_corridor_distance(scan.ranges, scan.angle_min, scan.angle_increment, half_width)


@dataclass
class PathFollower:
    """Pure pursuit along `waypoints` (world x, y); `progress` is the path length covered."""

    waypoints: list[tuple[float, float]]
    cruise_speed: float
    turn_speed: float
    lookahead: float
    leg: int = 0
    progress: float = 0.0

    def __post_init__(self) -> None:
        if len(self.waypoints) < 2:
            raise ValueError("a path needs at least two waypoints")
        legs = zip(self.waypoints, self.waypoints[1:], strict=False)
        self.lengths = [math.dist(a, b) for a, b in legs]

    @property
    def done(self) -> bool:
        return self.leg >= len(self.lengths)

    @property
    def goal(self) -> tuple[float, float]:
        return self.waypoints[-1]

    def command(self, pose: Pose2D) -> tuple[float, float]:
        """(v, omega) towards the path from `pose`; (0, 0) once the goal is reached."""
        self._advance(pose)
        if self.done:
            return 0.0, 0.0
        target = self._target(pose)
        error = _wrap(math.atan2(target[1] - pose.y, target[0] - pose.x) - pose.yaw)
        omega = max(-self.turn_speed, min(self.turn_speed, 2.0 * error))
        if abs(error) > _TURN_IN_PLACE:
            return 0.0, omega
        remaining = (
            math.dist((pose.x, pose.y), self.goal)
            if self.leg == len(self.lengths) - 1
            else math.inf
        )
        speed = min(self.cruise_speed, 0.3 + remaining)  # slow down for the goal
        return speed * math.cos(error), omega

    def _advance(self, pose: Pose2D) -> None:
        """Move on to the next leg once the robot is past, or near, the end of this one."""
        while not self.done:
            start, end = self.waypoints[self.leg], self.waypoints[self.leg + 1]
            along = _along(start, end, (pose.x, pose.y))
            covered = max(0.0, min(along, self.lengths[self.leg]))
            self.progress = sum(self.lengths[: self.leg]) + covered
            last = self.leg == len(self.lengths) - 1
            near = math.dist((pose.x, pose.y), end) < (_GOAL_TOLERANCE if last else _CORNER_RADIUS)
            if along >= self.lengths[self.leg] or near:
                self.leg += 1
            else:
                return

    def _target(self, pose: Pose2D) -> tuple[float, float]:
        """A point `lookahead` ahead of the robot's projection, on the current leg."""
        start, end = self.waypoints[self.leg], self.waypoints[self.leg + 1]
        along = max(0.0, _along(start, end, (pose.x, pose.y))) + self.lookahead
        t = min(1.0, along / self.lengths[self.leg]) if self.lengths[self.leg] > 0 else 1.0
        return (start[0] + t * (end[0] - start[0]), start[1] + t * (end[1] - start[1]))


def _along(
    start: tuple[float, float], end: tuple[float, float], point: tuple[float, float]
) -> float:
    """Signed distance of `point`'s projection from `start` along the segment's direction."""
    dx, dy = end[0] - start[0], end[1] - start[1]
    norm = math.hypot(dx, dy)
    if norm == 0.0:
        return 0.0
    return ((point[0] - start[0]) * dx + (point[1] - start[1]) * dy) / norm


def _wrap(angle: float) -> float:
    return math.atan2(math.sin(angle), math.cos(angle))
