"""The experiment's behaviours as the executor carries them out in the physics.

The brain decides *which* behaviour runs (en_behavior's remote behaviours); these classes
are what `enter_room`, `push`, `ask` and `alternative_route` do on the robot (thesis
3.6.1). Each is stepped by the world once per control period: `command()` gives the
(v, omega) for the next period, `check()` looks at the result (pose, laser scan) and
returns an `Ending` when the behaviour finished or failed. Neither blocks.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import Protocol

from en_sim import Entrance, LaserScan, Layout, Pose2D
from en_sim.world_behaviours import WorldBehaviour

from .config import LiveConfig
from .motion import PathFollower, corridor_distance
from .routes import detour_path, enter_path


class Phase(enum.Enum):
    """Where a behaviour is in its life cycle, as the executor sees it."""

    RUNNING = "running"
    """Driving or waiting; stepped every control period."""
    HALTED = "halted"
    """Stopped by `halt`, until `resume`."""
    ENDED = "ended"
    """Finished, failed or cancelled: no longer stepped."""


@dataclass(frozen=True)
class Ending:
    finished: bool
    reason: str = ""


class Body(Protocol):
    """What a behaviour may use of the world."""

    config: LiveConfig
    layout: Layout
    now: float

    def pose(self) -> Pose2D: ...
    def scan(self) -> LaserScan: ...
    def say(self, sentence: str) -> None: ...
    def hear(self, sentence: str) -> list[str]: ...


class LiveBehaviour:
    kind: WorldBehaviour
    """Which of the worlds' behaviours this one carries out."""

    def __init__(self, id: int, entrance: Entrance) -> None:
        self.id = id
        self.entrance = entrance
        self.phase = Phase.HALTED

    def start(self, body: Body) -> None:
        self.phase = Phase.RUNNING

    def halt(self) -> None:
        if self.phase is not Phase.ENDED:
            self.phase = Phase.HALTED

    def resume(self, body: Body) -> None:
        self.start(body)

    def end(self) -> None:
        self.phase = Phase.ENDED

    def command(self, body: Body) -> tuple[float, float]:
        return 0.0, 0.0

    def check(self, body: Body) -> Ending | None:
        return None


class _Guarded(LiveBehaviour):
    """Drives a path and fails when the doorway corridor stays blocked, or on a stall."""

    blocked_reason = "the entrance is blocked"

    def _follow(self, body: Body, waypoints: list[tuple[float, float]], guard_from: int) -> None:
        drive = body.config.drive
        self.path = PathFollower(waypoints, drive.cruise_speed, drive.turn_speed, drive.lookahead)
        self.guard_from = guard_from  # legs before this one are not guarded (turning away)
        self.blocked_since: float | None = None
        self.stall_mark = (body.now, 0.0)
        self.ahead = math.inf

    def command(self, body: Body) -> tuple[float, float]:
        detection = body.config.detection
        if self.ahead < detection.stop_distance and self.path.leg >= self.guard_from:
            return 0.0, 0.0  # stop in front of what blocks the way
        return self.path.command(body.pose())

    def check(self, body: Body) -> Ending | None:
        detection = body.config.detection
        self.path.command(body.pose())  # brings the leg and the progress up to date
        if self.path.done:
            return Ending(True)
        self.ahead = corridor_distance(body.scan(), detection.corridor_half_width)
        if self.ahead < detection.stop_distance and self.path.leg >= self.guard_from:
            if self.blocked_since is None:
                self.blocked_since = body.now
            if body.now - self.blocked_since >= detection.patience - 1e-9:
                return Ending(False, self.blocked_reason)
            return None
        self.blocked_since = None
        mark_time, mark_progress = self.stall_mark
        if self.path.progress - mark_progress >= detection.stall_progress:
            self.stall_mark = (body.now, self.path.progress)
        elif body.now - mark_time >= detection.stall_time:
            return Ending(False, "no progress towards the entrance")
        return None


class EnterRoom(_Guarded):
    """The top-level behaviour: from where RITA is, through `entrance`, into the room."""

    kind = WorldBehaviour.ENTER_ROOM

    def start(self, body: Body) -> None:
        super().start(body)
        self._follow(
            body,
            enter_path(body.layout, self.entrance, body.pose(), body.config.drive.inside),
            guard_from=0,
        )


class AlternativeRoute(_Guarded):
    """Cancel and replace: around the room and in through entrance `there`."""

    kind = WorldBehaviour.ALTERNATIVE_ROUTE
    blocked_reason = "the other entrance is blocked too"

    def __init__(self, id: int, entrance: Entrance, there: Entrance) -> None:
        super().__init__(id, entrance)
        self.there = there

    def start(self, body: Body) -> None:
        super().start(body)
        drive = body.config.drive
        waypoints = detour_path(
            body.layout, self.entrance, self.there, body.pose(), drive.corner_margin, drive.inside
        )
        self._follow(body, waypoints, guard_from=len(waypoints) - 2)


class Push(LiveBehaviour):
    """Halt and resume's recovery: shove the obstacle (a ball rolls away), then back off.

    Shoving is quick, so that a ball rolls on faster than RITA follows; backing off lets
    it roll clear before `enter_room` resumes. A box or a held person stop the shove."""

    kind = WorldBehaviour.PUSH
    stopped: float | None
    """When the shove ended (None: still shoving)."""
    backing: float | None
    """How far the shove went, once backing off (None: not yet)."""

    def start(self, body: Body) -> None:
        super().start(body)
        self.origin, self.began, self.stopped, self.backing = body.pose(), body.now, None, None

    def _travelled(self, body: Body) -> float:
        pose = body.pose()
        return (pose.x - self.origin.x) * math.cos(self.origin.yaw) + (
            pose.y - self.origin.y
        ) * math.sin(self.origin.yaw)

    def command(self, body: Body) -> tuple[float, float]:
        recovery = body.config.recovery
        if self.backing is not None:
            return -recovery.push_back_speed, 0.0
        return (0.0, 0.0) if self.stopped is not None else (recovery.push_speed, 0.0)

    def check(self, body: Body) -> Ending | None:
        # Shove, settle, then (through) back off; a box or a person stop the shove short.
        recovery = body.config.recovery
        travelled = self._travelled(body)
        if self.backing is not None:
            assert self.stopped is not None  # backing off follows the shove's end
            if self.backing - travelled >= recovery.push_back_off - 1e-3:
                return Ending(True)
            if body.now - self.stopped > recovery.push_settle + recovery.push_timeout:
                return Ending(True)  # something behind: it got through all the same
            return None
        if self.stopped is None and (
            travelled >= recovery.push_distance or body.now - self.began >= recovery.push_timeout
        ):
            self.stopped = body.now
        if self.stopped is not None and body.now - self.stopped >= recovery.push_settle - 1e-9:
            if travelled < recovery.push_min_progress:
                return Ending(False, "the obstacle did not move when pushed")
            self.backing = travelled
        return None


class Ask(LiveBehaviour):
    """Halt and resume's recovery: ask to step aside, wait for the doorway to clear.

    The sentence goes out on `say` at the start; the people hear it once it has been
    spoken (`ask_speech_time`), as a listener would."""

    kind = WorldBehaviour.ASK
    heard: float | None
    """When the people heard the sentence (None: still being spoken)."""

    def start(self, body: Body) -> None:
        super().start(body)
        self.began, self.heard = body.now, None
        body.say(body.config.recovery.ask_sentence)

    def check(self, body: Body) -> Ending | None:
        config = body.config
        if self.heard is None:
            if body.now - self.began < config.recovery.ask_speech_time - 1e-9:
                return None  # still speaking
            self.heard = body.now
            body.hear(config.recovery.ask_sentence)
        ahead = corridor_distance(body.scan(), config.detection.corridor_half_width)
        if ahead >= config.detection.stop_distance + 0.5:
            return Ending(True)
        if body.now - self.heard >= config.recovery.ask_timeout - 1e-9:
            return Ending(False, "nobody gave way")
        return None
