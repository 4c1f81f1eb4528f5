"""The executor of remote behaviours over actionlib (brain node side).

The task behaviour (``enter_room``) is a route of ``move_base_msgs/MoveBaseAction`` goals
at its entrance (a table of named routes, ``~navigation/goals``: the stand pose in front
of it, then inside the room), one goal after the other; the recoveries
and alternatives are ``rs_msgs/RecoveryAction`` goals to ``<recovery_ns>/<name>``. Each
first start of a task instance first asks the world to stage the next attempt there
(``<world>/next_attempt``). Halt and cancel cancel the goal; resume and a repeated start
send the current goal of the route again (the robot drives on from where it stands, as
after a push). Nothing blocks: goals go out in the body step, the staging call runs in a
thread, and actionlib's callbacks only cache the newest report of the instance's current
goal under a lock.

Outcomes as the recovery layer reads them (`en_behavior.recovery_layer.ros_actions`):
SUCCEEDED finishes; ABORTED, REJECTED and LOST fail, with the status text as the reason
and, as ``status``, the outcome and the result's code; PREEMPTED and RECALLED cancel. A
task's failure waits (up to ``label_wait`` wall seconds) for the world's failure event
on it, whose label it carries. rospy's action client waits for ever on a server that
died, so the body step also watches every goal in flight: one whose server sent no
status for ``lost_after`` seconds of ROS time, or never listed it, is LOST; one without a
result after ``result_timeout`` seconds is cancelled and fails as ``timeout``.
"""

from __future__ import annotations

import dataclasses
import math
import threading
import time
from collections.abc import Mapping, Sequence
from typing import Any

import actionlib
import rospy
from actionlib.action_client import CommState
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

from en_behavior.recovery_layer.ros_actions import CODE_FIELDS, OUTCOMES
from en_behavior.remote import Executor, ExecutorStatus, RemoteBehaviour
from en_behavior.state import BehaviourState, Command
from rs_behavior_recovery.recoverer import FailureStatus
from rs_msgs.msg import FailureEvent, RecoveryAction, RecoveryGoal
from rs_msgs.srv import NextAttempt, NextAttemptRequest

FAILED = {GoalStatus.ABORTED, GoalStatus.REJECTED, GoalStatus.LOST}
CANCELLED = {GoalStatus.PREEMPTED, GoalStatus.RECALLED}
OWN_FINDINGS = ("lost", "timeout")
"""Failures the executor finds itself (`_watch`): no world announces them, none is waited for."""
ENTRANCES = ("west", "south", "east")
"""The entrances 1, 2, 3 by name, as ``~navigation/goals`` names them."""


def move_base_goal(pose: Sequence[float], frame: str) -> MoveBaseGoal:
    """A goal at ``(x, y, yaw)`` in ``frame``."""
    x, y, yaw = (float(v) for v in pose)
    goal = MoveBaseGoal()
    goal.target_pose.header.frame_id = frame
    goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = x, y
    goal.target_pose.pose.orientation.z = math.sin(yaw / 2.0)
    goal.target_pose.pose.orientation.w = math.cos(yaw / 2.0)
    return goal


class ActionExecutor(Executor):
    """Carries out remote behaviours as goals of action servers."""

    def __init__(
        self,
        task: str,
        goals: Mapping[str, Sequence[Sequence[float]]],
        frame: str = "odom",
        move_base: str = "move_base",
        recovery_ns: str = "rita_sim",
        world: str = "rita_sim",
        label_wait: float = 2.0,
        lost_after: float = 5.0,
        result_timeout: float = 120.0,
    ) -> None:
        self.task = task
        self.goals = {str(name): [tuple(pose) for pose in route] for name, route in goals.items()}
        self.frame = frame
        self.move_base = move_base
        self.recovery_ns = recovery_ns
        self.world = world
        self.label_wait = label_wait
        self.lost_after = lost_after
        self.result_timeout = result_timeout
        self._lock = threading.Lock()
        self._outbox: list[tuple[Command, RemoteBehaviour]] = []
        self._handles: dict[int, Any] = {}
        """Instance id -> the goal handle of its current goal."""
        self._reports: dict[int, ExecutorStatus] = {}
        self._labels: dict[int, tuple[str, float]] = {}
        """Task instance id -> the label and stamp of the world's failure event on it."""
        self._staged: set[int] = set()
        self._released: dict[int, ExecutorStatus] = {}
        """Task instance id -> its failure report as handed out, with its label."""
        self._legs: dict[int, int] = {}
        """Task instance id -> the index of its current goal in the route."""
        self._clients: dict[str, actionlib.ActionClient] = {}
        self._unsent: dict[int, tuple[RemoteBehaviour, float]] = {}
        """Instance id -> its goal held back until its server is connected, since when."""
        self._sent: dict[int, _Watch] = {}
        """Instance id -> its goal in flight, watched for its server's silence."""

    def setup(self, recoveries: Sequence[str]) -> None:
        """The action clients, the staging service and the failure events."""
        self._clients[self.task] = actionlib.ActionClient(self.move_base, MoveBaseAction)
        for name in recoveries:
            self._clients[name] = actionlib.ActionClient(
                f"{self.recovery_ns}/{name}", RecoveryAction
            )
        self._stage = rospy.ServiceProxy(f"{self.world}/next_attempt", NextAttempt)
        rospy.Subscriber("failure", FailureEvent, self._on_failure, queue_size=100)

    # -- Executor --------------------------------------------------------------------------
    def send(self, command: Command, behaviour: RemoteBehaviour) -> None:
        with self._lock:
            self._outbox.append((command, behaviour))

    def status(self, id: int) -> ExecutorStatus | None:
        """The newest report; a task's failure once it carries the world's label (or
        waited ``label_wait`` for it), the same object from then on (a behaviour tells a
        stale report by its identity)."""
        with self._lock:
            report = self._reports.get(id)
            if (
                report is None
                or report.state is not BehaviourState.FAILED
                or report.behaviour != self.task
                or report is self._released.get(id)
            ):
                return report
            event = self._labels.get(id)
            announced = report.status is None or report.status.outcome not in OWN_FINDINGS
            if (
                event is None
                and announced
                and time.monotonic() - report.stamp_wall < self.label_wait
            ):
                return None  # the world's failure event is on its way
            # The failure's stamp is the world's, as its event says, when it told one: the
            # event is the attempt's first failure's; a later one (after Continue) keeps the
            # label and has the stamp the executor read it at.
            label, stamp = event if event is not None else ("", 0.0)
            if event is not None:
                self._labels[id] = (label, 0.0)
            released = dataclasses.replace(report, label=label, stamp=stamp or report.stamp)
            self._reports[id] = self._released[id] = released
            return released

    def forget(self, id: int) -> None:
        with self._lock:
            self._reports.pop(id, None)
            self._handles.pop(id, None)
            self._legs.pop(id, None)
            self._released.pop(id, None)
            self._labels.pop(id, None)
            self._sent.pop(id, None)
            self._unsent.pop(id, None)

    # -- body step -------------------------------------------------------------------------
    def flush(self) -> None:
        """Carry out the commands the behaviours queued, in order."""
        with self._lock:
            outbox, self._outbox = self._outbox, []
        for command, behaviour in outbox:
            if command is Command.START or command is Command.RESUME:
                if behaviour.name == self.task and behaviour.id not in self._staged:
                    self._staged.add(behaviour.id)
                    threading.Thread(
                        target=self._stage_and_send, args=(behaviour,), daemon=True
                    ).start()
                else:
                    self._send_goal(behaviour)
            else:
                with self._lock:
                    handle = self._handles.get(behaviour.id)
                    self._unsent.pop(behaviour.id, None)  # a goal held back is not sent
                if handle is not None and handle.get_comm_state() != CommState.DONE:
                    handle.cancel()
                if command is Command.CANCEL:
                    self.forget(behaviour.id)
        self._watch()

    def _watch(self) -> None:
        """Send the goals held back whose server is now connected, fail those whose server
        did not come within ``lost_after``; fail the goals in flight that no status of
        their server lists any more (it died, or never got the goal), or that ran out of
        time."""
        now = rospy.get_time()
        with self._lock:
            unsent = list(self._unsent.items())
        for id, (behaviour, since) in unsent:
            client = self._clients[behaviour.name]
            if _connected(client):
                self._send_goal(behaviour)
            elif self.lost_after and now - since > self.lost_after:
                with self._lock:
                    self._unsent.pop(id, None)
                text = f"no action server {client.ns} for {self.lost_after:g} s"
                rospy.logwarn("%s %d: %s", behaviour.name, id, text)
                failure = FailureStatus("lost", text)
                self._report(behaviour, BehaviourState.FAILED, text, status=failure)
        with self._lock:
            flying = [(id, self._handles.get(id), watch) for id, watch in self._sent.items()]
        for id, handle, watch in flying:
            if handle is None or handle.get_comm_state() == CommState.DONE:
                with self._lock:
                    self._sent.pop(id, None)
                continue
            client = self._clients[watch.behaviour.name]
            latest = client.last_status_msg
            if latest is not None and latest is not watch.seen:
                watch.seen = latest
                goal = handle.comm_state_machine.action_goal.goal_id.id
                if any(status.goal_id.id == goal for status in latest.status_list):
                    watch.listed = now
            if self.lost_after and now - watch.listed > self.lost_after:
                outcome, text = (
                    "lost",
                    f"no status of the goal from {client.ns} for {self.lost_after:g} s",
                )
            elif self.result_timeout and now - watch.sent > self.result_timeout:
                outcome, text = "timeout", f"no result within {self.result_timeout:g} s"
            else:
                continue
            handle.cancel()  # a server that is there after all stops it
            with self._lock:
                self._sent.pop(id, None)
                if self._handles.get(id) != handle:
                    continue  # a newer goal of the instance went out meanwhile
                self._handles[id] = None  # its late callbacks are ignored
            rospy.logwarn("%s %d: %s", watch.behaviour.name, id, text)
            failure = FailureStatus(outcome, text)
            self._report(watch.behaviour, BehaviourState.FAILED, text, status=failure)

    def _stage_and_send(self, behaviour: RemoteBehaviour) -> None:
        entrance = str(behaviour.parameters.get("entrance", ""))
        try:
            self._stage.wait_for_service(timeout=60.0)
            answer = self._stage(NextAttemptRequest(entrance=entrance, instance=behaviour.id))
            ok, text = answer.success, answer.message
        except (rospy.ServiceException, rospy.ROSException) as error:
            ok, text = False, f"{self.world}/next_attempt: {error}"
        if not ok:
            rospy.logerr("cannot stage an attempt at entrance %s: %s", entrance, text)
        self._send_goal(behaviour)

    def _goal(self, behaviour: RemoteBehaviour) -> Any:
        parameters = behaviour.parameters
        if behaviour.name == self.task:
            route = self.goals.get(_entrance_name(parameters.get("entrance", "")))
            leg = self._legs.get(behaviour.id, 0)
            if route is None or leg >= len(route):
                return None
            return move_base_goal(route[leg], self.frame)
        entrances = [e for e in str(parameters.get("entrances", "")).split(",") if e]
        return RecoveryGoal(entrance=str(parameters.get("entrance", "")), entrances=entrances)

    def _send_goal(self, behaviour: RemoteBehaviour) -> None:
        client = self._clients.get(behaviour.name)
        goal = self._goal(behaviour)
        if client is None or goal is None:
            reason = f"no action for {behaviour.name} with {dict(behaviour.parameters)}"
            self._report(behaviour, BehaviourState.FAILED, reason)
            return
        id = behaviour.id
        if not _connected(client):  # a goal sent now would be lost: sent once it is
            with self._lock:
                self._unsent.setdefault(id, (behaviour, rospy.get_time()))
            return
        with self._lock:
            self._unsent.pop(id, None)

        def transition(handle: Any) -> None:
            with self._lock:  # each callback wraps the goal's state machine anew: compare
                current = self._handles.get(id)
                if current is None or current != handle:
                    return  # an older goal of the instance
            if handle.get_comm_state() != CommState.DONE:
                if handle.get_goal_status() == GoalStatus.ACTIVE:
                    self._report(behaviour, BehaviourState.RUNNING)
                return
            state, text = handle.get_goal_status(), handle.get_goal_status_text()
            if state == GoalStatus.SUCCEEDED and self._next_leg(behaviour):
                with self._lock:  # on along the route, in the body step
                    self._outbox.append((Command.RESUME, behaviour))
            elif state == GoalStatus.SUCCEEDED:
                self._report(behaviour, BehaviourState.FINISHED, text)
            elif state in CANCELLED:
                self._report(behaviour, BehaviourState.CANCELLED, text)
            else:
                result = handle.get_result()
                code = next(
                    (
                        getattr(result, f)
                        for f in CODE_FIELDS
                        if isinstance(getattr(result, f, None), int)
                    ),
                    None,
                )
                outcome = OUTCOMES.get(state)
                status = FailureStatus(outcome.value if outcome else "lost", text, code)
                self._report(behaviour, BehaviourState.FAILED, text or "failed", status=status)

        with self._lock:
            self._handles[id] = None
        handle = client.send_goal(goal, transition_cb=transition)
        with self._lock:
            self._handles[id] = handle
            now = rospy.get_time()
            self._sent[id] = _Watch(behaviour, sent=now, listed=now)
        transition(handle)

    def _next_leg(self, behaviour: RemoteBehaviour) -> bool:
        """Move on to the route's next goal; False: the last one was reached."""
        if behaviour.name != self.task:
            return False
        route = self.goals.get(_entrance_name(behaviour.parameters.get("entrance", "")), [])
        with self._lock:
            leg = self._legs.get(behaviour.id, 0) + 1
            if leg >= len(route):
                return False
            self._legs[behaviour.id] = leg
        return True

    def _report(
        self,
        behaviour: RemoteBehaviour,
        state: BehaviourState,
        reason: str = "",
        status: FailureStatus | None = None,
    ) -> None:
        report = ExecutorStatus(
            behaviour.id, behaviour.name, state, rospy.get_time(), reason, status=status
        )
        with self._lock:
            self._reports[behaviour.id] = report

    def _on_failure(self, event: FailureEvent) -> None:
        if event.label:
            with self._lock:
                stamp = event.header.stamp.to_sec()
                self._labels[event.behaviour_id] = (event.label, stamp)


def _connected(client: actionlib.ActionClient) -> bool:
    """Whether a goal sent now reaches ``client``'s server and its result comes back (what
    ``ActionClient.wait_for_server`` waits for, looked at once)."""
    status = client.last_status_msg
    if status is None:
        return False
    server = status._connection_header.get("callerid", "")
    return (
        client.pub_goal.impl.has_connection(server)
        and client.pub_cancel.impl.has_connection(server)
        and any(c.callerid_pub == server for c in client.result_sub.impl.connections)
    )


@dataclasses.dataclass
class _Watch:
    """A goal in flight: when (ROS time) it went, when a status of its server last listed
    it, and the newest status message looked at."""

    behaviour: RemoteBehaviour
    sent: float
    listed: float
    seen: Any = None


def _entrance_name(entrance: object) -> str:
    """``west``, ``south``, ``east`` for the entrances 1, 2, 3; a name as it is."""
    text = str(entrance)
    if text.isdigit() and 1 <= int(text) <= len(ENTRANCES):
        return ENTRANCES[int(text) - 1]
    return text
