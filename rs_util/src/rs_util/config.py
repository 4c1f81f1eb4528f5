"""A typed configuration loader: dataclass schemas with defaults, YAML or mappings on top.

One schema per component holds every default in code (KISS-ICP style); a YAML file, a
ROS parameter dictionary or a plain mapping only overrides what it names. Keys may be
nested (``{"exploration": {"epsilon": 0.1}}``) or dotted (``{"exploration.epsilon": 0.1}``),
so the same names serve YAML files and ROS parameters. Unknown keys and values of the
wrong type raise :class:`ConfigError` naming the offending key.

`load_config` starts from a schema's defaults, `merge` from any config instance: a
section's defaults are the parent's (``SimConfig().lower_camera`` has its own link
names), and several sources apply one after the other. Values are checked against the
field's type hint: ``bool``, ``int``, ``float`` (not NaN), ``str``, enums by value, fixed or
variable-length ``tuple[...]`` from YAML lists; ``check(key, value)`` may refuse more.

`parse_overrides` reads the ``key=value`` overrides of a command line or a method name
(``epsilon=0.1,quantile=z``) into such a mapping of dotted keys, checked against a schema.
"""

from __future__ import annotations

import dataclasses
import enum
import os
import typing
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any, TypeVar

from rs_util.input_files import MAX_DEPTH, InputFileError, load_yaml, parse_yaml
from rs_util.secrets import mask_secrets

T = TypeVar("T")
Check = Callable[[str, Any], None]
"""``check(dotted_key, value)`` raises ValueError("must be ...") to refuse a value."""


class ConfigError(ValueError):
    """A configuration value is unknown, missing or of the wrong type."""


def load_config(
    schema: type[T],
    source: Mapping[str, Any] | str | os.PathLike | None = None,
    where: str = "",
    check: Check | None = None,
) -> T:
    """Build a ``schema`` dataclass from defaults overridden by ``source``.

    ``source`` is a mapping, the path of a YAML file, or ``None`` for the defaults.
    ``where`` names the origin in error messages (a file name, a ROS namespace).
    """
    return merge(schema(), source, where, check)


def merge(
    config: T,
    source: Mapping[str, Any] | str | os.PathLike | None,
    where: str = "",
    check: Check | None = None,
) -> T:
    """A copy of the dataclass instance ``config`` with ``source`` applied (see
    `load_config`); nested sections start from ``config``'s own."""
    if isinstance(source, (str, os.PathLike)):
        where = where or os.fspath(source)
        try:
            source = load_yaml(source) or {}
        except InputFileError as error:
            raise ConfigError(str(error)) from None
    if source is None:
        source = {}
    if not isinstance(source, Mapping):
        raise ConfigError(f"{where or 'config'}: expected a mapping, got {type(source).__name__}")
    return _apply(config, _nest(source, where), prefix="", where=where, check=check)


def parse_overrides(
    items: str | Iterable[str],
    schema: Any = None,
    where: str = "override",
    bare: Sequence[str] = (),
) -> dict[str, Any]:
    """``key=value`` overrides as ``{dotted key: value}``, each value read as YAML.

    ``items`` is a sequence of ``key=value`` texts or one text of them separated by commas.
    With ``schema`` (a config dataclass or an instance of one) each key must name one of its
    settings and each value have that setting's type; the values stay as YAML reads them, a
    mapping for `load_config` or `merge`, which check ranges and the settings together.
    ``bare`` names sections whose keys may be written alone (``epsilon`` for
    ``exploration.epsilon``). A text without ``=``, an empty key, an unknown key, a value of
    the wrong type or a key given twice is a `ConfigError` that starts with ``where``.
    """
    if isinstance(items, str):
        items = items.split(",") if items.strip() else []
    overrides: dict[str, Any] = {}
    for item in items:
        key, sep, text = (part.strip() for part in item.partition("="))
        if not sep:
            raise ConfigError(f"{where}: {item.strip()!r} is not key=value")
        if not key:
            raise ConfigError(f"{where}: {item.strip()!r} has no key before '='")
        try:
            value = parse_yaml(text, f"{where} {key!r}")
        except InputFileError as error:
            raise ConfigError(str(error)) from None
        if schema is not None:
            key = _checked_override(schema, key, value, where, bare)
        if key in overrides:
            raise ConfigError(
                f"{where}: '{key}' is given twice ({overrides[key]!r}, then {value!r})"
            )
        overrides[key] = value
    return overrides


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


def flatten(config: Any) -> dict[str, Any]:
    """Every setting of a config dataclass as ``{dotted key: value}`` (enums as their
    values), in field order: what a node logs of what it read, so a URL's password in a
    text value is masked (``user:***@host``)."""
    return {
        key: mask_secrets(value) if isinstance(value, str) else value
        for key, value in dotted_keys(to_dict(config)).items()
    }


def dotted_keys(tree: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """Nested mappings as one mapping of dotted keys, in their order:
    ``{"drive": {"speed": 1}}`` -> ``{"drive.speed": 1}`` (an empty mapping stays a value).
    `load_config` and `merge` read either form; this is the way back from nested to dotted,
    for sources laid over each other or a node's parameters logged one key a line."""
    out: dict[str, Any] = {}
    for key, value in tree.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping) and value:
            out.update(dotted_keys(value, f"{name}."))
        else:
            out[name] = value
    return out


def _checked_override(schema: Any, key: str, value: Any, where: str, bare: Sequence[str]) -> str:
    """The dotted key an override names in ``schema`` (a ``bare`` section's key gets the
    section's name), its value checked against the setting's type hint."""
    settings = _settings(schema if isinstance(schema, type) else type(schema))
    if key not in settings:
        key = next((f"{section}.{key}" for section in bare if f"{section}.{key}" in settings), key)
    if key not in settings:
        # Within a section it names, the section's keys; otherwise all of them.
        section = key.rpartition(".")[0] + "."
        while section != "." and not any(name.startswith(section) for name in settings):
            section = section[:-1].rpartition(".")[0] + "."
        known = [name for name in settings if section == "." or name.startswith(section)]
        alone = f"; {', '.join(bare)} keys may be written alone" if bare else ""
        raise ConfigError(f"{where}: unknown key '{key}' (known: {', '.join(known)}{alone})")
    _convert(settings[key], value, key, where)
    return key


def _settings(schema: type, prefix: str = "") -> dict[str, Any]:
    """The type hint of each setting of a config dataclass by dotted key, sections opened."""
    hints = typing.get_type_hints(schema)
    out: dict[str, Any] = {}
    for field in dataclasses.fields(schema):
        kind = hints[field.name]
        if dataclasses.is_dataclass(kind):
            out.update(_settings(kind, f"{prefix}{field.name}."))
        else:
            out[prefix + field.name] = kind
    return out


def _nest(source: Mapping[str, Any], where: str, depth: int = 0) -> dict[str, Any]:
    """Turn dotted keys into nested dictionaries."""
    if depth > MAX_DEPTH:  # ROS parameters and mappings in code have no YAML nesting limit
        raise ConfigError(f"{where or 'config'}: nested more than {MAX_DEPTH} deep (max_depth)")
    nested: dict[str, Any] = {}
    for key, value in source.items():
        if not isinstance(key, str):
            raise ConfigError(f"{where or 'config'}: key {key!r} is not a string")
        node = nested
        parts = key.split(".")
        for at, part in enumerate(parts[:-1]):
            node = node.setdefault(part, {})
            if not isinstance(node, dict):  # {"inner": 1, "inner.rate": 2}
                section = ".".join(parts[: at + 1])
                raise ConfigError(
                    f"{where or 'config'}: '{key}' is inside '{section}', which is given a "
                    f"value ({node!r}), not a mapping"
                )
        if isinstance(value, Mapping):
            section = node.setdefault(parts[-1], {})
            if not isinstance(section, dict):
                raise ConfigError(
                    f"{where or 'config'}: '{key}' is given a value ({section!r}) and a mapping"
                )
            section.update(_nest(value, where, depth + 1))
        else:
            node[parts[-1]] = value
    return nested


def _apply(config: T, values: Mapping[str, Any], prefix: str, where: str, check: Check | None) -> T:
    hints = typing.get_type_hints(type(config))
    names = [field.name for field in dataclasses.fields(config)]
    for key in values:
        if key not in names:
            raise ConfigError(
                f"{where or 'config'}: unknown key '{prefix}{key}' (known: {', '.join(names)})"
            )
    changes = {}
    for name, value in values.items():
        key, current = prefix + name, getattr(config, name)
        if dataclasses.is_dataclass(current):
            if not isinstance(value, Mapping):
                raise ConfigError(f"{where or 'config'}: '{key}' must be a mapping")
            changes[name] = _apply(current, value, key + ".", where, check)
            continue
        changes[name] = _convert(hints[name], value, key, where)
        if check is not None:
            try:
                check(key, changes[name])
            except ValueError as error:
                raise ConfigError(f"{where or 'config'}: '{key}' {error}") from None
    try:
        return dataclasses.replace(config, **changes)
    except (TypeError, ValueError) as error:
        raise ConfigError(
            f"{where or 'config'}: {prefix.rstrip('.') or type(config).__name__}: {error}"
        ) from error


def _convert(kind: Any, value: Any, key: str, where: str) -> Any:
    origin = where or "config"
    if typing.get_origin(kind) is tuple:
        return _tuple(typing.get_args(kind), value, key, where)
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
        if isinstance(value, bool) or not isinstance(value, (int, float)) or value != value:
            raise ConfigError(f"{origin}: '{key}' must be a number, got {value!r}")
        return float(value)
    if kind is str:
        if not isinstance(value, str):
            raise ConfigError(f"{origin}: '{key}' must be a string, got {value!r}")
        return value
    return value


def _tuple(items: tuple, value: Any, key: str, where: str) -> tuple:
    if not isinstance(value, (list, tuple)):
        raise ConfigError(f"{where or 'config'}: '{key}' must be a list, got {value!r}")
    if len(items) == 2 and items[1] is Ellipsis:
        items = (items[0],) * len(value)
    if len(value) != len(items):
        raise ConfigError(
            f"{where or 'config'}: '{key}' must be a list of {len(items)} values, got {len(value)}"
        )
    return tuple(_convert(kind, v, key, where) for kind, v in zip(items, value, strict=True))
