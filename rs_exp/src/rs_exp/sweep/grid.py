"""A sweep's grid file: methods x parameter values x scenarios x seeds, read and checked.

A grid (docs/sweeps.md)::

    name: epsilon_study        # results/sweeps/<name>/ (default: the file's name)
    runs: 1000                 # runs per curve
    attempts: null             # attempts per run (null: the scenario's)
    seeds: [0, 1]
    scenarios: [scenario1, scenario2]
    methods:
      - ground_truth/egreedy
      - symbolic/bayes
      - method: ground_truth/naive25     # a method with parameters of its own
        parameters: {n: [10, 25, 100]}
    parameters:                # swept for every method without parameters of its own
      epsilon: [0.05, 0.1, 0.2]
    rewards: null              # a reward table (null: the thesis's)

A parameter is any override key of a method (`rs_exp.methods`): the cell's method is the
method name with ``,key=value`` appended. Every error is one line naming the file and the
field.
"""

from __future__ import annotations

import dataclasses
import itertools
import os
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any, TypeGuard, TypeVar

import yaml

from rs_exp.methods import Method
from rs_exp.scenario import ScenarioError, load_scenario
from rs_util.input_files import InputFileError, load_yaml

FIELDS = ("name", "runs", "attempts", "seeds", "scenarios", "methods", "parameters", "rewards")


class GridError(ValueError):
    """A grid file that cannot be swept: names the file and the field."""


@dataclasses.dataclass(frozen=True)
class MethodAxis:
    """A method of the grid and the parameter values swept for it (in grid order)."""

    method: str
    parameters: tuple[tuple[str, tuple[Any, ...]], ...] = ()

    def variants(self) -> list[tuple[str, dict[str, Any]]]:
        """Every ``(method name with overrides, {parameter: value})`` of this axis."""
        keys = [key for key, _ in self.parameters]
        out = []
        for values in itertools.product(*(values for _, values in self.parameters)):
            setting = dict(zip(keys, values, strict=True))
            overrides = "".join(f",{key}={format_value(value)}" for key, value in setting.items())
            out.append((self.method + overrides, setting))
        return out


@dataclasses.dataclass(frozen=True)
class Grid:
    name: str
    runs: int
    attempts: int | None
    seeds: tuple[int, ...]
    scenarios: tuple[str, ...]
    methods: tuple[MethodAxis, ...]
    rewards: str | None = None

    @property
    def swept(self) -> list[str]:
        """The parameter names of the grid, in order of appearance."""
        return list(dict.fromkeys(key for axis in self.methods for key, _ in axis.parameters))


def format_value(value: Any) -> str:
    """A parameter value as an override writes it (YAML: ``true``, ``0.1``, ``z``)."""
    return yaml.safe_dump(value, default_flow_style=True).strip().removesuffix("...").strip()


def load_grid(path: str | os.PathLike) -> Grid:
    """Read and check the grid file at ``path`` (`GridError`: one line)."""
    path = Path(path)
    try:
        data = load_yaml(path)
    except OSError as error:
        raise GridError(f"{path}: cannot read: {error.strerror}") from None
    except InputFileError as error:
        raise GridError(str(error)) from None
    return parse_grid(data, path)


def parse_grid(data: Any, path: Path) -> Grid:
    def fail(field: str, message: str) -> GridError:
        return GridError(f"{path}: '{field}' {message}")

    if not isinstance(data, Mapping):
        raise GridError(f"{path}: a grid is a mapping of {', '.join(FIELDS)}")
    for key in data:
        if key not in FIELDS:
            raise fail(str(key), f"is not a grid field (known: {', '.join(FIELDS)})")
    name = data.get("name", path.stem)
    if not isinstance(name, str) or not name or "/" in name or name.startswith("."):
        raise fail("name", f"must be a folder name, got {name!r}")
    runs = _positive(data.get("runs", 1000), "runs", fail)
    attempts = data.get("attempts")
    if attempts is not None:
        attempts = _positive(attempts, "attempts", fail)
    seeds = data.get("seeds", [0])
    seeds = [seeds] if isinstance(seeds, int) and not isinstance(seeds, bool) else seeds
    if not _list_of(seeds, int) or any(seed < 0 for seed in seeds):
        raise fail("seeds", f"must be a non-empty list of integers >= 0, got {seeds!r}")
    scenarios = data.get("scenarios")
    if not _list_of(scenarios, str):
        raise fail("scenarios", f"must be a non-empty list of scenario names, got {scenarios!r}")
    for index, scenario in enumerate(scenarios):
        try:
            load_scenario(_relative(scenario, path))
        except ScenarioError as error:
            raise fail(f"scenarios[{index}]", f"{scenario!r}: {error}") from None
    shared = _parameters(data.get("parameters", {}), "parameters", fail)
    methods = data.get("methods")
    if not isinstance(methods, list) or not methods:
        raise fail("methods", f"must be a non-empty list of methods, got {methods!r}")
    axes = tuple(_method_axis(entry, i, shared, fail) for i, entry in enumerate(methods))
    rewards = data.get("rewards")
    if rewards is not None and not isinstance(rewards, str):
        raise fail("rewards", f"must be a reward table's path or null, got {rewards!r}")
    if rewards is not None and not _is_file(_relative(rewards, path)):
        raise fail("rewards", f"{rewards!r}: no such file")
    grid = Grid(
        name,
        runs,
        attempts,
        tuple(dict.fromkeys(seeds)),
        tuple(_relative(s, path) for s in dict.fromkeys(scenarios)),
        axes,
        None if rewards is None else _relative(rewards, path),
    )
    return grid


_Fail = Callable[[str, str], GridError]
"""The error of a field and what is wrong with it."""
_T = TypeVar("_T")


def _method_axis(
    entry: Any, index: int, shared: tuple[tuple[str, tuple[Any, ...]], ...], fail: _Fail
) -> MethodAxis:
    field = f"methods[{index}]"
    if isinstance(entry, Mapping):
        unknown = [key for key in entry if key not in ("method", "parameters")]
        if unknown or not isinstance(entry.get("method"), str):
            raise fail(field, "must be a method name or {method: NAME, parameters: {...}}")
        axis = MethodAxis(
            entry["method"], _parameters(entry.get("parameters", {}), f"{field}.parameters", fail)
        )
    elif isinstance(entry, str):
        axis = MethodAxis(entry, shared)
    else:
        raise fail(field, f"must be a method name such as ground_truth/egreedy, got {entry!r}")
    for method, _setting in axis.variants():
        try:
            Method.parse(method).config()
        except ValueError as error:  # ConfigError is one
            raise fail(field, f"{method!r}: {error}") from None
    return axis


def _parameters(value: Any, field: str, fail: _Fail) -> tuple[tuple[str, tuple[Any, ...]], ...]:
    if not isinstance(value, Mapping):
        raise fail(field, f"must map override keys to lists of values, got {value!r}")
    out = []
    for key, values in value.items():
        if not isinstance(key, str) or not key or "," in key or "=" in key:
            raise fail(field, f"has a bad key {key!r}")
        values = values if isinstance(values, list) else [values]
        if not values or any(isinstance(v, (list, dict)) or v is None for v in values):
            raise fail(f"{field}.{key}", f"must be a non-empty list of values, got {values!r}")
        out.append((key, tuple(dict.fromkeys(values))))
    return tuple(out)


def _positive(value: Any, field: str, fail: _Fail) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise fail(field, f"must be a positive integer, got {value!r}")
    return value


def _list_of(value: Any, kind: type[_T]) -> TypeGuard[list[_T]]:
    return (
        isinstance(value, list)
        and bool(value)
        and all(isinstance(v, kind) and not isinstance(v, bool) for v in value)
    )


def _relative(name: str, grid_path: Path) -> str:
    """A scenario or reward file named by a relative path is read beside the grid file;
    a bare name (``scenario1``) stays a name."""
    if name.endswith((".yaml", ".yml")) and not os.path.isabs(name):
        return os.fspath((grid_path.parent / name).resolve())
    return name


def _is_file(name: str) -> bool:
    """Whether ``name`` is a file; a name no file can have (too long, a NUL) is none."""
    try:
        return Path(name).is_file()
    except (OSError, ValueError):
        return False
