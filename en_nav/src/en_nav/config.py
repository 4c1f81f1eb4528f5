"""The navigation's settings: one typed schema with its defaults, dotted keys.

The same dotted keys are in ``en_nav/config/move_base.yaml`` and are the ``move_base``
node's private parameters (``~drive/cruise_speed``, ...). The defaults are the live demo's
(en_sim's ``config/rita_sim.yaml``: speeds and the blocked rule of thesis 3.6's failure,
"the entrance is blocked") where it has one, else move_base's (tolerances, rates).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from rs_util.config import ConfigError, merge

__all__ = ["ConfigError", "NavConfig", "load_config"]


@dataclass(frozen=True)
class DriveConfig:
    """How the controller drives a differential base (m, s, rad)."""

    cruise_speed: float = 0.6
    """Forward speed on the way (rita_sim's drive.cruise_speed)."""
    turn_speed: float = 1.2
    """Largest turn rate (rita_sim's drive.turn_speed)."""
    min_turn_speed: float = 0.2
    """Smallest turn rate while turning on the spot, so that friction cannot stop it short."""
    heading_gain: float = 2.0
    """Turn rate per radian of heading error."""
    turn_in_place: float = 0.6
    """Heading error (rad) above which the robot turns on the spot instead of driving."""
    approach: float = 0.3
    """Speed at the goal: the robot slows to ``approach + distance`` in its last metre."""


@dataclass(frozen=True)
class GoalConfig:
    """When a goal is reached (move_base's base_local_planner defaults, yaw relaxed)."""

    xy_tolerance: float = 0.1
    """Within this distance of the goal's position (m); then it turns to the goal's yaw..."""
    yaw_tolerance: float = 0.1
    """...until within this of it (rad)."""


@dataclass(frozen=True)
class BlockedConfig:
    """When the way is blocked (rita_sim's detection: thesis 3.6's blocked entrance)."""

    stop_distance: float = 0.9
    """A laser return this close ahead (laser x) inside the corridor stops the robot..."""
    corridor_half_width: float = 0.32
    """...within this of the robot's centre line (half the chassis plus 9 cm)..."""
    patience: float = 1.5
    """...and when the way stays blocked this long (s), the goal is aborted."""


@dataclass(frozen=True)
class ProgressConfig:
    """When a goal makes no progress (rita_sim's detection: a stall of ``enter_room``)."""

    stall_time: float = 4.0
    """Driving towards the goal without getting ``stall_progress`` closer for this long
    (s) aborts it: the robot is stuck on something beside its corridor."""
    stall_progress: float = 0.05


@dataclass(frozen=True)
class NavConfig:
    drive: DriveConfig = field(default_factory=DriveConfig)
    goal: GoalConfig = field(default_factory=GoalConfig)
    blocked: BlockedConfig = field(default_factory=BlockedConfig)
    progress: ProgressConfig = field(default_factory=ProgressConfig)
    frame: str = "odom"
    """The frame goals are in (empty frame_id: this one) and the odometry's: the arena's
    world frame (en_sim.frames.WORLD_FRAME), which is its map."""
    rate: float = 10.0
    """Control steps per second (rita_sim's control period, 0.1 s)."""
    odom_timeout: float = 1.0
    """A goal is aborted when no odometry came for this long (s)."""
    scan_timeout: float = 1.0
    """...or no laser scan: a robot that cannot see its way does not drive it."""
    sensor_sync: float = 0.0
    """Wall seconds each control step waits for odometry and a scan newer than those of the
    last step (a simulator in lock-step publishes them with its clock, on topics that may
    come later than the clock); 0: the newest as they came (a real robot's drivers)."""
    action: str = "move_base"
    """The action's name (resolved in the node's namespace)."""
    odom_topic: str = "odom"
    scan_topic: str = "scan"
    cmd_vel_topic: str = "cmd_vel"


def load_config(values: dict[str, Any] | None = None, where: str = "move_base") -> NavConfig:
    """A `NavConfig` with ``values`` (nested dicts or dotted keys) over the defaults; an
    unknown key, a value of the wrong type or a number out of range is a `ConfigError`
    naming its dotted key."""
    return merge(NavConfig(), values, where=where, check=_check)


_POSITIVE = {"drive.cruise_speed", "drive.turn_speed", "drive.heading_gain", "rate"}
_POSITIVE |= {"goal.xy_tolerance", "goal.yaw_tolerance", "odom_timeout", "scan_timeout"}
_POSITIVE |= {"blocked.stop_distance", "blocked.corridor_half_width", "progress.stall_time"}
_NAMES = {"frame", "action", "odom_topic", "scan_topic", "cmd_vel_topic"}


def _check(key: str, value: Any) -> None:
    """Numbers are finite and not negative (speeds, tolerances and rates above 0); names
    are not empty."""
    if key in _NAMES:
        if not str(value).strip():
            raise ValueError("must not be empty")
        return
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return
    if not math.isfinite(value) or value < 0:
        raise ValueError(f"must be finite and not negative, not {value!r}")
    if key in _POSITIVE and value == 0:
        raise ValueError("must be above 0")
