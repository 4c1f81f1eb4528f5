"""Behaviours carried out by an external executor (a robot driver or a simulator).

A :class:`RemoteBehaviour` runs inside the hierarchy like any other behaviour, but its
work is done elsewhere: its life-cycle transitions become :class:`Command` messages to an
:class:`Executor`, and it ends when the executor reports ``finished`` or ``failed``. The
brain node's executor sends action goals (``en_behavior.ros_action_executor``); tests use
an in-process one.

Instance ids are unique across restarts of the brain: each process numbers its
instances on from a random start (:data:`FIRST_ID`) in the 32 bits of the messages, so a
world that outlived a dead brain never takes a new brain's command for one of the old
brain's instances, and the executor drops reports on ids this process never issued.
"""

from __future__ import annotations

import abc
import dataclasses
import itertools
import secrets
import time
from collections.abc import Mapping
from typing import Any

from en_behavior.behaviour import Behaviour
from en_behavior.state import BehaviourState, Command
from rs_behavior_recovery.recoverer import FailureStatus


@dataclasses.dataclass(frozen=True)
class ExecutorStatus:
    """An executor's report on one behaviour instance."""

    id: int
    behaviour: str
    state: BehaviourState
    stamp: float
    """When the executor reached ``state`` (its clock, which is the brain's clock in ROS)."""
    reason: str = ""
    label: str = ""
    status: FailureStatus | None = None
    """How a remote server said the behaviour failed (an action executor's)."""
    stamp_wall: float = dataclasses.field(default_factory=time.monotonic)
    """When the report was made, in monotonic wall seconds."""


class Executor(abc.ABC):
    """Carries out remote behaviours. Neither method may block."""

    @abc.abstractmethod
    def send(self, command: Command, behaviour: RemoteBehaviour) -> None:
        """Ask for ``command`` on ``behaviour`` (delivered in the body step of the tick)."""

    @abc.abstractmethod
    def status(self, id: int) -> ExecutorStatus | None:
        """The newest report on instance ``id``, or ``None`` if there is none."""

    def forget(self, id: int) -> None:  # noqa: B027 - optional, nothing to do by default
        """Instance ``id`` ended: its reports are no longer needed."""


ID_SPACE = 2**32
"""Instance ids travel as uint32 (``rs_msgs/NextAttempt.instance``,
``rs_msgs/FailureEvent.behaviour_id``)."""
ID_RUN = 2**24
"""Ids one process may issue before they wrap (16 M instances: years of attempts)."""


def first_id() -> int:
    """A random first instance id, with ``ID_RUN`` ids after it in the uint32 range."""
    return 1 + secrets.randbelow(ID_SPACE - ID_RUN - 1)


FIRST_ID = first_id()
"""This process's first instance id: random, so two lives of a brain share no id (two
lives of ``n`` instances each overlap with a probability of about ``2 n / 2**32``: one in
two million for a thousand instances)."""
_ids = itertools.count(FIRST_ID)


class RemoteBehaviour(Behaviour):
    """A behaviour whose execution is delegated to ``executor``.

    Each start sends ``start`` again (Continue starts the same instance anew). The report
    that was the newest when the latest command went out is ignored, so a stale
    ``failed`` cannot end the restarted or resumed behaviour.
    """

    def __init__(
        self,
        name: str,
        executor: Executor,
        parameters: Mapping[str, Any] | None = None,
    ) -> None:
        super().__init__(name, parameters)
        self.executor = executor
        self.id = next(_ids)
        self._stale: ExecutorStatus | None = None

    def on_start(self) -> None:
        self._command(Command.START)

    def on_halt(self) -> None:
        self._command(Command.HALT)

    def on_resume(self) -> None:
        self._command(Command.RESUME)

    def on_cancel(self) -> None:
        self._command(Command.CANCEL)
        self.executor.forget(self.id)

    def update(self) -> None:
        status = self.executor.status(self.id)
        if status is None or status is self._stale:
            return
        if status.state is BehaviourState.FINISHED:
            self.finish(stamp=status.stamp)
            self.executor.forget(self.id)
        elif status.state is BehaviourState.FAILED:
            self.fail(
                status.reason or "failed",
                label=status.label or None,
                stamp=status.stamp,
                status=status.status,
            )
        elif status.state is BehaviourState.CANCELLED:
            self.cancel()

    def _command(self, command: Command) -> None:
        self._stale = self.executor.status(self.id)
        self.executor.send(command, self)
