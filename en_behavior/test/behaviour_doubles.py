"""Scripted stand-ins for the en_behavior tests: behaviours, a recoverer, a listener."""

from __future__ import annotations

from collections.abc import Sequence

from en_behavior.behaviour import Behaviour
from en_behavior.clock import FakeClock
from en_behavior.failure_handling import RecoveryListener
from en_behavior.memory import Memory
from rs_behavior_recovery.recoverer import Decision, FailureContext, Recoverer


class Scripted(Behaviour):
    """Ends after ``ticks`` ticks with the next outcome of ``outcomes``
    (``"finish"`` or a failure reason); time moves ``step`` seconds per tick."""

    def __init__(
        self,
        name: str,
        outcomes: Sequence[str] = ("finish",),
        ticks: int = 1,
        clock: FakeClock | None = None,
        step: float = 0.0,
        label: str | None = None,
    ):
        super().__init__(name)
        self.outcomes = list(outcomes)
        self.ticks = ticks
        self.step = step
        self.fake_clock = clock
        self.label = label
        self.log: list[str] = []
        self._left = ticks

    def on_start(self) -> None:
        self.log.append("start")
        self._left = self.ticks

    def on_halt(self) -> None:
        self.log.append("halt")

    def on_resume(self) -> None:
        self.log.append("resume")
        self._left = self.ticks

    def on_cancel(self) -> None:
        self.log.append("cancel")

    def update(self) -> None:
        if self.fake_clock is not None and self.step:
            self.fake_clock.advance(self.step)
        self._left -= 1
        if self._left > 0:
            return
        outcome = self.outcomes.pop(0) if len(self.outcomes) > 1 else self.outcomes[0]
        if outcome == "finish":
            self.finish()
        else:
            self.fail(outcome, label=self.label)


class ScriptedRecoverer(Recoverer):
    """Chooses the given solutions in turn and remembers what it was taught."""

    def __init__(self, solutions: Sequence[str]) -> None:
        self.solutions = list(solutions)
        self.contexts: list[FailureContext] = []
        self.learned: list[tuple[str, float]] = []

    def choose(self, context: FailureContext) -> Decision:
        self.contexts.append(context)
        return Decision(solution=self.solutions.pop(0), state=context.label or "")

    def learn(self, context: FailureContext, decision: Decision, reward: float) -> None:
        self.learned.append((decision.solution, reward))


class RecordingListener(RecoveryListener):
    """Keeps every report of the failure handling."""

    def __init__(self) -> None:
        self.decisions, self.experiences, self.give_ups, self.errors = [], [], [], []
        self.give_up_reasons: list[str] = []

    def on_decision(self, attempt) -> None:
        self.decisions.append(attempt)

    def on_experience(self, attempt, experience) -> None:
        self.experiences.append(experience)

    def on_give_up(self, behaviour, failure, why) -> None:
        self.give_ups.append((behaviour.name, failure.reason))
        self.give_up_reasons.append(why)

    def on_error(self, message: str) -> None:
        self.errors.append(message)


def set_up(behaviour: Behaviour, clock: FakeClock | None = None) -> Behaviour:
    """Bind a fresh memory and ``clock`` to ``behaviour``."""
    clock = clock or FakeClock()
    behaviour.setup(Memory(clock), clock)
    return behaviour


def tick_until_ended(behaviour: Behaviour, limit: int = 100) -> int:
    """Tick ``behaviour`` until it ends; the number of ticks it took."""
    for n in range(1, limit + 1):
        behaviour.tick()
        if behaviour.state.is_ended:
            return n
    raise AssertionError(f"{behaviour!r} did not end within {limit} ticks")
