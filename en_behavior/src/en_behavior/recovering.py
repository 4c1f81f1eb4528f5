"""A failure-prone behaviour and the recovery techniques run around it (thesis 4.1).

The designer wraps a failure-prone behaviour in :class:`Recovering` and declares, in a
:class:`RecoveryDeclaration`, its recovery behaviours (for Halt and resume) and its
alternative behaviours (for Cancel and replace). When the behaviour fails, the
:class:`~en_behavior.failure_handling.FailureHandler` either gives up, and
:class:`Recovering` fails so that its parent handles it (4.1, 1.), or returns the
recoverer's choice, which is carried out (4.1, 2.):

* Continue: start the failed behaviour again.
* Halt and resume: halt it, run the recovery behaviour; once that finishes, resume it.
* Cancel and replace: cancel it and run the alternative behaviour in its place.

The attempt succeeds when the behaviour doing the job at the end (the restarted or
resumed original, or the alternative) finishes; it fails when that one, or the
recovery behaviour, fails.
"""

from __future__ import annotations

import dataclasses
import enum
from collections.abc import Callable, Mapping

from en_behavior.behaviour import Behaviour, Failure
from en_behavior.failure_handling import Attempt, FailureHandler
from en_behavior.state import BehaviourState
from rs_behavior_recovery.solutions import Solution, Technique

BehaviourFactory = Callable[[Behaviour], Behaviour]
"""Makes a recovery or alternative behaviour for the given failing behaviour."""


@dataclasses.dataclass(frozen=True)
class RecoveryDeclaration:
    """The solutions a failure-prone behaviour offers, by name (thesis 4.1)."""

    recoveries: Mapping[str, BehaviourFactory] = dataclasses.field(default_factory=dict)
    """Recovery behaviours for Halt and resume, e.g. ``push`` and ``ask``."""
    alternatives: Mapping[str, BehaviourFactory] = dataclasses.field(default_factory=dict)
    """Alternative behaviours for Cancel and replace, e.g. ``alternative_route``."""

    def __post_init__(self) -> None:
        names = [*self.recoveries, *self.alternatives]
        if Solution.CONTINUE.value in names or len(set(names)) != len(names):
            raise ValueError(f"solution names must be unique and not 'continue': {names}")

    @property
    def options(self) -> tuple[str, ...]:
        """Continue, then the recovery behaviours, then the alternative behaviours."""
        return (Solution.CONTINUE.value, *self.recoveries, *self.alternatives)

    def technique(self, solution: str) -> Technique:
        """The technique that carries out ``solution``."""
        if solution == Solution.CONTINUE.value:
            return Technique.CONTINUE
        if solution in self.recoveries:
            return Technique.HALT_AND_RESUME
        if solution in self.alternatives:
            return Technique.CANCEL_AND_REPLACE
        raise KeyError(f"unknown solution {solution!r}; declared: {', '.join(self.options)}")


class Phase(enum.Enum):
    """What :class:`Recovering` is waiting for."""

    ORIGINAL = "original"
    """The original behaviour runs (first try, after Continue, or resumed)."""
    RECOVERY = "recovery"
    """The original is halted while its recovery behaviour runs."""
    ALTERNATIVE = "alternative"
    """The original was cancelled; the alternative behaviour runs."""


class Recovering(Behaviour):
    """Runs ``original`` and recovers it when it fails; finishes when the job is done."""

    def __init__(
        self,
        original: Behaviour,
        declaration: RecoveryDeclaration,
        handler: FailureHandler,
    ) -> None:
        super().__init__(original.name, original.parameters)
        self.original = original
        self.declaration = declaration
        self.handler = handler
        self.phase = Phase.ORIGINAL
        self.attempt: Attempt | None = None
        self.attempts_made = 0
        self.helper: Behaviour | None = None
        """The recovery or alternative behaviour of the current attempt."""
        self._original_failure: Failure | None = None
        """The failure the current attempt recovers from."""

    def on_start(self) -> None:
        self.phase, self.attempt, self.attempts_made, self.helper = Phase.ORIGINAL, None, 0, None
        self.start_child(self.original)

    def update(self) -> None:
        if self.phase is Phase.RECOVERY:
            self._after_recovery()
        elif self.phase is Phase.ALTERNATIVE:
            self._after_alternative()
        else:
            self._after_original()

    def _after_original(self) -> None:
        state = self.original.state
        if state is BehaviourState.FINISHED:
            self._close(resolved=True, ended_at=self.original.ended_at)
            self.finish(stamp=self.original.ended_at)
        elif state is BehaviourState.FAILED:
            assert self.original.failure is not None
            self._close(resolved=False, ended_at=self.original.failure.stamp)
            self._recover(self.original.failure)

    def _after_recovery(self) -> None:
        assert self.helper is not None
        if self.helper.state is BehaviourState.FINISHED:
            # Halt and resume: the recovery behaviour did its job, the original goes on
            # (or starts again, if an earlier Cancel and replace had cancelled it).
            self.phase = Phase.ORIGINAL
            if self.original.state is BehaviourState.HALTED:
                self.original.resume()
            else:
                self.start_child(self.original)
        elif self.helper.state in (BehaviourState.FAILED, BehaviourState.CANCELLED):
            failure = self.helper.failure or Failure("recovery cancelled", self.now())
            self._close(resolved=False, ended_at=failure.stamp)
            assert self._original_failure is not None
            self._recover(self._original_failure)

    def _after_alternative(self) -> None:
        assert self.helper is not None
        if self.helper.state is BehaviourState.FINISHED:
            self._close(resolved=True, ended_at=self.helper.ended_at)
            self.finish(stamp=self.helper.ended_at)
        elif self.helper.state in (BehaviourState.FAILED, BehaviourState.CANCELLED):
            failure = self.helper.failure or Failure("alternative cancelled", self.now())
            self._close(resolved=False, ended_at=failure.stamp)
            assert self._original_failure is not None
            self._recover(self._original_failure, replaced_by=failure)

    def _recover(self, failure: Failure, replaced_by: Failure | None = None) -> None:
        """Fail and give up, or carry out the recoverer's choice (thesis 4.1)."""
        if self.attempts_made >= self.handler.max_attempts:
            self._original_failure = failure
            self._give_up(replaced_by or failure, f"{self.attempts_made} attempt(s) made")
            return
        if failure is not self._original_failure and self.handler.observation_pending(
            self.original, failure
        ):
            return  # its observation is on its way: a later tick decides
        self._original_failure = failure
        speaker = self.handler.told_to_stop(failure.stamp)
        if speaker is not None:
            self._give_up(replaced_by or failure, f"{speaker} told me to stop")
            return
        attempt = self.handler.decide(
            self.original, failure, self.declaration.options, self.declaration.technique
        )
        if attempt is None:
            self._give_up(replaced_by or failure, "no recovery chosen")
            return
        self.attempts_made += 1
        self.attempt = attempt
        solution = attempt.decision.solution
        if attempt.technique is Technique.CONTINUE:
            self.phase = Phase.ORIGINAL
            self.start_child(self.original)  # adopts it again after a Cancel and replace
        elif attempt.technique is Technique.HALT_AND_RESUME:
            if self.original.state in (BehaviourState.RUNNING, BehaviourState.FAILED):
                self.original.halt()
            self.phase = Phase.RECOVERY
            self.helper = self.start_child(self.declaration.recoveries[solution](self.original))
        else:  # Cancel and replace
            self.original.cancel()
            attempt.replaced_at = self.now()
            self.phase = Phase.ALTERNATIVE
            self.helper = self.start_child(self.declaration.alternatives[solution](self.original))
            attempt.alternative_started_at = self.helper.started_at or self.now()

    def _close(self, resolved: bool, ended_at: float | None) -> None:
        if self.attempt is not None:
            self.handler.close(self.attempt, resolved, self.now() if ended_at is None else ended_at)
            self.attempt = None

    def _give_up(self, failure: Failure, why: str) -> None:
        if self.original.state.is_active:
            self.original.cancel()
        self.handler.give_up(self.original, failure, why)
        self.fail(failure.reason, label=failure.label)
