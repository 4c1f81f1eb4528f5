"""Method strings, read in this one place: a recoverer, its preset and overrides.

A method is ``<recoverer>[/<preset>[,key=value...]]``: ``ground_truth/naive25``,
``symbolic/calibrated,min_tries=3``, ``non_symbolic/dynamic,epsilon=0.1``, or a plug-in of
no file of this workspace, ``my_lab.recoverers:TOY/fixed``. The recoverer is a name
:func:`rs_behavior_recovery.registry.find` knows; the preset is one its plug-in declares
(:class:`~rs_behavior_recovery.plugins.Presets`), the overrides are keys of its config
schema, each value read as YAML. Without a preset a method is its plug-in's default one
(the robot's: :attr:`~rs_behavior_recovery.plugins.RobotInputs.preset`).

Two options say what an experiment hands the recoverer rather than how it is configured:
``+sp`` after the preset (``symbolic/dynamic+sp``), the concepts symbol perception found
in the recorded images instead of the ground truth's, for a recoverer that needs concepts;
and the override ``dataset=<variant>`` (``non_symbolic/dynamic,dataset=facing``), the
features of a dataset variant, for one that needs features.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Mapping
from typing import Any

from rs_behavior_recovery import registry
from rs_behavior_recovery.plugins import Need, RecovererPlugin
from rs_util.config import ConfigError, parse_overrides

PERCEIVED = "+sp"
"""Option of a recoverer that needs concepts: they come from symbol perception (chapter 7),
not from the ground truth."""
DATASET_KEY = "dataset"
"""Option of a recoverer that needs features: the dataset variant whose features it compares
(empty: the thesis's dataset)."""
_PERCEIVED = re.compile(re.escape(PERCEIVED) + r"(?=\s*(,|$))")


@dataclasses.dataclass(frozen=True)
class ExperimentOptions:
    """What a method's options ask of an experiment (:data:`PERCEIVED`, :data:`DATASET_KEY`)."""

    perceived: bool = False
    dataset: str | None = None
    """The variant ``dataset=`` names; ``""``: the option names none (the thesis's dataset);
    None: no such option."""


@dataclasses.dataclass(frozen=True)
class MethodChoice:
    """What a method string names."""

    plugin: RecovererPlugin
    config: dict[str, Any]
    """The config mapping of the preset with its overrides (nested or dotted keys)."""
    options: ExperimentOptions = ExperimentOptions()


def split_method(text: str) -> tuple[str, str]:
    """``symbolic/dynamic+sp`` -> ``("symbolic", "dynamic+sp")``; no preset: ``""``."""
    recoverer, _, preset = text.partition("/")
    return recoverer, preset


def parse_method(text: str, extra: Mapping[str, str] | None = None) -> MethodChoice:
    """The plug-in, config mapping and options of ``text``; ``extra`` names plug-ins beyond
    the built-in ones (see :func:`rs_behavior_recovery.registry.find`)."""
    recoverer, preset = split_method(text)
    plugin = registry.find(recoverer, extra)
    return read_preset(plugin, preset or plugin.presets.default)


def robot_method(text: str) -> MethodChoice:
    """A method as the robot runs it: without a preset, its plug-in's robot preset; the
    options of an experiment are refused."""
    recoverer, preset = split_method(text)
    plugin = registry.find(recoverer)
    choice = read_preset(plugin, preset or plugin.robot.preset or plugin.presets.default)
    if choice.options != ExperimentOptions():
        raise ValueError(
            f"method {text!r}: {PERCEIVED} and {DATASET_KEY}= say what an experiment "
            "hands the recoverer; the robot has its own perception"
        )
    return choice


def method_config(text: str, extra: Mapping[str, str] | None = None) -> dict[str, Any]:
    """The config mapping a method stands for: ``method_config("non_symbolic/k50")``."""
    return parse_method(text, extra).config


def experiment_options(preset: str) -> tuple[str, ExperimentOptions]:
    """A preset without its experiment options, and those options (unchecked)."""
    perceived = bool(_PERCEIVED.search(preset))
    head, *overrides = _PERCEIVED.sub("", preset).split(",")
    kept, dataset = [head], None
    for item in overrides:
        key, _, value = (part.strip() for part in item.partition("="))
        if key == DATASET_KEY:
            dataset = value
        else:
            kept.append(item)
    return ",".join(kept), ExperimentOptions(perceived, dataset)


def read_preset(plugin: RecovererPlugin, preset: str) -> MethodChoice:
    """The config mapping and options of ``preset`` (``<head>[,key=value...]``) of ``plugin``.

    Raises ``ValueError`` for an unknown head, ``rs_util.config.ConfigError`` for a bad
    override or an option the plug-in has no need for.
    """
    rest, options = experiment_options(preset)
    if options.perceived and Need.CONCEPTS not in plugin.needs:
        raise ConfigError(
            f"{plugin.name} preset {preset!r}: {PERCEIVED} is for recoverers of concepts"
        )
    if options.dataset is not None and Need.FEATURES not in plugin.needs:
        raise ConfigError(
            f"{plugin.name} preset {preset!r}: {DATASET_KEY}= is for recoverers of features"
        )
    head, *overrides = [part.strip() for part in rest.split(",")]
    config = plugin.presets.config(head)
    if config is None:
        known = ", ".join(plugin.presets.known())
        raise ValueError(f"unknown {plugin.name} preset {head!r} (known: {known})")
    where = f"{plugin.name} override"
    config.update(parse_overrides(overrides, plugin.schema, where, bare=plugin.presets.bare))
    return MethodChoice(plugin, config, options)
