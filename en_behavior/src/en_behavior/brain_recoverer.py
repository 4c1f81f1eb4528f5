"""The brain's recoverer: the method ``~recoverer`` names, configured and observed as its
plug-in declares (ROS-free, so that it is tested without a master).

``~recoverer`` is a method string (``symbolic/calibrated``; without a preset the plug-in's
robot preset, e.g. ``non_symbolic`` runs ``objects``); ``~recoverer_config`` and
``~exploration`` override its preset. Where the parameters name no ``~perception`` or
``~observation_key``, the plug-in's robot inputs fill them in.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from en_behavior.config import BrainConfig
from rs_behavior_recovery.methods import robot_method
from rs_behavior_recovery.plugins import RecovererPlugin
from rs_behavior_recovery.recoverer import Recoverer
from rs_util.config import flatten


@dataclasses.dataclass(frozen=True)
class BrainRecoverer:
    """The recoverer the brain runs, and what it was made of."""

    recoverer: Recoverer
    plugin: RecovererPlugin
    settings: Any
    """The recoverer's config (an instance of its plug-in's schema)."""
    config: BrainConfig
    """The brain's config with the plug-in's observation key and perception filled in."""

    def settings_lines(self) -> list[str]:
        """Each setting of the recoverer as ``recoverer.<dotted key> = <value>``, for the log."""
        return [f"recoverer.{key} = {value!r}" for key, value in flatten(self.settings).items()]


def make_brain_recoverer(config: BrainConfig) -> BrainRecoverer:
    """The recoverer of ``config.recoverer`` seeded by ``config.seed``.

    Raises ``ValueError`` (``ConfigError`` among them) naming the method, preset or key.
    """
    choice = robot_method(config.recoverer)
    settings = choice.plugin.load_config(choice.config, config.recoverer_overrides())
    recoverer = choice.plugin.recoverer(settings, random_state=config.seed)
    return BrainRecoverer(
        recoverer, choice.plugin, settings, config.with_robot_inputs(choice.plugin.robot)
    )
