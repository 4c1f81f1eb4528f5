"""Recoverers by name: ``create("ground_truth", config, random_state)``.

The brain node and the experiments build recoverers only through :func:`create`, so a
new recoverer is one enum member and one factory here. ``config`` is a mapping with
nested or dotted keys (e.g. ``{"exploration": {"scheme": "egreedy", "epsilon": 0.05}}``)
that overrides the defaults of the recoverer's typed config schema.
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Mapping

from rs_behavior_recovery.recoverer import Recoverer


class RecovererName(enum.Enum):
    """The recoverers of the thesis."""

    GROUND_TRUTH = "ground_truth"
    """Learns per ground-truth failure label (chapter 4)."""
    SYMBOLIC = "symbolic"
    """Interprets the failure's concepts with naive Bayes over representations (chapter 6)."""
    NON_SYMBOLIC = "non_symbolic"
    """Uses the rewards of the most similar snapshots it remembers (chapter 5)."""


Factory = Callable[[Mapping | None, int | None], Recoverer]


def _ground_truth(config: Mapping | None, random_state: int | None) -> Recoverer:
    from rs_behavior_recovery.ground_truth.recoverer import create_ground_truth

    return create_ground_truth(config, random_state)


def _symbolic(config: Mapping | None, random_state: int | None) -> Recoverer:
    from rs_behavior_recovery.symbolic.recoverer import create_symbolic

    return create_symbolic(config, random_state)


def _non_symbolic(config: Mapping | None, random_state: int | None) -> Recoverer:
    from rs_behavior_recovery.non_symbolic.recoverer import create_non_symbolic

    return create_non_symbolic(config, random_state)


FACTORIES: dict[RecovererName, Factory] = {
    RecovererName.GROUND_TRUTH: _ground_truth,
    RecovererName.SYMBOLIC: _symbolic,
    RecovererName.NON_SYMBOLIC: _non_symbolic,
}


def names() -> list[str]:
    """Names :func:`create` accepts."""
    return [name.value for name in FACTORIES]


def create(
    name: str | RecovererName, config: Mapping | None = None, random_state: int | None = None
) -> Recoverer:
    """The recoverer called ``name`` configured by ``config`` and seeded by ``random_state``.

    Raises ``ValueError`` for an unknown name and ``rs_util.config.ConfigError`` for a bad
    config key or value.
    """
    try:
        key = RecovererName(name)
    except ValueError:
        raise ValueError(f"unknown recoverer {name!r}; known: {', '.join(names())}") from None
    if key not in FACTORIES:
        raise ValueError(f"recoverer {key.value!r} is not available yet")
    return FACTORIES[key](config, random_state)
