"""The live demo's world: failure situations in the physics, and the behaviour executor.

`ArenaWorld` owns an `en_sim.Simulator` and carries out the behaviours the brain
commands (the remote-behaviour protocol of docs/architecture.md). Each new `enter_room`
starts an episode: the next failure situation of the scenario's seeded draw is built at
the commanded entrance, RITA at a random start, and `enter_room` drives for real until
the laser sees the doorway blocked. The recoverer's choice then runs in the physics too.

Lock-step (docs/live_demo.md): physics advances only while a behaviour runs, by whole
control periods; while the brain decides, simulated time passes (the brain's clock) but
the physics stands still. Every random draw comes from (seed, attempt). So a seed gives
the same situations, physics and outcomes whatever the machine's load.

ROS-free: the node moves commands in and `take_outbox()` out.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pybullet as pb

from en_sim import (
    Colour,
    Concept,
    Entrance,
    LaserScan,
    ObjectType,
    Pose2D,
    Scene,
    SceneObject,
    SimConfig,
    Simulator,
    scene_from_situation,
)
from en_sim.world_behaviours import BehaviourState, Command, WorldBehaviour

from .behaviours import AlternativeRoute, Ask, EnterRoom, LiveBehaviour, Phase, Push
from .config import LiveConfig
from .failures import FailurePlan, load_failure_plan
from .hearing import SpokenHearing, is_request_to_step_aside

_COLOURS = (Colour.RED, Colour.GREEN, Colour.BLUE, Colour.YELLOW)


@dataclass(frozen=True)
class Report:
    """A behaviour's state (a served recovery goal's end or feedback), stamped with the
    world's clock."""

    id: int
    behaviour: WorldBehaviour
    state: BehaviourState
    stamp: float
    reason: str = ""
    label: str = ""


@dataclass(frozen=True)
class FailureNotice:
    """`enter_room` failed at the start of an attempt: the failure event and the truth."""

    id: int
    behaviour: WorldBehaviour
    parameters: dict[str, str]
    reason: str
    label: str
    best: str
    attempt: int
    stamp: float


@dataclass(frozen=True)
class Said:
    sentence: str
    stamp: float


@dataclass
class Episode:
    """One attempt as the world sees it (the record of `~record`)."""

    attempt: int
    situation: int
    entrance: str
    label: str
    best: str
    start: Pose2D
    blocked: tuple[str, ...] = ()
    failed_at: float | None = None
    chosen: str | None = None
    success: bool | None = None
    target: str | None = None

    def as_dict(self) -> dict[str, Any]:
        record = dataclasses.asdict(self)
        record["start"] = [round(v, 4) for v in (self.start.x, self.start.y, self.start.yaw)]
        return record


@dataclass
class _Instance:
    behaviour: LiveBehaviour
    parameters: dict[str, str] = field(default_factory=dict)


class ArenaWorld:
    """The scenario's failures in the simulator, and the executor of the brain's behaviours."""

    def __init__(self, config: LiveConfig | None = None, sim_config: SimConfig | None = None):
        self.config = config or LiveConfig()
        self.sim_config = sim_config
        self.now = 0.0
        self.episode: Episode | None = None
        self.finished_episodes: list[Episode] = []
        self.instances: dict[int, _Instance] = {}
        self.outbox: list[Report | FailureNotice | Said] = []
        self.manual: tuple[float, float, float] | None = None  # (v, omega, until)
        self._scan: LaserScan | None = None
        self.next_attempt = 0
        self._ears: SpokenHearing | None = None
        self.staged: tuple[int, dict[str, str]] | None = None
        """The brain's task instance and its parameters, for an attempt staged for move_base."""
        """Index in the scenario draw of the next episode's situation (tests may skip ahead)."""

    # -- lifetime -----------------------------------------------------------------------
    def setup(self) -> ArenaWorld:
        episode = self.config.episode
        self.sim = Simulator(self.sim_config, seed=episode.seed).setup()
        self.layout = self.sim.layout
        self.failures: FailurePlan = load_failure_plan(
            episode.failures, episode.scenario, episode.seed, episode.attempts
        )
        self.sim.build(Scene((), self.layout.stand_pose(Entrance.SOUTH)))
        return self

    def close(self) -> None:
        self.sim.close()

    # -- the executor -------------------------------------------------------------------
    def command(
        self, id: int, behaviour: WorldBehaviour, command: Command, parameters: dict[str, str]
    ) -> None:
        """Carry out one command on a behaviour instance (a recovery goal's, or a test's;
        names read by `en_sim.world_behaviours.behaviour_of` and `command_of`); raises
        ValueError for one it cannot."""
        instance = self.instances.get(id)
        if command is Command.START:
            if instance is None:
                instance = self._create(id, behaviour, parameters)
            elif instance.behaviour.kind is not behaviour:
                kind = instance.behaviour.kind
                raise ValueError(f"instance {id} is {kind.value}, not {behaviour.value}")
            self._note_choice(instance)
            instance.behaviour.start(self)
            self._report(instance, BehaviourState.RUNNING)
        elif instance is None:
            raise ValueError(f"cannot {command.value} {behaviour.value} {id}: it was never started")
        elif command is Command.HALT:
            instance.behaviour.halt()
            self._report(instance, BehaviourState.HALTED)
        elif command is Command.RESUME:
            instance.behaviour.resume(self)
            self._report(instance, BehaviourState.RUNNING)
        elif command is Command.CANCEL:
            instance.behaviour.end()
            del self.instances[id]

    # -- attempts driven by move_base and the recovery actions ----------------------------
    def stage(self, id: int, entrance: str) -> None:
        """The next attempt at ``entrance`` for a task driven by move_base
        (``~next_attempt``): its failure situation built, RITA at its start. ``id`` is the
        brain's task instance, which the failure event names. ValueError: an unknown
        entrance."""
        where = _entrance(entrance)
        self.manual = None
        self._new_episode(where)
        self.sim.stop()
        self.staged = (id, {"entrance": str(entrance)})

    def navigation_started(self) -> None:
        """A move_base goal: the first one after the failure is the choice to continue."""
        episode = self.episode
        if self.staged is None or episode is None or episode.failed_at is None:
            return
        if episode.chosen is None:
            episode.chosen = WorldBehaviour.ENTER_ROOM.solution.value

    def navigation_ended(self, succeeded: bool, aborted: bool, reason: str) -> None:
        """A move_base goal's end. The first abort of a staged attempt is its failure (the
        failure event and the truth, as `enter_room`'s failure is); after a choice, the
        end of the goal is the attempt's outcome. A preempted goal tells nothing."""
        episode = self.episode
        if self.staged is None or episode is None or not (succeeded or aborted):
            return
        if episode.failed_at is None and aborted:
            id, parameters = self.staged
            episode.failed_at = self.now
            self.outbox.append(
                FailureNotice(
                    id,
                    WorldBehaviour.ENTER_ROOM,
                    parameters,
                    reason,
                    episode.label,
                    episode.best,
                    episode.attempt,
                    self.now,
                )
            )
            if "passer_by" in self.sim.obstacles and self._willing("passer_by", 2):
                self.sim.step_aside("passer_by")  # the failure resolves itself
        elif episode.chosen is not None:
            episode.success = succeeded

    @property
    def busy(self) -> bool:
        """Whether a behaviour (or a recent manual cmd_vel) drives the robot."""
        return self._driver() is not None or (self.manual is not None and self.manual[2] > self.now)

    def tick(self) -> float:
        """One loop step: a control period of physics while busy, else an idle step."""
        driver = self._driver()
        if driver is None and not self.busy:
            self.manual = None
            self.now += self.config.pacing.idle_step
            return self.config.pacing.idle_step
        period = self.config.drive.control_period
        if driver:
            v, omega = driver.behaviour.command(self)
        else:
            assert self.manual is not None  # busy without a behaviour: driven by cmd_vel
            v, omega = self.manual[:2]
        self.sim.drive(v, omega)
        self.sim.run(period)
        self.now += period
        self._scan = None
        for instance in list(self.instances.values()):
            if instance.behaviour.phase is Phase.RUNNING:
                ending = instance.behaviour.check(self)
                if ending is not None:
                    self._end(instance, ending.finished, ending.reason)
        if self._driver() is None:
            self.sim.stop()
        return period

    def drive_manual(self, linear: float, angular: float, hold: float = 0.5) -> bool:
        """A cmd_vel: drives when no behaviour does (False: ignored), for `hold` seconds."""
        for value in (linear, angular):
            if not math.isfinite(value):
                raise ValueError(f"cmd_vel must be finite, got ({linear}, {angular})")
        if self._driver() is not None:
            return False
        self.manual = (linear, angular, self.now + hold)
        return True

    def hear(self, sentence: str) -> list[str]:
        """Someone said `sentence`: people in front of the robot step aside when it asks
        them to, and when they are willing (drawn per attempt; SPEC 2's p of ask)."""
        if self.config.recovery.speech:
            if self._ears is None:
                self._ears = SpokenHearing()
            sentence = self._ears(sentence)
        if not is_request_to_step_aside(sentence):
            return []
        robot, moved = self.sim.robot_pose(), []
        for name, obstacle in self.sim.obstacles.items():
            if obstacle.spec.type.value != "person":
                continue
            pose = obstacle.pose()
            dx, dy = pose.x - robot.x, pose.y - robot.y
            ahead = dx * math.cos(robot.yaw) + dy * math.sin(robot.yaw)
            if 0.0 < ahead < 3.0 and self._willing(name):
                self.sim.step_aside(name)
                moved.append(name)
        return moved

    def velocity(self) -> tuple[float, float]:
        """(v, omega) from the wheel encoders' velocities, for the odometry's twist."""
        robot, joints = self.sim.robot, self.sim.joint_states()
        left, right = joints[robot.LEFT_WHEEL][1], joints[robot.RIGHT_WHEEL][1]
        r, b = robot.wheel_radius, robot.wheel_separation
        return r * (left + right) / 2.0, r * (right - left) / b

    def sensor_frames(self, links: tuple[str, ...]) -> dict[str, tuple[tuple, tuple]]:
        """Each link's pose in base_link (translation, quaternion x y z w)."""
        base = pb.invertTransform(*self.sim.link_pose("base_link"))
        return {link: pb.multiplyTransforms(*base, *self.sim.link_pose(link)) for link in links}

    def take_outbox(self) -> list[Report | FailureNotice | Said]:
        out, self.outbox = self.outbox, []
        return out

    # -- what behaviours see (the `Body` protocol) ---------------------------------------
    def pose(self) -> Pose2D:
        return self.sim.robot_pose()

    def scan(self) -> LaserScan:
        if self._scan is None:
            self._scan = self.sim.laser_scan()
        return self._scan

    def say(self, sentence: str) -> None:
        self.outbox.append(Said(sentence, self.now))

    # -- episodes -----------------------------------------------------------------------
    def _create(self, id: int, kind: WorldBehaviour, parameters: dict[str, str]) -> _Instance:
        entrance = _entrance(parameters.get("entrance", "1"))
        behaviour: LiveBehaviour
        if kind is WorldBehaviour.ENTER_ROOM:
            behaviour = EnterRoom(id, entrance)
            self._new_episode(entrance)
            self.staged = None
        elif kind is WorldBehaviour.PUSH:
            behaviour = Push(id, entrance)
        elif kind is WorldBehaviour.ASK:
            behaviour = Ask(id, entrance)
        else:
            there = self._other_entrance(entrance, parameters.get("entrances", "1,2,3"))
            if self.episode is not None:
                self.episode.target = there.name.lower()
            behaviour = AlternativeRoute(id, entrance, there)
        instance = _Instance(behaviour, dict(parameters))
        self.instances[id] = instance
        return instance

    def _new_episode(self, entrance: Entrance) -> None:
        """The next failure situation of the draw at `entrance` (none left: a free way)."""
        if self.episode is not None:
            self.finished_episodes.append(self.episode)
        # The brain starts an episode once the last one ended: what still runs or waits is
        # a dead brain's (its instance ids are not the new brain's) and ends unreported.
        for instance in self.instances.values():
            if instance.behaviour.phase is not Phase.ENDED:
                instance.behaviour.end()
        self.instances = {}
        attempt, self.next_attempt = self.next_attempt, self.next_attempt + 1
        rng = self._rng(attempt, 0)
        drive = self.config.drive
        start = self.layout.stand_pose(entrance).compose(
            Pose2D(
                -rng.uniform(*drive.start_back),
                rng.uniform(-drive.start_lateral, drive.start_lateral),
                rng.uniform(-drive.start_yaw, drive.start_yaw),
            )
        )
        if attempt >= len(self.failures):
            self.episode = None
            self.sim.build(Scene((), start), seed=attempt)
            return
        failure = self.failures[attempt]
        objects = list(scene_from_situation(failure.situation, self.layout, entrance).objects)
        if not objects:  # "nothing": a passer-by in the door, who will walk on
            block = self.layout.blocking_position(entrance)
            objects.append(
                SceneObject(
                    Concept(ObjectType.PERSON, _COLOURS[int(rng.integers(4))]),
                    block,
                    name="passer_by",
                )
            )
        blocked = []
        for other in Entrance:
            if other != entrance and rng.random() < self.config.episode.other_entrance_blocked:
                block = self.layout.blocking_position(other)
                objects.append(
                    SceneObject(
                        Concept(ObjectType.BOX, _COLOURS[int(rng.integers(4))]),
                        block,
                        name=f"box_{other.name.lower()}",
                    )
                )
                blocked.append(other.name.lower())
        self.sim.build(Scene(tuple(objects), start), seed=attempt)
        self.episode = Episode(
            attempt + 1,
            failure.index,
            entrance.name.lower(),
            failure.label,
            failure.best,
            start,
            tuple(blocked),
        )

    def _end(self, instance: _Instance, finished: bool, reason: str) -> None:
        behaviour, episode = instance.behaviour, self.episode
        behaviour.end()
        label = episode.label if episode is not None and not finished else ""
        first_failure = (
            episode is not None and episode.failed_at is None and isinstance(behaviour, EnterRoom)
        )
        if first_failure and not finished:
            assert episode is not None
            episode.failed_at = self.now
            self.outbox.append(
                FailureNotice(
                    behaviour.id,
                    behaviour.kind,
                    instance.parameters,
                    reason,
                    label,
                    episode.best,
                    episode.attempt,
                    self.now,
                )
            )
            if "passer_by" in self.sim.obstacles and self._willing("passer_by", 2):
                self.sim.step_aside("passer_by")  # the failure resolves itself
        elif episode is not None and episode.chosen is not None:
            if not finished or not isinstance(behaviour, (Push, Ask)):
                episode.success = finished
        state = BehaviourState.FINISHED if finished else BehaviourState.FAILED
        self._report(instance, state, reason, label)

    def _note_choice(self, instance: _Instance) -> None:
        """The first behaviour started after the failure tells the brain's choice."""
        episode = self.episode
        if episode is None or episode.failed_at is None or episode.chosen is not None:
            return
        episode.chosen = instance.behaviour.kind.solution.value  # enter_room again: continue

    def _driver(self) -> _Instance | None:
        running = [x for x in self.instances.values() if x.behaviour.phase is Phase.RUNNING]
        return running[-1] if running else None

    def _report(
        self, instance: _Instance, state: BehaviourState, reason: str = "", label: str = ""
    ) -> None:
        behaviour = instance.behaviour
        self.outbox.append(Report(behaviour.id, behaviour.kind, state, self.now, reason, label))

    def _rng(self, attempt: int, stream: int) -> np.random.Generator:
        return np.random.default_rng([self.config.episode.seed, attempt, stream])

    def _willing(self, name: str, stream: int = 1) -> bool:
        """Whether person `name` moves in this attempt: one draw per (attempt, stream)."""
        attempt = self.episode.attempt if self.episode is not None else 0
        p = (
            self.config.episode.passer_by_leaves
            if stream == 2
            else self.config.episode.person_complies
        )
        return bool(self._rng(attempt, stream).random() < p)

    def _other_entrance(self, here: Entrance, entrances: str) -> Entrance:
        others = [e for e in (_entrance(x) for x in entrances.split(",") if x.strip()) if e != here]
        if not others:
            raise ValueError(f"no entrance other than {here.name.lower()} in {entrances!r}")
        attempt = self.episode.attempt if self.episode is not None else 0
        return others[int(self._rng(attempt, 3).integers(len(others)))]


def _entrance(value: str) -> Entrance:
    """The brain's entrances are 1, 2, 3 (west, south, east); names are accepted too."""
    text = str(value).strip().lower()
    if text.isdigit() and 1 <= int(text) <= 3:
        return Entrance(int(text) - 1)
    try:
        return Entrance[text.upper()]
    except KeyError:
        raise ValueError(f"unknown entrance {value!r} (1, 2, 3 or west, south, east)") from None
