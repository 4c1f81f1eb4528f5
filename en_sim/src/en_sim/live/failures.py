"""What the arena stages at each attempt: a failure plan, given by name.

The simulator knows how to build a scene, not which failures an experiment wants. A
`FailurePlan` is the sequence of failures of one run, one per attempt; the `rita_sim`
node loads it by the name in ``~episode/failures``, a ``module:callable`` that is called
with the episode's scenario, seed and attempts (as pluginlib names a plugin by its class).
The experiments' plan is ``rs_exp.arena_failures:ScenarioFailures``: the scenario's seeded
draw over the dataset's situations. An empty name stages no failure: every way is free.
"""

from __future__ import annotations

import importlib
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

from rs_util.concepts import Concept
from rs_util.config import ConfigError

from ..situation_scene import SituationLike


@dataclass(frozen=True)
class StagedFailure:
    """One attempt's failure: the situation to build at the entrance and its truth."""

    situation: SituationLike
    """The placed concepts and the robot's noise in the entrance's stand frame."""
    index: int
    """The situation's number in the plan's own list (the record's ``situation``)."""
    label: str
    """The ground-truth failure label of the scenario's state."""
    best: str
    """The name of the solution that is best here."""
    concepts: Sequence[Concept]
    """The scene's symbols as the ground truth has them (``~truth_symbols``)."""


class FailurePlan(Protocol):
    """The failures of one run, by attempt (0-based)."""

    def __len__(self) -> int: ...

    def __getitem__(self, attempt: int) -> StagedFailure: ...


class NoFailures:
    """A plan that stages nothing: each entrance is free."""

    def __len__(self) -> int:
        return 0

    def __getitem__(self, attempt: int) -> StagedFailure:
        raise IndexError(attempt)


def load_failure_plan(name: str, scenario: str, seed: int, attempts: int) -> FailurePlan:
    """The plan that ``name`` (``module:callable``, empty: none) makes for an episode.

    Raises `ConfigError` naming ``episode.failures`` when the name cannot be loaded or
    makes no plan, and passes on what the plan itself refuses (e.g. an unknown scenario).
    """
    if not name:
        return NoFailures()
    module_name, _, attribute = name.partition(":")
    if not module_name or not attribute:
        raise ConfigError(f"episode.failures: {name!r} is not of the form module:callable")
    try:
        factory = getattr(importlib.import_module(module_name), attribute)
    except (ImportError, TypeError, ValueError) as error:  # e.g. a relative or empty name
        raise ConfigError(f"episode.failures: cannot import {module_name!r}: {error}") from None
    except AttributeError:
        raise ConfigError(f"episode.failures: {module_name!r} has no {attribute!r}") from None
    if not callable(factory):
        raise ConfigError(f"episode.failures: {name!r} is not callable")
    try:
        plan = factory(scenario=scenario, seed=seed, attempts=attempts)
    except TypeError as error:  # not a plan's maker: it takes other arguments
        raise ConfigError(f"episode.failures: {name!r} makes no plan: {error}") from None
    if not (hasattr(plan, "__len__") and hasattr(plan, "__getitem__")):
        raise ConfigError(f"episode.failures: {name!r} made a {type(plan).__name__}, not a plan")
    return plan
