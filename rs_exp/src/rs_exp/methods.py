"""Named methods of the experiments: a recoverer plug-in with a preset.

A method is written ``<recoverer>/<preset>``, e.g. ``ground_truth/naive25``,
``symbolic/dynamic+sp`` or ``non_symbolic/dynamic,dataset=facing``; the one reader of
that text, the presets of each recoverer and the options ``+sp`` and ``dataset=`` are
:mod:`rs_behavior_recovery.methods`. The experiments add their own plug-in, the oracle
(``oracle/ie``, :mod:`rs_exp.oracle`), and any plug-in joins as
``package.module:ATTRIBUTE`` (``my_lab.recoverers:TOY/fixed``).
"""

from __future__ import annotations

import dataclasses
from typing import Any

from rs_behavior_recovery import methods, registry
from rs_behavior_recovery.methods import ExperimentOptions
from rs_behavior_recovery.plugins import Need, RecovererPlugin

EXPERIMENT_PLUGINS = {
    "oracle": "rs_exp.oracle:ORACLE",
    "peer": "rs_behavior_recovery.peer.plugin:PLUGIN",
    "peer_raw": "rs_behavior_recovery.peer.plugin:RAW_PLUGIN",
}
"""The recoverers only the experiments have, by name: the oracle and the peers (``peer/vw``,
Vowpal Wabbit's contextual bandit over the situations' concepts; ``peer_raw/vw``, over
their raw feature vectors)."""


@dataclasses.dataclass(frozen=True)
class Method:
    """A recoverer and its preset, as in the curves' legends."""

    recoverer: str = "ground_truth"
    exploration: str = ""
    """The preset with its overrides and options; empty: the recoverer's default preset."""

    def __post_init__(self) -> None:
        if not self.exploration:
            object.__setattr__(self, "exploration", self.plugin.presets.default)

    @property
    def plugin(self) -> RecovererPlugin:
        """The recoverer's plug-in (``ValueError`` for an unknown one)."""
        return registry.find(self.recoverer, EXPERIMENT_PLUGINS)

    @property
    def options(self) -> ExperimentOptions:
        """What the method's options ask of the experiment (not yet checked)."""
        return methods.experiment_options(self.exploration)[1]

    @property
    def perceives(self) -> bool:
        """Are the concepts perceived from the recorded images (``+sp``)?"""
        return Need.CONCEPTS in self.plugin.needs and self.options.perceived

    @property
    def needs_dataset(self) -> bool:
        """Does it compare recorded sensor data (features or perceived symbols)?"""
        return Need.FEATURES in self.plugin.needs or self.perceives

    @property
    def dataset(self) -> str | None:
        """The dataset variant whose features the method compares (None: the thesis's
        dataset, ``data/dataset``)."""
        if Need.FEATURES not in self.plugin.needs:
            return None
        return self.options.dataset or None

    @property
    def name(self) -> str:
        return f"{self.recoverer}/{self.exploration}"

    @classmethod
    def parse(cls, text: str) -> Method:
        """``ground_truth/ie`` -> ``Method("ground_truth", "ie")``."""
        recoverer, preset = methods.split_method(text)
        return cls(recoverer, preset)

    def config(self) -> dict[str, Any]:
        """The recoverer config mapping this method stands for."""
        return methods.read_preset(self.plugin, self.exploration).config
