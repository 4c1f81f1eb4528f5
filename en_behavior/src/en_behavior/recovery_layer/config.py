"""The recovery layer's typed configuration (the node's private parameters), ROS-free.

``~action`` is the action the layer serves (``/rita/move_base``), ``~server`` the real
server behind it (``/move_base``), ``~type`` their action type
(``move_base_msgs/MoveBaseAction``), ``~recoveries`` the recoveries file
(:mod:`en_behavior.recovery_layer.recoveries`). The recoverer is a method as the brain's
``~recoverer`` (``rs_behavior_recovery.methods``), with the same ``~exploration``,
``~recoverer_config``, ``~seed``, ``~perception`` and ``~observation_key``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

from en_behavior.brain_recoverer import BrainRecoverer, make_brain_recoverer
from en_behavior.config import BrainConfig, PerceptionSource
from rs_util.config import ConfigError
from rs_util.config import load_config as _load


@dataclasses.dataclass(frozen=True)
class LayerConfig:
    """Everything the recovery layer node reads."""

    action: str = ""
    """The action served to clients, e.g. ``/rita/move_base``."""
    server: str = ""
    """The real action server the goals go to, e.g. ``/move_base``."""
    type: str = ""
    """The action type of both, ``package/NameAction``."""
    recoveries: str = ""
    """Path of the recoveries file."""
    behaviour: str = ""
    """The name experiences are stored under; empty: the served action's name."""
    max_attempts: int = 3
    """Recoveries tried for one goal before it is aborted for good."""
    result_timeout: float = 0.0
    """Seconds a sending of the goal may take before it counts as failed (the goal is
    cancelled); 0: no limit."""
    lost_after: float = 2.0
    """Seconds without a status message of the real server, while a goal is active, after
    which the goal counts as LOST (the server died)."""
    server_wait: float = 5.0
    """Seconds a goal waits for the real server to be up; then it is LOST."""
    recoverer: str = "ground_truth"
    """A method: a recoverer, its preset and overrides."""
    exploration: dict = dataclasses.field(default_factory=dict)
    recoverer_config: dict = dataclasses.field(default_factory=dict)
    seed: int = 0
    perception: list = dataclasses.field(default_factory=list)
    """Perception topics (``{topic, type, key}``); empty: those of the recoverer's plug-in."""
    observation_key: str = ""
    """Memory name of the observation handed to the recoverer; empty: its plug-in's."""
    max_observation_age: float = 5.0
    experience_store: str = "memory"
    """``memory``, an SQLite path or a database URL (``en_behavior.storage.open_store``)."""
    robot_name: str = ""
    """The writer's name in the store; empty: ``RS_ROBOT_NAME`` or the host name."""
    replay_experience: bool = True
    """At start, learn every stored experience of ``behaviour``."""

    def __post_init__(self) -> None:
        if self.type and (not self.type.endswith("Action") or self.type.count("/") != 1):
            raise ValueError(f"type {self.type!r} is no action type (package/NameAction)")
        if self.max_attempts < 1:
            raise ValueError(f"max_attempts must be at least 1, got {self.max_attempts}")
        for key in ("result_timeout", "max_observation_age"):
            if getattr(self, key) < 0:
                raise ValueError(f"{key} cannot be negative, got {getattr(self, key)}")
        for key in ("lost_after", "server_wait"):
            if not getattr(self, key) > 0:
                raise ValueError(f"{key} must be positive, got {getattr(self, key)}")

    @property
    def name(self) -> str:
        return self.behaviour or self.action

    def brain_config(self) -> BrainConfig:
        """The brain's config of the same recoverer and perception (validates them)."""
        return BrainConfig(
            recoverer=self.recoverer,
            exploration=self.exploration,
            recoverer_config=self.recoverer_config,
            seed=self.seed,
            perception=self.perception,
            observation_key=self.observation_key,
            max_observation_age=self.max_observation_age,
            experience_store=self.experience_store,
            robot_name=self.robot_name,
        )


def load_config(source: Mapping[str, Any] | str | None = None, where: str = "") -> LayerConfig:
    """A validated :class:`LayerConfig`; raises ``ConfigError`` naming the key."""
    config = _load(LayerConfig, source, where=where)
    for key in ("action", "server", "type", "recoveries"):
        if not getattr(config, key):
            raise ConfigError(f"{where or 'config'}: '{key}' must be given")
    return config


def make_recoverer(config: LayerConfig) -> tuple[BrainRecoverer, tuple[PerceptionSource, ...]]:
    """The recoverer of ``config.recoverer`` and the perception topics it observes (the
    brain's failure events left out: the layer's failures come from the server)."""
    built = make_brain_recoverer(config.brain_config())
    sources = tuple(s for s in built.config.perception_sources if s.type != "rs_msgs/FailureEvent")
    return built, sources


__all__ = ["ConfigError", "LayerConfig", "load_config", "make_recoverer"]
