"""Recoverer plug-ins: each recoverer declares itself once, in its own package.

A :class:`RecovererPlugin` holds everything the robot and the experiments know of a
recoverer: its typed config schema and the presets a method names after its slash
(``symbolic/calibrated``, :class:`Presets`), how to make it for the robot (a
:class:`~rs_behavior_recovery.recoverer.Recoverer`) and for the experiments (a
:class:`BatchLearner` of ``R`` runs), what an experiment hands that batch learner
(:class:`Need`, :class:`BatchInputs`) and what the brain observes for it
(:class:`RobotInputs`). The built-in plug-ins are named in
:mod:`rs_behavior_recovery.registry`; any other is found by ``package.module:ATTRIBUTE``.
Method strings are read in :mod:`rs_behavior_recovery.methods`.
"""

from __future__ import annotations

import dataclasses
import enum
import re
from collections.abc import Callable, Mapping, Sequence
from typing import Any, Protocol

import numpy as np

from rs_behavior_recovery.recoverer import Recoverer
from rs_util.config import load_config, merge


class Need(enum.Enum):
    """What a recoverer's batch learner needs from an experiment besides its config."""

    LABELS = "labels"
    """The ground-truth state of each failure: the runner's ``states``, of which there are
    ``BatchInputs.n_states``."""
    DECISIVE_LABELS = "decisive_labels"
    """The state that decides each dataset situation's best solution, which only an
    experiment knows (``BatchInputs.situation_states``, ``n_states`` of them): the oracle's."""
    CONCEPTS = "concepts"
    """The concepts seen in each dataset situation (``BatchInputs.concepts``): the ground
    truth's, or with the method option ``+sp`` what symbol perception found in its images."""
    FEATURES = "features"
    """The feature vectors of the dataset situations' recorded snapshots
    (``BatchInputs.situation_features``), of the dataset variant a method names with the
    option ``dataset=<name>``."""


class BatchLearner(Protocol):
    """What the experiment runner drives: arrays in, arrays out, one row per run."""

    def choose(self, states: np.ndarray | None, situations: np.ndarray) -> np.ndarray:
        """The chosen solution index per run (``states`` may be None: not known)."""

    def learn(
        self,
        states: np.ndarray | None,
        situations: np.ndarray,
        actions: np.ndarray,
        rewards: np.ndarray,
    ) -> None:
        """Credit each run's action with its reward."""


@dataclasses.dataclass(frozen=True)
class BatchInputs:
    """What an experiment hands a batch factory: what its plug-in's needs name, else empty."""

    n_states: int = 0
    """``LABELS``: how many states the runner's ``states`` index; ``DECISIVE_LABELS``: how
    many decisive states there are."""
    situation_states: np.ndarray | None = None
    """``DECISIVE_LABELS``: the decisive state of each dataset situation (-1: none)."""
    concepts: Sequence[Any] | None = None
    """``CONCEPTS``: what the robot sees in each dataset situation, in situation order."""
    situation_features: Callable[[str], str] | None = None
    """``FEATURES``: the ``.npy`` file of one feature vector per dataset situation for a
    feature set (``grid450``, ``hue_depth``, ...)."""


@dataclasses.dataclass(frozen=True)
class PerceptionInput:
    """A perception topic whose messages the brain keeps in its memory under ``key``."""

    topic: str
    type: str
    """Message type, ``package/Message``."""
    key: str


SYMBOLS = PerceptionInput("symbols", "rs_msgs/SymbolicRepresentation", "symbols")
"""The failure scene's concepts, from symbol perception or the world's ground truth."""


@dataclasses.dataclass(frozen=True)
class RobotInputs:
    """What the brain observes for a recoverer where its parameters name nothing else."""

    observation_key: str = "symbols"
    """Memory name of the observation handed to the recoverer (``colour+depth``: a mapping
    of both)."""
    perception: tuple[PerceptionInput, ...] = (SYMBOLS,)
    """Topics read into the memory besides the failure events."""
    preset: str = ""
    """The preset the robot runs when its method names none; empty: the plug-in's
    :attr:`Presets.default`."""


ConfigMapping = Mapping[str, Any]
NUMBER = re.compile(r"(\d+)$")


@dataclasses.dataclass(frozen=True)
class Presets:
    """The presets of a recoverer: the head of a method's text after its slash, before the
    ``key=value`` overrides (``naive25,keep_learning=false``)."""

    named: Mapping[str, ConfigMapping] = dataclasses.field(default_factory=dict)
    """Heads by name and the config mapping (nested or dotted keys) each stands for."""
    numbered: Mapping[str, Callable[[int], ConfigMapping]] = dataclasses.field(default_factory=dict)
    """Heads ``<prefix><N>`` (``naive25``, ``k50``) by prefix: the config mapping of N."""
    bare: tuple[str, ...] = ()
    """Config sections whose keys an override may write alone (``epsilon`` for
    ``exploration.epsilon``)."""
    default: str = ""
    """The preset of a method that names none (``ground_truth``: ``ground_truth/egreedy``)."""

    def __add__(self, other: Presets) -> Presets:
        """Both sets of presets, this one's first; this one's ``bare`` and ``default``."""
        return dataclasses.replace(
            self,
            named={**self.named, **{k: v for k, v in other.named.items() if k not in self.named}},
            numbered={
                **self.numbered,
                **{k: v for k, v in other.numbered.items() if k not in self.numbered},
            },
            bare=tuple(dict.fromkeys((*self.bare, *other.bare))),
        )

    def config(self, head: str) -> dict[str, Any] | None:
        """The config mapping of the preset ``head``; None when there is no such preset."""
        if head in self.named:
            return dict(self.named[head])
        number = NUMBER.search(head)
        if number is not None and head[: number.start()] in self.numbered:
            return dict(self.numbered[head[: number.start()]](int(number[1])))
        return None

    def known(self) -> list[str]:
        """The presets as an error message lists them."""
        return [*self.named, *(f"{prefix}<N>" for prefix in self.numbered)]


@dataclasses.dataclass(frozen=True)
class RecovererPlugin:
    """One recoverer, as the robot and the experiments know it."""

    name: str
    """What a method calls it, e.g. ``symbolic``."""
    schema: type
    """Its typed config dataclass: the keys of presets, overrides and ``~recoverer_config``."""
    make_batch: Callable[[Any, int, Any, BatchInputs], BatchLearner]
    """``(config, n_runs, random_state, inputs)``: the experiments' learner of ``n_runs``
    independent runs, all of its randomness from ``random_state``."""
    make_recoverer: Callable[[Any, Any], Recoverer] | None = None
    """``(config, random_state)``: the robot's recoverer; None: it exists only in the
    experiments."""
    presets: Presets = Presets()
    needs: frozenset[Need] = frozenset()
    """What the batch learner needs from the experiment."""
    robot: RobotInputs = RobotInputs()
    summary: str = ""
    """One line on what it is, for listings."""

    def __post_init__(self) -> None:
        if {Need.LABELS, Need.DECISIVE_LABELS} <= self.needs:
            raise ValueError(f"recoverer {self.name!r}: labels or decisive labels, not both")

    def load_config(self, *sources: ConfigMapping | None) -> Any:
        """The schema's defaults overridden by each source in turn (nested or dotted keys):
        a preset's mapping, then the overrides of the robot's parameters."""
        config: Any = load_config(self.schema)
        for source in sources:
            config = merge(config, source)
        return config

    def recoverer(self, config: Any = None, random_state: Any = None) -> Recoverer:
        """The robot's recoverer with ``config`` (the schema or a mapping over its defaults)."""
        if self.make_recoverer is None:
            raise ValueError(f"recoverer {self.name!r} exists only in the experiments")
        if not isinstance(config, self.schema):
            config = self.load_config(config)
        return self.make_recoverer(config, random_state)

    def batch(
        self, config: Any, n_runs: int, random_state: Any, inputs: BatchInputs
    ) -> BatchLearner:
        """The experiments' learner with ``config`` (the schema or a mapping over its
        defaults) for ``n_runs`` runs, given what :attr:`needs` names."""
        if not isinstance(config, self.schema):
            config = self.load_config(config)
        return self.make_batch(config, n_runs, random_state, inputs)
