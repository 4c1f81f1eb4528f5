"""The brain's typed configuration: defaults in code, validated by :func:`load_config`.

The same dotted keys serve a YAML file and the brain node's private ROS parameters
(``~rate``, ``~task/entrances``, ``~exploration/scheme``, ...). The defaults are the
thesis's experiment: the ground-truth recoverer (chapter 4) with its default exploration
(ε-greedy, ε = 0.05, thesis 4.6), a top-level behaviour that enters the room through one
of three entrances and declares push and ask (Halt and resume) and alternative_route
(Cancel and replace) besides Continue (thesis 3.6.1, 4.1). What the brain observes for
its recoverer (``perception``, ``observation_key``) is, unless set, what the recoverer's
plug-in declares (:meth:`BrainConfig.with_robot_inputs`).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from typing import Any

from en_behavior.reward import TimingOrigin
from rs_behavior_recovery.plugins import RobotInputs
from rs_util.config import ConfigError, flatten
from rs_util.config import load_config as _load


@dataclasses.dataclass(frozen=True)
class PerceptionSource:
    """A perception topic whose messages go into the central memory under ``key``."""

    topic: str
    type: str
    """Message type, ``package/Message``."""
    key: str
    """Name of the observations in the memory."""


FAILURE_SOURCE = {"topic": "failure", "type": "rs_msgs/FailureEvent", "key": "failure"}
"""The failure events, which the brain reads whatever its recoverer."""


@dataclasses.dataclass(frozen=True)
class TaskConfig:
    """The top-level, failure-prone behaviour and the solutions it declares (thesis 4.1)."""

    behaviour: str = "enter_room"
    entrances: list = dataclasses.field(default_factory=lambda: [1, 2, 3])
    """Each episode starts at one of these, drawn with the brain's seed."""
    recoveries: list = dataclasses.field(default_factory=lambda: ["push", "ask"])
    """Recovery behaviours (Halt and resume)."""
    alternatives: list = dataclasses.field(default_factory=lambda: ["alternative_route"])
    """Alternative behaviours (Cancel and replace)."""
    max_attempts: int = 1
    """Recovery attempts per failure before the behaviour gives up."""

    def __post_init__(self) -> None:
        _require_list("task.entrances", self.entrances, (int, str), allow_empty=False)
        _require_list("task.recoveries", self.recoveries, (str,))
        _require_list("task.alternatives", self.alternatives, (str,))
        if self.max_attempts < 1:
            raise ValueError(f"task.max_attempts must be at least 1, got {self.max_attempts}")


@dataclasses.dataclass(frozen=True)
class NavigationConfig:
    """How the remote behaviours are carried out: as goals of action servers, the task a
    route of move_base goals, the solutions Recovery goals."""

    goals: dict = dataclasses.field(
        default_factory=lambda: {
            "west": [[-6.7, 0.0, 0.0], [-2.1, 0.0, 0.0]],
            "south": [[0.0, -6.7, 1.5707963267948966], [0.0, -2.1, 1.5707963267948966]],
            "east": [[6.7, 0.0, 3.141592653589793], [2.1, 0.0, 3.141592653589793]],
        }
    )
    """The task's route at each entrance, goals ``[x, y, yaw]`` in ``frame`` one after the
    other: the stand pose in front of it, then 1 m inside the room (entrances 1, 2, 3 are
    west, south, east)."""
    frame: str = "odom"
    move_base: str = "move_base"
    """The move_base action's namespace."""
    recovery_ns: str = "rita_sim"
    """The namespace of the recovery actions (``<recovery_ns>/push``, ...)."""
    world: str = "rita_sim"
    """The world that stages each attempt (``<world>/next_attempt``)."""
    label_wait: float = 2.0
    """Wall seconds a task's failure waits for the world's failure event on it."""
    lost_after: float = 5.0
    """Seconds of ROS time a goal's server may send no status (or leave the goal unlisted)
    before the goal is LOST, a failure; 0: never. actionlib servers send it at 5 Hz."""
    result_timeout: float = 120.0
    """Seconds of ROS time a goal may take before it is cancelled as a failure (outcome
    ``timeout``); 0: no limit."""

    def __post_init__(self) -> None:
        if not isinstance(self.goals, dict):
            raise ValueError(f"navigation.goals must be a mapping of routes, got {self.goals!r}")
        for name, route in self.goals.items():
            if not isinstance(route, list) or not route:
                raise ValueError(f"navigation.goals.{name} must be a list of [x, y, yaw]")
            for pose in route:
                if not (
                    isinstance(pose, list)
                    and len(pose) == 3
                    and all(
                        isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
                        for v in pose
                    )
                ):
                    raise ValueError(
                        f"navigation.goals.{name}: each goal must be [x, y, yaw] of finite "
                        f"numbers, got {pose!r}"
                    )
        for key in ("label_wait", "lost_after", "result_timeout"):
            value = getattr(self, key)
            if not math.isfinite(value) or value < 0:
                raise ValueError(f"navigation.{key} must be finite and not negative, got {value}")


@dataclasses.dataclass(frozen=True)
class BrainConfig:
    """Everything the brain node reads."""

    recoverer: str = "ground_truth"
    """A method (``rs_behavior_recovery.methods``): a recoverer's name, optionally with a
    preset and overrides (``symbolic/calibrated``, ``non_symbolic/views,radius=0.05``), or
    ``package.module:ATTRIBUTE`` of a plug-in; without a preset, its robot preset."""
    exploration: dict = dataclasses.field(default_factory=dict)
    """Exploration overrides for the recoverer, e.g. ``{"epsilon": 0.1}``, over its preset."""
    recoverer_config: dict = dataclasses.field(default_factory=dict)
    """Other overrides of the recoverer's config schema, over its preset."""
    seed: int = 0
    """Seeds the recoverer and the choice of entrances."""
    rate: float = 10.0
    """Brain ticks per second (of ROS time, simulated or not)."""
    attempts: int = 0
    """Stop after this many recovery attempts; 0: run forever."""
    exit_when_done: bool = False
    """After the last of ``attempts``: shut the node down (exit 0) instead of serving
    statistics; as a launch's required node, that ends the launch."""
    timing_origin: TimingOrigin = TimingOrigin.FAILURE
    """Where d_o starts (docs/architecture.md)."""
    task: TaskConfig = dataclasses.field(default_factory=TaskConfig)
    navigation: NavigationConfig = dataclasses.field(default_factory=NavigationConfig)
    perception: list = dataclasses.field(default_factory=list)
    """Perception topics: a list of ``{topic, type, key}``; empty: the failure events and
    the topics the recoverer's plug-in reads."""
    observation_key: str = ""
    """Memory name of the observation handed to the recoverer; empty: its plug-in's."""
    failure_key: str = "failure"
    """Memory name of failure events (their label is used when a status has none)."""
    max_observation_age: float = 5.0
    """Seconds an observation may precede the failure and still describe it."""
    observation_wait: float = 1.0
    """Wall seconds a decision waits for an observation made while the failing behaviour
    ran, when perception sends them and none has come yet (it may still be on its way on
    another topic); then it decides on the newest there is."""
    memory_capacity: int = 100
    """Observations kept per name."""
    experience_store: str = "memory"
    """Where experiences are kept: ``memory``, an SQLite path or a database URL
    (``en_behavior.storage.open_store``)."""
    robot_name: str = ""
    """Name of this robot in a shared store; empty: ``RS_ROBOT_NAME`` or the host name."""
    replay_experience: bool = True
    """At start, teach the recoverer every experience in the store (every robot's), so a
    restarted brain goes on learning where it stopped (thesis 4.4)."""
    store_retry_first: float = 1.0
    """Seconds before a write the store refused (full disk, read-only, locked) is tried
    again; the experience is kept in memory meanwhile."""
    store_retry_max: float = 30.0
    """The delay doubles at every refusal up to this many seconds."""
    store_journal_fallback: str = ""
    """A second folder for the journal of refused experiences, used when the store's own
    disk cannot take them (full); empty: none (``en_behavior.storage.journal``)."""
    new_store: bool = False
    """Start a new, empty SQLite store where one is gone (its claim files are still
    there); false: such a store is refused at start."""
    hearing_topic: str = "heard"
    """What people say (``rs_msgs/Heard`` from rs_speech's listen node): a scene enters the
    memory under ``observation_key`` with its speaker as source, a command is the next
    recovery tried; "" hears nothing."""
    advice_age: float = 30.0
    """Seconds a heard command stays the next recovery to try."""

    def __post_init__(self) -> None:
        if not self.rate > 0:
            raise ValueError(f"rate must be positive, got {self.rate}")
        if self.attempts < 0:
            raise ValueError(f"attempts must be 0 (forever) or positive, got {self.attempts}")
        if self.max_observation_age < 0:
            raise ValueError(
                f"max_observation_age cannot be negative, got {self.max_observation_age}"
            )
        if self.observation_wait < 0:
            raise ValueError(f"observation_wait cannot be negative, got {self.observation_wait}")
        if not 0 < self.store_retry_first <= self.store_retry_max:
            raise ValueError(
                "store_retry_first and store_retry_max must satisfy 0 < first <= max, got "
                f"{self.store_retry_first} and {self.store_retry_max}"
            )
        if self.advice_age <= 0:
            raise ValueError(f"advice_age must be positive, got {self.advice_age}")
        if self.memory_capacity < 1:
            raise ValueError(f"memory_capacity must be at least 1, got {self.memory_capacity}")
        sources = self.perception_sources  # validates
        if len({source.topic for source in sources}) != len(sources):
            raise ValueError("perception topics must be unique")

    @property
    def perception_sources(self) -> tuple[PerceptionSource, ...]:
        """``perception`` as typed sources."""
        sources = []
        for n, entry in enumerate(self.perception):
            if not isinstance(entry, Mapping) or set(entry) != {"topic", "type", "key"}:
                raise ValueError(
                    f"perception[{n}] must have exactly topic, type and key: {entry!r}"
                )
            if not all(isinstance(entry[k], str) and entry[k] for k in entry):
                raise ValueError(f"perception[{n}]: topic, type and key must be non-empty strings")
            if "/" not in entry["type"]:
                raise ValueError(f"perception[{n}]: type {entry['type']!r} is not package/Message")
            sources.append(PerceptionSource(entry["topic"], entry["type"], entry["key"]))
        return tuple(sources)

    def with_robot_inputs(self, inputs: RobotInputs) -> BrainConfig:
        """This config with what the recoverer's plug-in observes where it names nothing:
        the plug-in's observation key, and the failure events with the plug-in's topics."""
        perception = self.perception or [
            dict(FAILURE_SOURCE),
            *(dataclasses.asdict(source) for source in inputs.perception),
        ]
        return dataclasses.replace(
            self,
            perception=perception,
            observation_key=self.observation_key or inputs.observation_key,
        )

    def recoverer_overrides(self) -> dict[str, Any]:
        """The overrides of the recoverer's preset: ``recoverer_config`` and ``exploration``."""
        overrides = dict(self.recoverer_config)
        if self.exploration:
            overrides["exploration"] = dict(self.exploration)
        return overrides


def load_config(source: Mapping[str, Any] | str | None = None, where: str = "") -> BrainConfig:
    """A validated :class:`BrainConfig` from defaults overridden by ``source``.

    Raises ``rs_util.config.ConfigError`` naming the offending key.
    """
    return _load(BrainConfig, source, where=where)


def _require_list(key: str, value: Any, kinds: tuple[type, ...], allow_empty: bool = True) -> None:
    if not isinstance(value, (list, tuple)):
        raise ValueError(f"{key} must be a list, got {value!r}")
    if not allow_empty and not value:
        raise ValueError(f"{key} must not be empty")
    for item in value:
        if isinstance(item, bool) or not isinstance(item, kinds):
            raise ValueError(f"{key}: {item!r} is not a {' or '.join(k.__name__ for k in kinds)}")


__all__ = [
    "BrainConfig",
    "ConfigError",
    "NavigationConfig",
    "PerceptionSource",
    "TaskConfig",
    "flatten",
    "load_config",
]
