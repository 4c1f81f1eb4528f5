"""Replaying the dataset into the brain: the ROS-free part of the ``dataset_world`` node.

The world raises the failures of a scenario (``rs_exp.scenario``) one attempt after the
other. For each attempt it replays the recorded failure situation from the dataset bags
(camera images, camera info, ground truth, restamped to the current simulated time) and
its ground-truth symbols (``rs_msgs/SymbolicRepresentation``), so the brain's memory fills
from topics; then it carries out the behaviours the brain commands and decides their
outcome and duration with ``rs_exp.reward.RewardModel`` (SPEC 2):

* ``start enter_room`` approaches the entrance for ``approach`` s, perceives half-way and
  fails with the ground-truth label of the attempt's state;
* the first command after a failure tells which solution the brain carries out:
  ``start enter_room`` again is Continue, ``start push|ask`` (after ``halt enter_room``)
  Halt and resume, ``start alternative_route`` (after ``cancel enter_room``) Cancel and
  replace; it succeeds and lasts as the reward model draws, counted from that command.

A failure belongs to the ``enter_room`` instance that met it. A ``start enter_room`` of
any other instance id (a restarted brain numbers its instances afresh) abandons a pending
failure instead of being taken as its Continue, and the outcomes of an abandoned failure
are never reported. Every outcome the world reports is an ``Outcome`` for its
``journal`` (the node writes them as JSON lines): what the brain may have learned.

The brain's own rostests use the same world without a dataset (the planned situations
are told as ground-truth symbols only). A ``WorldOutput`` receives what the world
reports, and the node (``rs_exp.dataset_world_node``) turns it into messages.

A small dataset need not hold the situation the scenario draws: an attempt then replays
a situation of the same scenario state from the dataset (``PlannedAttempt.shown``), drawn
with its own generator, so the failure state and the best solution stay the scenario's.
"""

from __future__ import annotations

import dataclasses
import functools
import heapq
import itertools
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from en_sim.world_behaviours import (
    BehaviourState,
    WorldBehaviour,
    behaviour_of,
    command_of,
)
from en_sim.world_behaviours import Command as Verb
from rs_behavior_recovery.solutions import SOLUTIONS, Solution
from rs_exp import scene_formulas
from rs_exp.reward import RewardModel
from rs_exp.scenario import Scenario

if TYPE_CHECKING:
    from rs_exp.dataset import Dataset, GroundTruth, IndexEntry
    from rs_exp.situations import Situation

FAILURE_REASON = "the entrance is blocked"
REASONS = {
    Solution.CONTINUE: "the entrance is still blocked",
    Solution.PUSH: "the obstacle did not move when pushed",
    Solution.ASK: "nobody gave way",
    Solution.ALTERNATIVE_ROUTE: "the other entrance is blocked too",
}
"""Why an attempt with each solution failed."""
ABANDONED = "abandoned: a new enter_room started"
"""What the goals of an abandoned attempt's recovery end with."""


class ReplayWorldError(RuntimeError):
    """The dataset cannot replay the scenario (a state without any of its situations)."""


@dataclasses.dataclass(frozen=True)
class PlannedAttempt:
    """One failure of the run."""

    number: int
    """1, 2, ..."""
    situation: int
    """The situation index the scenario drew."""
    shown: int
    """The situation index replayed: ``situation`` if the dataset holds it, else one of the
    same state."""
    position: int
    """Its position in the dataset (``Dataset.sample(position)``)."""
    label: str
    """The scenario's state label (scenario 1: nothing, ball, box, person)."""
    best: Solution


def plan_attempts(
    scenario: Scenario, entries: Sequence[IndexEntry] | None, seed: int, attempts: int
) -> list[PlannedAttempt]:
    """The ``attempts`` failures of one run of ``scenario`` on a dataset with ``entries``
    (its index entries: ``kind``, ``index``; ``None``: no recordings, every situation is
    shown as planned). The draw is ``draw_runs(1, default_rng(seed))``; substitutes for
    situations a small dataset lacks come from ``default_rng([seed, 2])``."""
    runs = scenario.draw_runs(1, np.random.default_rng(seed), attempts=attempts)
    assert runs.state is not None  # a scenario's draw has the states
    labels = {s.index: scenario.label_of(s) for s in scenario.pool}
    if entries is None:
        held = {index: index for index in labels}
    else:
        held = {
            e.index: position
            for position, e in enumerate(entries)
            if e.kind == "failure" and e.index in labels
        }
    by_state: dict[str, list[int]] = {}
    for index in sorted(held):
        by_state.setdefault(labels[index], []).append(index)
    rng = np.random.default_rng([seed, 2])
    plan = []
    for t in range(attempts):
        situation = int(runs.situation[0, t])
        label = runs.labels[int(runs.state[0, t])]
        shown = situation
        if situation not in held:
            choices = by_state.get(label)
            if not choices:
                raise ReplayWorldError(
                    f"the dataset holds no failure situation of state '{label}' of "
                    f"{scenario.name} (it has {sorted(by_state) or 'none'}); generate more "
                    "situations (generate_dataset --limit)"
                )
            shown = choices[int(rng.integers(len(choices)))]
        plan.append(
            PlannedAttempt(
                t + 1, situation, shown, held[shown], label, SOLUTIONS[int(runs.best[0, t])]
            )
        )
    return plan


@dataclasses.dataclass(frozen=True)
class Command:
    """What a goal asks of the world: a verb for an instance of one of its behaviours."""

    id: int
    behaviour: WorldBehaviour
    command: Verb
    parameters: tuple[tuple[str, str], ...] = ()

    @classmethod
    def parse(
        cls, id: int, behaviour: str, command: str, parameters: tuple[tuple[str, str], ...] = ()
    ) -> Command:
        """The command of a message's text (ValueError naming an unknown behaviour or
        command and the known ones)."""
        return cls(id, behaviour_of(behaviour), command_of(command), parameters)


class WorldOutput(Protocol):
    """What the world reports; the node publishes it, tests record it."""

    def perceive(self, attempt: PlannedAttempt, stamp: float) -> None:
        """The robot sees the attempt's situation (dataset replay and symbols)."""

    def failure(self, command: Command, attempt: PlannedAttempt, stamp: float) -> None:
        """``enter_room`` failed in the attempt's state (failure event and truth)."""

    def status(
        self,
        command: Command,
        state: BehaviourState,
        stamp: float,
        reason: str = "",
        label: str = "",
    ) -> None:
        """A behaviour reached ``state``."""


@dataclasses.dataclass(frozen=True)
class Outcome:
    """What the world reported of one failure: the recovery's end, or its abandonment."""

    attempt: int
    label: str
    enter_id: int
    """The ``enter_room`` instance that failed."""
    failed_at: float
    """The failure's stamp (the brain's experience carries it as its ``stamp``)."""
    solution: str
    """The solution carried out; empty when abandoned before one was chosen."""
    success: bool
    ended_at: float
    abandoned: bool = False
    """The brain went on to a new ``enter_room`` before the recovery ended: nothing of it
    was reported, so nothing of it may be learned."""


@dataclasses.dataclass
class _Pending:
    """A failure waiting for the brain's recovery."""

    attempt: PlannedAttempt
    enter_id: int
    failed_at: float = 0.0
    chosen: Solution | None = None
    started: float = 0.0
    duration: float = 0.0
    success: bool = False
    open: list[Command] = dataclasses.field(default_factory=list)
    """The commands of its recovery the world has still to report on (a client waits)."""

    def outcome(self, success: bool, ended: float, abandoned: bool = False) -> Outcome:
        """What the world reports of this failure when it ends at ``ended``."""
        solution = self.chosen.value if self.chosen is not None else ""
        return Outcome(
            self.attempt.number,
            self.attempt.label,
            self.enter_id,
            self.failed_at,
            solution,
            success,
            ended,
            abandoned=abandoned,
        )


class ReplayWorld:
    """The world's behaviours on a simulated clock that only ``advance`` moves."""

    def __init__(
        self,
        plan: Sequence[PlannedAttempt],
        output: WorldOutput,
        rewards: RewardModel,
        rng: np.random.Generator,
        approach: float = 2.0,
        start: float = 1.0,
        journal: Callable[[Outcome], None] | None = None,
    ) -> None:
        self.plan = list(plan)
        self.output = output
        self.journal = journal or (lambda outcome: None)
        self.rewards = rewards
        self.rng = rng
        self.approach = approach
        self.now = start
        self.next_attempt = 0
        self.pending: _Pending | None = None
        self._events: list[tuple[float, int, Callable[[float], None]]] = []
        self._order = itertools.count()

    @property
    def done(self) -> bool:
        """Every planned attempt has failed and been resolved."""
        return self.next_attempt >= len(self.plan) and self.pending is None and not self._events

    def advance(self, seconds: float, commands: Sequence[Command] = ()) -> list[Command]:
        """Move the clock on, carry out the ``commands`` received meanwhile, then what falls
        due, in order; the commands this world cannot carry out are returned."""
        self.now += seconds
        rejected = [command for command in commands if not self.command(command)]
        while self._events and self._events[0][0] <= self.now:
            due, _, action = heapq.heappop(self._events)
            action(due)
        return rejected

    def at(self, due: float, action: Callable[[float], None]) -> None:
        heapq.heappush(self._events, (due, next(self._order), action))

    # -- the behaviours --------------------------------------------------------------------
    def enter_command(self, id: int, parameters: tuple[tuple[str, str], ...] = ()) -> Command:
        """What a new goal of ``enter_room``'s instance ``id`` asks for: to resume it after
        a push or an ask was chosen for its pending failure, else to start it (the first
        start of an attempt, or Continue after its failure)."""
        pending = self.pending
        resuming = (
            pending is not None
            and pending.enter_id == id
            and pending.chosen in (Solution.PUSH, Solution.ASK)
        )
        verb = Verb.RESUME if resuming else Verb.START
        return Command(id, WorldBehaviour.ENTER_ROOM, verb, parameters)

    def command(self, command: Command) -> bool:
        """Carry out ``command``; False if this world cannot (``resume push``, say)."""
        entering = command.behaviour is WorldBehaviour.ENTER_ROOM
        kind, pending = command.command, self.pending
        if entering and kind is Verb.START:
            if pending is not None and pending.enter_id == command.id:
                if pending.chosen is not None:
                    return False  # its recovery is under way: one solution per failure
                self._choose(Solution.CONTINUE, command)
            else:
                self._enter(command)
        elif kind is Verb.START:
            if pending is None or pending.chosen is not None:
                self.output.status(
                    command, BehaviourState.FAILED, self.now, "nothing to recover from"
                )
            else:
                self._choose(command.behaviour.solution, command)
        elif entering and kind is Verb.RESUME and pending is not None:
            if pending.enter_id != command.id:  # not the instance that failed
                return False
            if pending.chosen is not None and pending.success:
                resumed: _Pending = pending  # (its type, for the closure)
                pending.open.append(command)
                self.at(
                    max(self.now, pending.started + pending.duration),
                    lambda due: self._resolve(resumed, command, due, BehaviourState.FINISHED),
                )
            elif pending.chosen is not None:  # resumed before its recovery fails: with it
                chosen, label = pending.chosen, pending.attempt.label
                self.at(
                    max(self.now, pending.started + pending.duration),
                    lambda due: self.output.status(
                        command, BehaviourState.FAILED, due, REASONS[chosen], label
                    ),
                )
        elif kind not in (Verb.HALT, Verb.CANCEL):  # known once the next behaviour starts
            return False
        return True

    def _enter(self, command: Command) -> None:
        self._abandon()
        if self.next_attempt >= len(self.plan):
            self.at(
                self.now + self.approach,
                lambda due: self.output.status(command, BehaviourState.FINISHED, due),
            )
            return
        attempt = self.plan[self.next_attempt]
        self.next_attempt += 1
        self.at(self.now + self.approach / 2, lambda due: self.output.perceive(attempt, due))
        self.at(self.now + self.approach, lambda due: self._fail(command, attempt, due))

    def _fail(self, command: Command, attempt: PlannedAttempt, stamp: float) -> None:
        self._abandon()  # two attempts approached at once: the older failure is dropped
        self.pending = _Pending(attempt, command.id, failed_at=stamp)
        self.output.failure(command, attempt, stamp)
        self.output.status(command, BehaviourState.FAILED, stamp, FAILURE_REASON, attempt.label)

    def _abandon(self) -> None:
        """The pending failure's brain went on (or died): nothing of it is learned, but
        whoever still waits on the goals of its recovery hears the end."""
        pending, self.pending = self.pending, None
        if pending is None:
            return
        for left in pending.open:
            self.output.status(left, BehaviourState.FAILED, self.now, ABANDONED)
        self.journal(pending.outcome(False, self.now, abandoned=True))

    def _choose(self, solution: Solution, command: Command) -> None:
        assert self.pending is not None  # a solution is chosen for the failure pending
        pending: _Pending = self.pending
        chosen, best = SOLUTIONS.index(solution), SOLUTIONS.index(pending.attempt.best)
        success, duration = self.rewards.sample(np.array([chosen]), np.array([best]), self.rng)
        pending.chosen, pending.started = solution, self.now
        pending.open.append(command)
        pending.success, pending.duration = bool(success[0]), float(duration[0])
        if solution in (Solution.PUSH, Solution.ASK) and pending.success:
            # The recovery behaviour takes half the time; the resumed enter_room the rest.
            def recovered(due: float) -> None:
                if self.pending is pending:  # not abandoned meanwhile
                    pending.open.remove(command)
                    self.output.status(command, BehaviourState.FINISHED, due)

            self.at(self.now + pending.duration / 2, recovered)
        elif pending.success:
            self.at(
                self.now + pending.duration,
                lambda due: self._resolve(pending, command, due, BehaviourState.FINISHED),
            )
        else:
            self.at(
                self.now + pending.duration,
                lambda due: self._resolve(
                    pending, command, due, BehaviourState.FAILED, REASONS[solution]
                ),
            )

    def _resolve(
        self,
        pending: _Pending,
        command: Command,
        stamp: float,
        state: BehaviourState,
        reason: str = "",
    ) -> None:
        if self.pending is not pending or pending.chosen is None:
            return  # abandoned (a new enter_room started) before it ended: nobody waits
        finished = state is BehaviourState.FINISHED
        label = "" if finished else pending.attempt.label
        self.output.status(command, state, stamp, reason, label)
        self.pending = None
        self.journal(pending.outcome(finished, stamp))


def perception_messages(
    dataset: Dataset | None, attempt: PlannedAttempt, seconds: float, truth_symbols: bool = True
) -> dict[str, Any]:
    """What the robot perceives in ``attempt`` at simulated time ``seconds``: the symbols
    (``symbols``, from the ground-truth concepts; left out without ``truth_symbols``, when
    symbol perception reads them from the images), the tf tree of the sample
    (``/tf``: ``rs_exp.dataset.frames``) and the recorded sample's replay topics
    (``rs_exp.dataset.replay``), every message stamped ``seconds``, in this order. Topic
    names other than ``/tf`` are relative. Without a dataset, the symbols of the planned
    situation alone."""
    import genpy

    from en_sim.live.messages import header
    from rs_exp.dataset.frames import sample_transforms
    from rs_exp.dataset.replay import replay_messages
    from rs_msgs.concepts import representation_msg

    if dataset is None:
        concepts = _situations()[attempt.shown].concepts
        return {"symbols": representation_msg(concepts, header("base_link", seconds))}
    sample = dataset.sample(attempt.position)
    messages: dict[str, Any] = {}
    if truth_symbols:
        concepts = sample.ground_truth.concepts
        messages["symbols"] = representation_msg(concepts, header("base_link", seconds))
    stamp = genpy.Time.from_sec(seconds)
    messages["/tf"] = sample_transforms(sample.ground_truth, stamp)
    for topic, message in replay_messages(sample, stamp).items():
        messages[topic.value] = message
    return messages


def truth_record(
    attempt: PlannedAttempt, stamp: float, truth: GroundTruth | None = None
) -> dict[str, Any]:
    """What the brain should have chosen, for test nodes (``world/truth``, JSON), with what
    the replayed sample shows (its ``GroundTruth``): the sentence and every word that names
    something of its concepts (type, colour, location, distance and what each of them *is
    a* in the symbolic recoverer's ontology)."""
    concepts = truth.concepts if truth is not None else ()
    ontology = scene_formulas.ontology()
    return {
        "stamp": stamp,
        "attempt": attempt.number,
        "label": attempt.label,
        "best": attempt.best.value,
        "situation": attempt.situation,
        "shown": attempt.shown,
        "sentence": truth.sentence if truth is not None else "",
        "words": sorted(
            {
                ancestor
                for c in concepts
                for word in c.words().values()
                for ancestor in ontology.ancestors(word)
            }
        ),
    }


@functools.cache
def _situations() -> tuple[Situation, ...]:
    from rs_exp.situations import build_situations

    return build_situations()
