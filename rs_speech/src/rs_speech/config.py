"""The settings of the speech core (``config/speech.yaml``): voice, grammar, commands and
the confidence under which a heard sentence is not understood."""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from rs_speech.commands import Command, read_commands
from rs_speech.grammar import Grammar
from rs_speech.synthesis import Voice
from rs_util.config import ConfigError, dotted_keys, load_config
from rs_util.files import package_path
from rs_util.input_files import InputFileError, load_yaml
from rs_util.ontology import Ontology

CONFIG = package_path("rs_speech", "config", "speech.yaml")
ONTOLOGY_FILE = package_path("rs_behavior_recovery", "config", "ontology.yaml")
"""The ontology of the words the robot understands: the symbolic recoverer's."""


@dataclasses.dataclass(frozen=True)
class VoiceConfig:
    name: str = "en-us+f2"
    rate: int = 150
    pitch: int = 50


@dataclasses.dataclass(frozen=True)
class GrammarConfig:
    max_phrases: int = 3
    ontology: str = ""
    """The ontology data file; "" for rs_behavior_recovery's config/ontology.yaml."""


@dataclasses.dataclass(frozen=True)
class SpeechConfig:
    voice: VoiceConfig = VoiceConfig()
    grammar: GrammarConfig = GrammarConfig()
    min_confidence: float = 0.01
    apology: str = "Sorry, I did not understand"


def _check(key: str, value: Any) -> None:
    if key == "min_confidence" and not 0.0 <= value <= 1.0:
        raise ValueError("must be within [0, 1]")
    if key == "grammar.max_phrases" and value < 1:
        raise ValueError("must be at least 1")


@dataclasses.dataclass(frozen=True)
class Speech:
    """Everything the speech nodes and the round trip use, read once."""

    config: SpeechConfig
    voice: Voice
    ontology: Ontology
    commands: Mapping[str, Command]
    grammar: Grammar


def load_speech(
    path: str | os.PathLike | None = None, overrides: Mapping[str, Any] | None = None
) -> Speech:
    """The speech settings of a YAML file (default ``config/speech.yaml``) with
    ``overrides`` (dotted keys, e.g. ROS parameters) on top."""
    path = Path(path) if path is not None else CONFIG
    try:
        loaded = load_yaml(path) or {}
    except InputFileError as error:
        raise ConfigError(str(error)) from None
    if not isinstance(loaded, dict):
        raise ConfigError(f"{path}: expected a mapping of settings")
    data = dict(loaded)
    try:
        commands = read_commands(data.pop("commands", None))
    except ValueError as error:
        raise ConfigError(f"{path}: {error}") from None
    config = load_config(SpeechConfig, data, str(path), _check)
    if overrides:
        config = load_config(SpeechConfig, {**dotted_keys(data), **overrides}, "parameters", _check)
    try:
        voice = Voice(config.voice.name, config.voice.rate, config.voice.pitch)
    except ValueError as error:
        raise ConfigError(f"voice: {error}") from None
    ontology = Ontology.from_file(config.grammar.ontology or ONTOLOGY_FILE)
    grammar = Grammar.from_ontology(ontology, commands, config.grammar.max_phrases)
    return Speech(config, voice, ontology, commands, grammar)
