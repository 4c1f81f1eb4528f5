"""The ``move_base`` node: ``move_base_msgs/MoveBaseAction`` served over ``cmd_vel``.

Thin ROS glue over `en_nav.navigation` (ROS-free). The subscribers only cache the newest
odometry and the laser's way ahead under a lock (py_trees_ros shape); the action's execute
callback steps a `Navigation` at ``~rate`` (the ROS clock: simulated time under
``use_sim_time``), publishes its command on ``cmd_vel`` and the robot's pose as feedback
(``base_position``), and ends the goal:

- SUCCEEDED, text "arrived", within the goal's tolerances;
- ABORTED, text "blocked: ... in the way", when the way stayed blocked ``~blocked/patience``
  seconds, or "stalled: ..." when driving got it no closer for ``~progress/stall_time``;
  ABORTED too for a goal it cannot drive to (another frame, a zero quaternion) or
  when odometry or the laser scan stop coming;
- PREEMPTED on a cancel or a new goal.

Whenever a goal ends, a zero ``cmd_vel`` stops the robot.
"""

from __future__ import annotations

import functools
import math
import threading
from typing import Any

import actionlib
import rospy
from geometry_msgs.msg import PoseStamped, Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseFeedback, MoveBaseGoal, MoveBaseResult
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan

from en_nav.config import NavConfig, load_config
from en_nav.navigation import Navigation, Outcome, Pose, corridor_distance
from rs_msgs.node import start_node
from rs_util.cli import entry_point


class GoalError(ValueError):
    """A goal the server cannot drive to."""


def goal_pose(goal: MoveBaseGoal, frame: str) -> Pose:
    """The goal's planar pose; GoalError for another frame or a quaternion of length 0."""
    target = goal.target_pose
    if target.header.frame_id.strip("/") not in ("", frame):
        raise GoalError(f"the goal is in frame {target.header.frame_id!r}, not {frame!r}")
    q, p = target.pose.orientation, target.pose.position
    if not all(math.isfinite(v) for v in (p.x, p.y, q.x, q.y, q.z, q.w)):
        raise GoalError("the goal's pose is not finite")
    if q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w < 1e-12:
        raise GoalError("the goal's orientation is a quaternion of length 0")
    return Pose(p.x, p.y, _yaw(q))


def odometry_pose(message: Odometry) -> Pose:
    p, q = message.pose.pose.position, message.pose.pose.orientation
    return Pose(p.x, p.y, _yaw(q))


def _stamp(stamp: rospy.Time) -> float:
    """A message's measurement time; one without a stamp (0) counts as measured on arrival."""
    return stamp.to_sec() if not stamp.is_zero() else rospy.get_time()


def _yaw(q: Any) -> float:
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class MoveBaseNode:
    def __init__(self, config: NavConfig) -> None:
        self.config = config
        self.lock = threading.Lock()
        self.pose: tuple[Pose, float] | None = None
        """The newest odometry and when it came (ROS time)."""
        self.ahead: tuple[float, float] | None = None
        """The laser's corridor distance and when it came."""
        self.stamps = (-math.inf, -math.inf)
        """The header stamps of the newest odometry and scan."""
        self.fresh = threading.Condition(self.lock)
        """Notified whenever odometry or a scan comes."""

    def setup(self) -> None:
        config = self.config
        self.cmd_vel = rospy.Publisher(config.cmd_vel_topic, Twist, queue_size=10)
        rospy.Subscriber(config.odom_topic, Odometry, self._odometry, queue_size=10)
        rospy.Subscriber(config.scan_topic, LaserScan, self._scan, queue_size=10)
        self.server = actionlib.SimpleActionServer(
            config.action, MoveBaseAction, self.execute, auto_start=False
        )
        self.server.start()
        rospy.loginfo("move_base: serving %s", rospy.resolve_name(config.action))

    # -- subscribers: cache only -----------------------------------------------------------
    def _odometry(self, message: Odometry) -> None:
        frame = message.header.frame_id.strip("/")
        if frame and frame != self.config.frame:
            rospy.logerr_throttle(
                5.0, f"move_base: odometry in frame {frame!r}, not {self.config.frame!r}: ignored"
            )
            return
        pose = odometry_pose(message)
        if not all(math.isfinite(v) for v in (pose.x, pose.y, pose.yaw)):
            rospy.logerr_throttle(5.0, "move_base: ignored an odometry message that is not finite")
            return
        with self.lock:
            self.pose = (pose, rospy.get_time())
            self.stamps = (_stamp(message.header.stamp), self.stamps[1])
            self.fresh.notify_all()

    def _scan(self, message: LaserScan) -> None:
        half_width = self.config.blocked.corridor_half_width
        try:
            ahead = corridor_distance(
                message.ranges, message.angle_min, message.angle_increment, half_width
            )
        except (TypeError, ValueError) as error:  # a broken message must not stop the server
            rospy.logerr_throttle(5.0, f"move_base: ignored a laser scan: {error}")
            return
        with self.lock:
            self.ahead = (ahead, rospy.get_time())
            self.stamps = (self.stamps[0], _stamp(message.header.stamp))
            self.fresh.notify_all()

    # -- the action ----------------------------------------------------------------------
    def execute(self, goal: MoveBaseGoal) -> None:
        try:
            target = goal_pose(goal, self.config.frame)
        except GoalError as error:
            self._end(self.server.set_aborted, str(error))
            return
        navigation = Navigation(target, self.config)
        rate, started = rospy.Rate(self.config.rate), rospy.get_time()
        used: tuple[float, float] | None = None  # the sensors' stamps of the last step
        # Odometry and a scan measured before the goal came may show the robot where it
        # was before it was moved (a simulator's next attempt teleports it): the first step
        # waits for both to be newer than the goal.
        waiting = True
        while not rospy.is_shutdown():
            if self.server.is_preempt_requested():
                self._end(self.server.set_preempted, "preempted")
                return
            now = rospy.get_time()
            with self.lock:
                if (
                    used is not None
                    and self.config.sensor_sync > 0
                    and not self.fresh.wait_for(
                        functools.partial(self._newer, used), timeout=self.config.sensor_sync
                    )
                ):
                    rospy.logwarn_throttle(
                        5.0,
                        "move_base: no new odometry and scan within %g s of wall time; "
                        "this step drives on the last ones",
                        self.config.sensor_sync,
                    )
                pose, ahead, stamps = self.pose, self.ahead, self.stamps
            if waiting:
                pose = pose if stamps[0] > started else None
                ahead = ahead if stamps[1] > started else None
                waiting = pose is None or ahead is None
            used = None if waiting else stamps
            missing = self._missing(pose, ahead, now, started, stamps)
            if missing:
                self._end(self.server.set_aborted, missing)
                return
            if pose is None or ahead is None:  # the first messages are still to come
                # Standing still meanwhile is also a command: a simulator in lock-step runs
                # its clock on one control period for it, and measures anew.
                self._drive(0.0, 0.0)
                self._sleep(rate)
                continue
            step = navigation.step(pose[0], ahead[0], now)
            if step.outcome is Outcome.ARRIVED:
                self._end(self.server.set_succeeded, "arrived")
                return
            if step.outcome in (Outcome.BLOCKED, Outcome.STALLED):
                rospy.loginfo("move_base: %s", step.reason)
                self._end(self.server.set_aborted, step.reason)
                return
            self._drive(step.linear, step.angular)
            self.server.publish_feedback(self._feedback(pose[0], now))
            self._sleep(rate)
        self._drive(0.0, 0.0)

    def _newer(self, stamps: tuple[float, float]) -> bool:
        """Have odometry and a scan newer than ``stamps`` come? (Called under the lock.)"""
        return all(new > old for new, old in zip(self.stamps, stamps, strict=True))

    @staticmethod
    def _sleep(rate: rospy.Rate) -> None:
        try:
            rate.sleep()
        except rospy.ROSInterruptException:  # shutting down: the loop's test ends it
            pass

    def _missing(
        self,
        pose: tuple[Pose, float] | None,
        ahead: tuple[float, float] | None,
        now: float,
        started: float,
        stamps: tuple[float, float] = (-math.inf, -math.inf),
    ) -> str:
        """Why the server cannot drive now ("" when it can): a sensor silent for longer
        than its timeout (its first message is waited for as long from the goal's start;
        `stamps`: the newest messages' stamps, which tell one measured before the goal)."""
        config = self.config
        checks = (
            (pose, config.odom_topic, "odometry", config.odom_timeout, stamps[0]),
            (ahead, config.scan_topic, "laser scan", config.scan_timeout, stamps[1]),
        )
        for cached, topic, what, timeout, stamp in checks:
            last = started if cached is None else max(cached[1], started)
            if now - last > timeout:
                where = rospy.resolve_name(topic)
                if cached is None and math.isfinite(stamp):
                    return (
                        f"no {what} on {where} measured after the goal came, for {timeout:g} s"
                        f" (the newest is stamped {started - stamp:.3g} s before it)"
                    )
                return f"no {what} on {where} for {timeout:g} s"
        return ""

    def _feedback(self, pose: Pose, now: float) -> MoveBaseFeedback:
        position = PoseStamped()
        position.header.stamp = rospy.Time.from_sec(now)
        position.header.frame_id = self.config.frame
        position.pose.position.x, position.pose.position.y = pose.x, pose.y
        position.pose.orientation.z = math.sin(pose.yaw / 2.0)
        position.pose.orientation.w = math.cos(pose.yaw / 2.0)
        return MoveBaseFeedback(base_position=position)

    def _drive(self, linear: float, angular: float) -> None:
        command = Twist()
        command.linear.x, command.angular.z = linear, angular
        self.cmd_vel.publish(command)

    def _end(self, outcome: Any, text: str) -> None:
        self._drive(0.0, 0.0)
        outcome(MoveBaseResult(), text=text)


def read_parameters(parameters: dict[str, Any], where: str) -> NavConfig:
    return load_config(parameters, where=where)


@entry_point("move_base", report=rospy.logfatal)
def main() -> None:
    """A bad parameter is one FATAL line in the log, and exit status 2."""
    config = start_node("move_base", read_parameters)
    node = MoveBaseNode(config)
    node.setup()
    rospy.spin()
