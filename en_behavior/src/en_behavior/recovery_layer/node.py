"""The ``recovery_layer`` node: learned recovery in front of any action server.

``rosrun en_behavior recovery_layer _action:=/rita/move_base _server:=/move_base
_type:=move_base_msgs/MoveBaseAction _recoveries:=recoveries.yaml``. It serves ``~action``
(any action type ``~type`` names), forwards each goal to ``~server`` and recovers its
failures as :mod:`en_behavior.recovery_layer.core` says, with the recoverer ``~recoverer``
names (a method, as the brain's). Like the brain it publishes ``recovery/decision`` and
``recovery/experience``, says why on ``say``, keeps each attempt in the experience store
``~experience_store`` and, restarted, learns what the store holds of ``~behaviour``.
A client's goal gets the real server's result, a status text naming what was tried
(also while it runs), and PREEMPTED when it is cancelled, whatever was in progress.
Bad parameters, a bad recoveries file and unknown action types are refused at start:
one FATAL line, exit status 2 (``rs_msgs.node.start_node``).
"""

from __future__ import annotations

import dataclasses
from typing import Any

import actionlib
import rospy

from en_behavior.brain_node import RosClock
from en_behavior.brain_recoverer import BrainRecoverer
from en_behavior.config import PerceptionSource
from en_behavior.failure_handling import FailureHandler
from en_behavior.memory import Memory
from en_behavior.recovery_layer.config import LayerConfig, load_config, make_recoverer
from en_behavior.recovery_layer.core import (
    GoalReport,
    RecoveryLayer,
    RecoveryOutcome,
    ServerReply,
    Verdict,
)
from en_behavior.recovery_layer.recoveries import Recovery, load_recoveries
from en_behavior.recovery_layer.ros_actions import (
    ActionCall,
    ActionTypes,
    RecoveryRunner,
    action_types,
    low_latency,
)
from en_behavior.ros_perception import PerceptionCache
from en_behavior.ros_reporter import RosRecoveryReporter
from en_behavior.storage import StoreError, open_store, replay
from rs_msgs.node import refuse, start_node
from rs_util.config import flatten


@dataclasses.dataclass(frozen=True)
class LayerSetup:
    """What the node's parameters name, checked at start."""

    config: LayerConfig
    recoveries: tuple[Recovery, ...]
    types: ActionTypes
    built: BrainRecoverer
    sources: tuple[PerceptionSource, ...]
    runner: RecoveryRunner


def read_setup(parameters: dict[str, Any], where: str) -> LayerSetup:
    config = load_config(parameters, where=where)
    recoveries = load_recoveries(config.recoveries)
    types = action_types(config.type)
    built, sources = make_recoverer(config)
    runner = RecoveryRunner(recoveries, config.lost_after, config.server_wait)
    return LayerSetup(config, recoveries, types, built, sources, runner)


def settings(setup: LayerSetup) -> dict[str, Any]:
    recoverer = {f"recoverer.{k}": v for k, v in flatten(setup.built.settings).items()}
    kinds = {f"recoveries.{r.name}": f"{r.kind.value} {r.target}".strip() for r in setup.recoveries}
    return {**flatten(setup.config), **recoverer, **kinds}


class RosGoalPort:
    """One client goal's reach into ROS (:class:`~en_behavior.recovery_layer.core.GoalPort`)."""

    def __init__(
        self,
        server: actionlib.SimpleActionServer,
        goal: Any,
        forward: ActionCall,
        runner: RecoveryRunner,
        timeout: float,
    ) -> None:
        self.server = server
        self.goal = goal
        self.forward_call = forward
        self.runner = runner
        self.timeout = timeout

    def cancelled(self) -> bool:
        return bool(self.server.is_preempt_requested()) or rospy.is_shutdown()

    def forward(self) -> ServerReply:
        return self.forward_call.send(
            self.goal, self.timeout, self.cancelled, self.server.publish_feedback
        )

    def recover(self, recovery: Recovery) -> tuple[RecoveryOutcome, str]:
        return self.runner.run(recovery, self.cancelled)

    def feedback(self, text: str) -> None:
        """The goal's status text names what is tried (the status array and every
        feedback message carry it)."""
        goal = self.server.current_goal
        if goal is not None and goal.status_tracker is not None:
            goal.status_tracker.status.text = text
            self.server.action_server.publish_status()


class LayerServer:
    """The served action: each goal run through the layer, its report sent back."""

    def __init__(self, setup: LayerSetup, layer: RecoveryLayer) -> None:
        self.setup_ = setup
        self.layer = layer
        config = setup.config
        self.forward = ActionCall(config.server, setup.types, config.lost_after, config.server_wait)
        self.server = actionlib.SimpleActionServer(
            config.action, setup.types.action, execute_cb=self.execute, auto_start=False
        )

    def start(self) -> None:
        self.server.start()  # makes the subscribers
        actions = self.server.action_server
        low_latency(
            self.setup_.config.action,
            (actions.goal_sub, actions.cancel_sub),
            (actions.status_pub, actions.result_pub, actions.feedback_pub),
        )

    def execute(self, goal: Any) -> None:
        config = self.setup_.config
        port = RosGoalPort(
            self.server, goal, self.forward, self.setup_.runner, config.result_timeout
        )
        report = self.layer.run(port)
        self.finish(report)

    def finish(self, report: GoalReport) -> None:
        result = report.result if isinstance(report.result, self.setup_.types.result) else None
        if report.verdict is Verdict.SUCCEEDED:
            self.server.set_succeeded(result, report.text)
        elif report.verdict is Verdict.PREEMPTED:
            self.server.set_preempted(result, report.text)
        else:
            self.server.set_aborted(result, report.text)
        rospy.loginfo("%s: goal %s: %s", rospy.get_name(), report.verdict.value, report.text)


def main(argv: list[str] | None = None) -> None:
    setup = start_node("recovery_layer", read_setup, argv, settings=settings)
    config, recoverer = setup.config, setup.built.recoverer
    try:
        store = open_store(config.experience_store, robot=config.robot_name or None)
    except (ValueError, StoreError) as error:
        refuse("recovery_layer", error)
    reporter = RosRecoveryReporter()
    handler = FailureHandler(
        recoverer,
        store=store,
        listener=reporter,
        max_attempts=config.max_attempts,
        observation_key=setup.built.config.observation_key,
        max_observation_age=config.max_observation_age,
    )
    if config.replay_experience:
        try:
            replayed = replay(store, recoverer, behaviour=config.name)
        except ValueError as error:
            refuse("recovery_layer", f"cannot learn from the stored experience: {error}")
        last_attempt = getattr(store, "last_attempt", None)
        handler.attempts = last_attempt() if last_attempt is not None else replayed
        rospy.loginfo(
            "%s: learned from %d stored experiences of %s", rospy.get_name(), replayed, config.name
        )
    clock = RosClock()
    perception = PerceptionCache(setup.sources)
    layer = RecoveryLayer(
        config.name,
        setup.recoveries,
        handler,
        clock,
        Memory(clock),
        sense=[perception.integrate],
        say=setup.runner.say,
        parameters={"action": config.action, "server": config.server, "type": config.type},
    )
    server = LayerServer(setup, layer)
    reporter.setup()
    setup.runner.setup()
    try:
        perception.setup()
    except ValueError as error:
        refuse("recovery_layer", error)
    close = getattr(store, "close", None)
    if close is not None:
        rospy.on_shutdown(close)
    server.start()
    rospy.loginfo(
        "%s: serving %s (%s) in front of %s",
        rospy.get_name(),
        config.action,
        config.type,
        config.server,
    )
    rospy.spin()
