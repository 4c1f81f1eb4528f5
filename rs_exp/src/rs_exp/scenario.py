"""Test scenarios (thesis 3.6, 5.5.1, 6.3.4; SPEC 3) read from data files.

A scenario file says which failure situations it draws from, how a situation is
labelled as a state, how the designated best solution is determined, and how many
attempts a run has. ``rs_exp/scenarios/*.yaml`` hold the thesis's; a new file runs
without code changes::

    scenario = load_scenario("scenario2")
    failures = scenario.draw_runs(1000, np.random.default_rng(0))
    failures.state   # (R, T) state indices into failures.labels
    failures.best    # (R, T) indices into SOLUTIONS

The fields and their values are described in ``rs_exp/scenarios/README.md``.
"""

from __future__ import annotations

import dataclasses
import enum
import functools
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from rs_behavior_recovery.solutions import SOLUTIONS, Solution
from rs_exp.reward import RewardModel
from rs_exp.scene_formulas import SceneFormula
from rs_exp.situations import Situation, build_situations
from rs_util.concepts import NOTHING, Colour, ConceptType
from rs_util.files import package_path
from rs_util.input_files import InputFileError, load_yaml

SCENARIO_DIR = package_path("rs_exp", "scenarios")
"""Where scenario names are looked up: ``rs_exp/scenarios``."""


class ScenarioError(ValueError):
    """A scenario file is malformed; the message names the file and the field."""


class SituationSet(enum.StrEnum):
    """Which of the 2340 dataset situations a scenario draws from."""

    BLOCKING = "blocking"
    """The 780 without distractors: nothing, or one concept at nearby-middle."""
    BLOCKING_SOMETHING = "blocking_something"
    """The 720 without distractors where a concept blocks (no 'nothing')."""
    ALL = "all"
    """All 2340, distractors included."""


class StateLabel(enum.StrEnum):
    """How a situation becomes the ground-truth state the recoverer is told."""

    BLOCKING_TYPE = "blocking_type"
    """The blocking concept's type, or 'nothing' (scenario 1)."""
    BLOCKING_TYPE_COLOUR = "blocking_type_colour"
    """The blocking concept's colour and type, e.g. 'red-ball' (scenario 2)."""
    FULL_SCENE = "full_scene"
    """The full scene, distractors included (scenario 3)."""
    BLOCKING_COLOUR = "blocking_colour"
    """The blocking concept's colour, or 'nothing' (what decides the custom scenario)."""


class DecisiveLabel(enum.StrEnum):
    """A decisive labelling of its own, beside the state labellings."""

    RULE = "rule"
    """The index of the first ``best`` rule that holds (``otherwise``: one past the last):
    the branch oracle of a ``best`` list."""


class BestRule(enum.StrEnum):
    """How the designated best solution of a situation is determined."""

    BY_TYPE = "by_type"
    """A fixed solution per blocking type (``solutions``: type or 'nothing' -> solution)."""
    RANDOM_PER_RUN = "random_per_run"
    """Per (type, colour), drawn uniformly from ``choices`` at the start of every run;
    ``nothing`` is fixed."""
    BY_COLOUR = "by_colour"
    """A fixed solution per blocking colour (``solutions``); ``nothing`` is fixed."""
    WHEN = "when"
    """An ordered list of ``{when: formula, solution}`` over the scene, the first that
    holds wins, and ``{otherwise: solution}`` (the file's ``best`` is a list)."""


class Draw(enum.StrEnum):
    """How each attempt's failure is drawn from the scenario's situations."""

    SITUATION = "situation"
    """Uniformly over situations: the randomised order of the recorded dataset (3.8)."""
    STATE = "state"
    """Uniformly over states, then uniformly over the situations of the state."""


@dataclasses.dataclass(frozen=True)
class FailureSequence:
    """The failures of ``R`` runs of ``T`` attempts."""

    state: np.ndarray | None
    """(R, T) state index of every attempt, into ``labels``; None where the failures are
    given without states (a batch of observations, `rs_exp.batches`)."""
    best: np.ndarray
    """(R, T) designated best solution, an index into ``SOLUTIONS``."""
    situation: np.ndarray
    """(R, T) index of the dataset situation (for a simulator that renders it)."""
    labels: tuple[str, ...]
    """State index -> ground-truth label."""


@dataclasses.dataclass(frozen=True)
class When:
    """One rule of a ``best`` list: ``solution`` is best where ``formula`` holds."""

    formula: SceneFormula
    solution: Solution


@dataclasses.dataclass(frozen=True)
class BestSolution:
    """The best-solution rule of a scenario file (its ``best`` block)."""

    rule: BestRule
    solutions: Mapping[str, Solution] = dataclasses.field(default_factory=dict)
    choices: tuple[Solution, ...] = ()
    nothing: Solution | None = None
    when: tuple[When, ...] = ()
    """The rules of :attr:`BestRule.WHEN`, in order; ``nothing`` is their ``otherwise``."""

    def of(self, situation: Situation) -> Solution:
        """The fixed best solution of ``situation`` (a placeholder for random per-run
        rules, which draw theirs per run)."""
        if self.rule is BestRule.WHEN:
            concepts = situation.concepts
            chosen = next((w.solution for w in self.when if w.formula.holds(concepts)), None)
            return chosen if chosen is not None else _required(self.nothing)
        blocking = situation.blocking
        if blocking is None:
            return self.nothing if self.nothing is not None else self.solutions[NOTHING]
        if self.rule is BestRule.BY_TYPE:
            return self.solutions[blocking.type.value]
        if self.rule is BestRule.BY_COLOUR:
            assert blocking.colour is not None  # every concept of a situation has a colour
            return self.solutions[blocking.colour.value]
        return self.choices[0]


def _required(solution: Solution | None) -> Solution:
    if solution is None:
        raise ValueError("a situation matches no rule of 'best' and there is no 'otherwise'")
    return solution


Labelling = StateLabel | SceneFormula
"""A state labelling: one of the fixed labels, or the concepts a selection formula picks."""


@dataclasses.dataclass(frozen=True)
class Scenario:
    """A validated scenario; build it with :func:`load_scenario`."""

    name: str
    situations: SituationSet | SceneFormula
    """A fixed set, or the situations whose scene satisfies a closed formula."""
    state: Labelling
    best: BestSolution
    attempts: int
    draw: Draw = Draw.SITUATION
    introduce_every: int | None = None
    """States are introduced one by one in random order, a new one every this many
    attempts (the incremental scenario of 5.5.1); ``None``: all from the start."""
    description: str = ""
    path: str = ""
    rewards: Mapping[Solution, Mapping[str, float]] = dataclasses.field(default_factory=dict)
    """Overrides of the reward table: solution -> {d, alpha, p} (any of them)."""
    decisive: Labelling | DecisiveLabel | None = None
    """The labelling that decides the best solution, the state the oracle is told;
    ``None``: the scenario's ``state``."""

    def reward_model(self, base: RewardModel) -> RewardModel:
        """``base`` (the reward table of the run) with this scenario's overrides."""
        return base.with_overrides(self.rewards, where=self.path) if self.rewards else base

    # -- derived data (computed once) -----------------------------------------------------
    @functools.cached_property
    def pool(self) -> tuple[Situation, ...]:
        """The situations this scenario draws from."""
        return tuple(s for s in build_situations() if in_set(s, self.situations))

    @functools.cached_property
    def labels(self) -> tuple[str, ...]:
        """The distinct state labels, sorted; a state index points into this."""
        return tuple(sorted({self.label_of(s) for s in self.pool}))

    @property
    def n_states(self) -> int:
        """Number of distinct failure states (scenario 1: 4, 2: 13, 3: the full scenes)."""
        return len(self.labels)

    def label_of(self, situation: Situation) -> str:
        """The state label of ``situation`` under this scenario's labelling."""
        return labelled(situation, self.state)

    def decisive_of(self, situation: Situation) -> str:
        """The decisive state of ``situation`` (:attr:`decisive`)."""
        if self.decisive is DecisiveLabel.RULE:
            rules = self.best.when
            holds = (i for i, w in enumerate(rules) if w.formula.holds(situation.concepts))
            return f"rule{next(holds, len(rules))}"
        return labelled(situation, self.decisive or self.state)

    @functools.cached_property
    def decisive_labels(self) -> tuple[str, ...]:
        """The distinct decisive states (:attr:`decisive`), sorted."""
        return tuple(sorted({self.decisive_of(s) for s in self.pool}))

    @functools.cached_property
    def decisive_state(self) -> np.ndarray:
        """Decisive state index (into :attr:`decisive_labels`) of every dataset situation,
        by the situation's dataset index; -1 for situations outside the pool."""
        index = {name: i for i, name in enumerate(self.decisive_labels)}
        table = np.full(len(build_situations()), -1, dtype=np.int64)
        for situation in self.pool:
            table[situation.index] = index[self.decisive_of(situation)]
        return table

    def undecided_state(self) -> str | None:
        """A decisive state whose situations have different best solutions (None: the
        decisive labelling decides them all, as it must)."""
        arrays = self._arrays
        per_situation = (
            arrays["key"] if self.best.rule is BestRule.RANDOM_PER_RUN else arrays["fixed"]
        )
        seen: dict[str, int] = {}
        for situation, value in zip(self.pool, per_situation, strict=True):
            name = self.decisive_of(situation)
            if seen.setdefault(name, int(value)) != value:
                return name
        return None

    @functools.cached_property
    def _arrays(self) -> dict[str, np.ndarray]:
        index = {label: i for i, label in enumerate(self.labels)}
        keys: list[tuple[ConceptType, Colour | None]] = [
            (kind, colour) for kind in ConceptType for colour in Colour
        ]
        state, key, fixed = [], [], []
        best_of: dict[tuple, int] = {}  # the rules are evaluated once per distinct scene
        for situation in self.pool:
            blocking = situation.blocking
            state.append(index[self.label_of(situation)])
            key.append(-1 if blocking is None else keys.index((blocking.type, blocking.colour)))
            if situation.concepts not in best_of:
                best_of[situation.concepts] = SOLUTIONS.index(self.best.of(situation))
            fixed.append(best_of[situation.concepts])
        state_arr = np.array(state)
        counts = np.bincount(state_arr, minlength=len(self.labels))
        weight = np.ones(len(state)) if self.draw is Draw.SITUATION else 1.0 / counts[state_arr]
        return {
            "state": state_arr,
            "key": np.array(key),
            "fixed": np.array(fixed),
            "weight": weight,
            "index": np.array([s.index for s in self.pool]),
        }

    # -- drawing runs ---------------------------------------------------------------------
    def draw_runs(
        self, n_runs: int, rng: np.random.Generator, attempts: int | None = None
    ) -> FailureSequence:
        """The failures of ``n_runs`` independent runs of ``attempts`` (default: the file's)."""
        attempts = self.attempts if attempts is None else attempts
        arrays = self._arrays
        # The per-run assignment of solutions is drawn "at the start of every run" (3.6.3).
        if self.best.rule is BestRule.RANDOM_PER_RUN:
            choices = np.array([SOLUTIONS.index(c) for c in self.best.choices])
            assignment = choices[rng.integers(0, len(choices), size=(n_runs, 12))]
        picks = self._draw_pool_indices(n_runs, attempts, rng)
        state = arrays["state"][picks]
        if self.best.rule is BestRule.RANDOM_PER_RUN:
            key = arrays["key"][picks]
            drawn = np.take_along_axis(assignment, np.maximum(key, 0), axis=1)
            best = np.where(key >= 0, drawn, arrays["fixed"][picks])
        else:
            best = arrays["fixed"][picks]
        return FailureSequence(state, best, arrays["index"][picks], self.labels)

    def _draw_pool_indices(
        self, n_runs: int, attempts: int, rng: np.random.Generator
    ) -> np.ndarray:
        arrays = self._arrays
        weight = arrays["weight"]
        if self.introduce_every is None:
            return rng.choice(len(weight), size=(n_runs, attempts), p=weight / weight.sum())
        # Incremental (5.5.1): a random order of states per run; phase k draws among the
        # first k + 1 of them.
        picks = np.empty((n_runs, attempts), dtype=np.int64)
        n_states = self.n_states
        for run in range(n_runs):
            order = rng.permutation(n_states)
            for phase, start in enumerate(range(0, attempts, self.introduce_every)):
                stop = min(start + self.introduce_every, attempts)
                active = np.isin(arrays["state"], order[: min(phase + 1, n_states)])
                p = np.where(active, weight, 0.0)
                picks[run, start:stop] = rng.choice(len(p), size=stop - start, p=p / p.sum())
        return picks


def labelled(situation: Situation, labelling: Labelling) -> str:
    """The state label of ``situation`` under ``labelling``."""
    if isinstance(labelling, SceneFormula):
        return labelling.label(situation.concepts)
    blocking = situation.blocking
    if labelling is StateLabel.FULL_SCENE:
        return situation.label
    if blocking is None:
        return NOTHING
    assert blocking.colour is not None  # every concept of a situation has a colour
    if labelling is StateLabel.BLOCKING_TYPE:
        return blocking.type.value
    if labelling is StateLabel.BLOCKING_COLOUR:
        return blocking.colour.value
    return f"{blocking.colour.value}-{blocking.type.value}"


def in_set(situation: Situation, which: SituationSet | SceneFormula) -> bool:
    if isinstance(which, SceneFormula):
        return which.holds(situation.concepts)
    if which is SituationSet.ALL:
        return True
    if situation.has_distractors:
        return False
    return which is SituationSet.BLOCKING or situation.blocking is not None


def available_scenarios() -> list[str]:
    """Names of the scenario files shipped in ``rs_exp/scenarios``."""
    return sorted(path.stem for path in SCENARIO_DIR.glob("*.yaml"))


def load_scenario(name_or_path: str | os.PathLike) -> Scenario:
    """Read and validate a scenario by name (``scenario1``) or by file path."""
    from rs_exp.scenario_schema import parse_scenario

    path = Path(name_or_path)
    if path.suffix not in (".yaml", ".yml"):
        path = SCENARIO_DIR / f"{name_or_path}.yaml"
    try:
        found = path.is_file()
    except (OSError, ValueError):  # a name no file can have: too long, a NUL
        found = False
    if not found:
        known = ", ".join(available_scenarios())
        raise ScenarioError(f"{path}: no such scenario file (known scenarios: {known})")
    try:
        data: Any = load_yaml(path)
    except InputFileError as error:
        raise ScenarioError(str(error)) from None
    return parse_scenario(data, path)
