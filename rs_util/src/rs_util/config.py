"""A typed configuration loader: dataclass schemas with defaults, YAML or mappings on top.

One schema per component holds every default in code (KISS-ICP style); a YAML file, a
ROS parameter dictionary or a plain mapping only overrides what it names. Keys may be
nested (``{"exploration": {"epsilon": 0.1}}``) or dotted (``{"exploration.epsilon": 0.1}``),
so the same names serve YAML files and ROS parameters. Unknown keys and values of the
wrong type raise :class:`ConfigError` naming the offending key.
"""

from __future__ import annotations

import dataclasses
import enum
import os
import typing
from collections.abc import Mapping
from typing import Any, TypeVar

import yaml

T = TypeVar("T")


class ConfigError(ValueError):
    """A configuration value is unknown, missing or of the wrong type."""


def load_config(schema: type[T], source: Mapping[str, Any] | str | os.PathLike | None = None,
                where: str = "") -> T:
    """Build a ``schema`` dataclass from defaults overridden by ``source``.

    ``source`` is a mapping, the path of a YAML file, or ``None`` for the defaults.
    ``where`` names the origin in error messages (a file name, a ROS namespace).
    """
    if isinstance(source, (str, os.PathLike)):
        where = where or os.fspath(source)
        with open(source, encoding="utf-8") as stream:
            source = yaml.safe_load(stream) or {}
    if source is None:
        source = {}
    if not isinstance(source, Mapping):
        raise ConfigError(f"{where or 'config'}: expected a mapping, got {type(source).__name__}")
    return _build(schema, _nest(source, where), prefix="", where=where)


def to_dict(config: Any) -> dict[str, Any]:
    """A config dataclass as plain nested dictionaries (enums become their values)."""
    out: dict[str, Any] = {}
    for field in dataclasses.fields(config):
        value = getattr(config, field.name)
        if dataclasses.is_dataclass(value):
            value = to_dict(value)
        elif isinstance(value, enum.Enum):
            value = value.value
        out[field.name] = value
    return out


def _nest(source: Mapping[str, Any], where: str) -> dict[str, Any]:
    """Turn dotted keys into nested dictionaries."""
    nested: dict[str, Any] = {}
    for key, value in source.items():
        if not isinstance(key, str):
            raise ConfigError(f"{where or 'config'}: key {key!r} is not a string")
        node = nested
        parts = key.split(".")
        for part in parts[:-1]:
            node = node.setdefault(part, {})
        if isinstance(value, Mapping):
            node.setdefault(parts[-1], {}).update(_nest(value, where))
        else:
            node[parts[-1]] = value
    return nested


def _build(schema: type[T], values: Mapping[str, Any], prefix: str, where: str) -> T:
    hints = typing.get_type_hints(schema)
    names = {field.name for field in dataclasses.fields(schema)}
    for key in values:
        if key not in names:
            raise ConfigError(f"{where or 'config'}: unknown key '{prefix}{key}'")
    kwargs = {}
    for field in dataclasses.fields(schema):
        if field.name not in values:
            continue
        kwargs[field.name] = _convert(hints[field.name], values[field.name],
                                      prefix + field.name, where)
    try:
        return schema(**kwargs)
    except (TypeError, ValueError) as error:
        raise ConfigError(f"{where or 'config'}: {prefix.rstrip('.') or schema.__name__}: "
                          f"{error}") from error


def _convert(kind: Any, value: Any, key: str, where: str) -> Any:
    origin = where or "config"
    if dataclasses.is_dataclass(kind):
        if not isinstance(value, Mapping):
            raise ConfigError(f"{origin}: '{key}' must be a mapping")
        return _build(kind, value, key + ".", where)
    if isinstance(kind, type) and issubclass(kind, enum.Enum):
        try:
            return kind(value)
        except ValueError:
            allowed = ", ".join(str(member.value) for member in kind)
            message = f"{origin}: '{key}' is {value!r}, expected one of {allowed}"
            raise ConfigError(message) from None
    if kind is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{origin}: '{key}' must be true or false, got {value!r}")
        return value
    if kind is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{origin}: '{key}' must be an integer, got {value!r}")
        return value
    if kind is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{origin}: '{key}' must be a number, got {value!r}")
        return float(value)
    if kind is str:
        if not isinstance(value, str):
            raise ConfigError(f"{origin}: '{key}' must be a string, got {value!r}")
        return value
    return value
