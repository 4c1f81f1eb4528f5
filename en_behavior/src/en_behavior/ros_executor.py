"""The executor of remote behaviours over ROS topics (brain node side).

Commands go out as ``rs_msgs/BehaviourCommand`` on ``behaviour/command`` during the body
step of the tick; reports come in as ``rs_msgs/BehaviourStatus`` on ``behaviour/status``.
The subscriber only checks and caches the report under a lock (py_trees_ros shape); the
behaviours read the cache when ticked. A report that names an unknown instance, a
behaviour other than the instance's, or an unknown state is logged as an error and
dropped; the brain keeps running.
"""

from __future__ import annotations

import threading

import rospy

from en_behavior.remote import Executor, ExecutorStatus, RemoteBehaviour
from en_behavior.state import BehaviourState, Command
from rs_msgs.msg import BehaviourCommand, BehaviourStatus, KeyValue

STATES = {state.value: state for state in BehaviourState}


class TopicExecutor(Executor):
    """Carries out remote behaviours through an executor node listening on the topics."""

    def __init__(
        self, command_topic: str = "behaviour/command", status_topic: str = "behaviour/status"
    ) -> None:
        self.command_topic = command_topic
        self.status_topic = status_topic
        self._lock = threading.Lock()
        self._names: dict[int, str] = {}
        self._reports: dict[int, ExecutorStatus] = {}
        self._outbox: list[BehaviourCommand] = []
        self._publisher: rospy.Publisher | None = None
        self._waiting = False

    def setup(self) -> None:
        """Create the publisher and the subscriber."""
        self._publisher = rospy.Publisher(self.command_topic, BehaviourCommand, queue_size=100)
        rospy.Subscriber(self.status_topic, BehaviourStatus, self._on_status, queue_size=100)

    # -- Executor --------------------------------------------------------------------------
    def send(self, command: Command, behaviour: RemoteBehaviour) -> None:
        message = BehaviourCommand(id=behaviour.id, behaviour=behaviour.name, command=command.value)
        message.header.stamp = rospy.Time.now()
        message.parameters = [
            KeyValue(key=str(k), value=str(v)) for k, v in sorted(behaviour.parameters.items())
        ]
        with self._lock:
            self._names[behaviour.id] = behaviour.name
            self._outbox.append(message)

    def status(self, id: int) -> ExecutorStatus | None:
        with self._lock:
            return self._reports.get(id)

    def forget(self, id: int) -> None:
        with self._lock:
            self._reports.pop(id, None)

    # -- body step -------------------------------------------------------------------------
    def flush(self) -> None:
        """Publish the commands the behaviours queued, in order; while no executor listens
        they are kept, so that a command is not lost to a connection still being made."""
        assert self._publisher is not None, "setup() was not called"
        if not self._publisher.get_num_connections():
            if self._outbox and not self._waiting:
                rospy.loginfo("waiting for an executor on %s", self._publisher.resolved_name)
            self._waiting = bool(self._outbox)
            return
        self._waiting = False
        with self._lock:
            outbox, self._outbox = self._outbox, []
        for message in outbox:
            self._publisher.publish(message)

    # -- subscriber: check and cache only --------------------------------------------------
    def _on_status(self, message: BehaviourStatus) -> None:
        state = STATES.get(message.state)
        if state is None:
            rospy.logerr(
                "behaviour/status: unknown state %r for %r (instance %d); expected one of %s",
                message.state,
                message.behaviour,
                message.id,
                ", ".join(STATES),
            )
            return
        with self._lock:
            name = self._names.get(message.id)
            if name is None:
                rospy.logerr(
                    "behaviour/status: no behaviour instance %d (%r) was started by this brain",
                    message.id,
                    message.behaviour,
                )
                return
            if name != message.behaviour:
                rospy.logerr(
                    "behaviour/status: instance %d is %r, but the status names %r",
                    message.id,
                    name,
                    message.behaviour,
                )
                return
            stamp = message.header.stamp.to_sec() or rospy.get_time()
            self._reports[message.id] = ExecutorStatus(
                id=message.id,
                behaviour=name,
                state=state,
                stamp=stamp,
                reason=message.reason,
                label=message.label,
            )
