"""Restart without forgetting: re-teach a recoverer what a store remembers.

A brain that starts with a durable store calls :func:`replay` before its first tick;
the recoverer then holds what it held when the previous run stopped (its learned tables,
its attempt count), and goes on learning. Replaying only calls ``learn``: a recoverer's
*choices* after a restart match an uninterrupted run's only if its random draws depend
on (seed, attempt) rather than on a generator that advanced with every past choice.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from en_behavior.experience import Experience, ExperienceStore
from rs_behavior_recovery.recoverer import Decision, FailureContext, Recoverer
from rs_util.concepts import NOTHING

ContextOf = Callable[[Experience], FailureContext]
"""Rebuilds the context a recoverer saw from the experience it left."""


def context_from_experience(experience: Experience) -> FailureContext:
    """The context of ``experience`` as the failure handling built it.

    The state is the ground-truth label (the failure handling stores the label when
    there is one); the observation text is split back into its symbols (``nothing``
    stands for an observation without concepts). The options a behaviour declared are
    not part of an experience: a recoverer that needs them at ``learn`` needs its own
    ``context_of``.
    """
    text = experience.observation
    observation = None if not text else () if text == NOTHING else tuple(text.split())
    return FailureContext(
        behaviour=experience.behaviour,
        options=(experience.solution,),
        parameters=dict(experience.parameters),
        label=experience.state,
        observation=observation,
        stamp=experience.stamp,
    )


def replay(
    experiences: ExperienceStore | Iterable[Experience],
    recoverer: Recoverer,
    context_of: ContextOf = context_from_experience,
    behaviour: str | None = None,
) -> int:
    """Teach ``recoverer`` every experience (of ``behaviour`` only, if given), oldest first.

    Returns how many were replayed.
    """
    if isinstance(experiences, ExperienceStore):
        experiences = experiences.experiences(behaviour)
    elif behaviour is not None:
        experiences = [e for e in experiences if e.behaviour == behaviour]
    count = 0
    for experience in experiences:
        decision = Decision(solution=experience.solution, state=experience.state)
        recoverer.learn(context_of(experience), decision, experience.reward)
        count += 1
    return count
