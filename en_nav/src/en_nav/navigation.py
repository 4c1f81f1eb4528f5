"""Driving a differential base to a pose, and the rule that gives up on a blocked way.

ROS-free: `Navigation` is given the robot's pose and what the laser sees ahead once per
control step and answers with a velocity command and whether the goal is reached, still on
its way, or aborted because the way stayed blocked. The ``move_base`` node runs it on
odometry and the laser scan and publishes its commands on ``cmd_vel``.

The controller, in order: (1) far from the goal's position, turn on the spot towards it
while the heading error exceeds ``turn_in_place``, else drive towards it, slowing down in
the last metre; (2) once within ``xy_tolerance`` (latched, as move_base's
``latch_xy_goal_tolerance``), turn on the spot to the goal's yaw; (3) within
``yaw_tolerance`` of it, the goal is reached. While it drives towards the goal the laser's
corridor ahead is its way: a return closer than ``stop_distance`` (and closer than the
goal) stops it, and a way blocked for ``patience`` seconds aborts the goal, as rita_sim's
``enter_room`` fails at a blocked entrance (thesis 3.6); so does driving that gets it less
than ``stall_progress`` closer in ``stall_time`` (stuck on something beside the corridor).
"""

from __future__ import annotations

import enum
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from en_nav.config import NavConfig

_EPSILON = 1e-9
"""Slack for comparing simulated times built from sums of control periods."""


@dataclass(frozen=True)
class Pose:
    """A planar pose in the navigation's frame (m, rad)."""

    x: float
    y: float
    yaw: float


class Outcome(enum.Enum):
    """Where a goal stands after a control step."""

    DRIVING = "driving"
    """On its way (or stopped in front of something that may still move away)."""
    ARRIVED = "arrived"
    """Within the position and yaw tolerances: the goal succeeded."""
    BLOCKED = "blocked"
    """The way stayed blocked for ``blocked.patience`` seconds: the goal is aborted."""
    STALLED = "stalled"
    """Driving towards the goal got it no closer for ``progress.stall_time``: aborted."""


@dataclass(frozen=True)
class Step:
    """One control step's answer: the velocity command and the goal's outcome."""

    linear: float
    angular: float
    outcome: Outcome
    reason: str = ""
    """Why the goal was aborted (the action's status text), empty otherwise."""


STOP = (0.0, 0.0)


def corridor_distance(
    ranges: Sequence[float] | np.ndarray,
    angle_min: float,
    angle_increment: float,
    half_width: float,
) -> float:
    """Distance ahead (laser x) of the nearest return within ``half_width`` of the centre
    line; +inf when the corridor is free up to the laser's range (non-finite ranges are no
    return)."""
    values = np.asarray(ranges, dtype=float)
    angles = angle_min + angle_increment * np.arange(values.size)
    finite = np.isfinite(values)
    x = values[finite] * np.cos(angles[finite])
    y = values[finite] * np.sin(angles[finite])
    ahead = x[(x > 0.0) & (np.abs(y) < half_width)]
    return float(ahead.min()) if ahead.size else math.inf


class Navigation:
    """One goal: ``step`` it once per control period until it is no longer DRIVING."""

    def __init__(self, goal: Pose, config: NavConfig) -> None:
        self.goal = goal
        self.config = config
        self.at_position = False
        """Within ``xy_tolerance`` once: only the yaw is left (latched)."""
        self.blocked_since: float | None = None
        """When the way ahead became blocked (None: it is free)."""
        self.progress_mark: tuple[float, float] | None = None
        """(when, distance) of the last progress while driving (None: not driving)."""

    def distance(self, pose: Pose) -> float:
        return math.hypot(self.goal.x - pose.x, self.goal.y - pose.y)

    def step(self, pose: Pose, ahead: float, now: float) -> Step:
        """The command for the next period from ``pose``, with ``ahead`` the laser's
        `corridor_distance` and ``now`` the time in seconds."""
        goal, drive = self.config.goal, self.config.drive
        distance = self.distance(pose)
        if not self.at_position and distance <= goal.xy_tolerance:
            self.at_position = True
        # (2), (3): at the position, turn to the goal's yaw.
        if self.at_position:
            self.blocked_since = self.progress_mark = None
            error = _wrap(self.goal.yaw - pose.yaw)
            if abs(error) <= goal.yaw_tolerance:
                return Step(*STOP, Outcome.ARRIVED)
            return Step(0.0, self._turn(error, spot=True), Outcome.DRIVING)
        # (1) towards the position: on the spot while the heading is far off.
        heading = _wrap(math.atan2(self.goal.y - pose.y, self.goal.x - pose.x) - pose.yaw)
        if abs(heading) > drive.turn_in_place:
            self.blocked_since = self.progress_mark = None
            return Step(0.0, self._turn(heading, spot=True), Outcome.DRIVING)
        blocked = self.config.blocked
        if ahead < blocked.stop_distance and ahead < distance:
            if self.blocked_since is None:
                self.blocked_since = now
            waited = now - self.blocked_since
            if waited >= blocked.patience - _EPSILON:
                reason = (
                    f"blocked: something {ahead:.2f} m ahead stayed in the way for "
                    f"{waited:.1f} s ({distance:.2f} m from the goal)"
                )
                return Step(*STOP, Outcome.BLOCKED, reason)
            self.progress_mark = None
            return Step(*STOP, Outcome.DRIVING)  # stop in front of it: it may move away
        self.blocked_since = None
        progress = self.config.progress
        if (
            self.progress_mark is None
            or distance <= self.progress_mark[1] - progress.stall_progress
        ):
            self.progress_mark = (now, distance)
        elif now - self.progress_mark[0] >= progress.stall_time - _EPSILON:
            reason = (
                f"stalled: less than {progress.stall_progress:g} m closer to the goal in "
                f"{now - self.progress_mark[0]:.1f} s ({distance:.2f} m from it)"
            )
            return Step(*STOP, Outcome.STALLED, reason)
        speed = min(drive.cruise_speed, drive.approach + distance)
        return Step(speed * math.cos(heading), self._turn(heading, spot=False), Outcome.DRIVING)

    def _turn(self, error: float, spot: bool) -> float:
        """The turn rate for a heading ``error``: proportional, at most ``turn_speed`` and,
        on the spot, at least ``min_turn_speed``."""
        drive = self.config.drive
        omega = max(-drive.turn_speed, min(drive.turn_speed, drive.heading_gain * error))
        if spot and abs(omega) < drive.min_turn_speed:
            omega = math.copysign(min(drive.min_turn_speed, drive.turn_speed), error)
        return omega


def _wrap(angle: float) -> float:
    return math.atan2(math.sin(angle), math.cos(angle))
