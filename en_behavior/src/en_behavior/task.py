"""The top-level behaviour of the thesis experiment, built from :class:`TaskConfig`.

One episode: enter the room through an entrance drawn at random (thesis 3, "enter a
room from a random start location using one of the three entrances"). ``enter_room`` is
failure-prone and declares (thesis 3.6.1, 4.1) its recovery behaviours (``push``,
``ask``: Halt and resume) and its alternative behaviours (``alternative_route``: Cancel
and replace). All of them are remote behaviours: an executor (the robot or a world
simulator) carries them out. Recovery and alternative behaviours get the failing
behaviour's parameters (e.g. the entrance), plus, for alternatives, all ``entrances``.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from en_behavior.behaviour import Behaviour
from en_behavior.composites import Repeat
from en_behavior.config import TaskConfig
from en_behavior.failure_handling import FailureHandler
from en_behavior.recovering import Recovering, RecoveryDeclaration
from en_behavior.remote import Executor, RemoteBehaviour


def declare_solutions(task: TaskConfig, executor: Executor) -> RecoveryDeclaration:
    """The declared recovery and alternative behaviours, carried out by ``executor``."""

    def recovery(name: str) -> Callable[[Behaviour], Behaviour]:
        return lambda failed: RemoteBehaviour(name, executor, failed.parameters)

    def alternative(name: str) -> Callable[[Behaviour], Behaviour]:
        entrances = ",".join(str(e) for e in task.entrances)
        return lambda failed: RemoteBehaviour(
            name, executor, {**failed.parameters, "entrances": entrances}
        )

    return RecoveryDeclaration(
        recoveries={name: recovery(name) for name in task.recoveries},
        alternatives={name: alternative(name) for name in task.alternatives},
    )


def attempt_budget(handler: FailureHandler, attempts: int) -> Callable[[], bool]:
    """``until`` for :func:`build_task`: true once ``handler`` made ``attempts`` recovery
    attempts (0: never).

    ``Repeat`` asks it when an episode has ended, and an episode ends only after its
    attempt was closed: when the task finishes, the last attempt has been learned from,
    stored and reported, and no further episode was started.
    """
    if attempts < 0:
        raise ValueError(f"attempts must be 0 (no limit) or positive, got {attempts}")
    if not attempts:
        return lambda: False
    return lambda: handler.attempts >= attempts


def build_task(
    task: TaskConfig,
    executor: Executor,
    handler: FailureHandler,
    rng: np.random.Generator,
    until: Callable[[], bool] = lambda: False,
) -> Repeat:
    """Episodes of the failure-prone ``task.behaviour`` until ``until()``."""
    declaration = declare_solutions(task, executor)

    def episode(n: int) -> Behaviour:
        entrance = task.entrances[int(rng.integers(len(task.entrances)))]
        original = RemoteBehaviour(task.behaviour, executor, {"entrance": str(entrance)})
        return Recovering(original, declaration, handler)

    return Repeat(f"{task.behaviour}_episodes", episode, until=until)
