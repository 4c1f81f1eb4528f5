"""Asking a recoverer, timing the attempt, rewarding and remembering it (thesis 4.1-4.4).

A :class:`FailureHandler` is shared by all failure-prone behaviours of a brain. When one
of them fails, it builds the :class:`~rs_behavior_recovery.recoverer.FailureContext`
(the failure, the declared options, the ground-truth label if known, the last
observation from the central memory), asks the recoverer, and later closes the
:class:`Attempt`: reward of 4.2, ``learn``, one experience of 4.4 in the store, and a
report to the :class:`RecoveryListener` (the brain node publishes and speaks there).
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Sequence
from typing import Any

from en_behavior.behaviour import Behaviour, Failure
from en_behavior.experience import Experience, ExperienceStore, InMemoryExperienceStore
from en_behavior.memory import Memory
from en_behavior.reward import TimingOrigin, recovery_reward
from rs_behavior_recovery.recoverer import Decision, FailureContext, Recoverer
from rs_behavior_recovery.solutions import Technique
from rs_util.concepts import NOTHING

STOP = "stop"
"""The advice to give up the next failure instead of recovering it (a spoken "stop")."""


@dataclasses.dataclass
class Attempt:
    """One recovery attempt in progress: what failed, what was chosen, when."""

    number: int
    context: FailureContext
    decision: Decision
    technique: Technique
    reason: str
    """Why the behaviour failed."""
    failed_at: float
    """``t_f``: the failure's stamp."""
    origin: float
    """Where ``d_o`` starts (``t_f``, or the original's start; see :mod:`en_behavior.reward`)."""
    replaced_at: float | None = None
    """When the original was cancelled (Cancel and replace)."""
    advised: bool = False
    """The solution was a person's advice, not the recoverer's choice."""
    alternative_started_at: float | None = None


class RecoveryListener:
    """Told what the failure handling does; the default ignores everything."""

    def on_decision(self, attempt: Attempt) -> None:
        """A recoverer chose a solution; it is about to be carried out."""

    def on_experience(self, attempt: Attempt, experience: Experience) -> None:
        """An attempt ended and was remembered."""

    def on_give_up(self, behaviour: Behaviour, failure: Failure, why: str) -> None:
        """A behaviour failed for good: its parent must handle it."""

    def on_error(self, message: str) -> None:
        """Something was wrong with a decision; the behaviour gives up instead."""


def describe_observation(value: Any) -> str:
    """An observation as text for the experience: symbols joined by spaces; named images
    by their sizes (``colour:480x640x3 depth:480x640``)."""
    if value is None:
        return ""
    if isinstance(value, (list, tuple)) and all(isinstance(item, str) for item in value):
        return " ".join(value) if value else NOTHING
    if isinstance(value, dict):  # camera images (colour+depth): their sizes, not pixels
        return " ".join(
            f"{key}:{'x'.join(map(str, getattr(v, 'shape', ())))}" for key, v in value.items()
        )
    return str(value)


STAMP_TOLERANCE = 1e-3
"""Seconds by which an observation of a behaviour's run may precede its start (the
stamps' rounding through ROS time)."""


class FailureHandler:
    """Recovers failing behaviours with a recoverer; shared by the whole brain.

    ``recoverer=None`` means every failure is given up (thesis 4.1, 1.). ``max_attempts``
    is how many attempts one failing behaviour gets before it gives up. The observation
    handed to the recoverer is the last one named ``observation_key`` in the memory, if
    it is at most ``max_observation_age`` seconds older than the failure. Perception and
    the failure come on different topics, so the failure may be heard first: with an
    ``observation_wait``, :meth:`observation_pending` says to wait (up to that many wall
    seconds) for an observation made while the failing behaviour ran.
    """

    def __init__(
        self,
        recoverer: Recoverer | None,
        store: ExperienceStore | None = None,
        listener: RecoveryListener | None = None,
        max_attempts: int = 1,
        observation_key: str = "symbols",
        failure_key: str = "failure",
        max_observation_age: float = 5.0,
        observation_wait: float = 0.0,
        timing_origin: TimingOrigin = TimingOrigin.FAILURE,
        describe: Callable[[Any], str] = describe_observation,
    ) -> None:
        if max_attempts < 1:
            raise ValueError(f"max_attempts must be at least 1, got {max_attempts}")
        self.recoverer = recoverer
        self.store = store if store is not None else InMemoryExperienceStore()
        self.listener = listener or RecoveryListener()
        self.max_attempts = max_attempts
        self.observation_key = observation_key
        self.failure_key = failure_key
        self.max_observation_age = max_observation_age
        self.observation_wait = observation_wait
        self._waiting: dict[int, float] = {}
        """Failures (by id) whose observation is awaited, and since when (monotonic s)."""
        self.timing_origin = timing_origin
        self.describe = describe
        self.attempts = 0
        self.advice: tuple[str, str, float] | None = None
        """(solution, speaker, until): a heard command, the next recovery to try."""

    def context(
        self, behaviour: Behaviour, failure: Failure, options: Sequence[str]
    ) -> FailureContext:
        """What the recoverer sees of ``behaviour``'s ``failure``."""
        memory = behaviour.memory
        assert memory is not None
        label = failure.label or self._reported_label(memory, behaviour, failure)
        if label is None and failure.status is not None:
            # No world labels it (a real robot, a server that died): the server's own
            # account, "aborted: blocked ..." or "lost: no status ...", as the recovery
            # layer labels its failures.
            label = failure.status.state
        return FailureContext(
            behaviour=behaviour.name,
            options=tuple(options),
            parameters=dict(behaviour.parameters),
            label=label,
            observation=self._observation(memory, failure.stamp),
            stamp=failure.stamp,
            status=failure.status,
        )

    def _observation(self, memory: Memory, stamp: float) -> Any:
        """The newest observation named ``observation_key`` that is recent enough; with
        several names joined by ``+`` (``colour+depth``), a mapping of each name to its
        newest value, or None unless all of them are recent enough."""
        too_old = stamp - self.max_observation_age
        names = self.observation_key.split("+")
        values = {}
        for name in names:
            observation = memory.last(name)
            if observation is None or observation.stamp < too_old:
                return None
            values[name] = observation.value
        return values if len(names) > 1 else values[names[0]]

    def advise(self, solution: str, speaker: str, until: float) -> None:
        """A person said which recovery to try next (until ``until``, brain time), or
        :data:`STOP`: to give up the next failure instead of recovering it."""
        self.advice = (solution, speaker, until)

    def told_to_stop(self, stamp: float) -> str | None:
        """Who said "stop" for a failure at ``stamp``, if a fresh stop is pending (it is
        used up; a stale one too)."""
        if self.advice is None or self.advice[0] != STOP:
            return None
        (_, speaker, until), self.advice = self.advice, None
        return (speaker or "a person") if stamp <= until else None

    def _advised(self, context: FailureContext, decision: Decision) -> Decision | None:
        """The recoverer's ``decision`` with the advised solution instead, if advice is
        pending, fresh and one of the options (it is used up either way)."""
        if self.advice is None:
            return None
        (solution, speaker, until), self.advice = self.advice, None
        if context.stamp > until or solution not in context.options:
            return None
        return dataclasses.replace(
            decision, solution=solution, explanation=f"{speaker or 'a person'} told me to"
        )

    def observation_pending(self, behaviour: Behaviour, failure: Failure) -> bool:
        """Should the decision on ``failure`` wait for its observation? Yes while
        perception has sent observations before, but none made since ``behaviour`` started
        (the failure's is on its way), for at most ``observation_wait`` wall seconds."""
        memory = behaviour.memory
        assert memory is not None
        since_start = failure.stamp if behaviour.started_at is None else behaviour.started_at
        newest = [memory.last(name) for name in self.observation_key.split("+")]
        arrived = all(o is not None and o.stamp >= since_start - STAMP_TOLERANCE for o in newest)
        if arrived or all(o is None for o in newest) or self.observation_wait <= 0:
            self._waiting.pop(id(failure), None)
            return False
        since = self._waiting.setdefault(id(failure), time.monotonic())
        if time.monotonic() - since < self.observation_wait:
            return True
        del self._waiting[id(failure)]
        return False

    def decide(
        self,
        behaviour: Behaviour,
        failure: Failure,
        options: Sequence[str],
        technique_of: Callable[[str], Technique],
    ) -> Attempt | None:
        """Ask the recoverer about ``behaviour``'s ``failure``; ``None`` means give up
        (there is no recoverer, or it made no valid choice)."""
        if self.recoverer is None:
            return None
        context = self.context(behaviour, failure, options)
        try:
            decision = self.recoverer.choose(context)
        except Exception as error:  # a broken recoverer must not stop the brain
            self.listener.on_error(f"the recoverer failed on {context.behaviour}: {error!r}")
            return None
        advised = self._advised(context, decision)
        decision = advised or decision
        if decision.solution not in context.options:
            self.listener.on_error(
                f"the recoverer chose {decision.solution!r}, which {context.behaviour} does "
                f"not declare (options: {', '.join(context.options)})"
            )
            return None
        self.attempts += 1
        origin = context.stamp
        if self.timing_origin is TimingOrigin.START and behaviour.started_at is not None:
            origin = min(behaviour.started_at, context.stamp)
        attempt = Attempt(
            number=self.attempts,
            context=context,
            decision=decision,
            technique=technique_of(decision.solution),
            reason=failure.reason,
            failed_at=context.stamp,
            origin=origin,
            advised=advised is not None,
        )
        self.listener.on_decision(attempt)
        return attempt

    def stored_observation(self, context: FailureContext) -> str:
        """The text an experience keeps of the context's observation: its description,
        and the words the recoverer needs to learn it again after a restart."""
        text = self.describe(context.observation)
        words = self.recoverer.remembered(context) if self.recoverer is not None else ""
        return f"{text} {words}".strip() if words else text

    def close(self, attempt: Attempt, resolved: bool, ended_at: float) -> Experience:
        """The attempt ended at ``ended_at``: reward (4.2), learn, remember (4.4)."""
        if attempt.technique is Technique.CANCEL_AND_REPLACE and attempt.replaced_at is not None:
            d_o = max(0.0, attempt.replaced_at - attempt.origin)
            started = attempt.alternative_started_at or attempt.replaced_at
            d_a = max(0.0, ended_at - started)
        else:
            d_o, d_a = max(0.0, ended_at - attempt.origin), 0.0
        reward = recovery_reward(attempt.technique, resolved, d_o, d_a)
        if self.recoverer is not None:
            self.recoverer.learn(attempt.context, attempt.decision, reward)
        context = attempt.context
        experience = Experience(
            attempt=attempt.number,
            behaviour=context.behaviour,
            parameters=dict(context.parameters),
            observation=self.stored_observation(context),
            state=context.label or attempt.decision.state,
            solution=attempt.decision.solution,
            technique=attempt.technique.value,
            success=resolved,
            duration=d_o + d_a,
            d_o=d_o,
            d_a=d_a,
            reward=reward,
            stamp=attempt.failed_at,
            advised=attempt.advised,
        )
        self.store.add(experience)
        self.listener.on_experience(attempt, experience)
        return experience

    def give_up(self, behaviour: Behaviour, failure: Failure, why: str) -> None:
        """Report that ``behaviour`` fails for good."""
        self.listener.on_give_up(behaviour, failure, why)

    def _reported_label(self, memory: Memory, behaviour: Behaviour, failure: Failure) -> str | None:
        """The label of a failure event in memory about this behaviour, near the failure
        (about this very instance, when both carry an id: a failure event on an instance of
        a dead brain describes nothing of this one)."""
        instance = getattr(behaviour, "id", None)
        for observation in reversed(memory.recent(self.failure_key, self.max_observation_age)):
            report = observation.value
            about = getattr(report, "behaviour_id", None)
            if instance is not None and about is not None and about != instance:
                continue
            if getattr(report, "behaviour", behaviour.name) == behaviour.name:
                label = getattr(report, "label", None)
                if label and abs(observation.stamp - failure.stamp) <= self.max_observation_age:
                    return str(label)
        return None
