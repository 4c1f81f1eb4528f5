"""Named methods of the experiments: a recoverer with an exploration preset.

A method is written ``<recoverer>/<preset>``, e.g. ``ground_truth/naive25``. For the
ground-truth recoverer the presets are the exploration settings of thesis 4.5, with
optional overrides after commas: ``egreedy,epsilon=0.1``, ``ie,quantile=z``,
``naive25,keep_learning=false``. For the symbolic recoverer they are its own presets
(``symbolic/bayes``: the original representation alone, ``symbolic/dynamic``: the
eight representations of 6.3.4), overridable the same way (``dynamic,epsilon=0.05``).
A non-symbolic method compares the recordings of the dataset, or with ``dataset=<name>``
those of a variant of it (``non_symbolic/dynamic,dataset=facing``: ``data/dataset_facing``).
"""

from __future__ import annotations

import dataclasses
import re
from typing import Any

from rs_behavior_recovery.ground_truth.exploration import ExplorationConfig, ExplorationScheme
from rs_util.config import parse_overrides

NAIVE_PRESET = re.compile(r"naive(\d+)$")
PERCEIVED = "+sp"
"""Suffix of a symbolic preset whose symbols come from symbol perception (chapter 7), not
from the ground truth: ``symbolic/dynamic+sp``."""
DATASET_KEY = "dataset"
"""Override naming the dataset variant a non-symbolic method compares."""


@dataclasses.dataclass(frozen=True)
class Method:
    """A recoverer and its exploration preset, as in the curves' legends."""

    recoverer: str = "ground_truth"
    exploration: str = "egreedy"

    @property
    def perceives(self) -> bool:
        """Are the symbols perceived from the recorded images (``+sp``)?"""
        return self.recoverer == "symbolic" and PERCEIVED in self.exploration

    @property
    def needs_dataset(self) -> bool:
        """Does it compare recorded sensor data (features or perceived symbols)?"""
        return self.recoverer == "non_symbolic" or self.perceives

    @property
    def dataset(self) -> str | None:
        """The dataset variant whose features a non-symbolic method compares (None: the
        thesis's dataset, ``data/dataset``)."""
        if self.recoverer != "non_symbolic":
            return None
        return _split_dataset(self.exploration)[1]

    @property
    def name(self) -> str:
        return f"{self.recoverer}/{self.exploration}"

    @classmethod
    def parse(cls, text: str) -> Method:
        """``ground_truth/ie`` -> ``Method("ground_truth", "ie")``."""
        recoverer, _, exploration = text.partition("/")
        return cls(recoverer, exploration or "egreedy")

    def config(self) -> dict[str, Any]:
        """The recoverer config mapping this method stands for."""
        if self.recoverer == "symbolic":
            from rs_behavior_recovery.symbolic.config import preset_config

            return preset_config(self.exploration.replace(PERCEIVED, ""))
        if self.recoverer == "non_symbolic":
            from rs_behavior_recovery.non_symbolic.config import preset_config as non_symbolic

            return non_symbolic(_split_dataset(self.exploration)[0])
        return {"exploration": exploration_config(self.exploration)}


def _split_dataset(exploration: str) -> tuple[str, str | None]:
    """A non-symbolic preset without its ``dataset=`` override, and that override's value
    (None when absent or empty)."""
    kept, dataset = [], None
    for index, part in enumerate(exploration.split(",")):
        key, _, value = (piece.strip() for piece in part.partition("="))
        if index > 0 and key == DATASET_KEY:
            dataset = value or None
        else:
            kept.append(part)
    return ",".join(kept), dataset


def exploration_config(preset: str) -> dict[str, Any]:
    """The exploration config of a preset: ``naive<N>``, ``egreedy``, ``ie`` (+ overrides)."""
    head, *overrides = [part.strip() for part in preset.split(",")]
    naive = NAIVE_PRESET.match(head)
    if naive:
        config: dict[str, Any] = {"scheme": ExplorationScheme.NAIVE.value, "n": int(naive[1])}
    else:
        try:
            config = {"scheme": ExplorationScheme(head).value}
        except ValueError:
            others = [s for s in ExplorationScheme if s is not ExplorationScheme.NAIVE]
            known = ", ".join(s.value for s in others)
            raise ValueError(
                f"unknown exploration preset {head!r} (known: naive<N>, {known})"
            ) from None
    return {**config, **parse_overrides(overrides, ExplorationConfig, "exploration override")}
