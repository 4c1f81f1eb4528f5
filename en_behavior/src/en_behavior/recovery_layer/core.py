"""The recovery layer's logic, free of ROS: forward a goal, recover its failures, learn.

A client's goal goes to the real server through a :class:`GoalPort`. When the server's
reply is a failure (ABORTED, REJECTED, LOST, or no result in time; PREEMPTED and RECALLED
are cancellations), the layer builds the failure context (the server's status text and
outcome code, the newest observation from the memory), asks the recoverer, carries out
the chosen recovery through the port, and sends the goal again, up to ``max_attempts``
recoveries a goal. Each attempt is closed as the brain closes one
(:meth:`en_behavior.failure_handling.FailureHandler.close`: the reward of thesis 4.2,
``learn``, one experience of 4.4 in the store, the listener told); the goal's final
reply goes back to the client with the recoveries that were tried.
"""

from __future__ import annotations

import dataclasses
import enum
from collections.abc import Callable, Sequence
from typing import Any, Protocol

from en_behavior.clock import Clock
from en_behavior.failure_handling import Attempt, FailureHandler
from en_behavior.memory import Memory
from en_behavior.recovery_layer.recoveries import Recovery
from rs_behavior_recovery.recoverer import Decision, FailureContext, FailureStatus
from rs_behavior_recovery.solutions import Technique


class GoalOutcome(enum.Enum):
    """How a server ended a goal (actionlib's terminal states, and two of the layer's)."""

    SUCCEEDED = "succeeded"
    """The goal was reached."""
    ABORTED = "aborted"
    """The server gave up on it: a failure."""
    REJECTED = "rejected"
    """The server refused it: a failure."""
    PREEMPTED = "preempted"
    """Cancelled while it ran: no failure."""
    RECALLED = "recalled"
    """Cancelled before it ran: no failure."""
    LOST = "lost"
    """The server no longer knows the goal (it died or restarted): a failure."""
    TIMEOUT = "timeout"
    """No result within the layer's result timeout (the goal was cancelled): a failure."""

    @property
    def failure(self) -> bool:
        return self in (
            GoalOutcome.ABORTED,
            GoalOutcome.REJECTED,
            GoalOutcome.LOST,
            GoalOutcome.TIMEOUT,
        )


@dataclasses.dataclass(frozen=True)
class ServerReply:
    """The real server's answer to one sending of the goal."""

    outcome: GoalOutcome
    text: str = ""
    """The goal status text."""
    result: Any = None
    """The action's result message, if one came."""
    code: int | None = None
    """The result's outcome code, where the action's result has one."""


class RecoveryOutcome(enum.Enum):
    """How carrying out a recovery ended."""

    DONE = "done"
    FAILED = "failed"
    """It could not be carried out (the service failed, the action did not succeed)."""
    CANCELLED = "cancelled"
    """The client cancelled the goal meanwhile."""


class GoalPort(Protocol):
    """The layer's reach into the world for one client goal (the node's actionlib side)."""

    def forward(self) -> ServerReply:
        """Send the client's goal to the real server; block until it ends or is cancelled."""

    def recover(self, recovery: Recovery) -> tuple[RecoveryOutcome, str]:
        """Carry out ``recovery``; block until done, failed (with why) or cancelled."""

    def cancelled(self) -> bool:
        """Has the client cancelled its goal?"""

    def feedback(self, text: str) -> None:
        """Tell the client what is being tried."""


class Verdict(enum.Enum):
    """What the client's goal ends as."""

    SUCCEEDED = "succeeded"
    ABORTED = "aborted"
    PREEMPTED = "preempted"


@dataclasses.dataclass(frozen=True)
class GoalReport:
    """The end of a client's goal."""

    verdict: Verdict
    text: str
    """The status text the client gets: the server's and what was tried."""
    result: Any = None
    """The real server's last result (None: none came)."""
    tried: tuple[str, ...] = ()


class RecoveryLayer:
    """Recovers the failures of one action's goals with a recoverer."""

    def __init__(
        self,
        name: str,
        recoveries: Sequence[Recovery],
        handler: FailureHandler,
        clock: Clock,
        memory: Memory | None = None,
        sense: Sequence[Callable[[Memory], None]] = (),
        say: Callable[[str], None] = lambda text: None,
        parameters: dict[str, Any] | None = None,
    ) -> None:
        if not recoveries:
            raise ValueError("the recovery layer needs at least one recovery")
        self.name = name
        self.recoveries = {recovery.name: recovery for recovery in recoveries}
        self.handler = handler
        self.clock = clock
        self.memory = memory if memory is not None else Memory(clock)
        self.sense = tuple(sense)
        self.say = say
        self.parameters = dict(parameters or {})

    def run(self, port: GoalPort) -> GoalReport:
        """Carry one client goal to its end (see the module's docstring)."""
        tried: list[str] = []
        attempt: Attempt | None = None
        while True:
            reply = port.forward()
            now = self.clock.now()
            if reply.outcome is GoalOutcome.SUCCEEDED:
                if attempt is not None:
                    self.handler.close(attempt, True, now)
                return GoalReport(
                    Verdict.SUCCEEDED, _told(reply.text, tried), reply.result, tuple(tried)
                )
            if not reply.outcome.failure or port.cancelled():
                # A cancellation: the attempt in progress is no completed attempt.
                return GoalReport(
                    Verdict.PREEMPTED, _told("cancelled", tried), reply.result, tuple(tried)
                )
            if attempt is not None:
                self.handler.close(attempt, False, now)
            if len(tried) >= self.handler.max_attempts:
                why = f"{reply.outcome.value}: {reply.text}" if reply.text else reply.outcome.value
                self.say(f"I give up on {self.name}: {why}, after {', '.join(tried)}.")
                return GoalReport(Verdict.ABORTED, _told(why, tried), reply.result, tuple(tried))
            attempt = self.decide(reply, now)
            if attempt is None:
                return GoalReport(
                    Verdict.ABORTED,
                    _told(reply.text or reply.outcome.value, tried),
                    reply.result,
                    tuple(tried),
                )
            solution = attempt.decision.solution
            tried.append(solution)
            port.feedback(_told(f"trying {solution} after {attempt.context.label}", tried))
            done, why = port.recover(self.recoveries[solution])
            if done is RecoveryOutcome.CANCELLED or port.cancelled():
                return GoalReport(Verdict.PREEMPTED, _told("cancelled", tried), None, tuple(tried))
            if done is RecoveryOutcome.FAILED:
                self.handler.listener.on_error(f"{solution} could not be carried out: {why}")

    def context(self, reply: ServerReply, stamp: float) -> FailureContext:
        """What the recoverer sees of a failed reply at ``stamp``."""
        status = FailureStatus(reply.outcome.value, reply.text, reply.code)
        return FailureContext(
            behaviour=self.name,
            options=tuple(self.recoveries),
            parameters=dict(self.parameters),
            label=status.state,
            observation=self.observation(stamp),
            stamp=stamp,
            status=status,
        )

    def observation(self, stamp: float) -> Any:
        """The newest observation under the handler's observation key (``colour+depth``: a
        mapping of each), None when one is missing or older than its maximum age."""
        for sense in self.sense:
            sense(self.memory)
        names = self.handler.observation_key.split("+")
        newest = {name: self.memory.last(name) for name in names}
        if any(
            o is None or o.stamp < stamp - self.handler.max_observation_age for o in newest.values()
        ):
            return None
        values = {name: o.value for name, o in newest.items() if o is not None}
        return values if len(names) > 1 else values[names[0]]

    def decide(self, reply: ServerReply, stamp: float) -> Attempt | None:
        """Ask the recoverer; None: it failed or chose no recovery of the file."""
        context = self.context(reply, stamp)
        handler = self.handler
        try:
            decision = handler.recoverer.choose(context) if handler.recoverer else None
        except Exception as error:  # a broken recoverer must not stop the layer
            handler.listener.on_error(f"the recoverer failed on {self.name}: {error!r}")
            return None
        if decision is None or decision.solution not in self.recoveries:
            chosen = decision.solution if decision else "nothing"
            handler.listener.on_error(f"the recoverer chose {chosen!r}, no recovery of the file")
            return None
        reason = f"{self.name.strip('/').replace('_', ' ')} {context.label}"
        technique = self.recoveries[decision.solution].technique
        return begin_attempt(handler, context, decision, technique, reason)


def begin_attempt(
    handler: FailureHandler,
    context: FailureContext,
    decision: Decision,
    technique: Technique,
    reason: str,
) -> Attempt:
    """The next attempt of ``handler`` on ``context``'s failure, ``d_o`` counted from it
    (thesis 4.2), its decision told to the listener."""
    handler.attempts += 1
    attempt = Attempt(
        number=handler.attempts,
        context=context,
        decision=decision,
        technique=technique,
        reason=reason,
        failed_at=context.stamp,
        origin=context.stamp,
    )
    handler.listener.on_decision(attempt)
    return attempt


def _told(text: str, tried: Sequence[str]) -> str:
    """The status text a client gets: ``text; tried: push, ask``."""
    return f"{text}; tried: {', '.join(tried)}" if tried else text
