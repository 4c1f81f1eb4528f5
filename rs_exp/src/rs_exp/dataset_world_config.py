"""The ``dataset_world`` node's settings: one typed schema with its defaults.

The names are the node's private parameters (``~dataset``, ``~seed``, ...), as the launch
files and rostests set them. `load_config` validates them and names the key of any value
it rejects; `flatten` lists every value for the node's log.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from rs_util.config import ConfigError, flatten, merge

__all__ = ["ConfigError", "DatasetWorldConfig", "flatten", "load_config"]


@dataclass(frozen=True)
class DatasetWorldConfig:
    """What the dataset world replays, how it owns time and whom it waits for."""

    dataset: str = "data/dataset"
    """The dataset folder (``index.json`` and the bags); empty: no recordings, the planned
    situations are told as ground-truth symbols only (the brain's own rostests)."""
    wait_for_dataset: float = 0.0
    """0: the dataset must be there; else wait up to this many wall seconds for an
    ``index.json`` written after the node started (a generator running beside it)."""
    scenario: str = "scenario1"
    seed: int = 1
    """Seeds the scenario's draw (``draw_runs(1, default_rng(seed))``) and, plus one, the
    outcomes."""
    attempts: int = 40
    """Failures of the run (the brain's ``~attempts`` should match)."""
    speed: float = 50.0
    """Simulated seconds per wall second."""
    clock_rate: float = 250.0
    """``/clock`` messages per wall second."""
    approach: float = 2.0
    """Simulated seconds ``enter_room`` drives before it fails; it perceives half-way."""
    settle: float = 0.05
    """Wall seconds the clock stands still after a situation is replayed, so that the brain
    has the perception before the failure."""
    truth_symbols: bool = True
    """Publish the ground-truth symbols on ``symbols``; false: leave them to the
    ``symbol_perception`` node, which reads them from the replayed images and ``/tf``."""
    perception_timeout: float = 5.0
    """Without ground-truth symbols: wall seconds the clock stands still at most until the
    symbols of the replayed frame come."""
    truth_subscribers: int = 0
    """Test nodes to wait for on ``world/truth``."""
    subscriber_timeout: float = 30.0
    """Wall seconds to wait for the brain, the test nodes and whoever makes the symbols to
    subscribe."""
    move_base: str = "move_base"
    """Where the task's ``move_base_msgs/MoveBaseAction`` is served (as move_base serves it
    on a robot); the solutions are ``~push``, ``~ask`` and ``~alternative_route``."""
    journal: str = ""
    """A file to append every outcome the world reports to, one JSON line each
    (``rs_exp.replay_world.Outcome``); empty: none."""


_POSITIVE = ("speed", "clock_rate")
"""Time must move: a step is ``speed / clock_rate`` simulated seconds."""


def load_config(
    values: dict[str, Any] | None = None, where: str = "dataset_world"
) -> DatasetWorldConfig:
    """A `DatasetWorldConfig` with ``values`` over the defaults; an unknown key, a value of
    the wrong type or a negative or infinite number is a `ConfigError` naming its key (and
    ``where``, the node's name)."""
    return merge(DatasetWorldConfig(), values, where=where, check=_check)


def _check(key: str, value: Any) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return
    if not math.isfinite(value) or value < 0:
        raise ValueError(f"must be finite and not negative, not {value!r}")
    if key in _POSITIVE and value == 0:
        raise ValueError("must be positive, not 0")
