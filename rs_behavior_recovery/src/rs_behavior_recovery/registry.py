"""Recoverers by name: the built-in plug-ins, and any other by ``package.module:ATTRIBUTE``.

``find("symbolic")`` is the :class:`~rs_behavior_recovery.plugins.RecovererPlugin` that
``rs_behavior_recovery/symbolic/plugin.py`` declares; ``find("my_lab.recoverers:TOY")``
imports ``my_lab.recoverers`` and takes its ``TOY``, a plug-in no file of this workspace
names. ``create(name, config, random_state)`` is the robot's recoverer of a plug-in, with
``config`` (nested or dotted keys, e.g. ``{"exploration": {"scheme": "egreedy"}}``) over
the defaults of its config schema. Method strings (a name and a preset) are read in
:mod:`rs_behavior_recovery.methods`.
"""

from __future__ import annotations

import enum
import importlib
from collections.abc import Mapping

from rs_behavior_recovery.plugins import RecovererPlugin
from rs_behavior_recovery.recoverer import Recoverer


class RecovererName(enum.Enum):
    """The built-in recoverers of the thesis."""

    GROUND_TRUTH = "ground_truth"
    """Learns per ground-truth failure label (chapter 4)."""
    SYMBOLIC = "symbolic"
    """Interprets the failure's concepts with naive Bayes over representations (chapter 6)."""
    NON_SYMBOLIC = "non_symbolic"
    """Uses the rewards of the most similar snapshots it remembers (chapter 5)."""


BUILTIN: dict[RecovererName, str] = {
    RecovererName.GROUND_TRUTH: "rs_behavior_recovery.ground_truth.plugin:PLUGIN",
    RecovererName.SYMBOLIC: "rs_behavior_recovery.symbolic.plugin:PLUGIN",
    RecovererName.NON_SYMBOLIC: "rs_behavior_recovery.non_symbolic.plugin:PLUGIN",
}
"""Where each built-in plug-in is declared, imported only when asked for."""


def names(extra: Mapping[str, str] | None = None) -> list[str]:
    """The names :func:`find` knows besides ``module:attribute``."""
    return [*(name.value for name in BUILTIN), *(extra or {})]


def find(name: str, extra: Mapping[str, str] | None = None) -> RecovererPlugin:
    """The plug-in called ``name``: a built-in, one of ``extra`` (name -> ``module:attribute``,
    e.g. the experiments' oracle) or ``package.module:ATTRIBUTE``.

    Raises ``ValueError`` naming ``name`` for an unknown name, a module that cannot be
    imported, a missing attribute or one that is no plug-in.
    """
    builtin = {member.value: where for member, where in BUILTIN.items()}
    where = builtin.get(name) or (extra or {}).get(name)
    if where is None and ":" not in name:
        known = ", ".join(names(extra))
        raise ValueError(
            f"unknown recoverer {name!r} (known: {known}, or package.module:ATTRIBUTE of a "
            "RecovererPlugin)"
        )
    return load_plugin(where or name, name)


def load_plugin(reference: str, name: str = "") -> RecovererPlugin:
    """The :class:`RecovererPlugin` at ``reference``, ``package.module:ATTRIBUTE``."""
    name = name or reference
    module_name, _, attribute = reference.partition(":")
    if not module_name or not attribute:
        raise ValueError(f"recoverer {name!r}: expected package.module:ATTRIBUTE")
    try:
        module = importlib.import_module(module_name)
    except Exception as error:  # any failure of a plug-in's module is this name's fault
        raise ValueError(
            f"recoverer {name!r}: cannot import module {module_name!r} "
            f"({type(error).__name__}: {error})"
        ) from error
    plugin = getattr(module, attribute, None)
    if plugin is None:
        raise ValueError(f"recoverer {name!r}: module {module_name!r} has no {attribute!r}")
    if not isinstance(plugin, RecovererPlugin):
        raise ValueError(
            f"recoverer {name!r}: {reference} is a {type(plugin).__name__}, not a RecovererPlugin"
        )
    return plugin


def create(name: str, config: Mapping | None = None, random_state: int | None = None) -> Recoverer:
    """The robot's recoverer of the plug-in ``name`` configured by ``config`` (over its
    schema's defaults, not a preset's) and seeded by ``random_state``.

    Raises ``ValueError`` for an unknown name and ``rs_util.config.ConfigError`` for a bad
    config key or value.
    """
    return find(name).recoverer(config, random_state)
