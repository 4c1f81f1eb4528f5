"""actionlib's side of the recovery layer: action types by name, goals sent with a timeout
and LOST detection, and the recoveries of a file carried out on ROS.

An :class:`ActionCall` sends a goal as smach_ros' ``SimpleActionState`` does (a terminal
state read once, a timeout, preemption passed through) and adds what a client of a
server that may die needs: a goal whose server sends no status for ``lost_after`` seconds
is LOST (rospy's action client waits for ever), and so is a goal the server never lists in
its status (a goal message it did not get): every caller gets a terminal outcome.
"""

from __future__ import annotations

import dataclasses
import importlib
import threading
import time
from collections.abc import Callable
from typing import Any

import actionlib
import genpy
import rospy
from actionlib.action_client import CommState
from actionlib_msgs.msg import GoalStatus
from std_msgs.msg import String

from en_behavior.recovery_layer.core import GoalOutcome, RecoveryOutcome, ServerReply
from en_behavior.recovery_layer.recoveries import Recovery, RecoveryKind

POLL = 0.005
"""Seconds between looks at a goal's cancellation, timeout and liveness (its end wakes
the wait at once)."""

OUTCOMES = {
    GoalStatus.SUCCEEDED: GoalOutcome.SUCCEEDED,
    GoalStatus.ABORTED: GoalOutcome.ABORTED,
    GoalStatus.REJECTED: GoalOutcome.REJECTED,
    GoalStatus.PREEMPTED: GoalOutcome.PREEMPTED,
    GoalStatus.RECALLED: GoalOutcome.RECALLED,
    GoalStatus.LOST: GoalOutcome.LOST,
}
CODE_FIELDS = ("outcome", "error_code")
"""Result fields that hold an outcome code (move_base_flex's ``outcome``, ``error_code``)."""


@dataclasses.dataclass(frozen=True)
class ActionTypes:
    """The message classes of an action type."""

    name: str
    action: type
    goal: type
    result: type
    feedback: type


def action_types(name: str) -> ActionTypes:
    """The classes of ``package/NameAction``; ``ValueError`` naming it when unknown."""
    package, _, action = name.partition("/")
    if not action.endswith("Action") or not package:
        raise ValueError(f"action type {name!r} is not package/NameAction")
    stem = action[: -len("Action")]
    try:
        module = importlib.import_module(f"{package}.msg")
    except ImportError:
        raise ValueError(f"unknown action type {name!r} (no message package {package!r})") from None
    parts = ("Action", "Goal", "Result", "Feedback")
    classes: list[Any] = [getattr(module, f"{stem}{part}", None) for part in parts]
    if any(cls is None for cls in classes):
        raise ValueError(f"unknown action type {name!r} (package {package!r} has no {action})")
    return ActionTypes(name, *classes)


ACTION_TOPICS = ("goal", "cancel", "status", "result", "feedback")


def low_latency(namespace: str, subscribers: tuple[Any, ...], publishers: tuple[Any, ...]) -> None:
    """The least latency on this node's connections of the action at ``namespace``.

    - TCP_NODELAY: without it, Nagle's algorithm holds a small goal or result back for tens
      of milliseconds. Publishers: the sockets accepted from now on; subscribers
      (actionlib's, just made): the connections they are about to request.
    - Messages written by the thread that publishes them: actionlib's publishers queue each
      message for a writer thread of its connection, a hand-over between threads (and their
      interpreter lock) per message. Connections made from now on write at once; the
      messages of an action are small, and its peers read them as they come."""
    from rospy.impl.tcpros import get_tcpros_handler

    for topic in ACTION_TOPICS:
        get_tcpros_handler().set_tcp_nodelay(rospy.resolve_name(f"{namespace}/{topic}"), True)
    for subscriber in subscribers:
        subscriber.impl.set_tcp_nodelay(True)
    for publisher in publishers:
        publisher.impl.set_queue_size(None)


def message_class(kind: str, name: str) -> type:
    """The message (``kind`` ``topic``) or service (``service``) class of ``package/Name``."""
    package, _, stem = name.partition("/")
    try:
        module = importlib.import_module(f"{package}.{'srv' if kind == 'service' else 'msg'}")
    except ImportError:
        raise ValueError(f"unknown {kind} type {name!r} (no package {package!r})") from None
    found = getattr(module, stem, None)
    if found is None:
        raise ValueError(f"unknown {kind} type {name!r}")
    return found


def filled(cls: type, fields: dict[str, Any], where: str) -> Any:
    """A message of ``cls`` with ``fields`` (as ``rostopic pub`` reads YAML)."""
    message = cls()
    try:
        genpy.message.fill_message_args(message, [fields] if fields else [])
    except (genpy.MessageException, ValueError, TypeError, KeyError) as error:
        raise ValueError(f"{where}: {error}") from None
    return message


class ActionCall:
    """Goals to one action server, each ending in a terminal :class:`ServerReply`."""

    def __init__(self, name: str, types: ActionTypes, lost_after: float, server_wait: float):
        self.name = name
        self.types = types
        self.lost_after = lost_after
        self.server_wait = server_wait
        self.client = actionlib.SimpleActionClient(name, types.action)
        actions = self.client.action_client
        low_latency(
            name,
            (actions.status_sub, actions.result_sub, actions.feedback_sub),
            (actions.pub_goal, actions.pub_cancel),
        )

    def send(
        self,
        goal: Any,
        timeout: float = 0.0,
        cancelled: Callable[[], bool] = lambda: False,
        feedback: Callable[[Any], None] | None = None,
    ) -> ServerReply:
        """Send ``goal`` and wait for its end: the server's, a cancellation (passed on),
        ``timeout`` seconds (0: none; the goal is cancelled) or the server's silence."""
        if not self.client.wait_for_server(rospy.Duration(self.server_wait)):
            return ServerReply(GoalOutcome.LOST, f"no action server {self.name}")
        done = threading.Event()
        self.client.send_goal(goal, done_cb=lambda state, result: done.set(), feedback_cb=feedback)
        started = heard = time.monotonic()
        status = self.client.action_client.last_status_msg
        ending: GoalOutcome | None = None
        while not done.wait(POLL) and not self._finished():
            now = time.monotonic()
            if self.client.action_client.last_status_msg is not status:
                status, heard = self.client.action_client.last_status_msg, now
            if ending is None and cancelled():
                ending = GoalOutcome.PREEMPTED
                self.client.cancel_goal()
            elif ending is None and timeout and now - started > timeout:
                ending = GoalOutcome.TIMEOUT
                self.client.cancel_goal()
            if now - heard > self.lost_after:
                self.client.stop_tracking_goal()
                text = f"no status from {self.name} for {self.lost_after:g} s"
                return ServerReply(ending or GoalOutcome.LOST, text)
            if now - started > self.lost_after and self._unacknowledged():
                # The server is alive but never listed the goal: it did not get it.
                self.client.cancel_goal()
                self.client.stop_tracking_goal()
                text = f"{self.name} did not acknowledge the goal in {self.lost_after:g} s"
                return ServerReply(ending or GoalOutcome.LOST, text)
        state = self.client.get_state()
        text = self.client.get_goal_status_text()
        result = self.client.get_result()
        outcome = OUTCOMES.get(state, GoalOutcome.LOST)
        if ending is GoalOutcome.TIMEOUT and outcome is not GoalOutcome.SUCCEEDED:
            outcome, text = GoalOutcome.TIMEOUT, f"no result within {timeout:g} s"
        code = next(
            (getattr(result, f) for f in CODE_FIELDS if isinstance(getattr(result, f, None), int)),
            None,
        )
        return ServerReply(outcome, text, result, code)

    def _finished(self) -> bool:
        """Has the goal ended? Asked of its goal handle: rospy's simple client drops the end
        of a goal whose result came before ``send_goal`` returned ("a goal handle that we're
        not tracking"), and its done callback never comes."""
        handle = getattr(self.client, "gh", None)
        return handle is not None and handle.get_comm_state() == CommState.DONE

    def _unacknowledged(self) -> bool:
        handle = getattr(self.client, "gh", None)
        return handle is not None and handle.get_comm_state() == CommState.WAITING_FOR_GOAL_ACK


def wait(seconds: float, cancelled: Callable[[], bool]) -> bool:
    """Wait ``seconds`` of ROS time; False if cancelled meanwhile."""
    until = rospy.get_time() + seconds
    while rospy.get_time() < until:
        if cancelled() or rospy.is_shutdown():
            return False
        time.sleep(POLL)
    return not cancelled()


class RecoveryRunner:
    """Carries out the recoveries of a file: their messages are checked at construction
    (``ValueError`` naming the recovery), their publishers and clients made by ``setup``."""

    def __init__(self, recoveries: tuple[Recovery, ...], lost_after: float, server_wait: float):
        self.recoveries = recoveries
        self.lost_after = lost_after
        self.server_wait = server_wait
        self.payloads: dict[str, Any] = {}
        self.kinds: dict[str, Any] = {}
        """The action types, service and message classes of the recoveries by name."""
        for recovery in recoveries:
            where = f"recovery {recovery.name}"
            if recovery.kind is RecoveryKind.ACTION:
                types = action_types(recovery.type)
                self.kinds[recovery.name] = types
                self.payloads[recovery.name] = filled(types.goal, dict(recovery.fields), where)
            elif recovery.kind in (RecoveryKind.SERVICE, RecoveryKind.TOPIC):
                cls: Any = message_class(recovery.kind.value, recovery.type)
                self.kinds[recovery.name] = cls
                request = cls._request_class if recovery.kind is RecoveryKind.SERVICE else cls
                self.payloads[recovery.name] = filled(request, dict(recovery.fields), where)
        self.handles: dict[str, Any] = {}
        """The action calls, publishers and service proxies of the recoveries by name."""
        self._say: rospy.Publisher | None = None

    def setup(self) -> None:
        self._say = rospy.Publisher("say", String, queue_size=10)
        for recovery in self.recoveries:
            kind: Any = self.kinds.get(recovery.name)
            if recovery.kind is RecoveryKind.ACTION:
                self.handles[recovery.name] = ActionCall(
                    recovery.target, kind, self.lost_after, self.server_wait
                )
            elif recovery.kind is RecoveryKind.TOPIC:
                self.handles[recovery.name] = rospy.Publisher(recovery.target, kind, queue_size=10)
            elif recovery.kind is RecoveryKind.SERVICE:
                self.handles[recovery.name] = rospy.ServiceProxy(recovery.target, kind)

    def say(self, text: str) -> None:
        if self._say is not None:
            self._say.publish(String(data=text))

    def run(self, recovery: Recovery, cancelled: Callable[[], bool]) -> tuple[RecoveryOutcome, str]:
        """Carry out ``recovery``; a cancellation ends it at once."""
        handle: Any = self.handles.get(recovery.name)
        payload = self.payloads.get(recovery.name)
        if recovery.kind is RecoveryKind.ACTION:
            reply = handle.send(payload, recovery.seconds, cancelled)
            if reply.outcome is GoalOutcome.SUCCEEDED:
                return RecoveryOutcome.DONE, reply.text
            if cancelled():
                return RecoveryOutcome.CANCELLED, ""
            return RecoveryOutcome.FAILED, f"{recovery.target} {reply.outcome.value}: {reply.text}"
        if recovery.kind is RecoveryKind.SERVICE:
            return self._call(recovery, handle, payload, cancelled)
        if recovery.kind is RecoveryKind.TOPIC:
            handle.publish(payload)
        elif recovery.kind is RecoveryKind.SAY:
            self.say(str(recovery.fields["text"]))
        ok = wait(recovery.seconds, cancelled)
        return (RecoveryOutcome.DONE, "") if ok else (RecoveryOutcome.CANCELLED, "")

    def _call(
        self, recovery: Recovery, proxy: Any, request: Any, cancelled: Callable[[], bool]
    ) -> tuple[RecoveryOutcome, str]:
        """A service call in a thread of its own, so that a cancellation need not wait."""
        answer: list[Any] = []

        def call() -> None:
            try:
                proxy.wait_for_service(timeout=self.server_wait)
                answer.append(proxy.call(request))
            except (rospy.ServiceException, rospy.ROSException) as error:
                answer.append(error)

        thread = threading.Thread(target=call, daemon=True)
        thread.start()
        started = time.monotonic()
        while thread.is_alive():
            if cancelled():
                return RecoveryOutcome.CANCELLED, ""
            if recovery.seconds and time.monotonic() - started > recovery.seconds:
                return (
                    RecoveryOutcome.FAILED,
                    f"{recovery.target}: no answer within {recovery.seconds:g} s",
                )
            thread.join(POLL)
        if isinstance(answer[0], Exception):
            return RecoveryOutcome.FAILED, f"{recovery.target}: {answer[0]}"
        return RecoveryOutcome.DONE, ""
