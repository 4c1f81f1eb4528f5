"""The live demo's configuration: one typed schema with its defaults, dotted keys.

The same dotted keys are used in `en_sim/config/rita_sim.yaml` and as the `rita_sim` node's
private parameters (`~world/cruise_speed`, ...). `load_config` validates a nested dict and
names the key of any value it rejects; `flatten` lists every value for the node's log.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from rs_util.config import ConfigError, flatten, merge

__all__ = ["ConfigError", "LiveConfig", "flatten", "load_config"]


@dataclass(frozen=True)
class DriveConfig:
    """How the executor's behaviours drive RITA (m, s, rad)."""

    control_period: float = 0.1
    """Simulated seconds per control step: one laser scan, one (v, omega) command."""
    cruise_speed: float = 0.6
    turn_speed: float = 1.2
    lookahead: float = 0.8
    """Pure-pursuit distance along the path's current leg."""
    inside: float = 1.0
    """The goal of `enter_room`: this far inside the room, on the entrance's axis."""
    start_back: tuple[float, float] = (0.3, 1.5)
    """A random start is this much further back than the stand pose (uniform range)..."""
    start_lateral: float = 1.0
    """...and up to this far to either side of the entrance's axis..."""
    start_yaw: float = 0.5
    """...with up to this heading error (thesis 3.8's orientation noise)."""
    corner_margin: float = 1.5
    """`alternative_route` passes the room's corners this far out."""
    cmd_vel_hold: float = 0.5
    """A `cmd_vel` (when no behaviour drives) drives for this long. A controller that
    sends one each control period (en_nav's move_base) runs in lock-step with the
    physics at ``control_period``: each command is one period, and the physics waits for
    the next."""


@dataclass(frozen=True)
class DetectionConfig:
    """When `enter_room` fails: something in the doorway corridor, or no progress."""

    stop_distance: float = 0.9
    """A laser return this close ahead (from the laser, in its x) inside the corridor..."""
    corridor_half_width: float = 0.32
    """...and within this of the robot's centre line (half the chassis plus 9 cm)..."""
    patience: float = 1.5
    """...for this long means the entrance is blocked (something may still move away)."""
    stall_time: float = 4.0
    """No more than `stall_progress` along the path in this long also fails."""
    stall_progress: float = 0.05


@dataclass(frozen=True)
class RecoveryConfig:
    """The recovery and alternative behaviours carried out in the physics."""

    push_speed: float = 0.8
    """A shove: a ball hit this fast rolls away faster than RITA follows it."""
    push_distance: float = 1.2
    """`push` drives forward this far; it succeeds when the robot got at least..."""
    push_min_progress: float = 1.05
    """...this far (a box or a person held on their feet stop it after the gap)."""
    push_timeout: float = 5.0
    push_settle: float = 1.0
    """After pushing, the robot waits this long (a ball rolls on)..."""
    push_back_off: float = 0.6
    """...and, when it got through, backs off this far to let the ball roll clear..."""
    push_back_speed: float = 0.3
    """...at this speed. Shoving is quick; the whole push takes about 10 s (thesis 3.8.1)."""
    ask_sentence: str = "Excuse me, could you please step aside? I would like to enter the room."
    ask_speech_time: float = 3.0
    """Saying the sentence takes this long; people react once it has been said (thesis
    3.4: speech synthesis, about 15 words at 5 words a second)."""
    ask_timeout: float = 5.0
    """`ask` fails when the doorway corridor is not free this long after the sentence."""
    speech: bool = False
    """People hear the robot's ask as sound: espeak-ng says it and the speech recogniser
    (rs_speech, free dictation) is what they understand of it; false: they hear its text."""


@dataclass(frozen=True)
class EpisodeConfig:
    """What the world builds for each attempt (thesis 3.6, SPEC 2 and 3)."""

    failures: str = ""
    """The failure plan, ``module:callable`` (`en_sim.live.failures`); empty: none, every
    way is free. ``arena.launch`` names the experiments' plan,
    ``rs_exp.arena_failures:ScenarioFailures``."""
    scenario: str = "scenario1"
    """The scenario the plan draws from (the plan's own names)."""
    seed: int = 1
    attempts: int = 100
    """Failure situations drawn for the run (the brain's `~attempts` should match)."""
    person_complies: float = 0.9
    """Probability that a person asked to step aside does (SPEC 2: p of `ask`)."""
    passer_by_leaves: float = 0.9
    """"Nothing" (thesis 3.6.2, 1.): a passer-by blocks the door at the failure and walks
    on by themselves with this probability (SPEC 2: p of `continue`)."""
    other_entrance_blocked: float = 0.5
    """Probability that each other entrance has a box at its blocking position (SPEC 2:
    `alternative_route` succeeds with p = 0.5)."""


@dataclass(frozen=True)
class SensorRates:
    """Publication rates in Hz of simulated time; 0 disables a periodic stream."""

    clock: float = 100.0
    odom: float = 20.0
    joint_states: float = 10.0
    scan: float = 10.0
    camera: float = 0.0
    """Rendering costs 0.1-0.25 s of wall time a frame; 0: only at each failure and on
    `~render`. Simulated time stands still while a frame is rendered."""
    camera_on_failure: bool = True


@dataclass(frozen=True)
class PacingConfig:
    """How simulated time relates to wall time (SPEC: the run is repeatable)."""

    idle_step: float = 0.05
    """Simulated seconds per loop while no behaviour runs (the brain is deciding)..."""
    idle_wall: float = 0.01
    """...and the wall seconds each such step takes, so the brain's 10 Hz ticks see it."""
    max_speed: float = 0.0
    """Upper bound of simulated seconds per wall second while behaviours run; 0: none."""
    controller_wait: float = 1.0
    """While a move_base goal is active and no command drives the robot, the clock waits up
    to this many wall seconds for the controller's next ``cmd_vel`` instead of idling on:
    the controller's time is then the physics' (lock-step), whatever the load. Past it (a
    controller that died or fell behind) the clock idles on. 0: it never waits."""


@dataclass(frozen=True)
class LiveConfig:
    drive: DriveConfig = field(default_factory=DriveConfig)
    detection: DetectionConfig = field(default_factory=DetectionConfig)
    recovery: RecoveryConfig = field(default_factory=RecoveryConfig)
    episode: EpisodeConfig = field(default_factory=EpisodeConfig)
    rates: SensorRates = field(default_factory=SensorRates)
    pacing: PacingConfig = field(default_factory=PacingConfig)
    frames_dir: str = ""
    """Where `~save_frames` and the first `frames_at_failures` failures write PNGs."""
    frames_at_failures: int = 0
    record: str = ""
    """A JSON-lines file of every attempt as the world saw it (empty: none)."""
    truth_symbols: bool = True
    """Publish the scene's ground-truth symbols on `symbols` at each failure; false: the
    `symbol_perception` node reads them from the camera frame rendered at the failure,
    and the failure is told once it has answered."""
    perception_timeout: float = 5.0
    """Without ground-truth symbols: wall seconds simulated time stands still for
    perception's answer to the failure's frame."""


def load_config(values: dict[str, Any] | None = None) -> LiveConfig:
    """A `LiveConfig` with `values` (nested dicts or dotted keys) over the defaults; an
    unknown key, a value of the wrong type or a negative or infinite number is a
    `ConfigError` naming its dotted key."""
    return merge(LiveConfig(), values, where="rita_sim", check=_finite_and_not_negative)


def _finite_and_not_negative(key: str, value: Any) -> None:
    """Every number of the demo is a rate, a time, a length or a probability."""
    for number in value if isinstance(value, tuple) else (value,):
        if (
            isinstance(number, (int, float))
            and not isinstance(number, bool)
            and (not math.isfinite(number) or number < 0)
        ):
            raise ValueError(f"must be finite and not negative, not {value!r}")
