"""The `rita_sim` node: RITA in the pybullet arena, the world of the brain's actions.

Thin ROS glue over `ArenaWorld` (ROS-free). One loop in the main thread owns pybullet:
subscribers and services only queue what arrived, under a lock; each loop step moves the
queue into the world, advances it (`ArenaWorld.tick`), publishes what came out, the
sensors that are due and `/clock`. Topics, parameters and the lock-step are described in
docs/live_demo.md. move_base (en_nav's, or a robot's) drives RITA to the goals of the task;
this node stages each attempt (``~next_attempt``), follows move_base's goals and results,
and serves push, ask and the alternative route as actions (`recovery_servers`: ``~push``,
``~ask``, ``~alternative_route``).
"""

from __future__ import annotations

import json
import math
import signal
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import rospy
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Twist
from move_base_msgs.msg import MoveBaseActionGoal, MoveBaseActionResult
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image, JointState, LaserScan, PointCloud2
from std_msgs.msg import String
from std_srvs.srv import Trigger, TriggerResponse

from en_sim import Entrance, SimConfig
from en_sim import load_config as load_sim_config
from en_sim.frames import ENTRANCE_FRAME, WORLD_FRAME, on_floor, stand_frame
from en_sim.perception_answer import PerceptionAnswer
from rs_msgs.camera import camera_info_msg, image_msg
from rs_msgs.concepts import representation_msg
from rs_msgs.msg import (
    Experience,
    FailureEvent,
    KeyValue,
    SymbolicRepresentation,
)
from rs_msgs.node import start_node
from rs_msgs.srv import NextAttempt, NextAttemptRequest, NextAttemptResponse
from rs_util.cli import entry_point
from rs_util.config import dotted_keys, flatten

from . import messages
from .config import LiveConfig, load_config
from .recovery_servers import RecoveryServers
from .world import ArenaWorld, FailureNotice, Report, Said

FRAME_DELIVERY = 0.3
"""Wall seconds a failure's camera frame is given to reach its subscribers before the
failure's status is published (simulated time stands still meanwhile)."""
_FRAMES = ("laser_link", "top_camera_rgb_optical_frame", "lower_camera_rgb_optical_frame")
_CAMERA_TOPICS = (
    "camera/rgb/image_raw",
    "camera/depth/image_raw",
    "camera/rgb/camera_info",
    "camera/depth/camera_info",
    "camera/depth/points",
)


class _Schedule:
    """When a periodic stream is due, in simulated time (0 Hz: never)."""

    def __init__(self, rate: float) -> None:
        self.period = 1.0 / rate if rate > 0 else math.inf
        self.next = 0.0

    def due(self, now: float) -> bool:
        if now + 1e-9 < self.next:
            return False
        self.next = max(self.next + self.period, now) if math.isfinite(self.period) else math.inf
        return True


CONTROLLER_POLL = 0.0005
"""Wall seconds between looks for the controller's next command (lock-step)."""


class RitaSimNode:
    def __init__(self, config: LiveConfig, sim: SimConfig) -> None:
        self.config = config
        self.world = ArenaWorld(config, sim)
        self.lock = threading.Lock()
        self.inbox: list[Callable[[], None]] = []
        rates = config.rates
        self.schedules = {
            name: _Schedule(getattr(rates, name))
            for name in ("clock", "odom", "joint_states", "scan", "camera")
        }
        self.record = Path(config.record) if config.record else None
        self._recorded: set[int] = set()  # attempt numbers already in the record
        self.navigation_goals: set[str] = set()
        """The ids of move_base's goals that have no result yet."""
        self._awaiting: float | None = None
        """Since when (wall) the clock waits for the controller's next command."""
        self._late = False
        """Whether that wait has run out (and was logged)."""
        self._stop = False
        """Set by SIGINT or SIGTERM (`stop`): the loop ends, then the node shuts down."""

    # -- middleware ---------------------------------------------------------------------
    def setup(self) -> None:
        self.world.setup()
        p = rospy.Publisher
        self.clock = p("/clock", Clock, queue_size=10)
        self.odom = p("odom", Odometry, queue_size=10)
        self.ground_truth = p("base_pose_ground_truth", Odometry, queue_size=10)
        self.joints = p("joint_states", JointState, queue_size=10)
        self.scan = p("scan", LaserScan, queue_size=10)
        self.rgb = p("camera/rgb/image_raw", Image, queue_size=2)
        self.depth = p("camera/depth/image_raw", Image, queue_size=2)
        self.rgb_info = p("camera/rgb/camera_info", CameraInfo, queue_size=2)
        self.depth_info = p("camera/depth/camera_info", CameraInfo, queue_size=2)
        self.points = p("camera/depth/points", PointCloud2, queue_size=2)
        self.failure = p("failure", FailureEvent, queue_size=100)
        self.truth = p("world/truth", String, queue_size=1000)
        self.label = p("ground_truth/label", String, queue_size=10, latch=True)
        # What the symbolic recoverer sees until symbol perception runs: the scene's truth.
        self.symbols = p("symbols", SymbolicRepresentation, queue_size=10)
        self.say = p("say", String, queue_size=100)
        self.answer = PerceptionAnswer()
        self._pose_stamp: float | None = None
        if not self.config.truth_symbols:
            rospy.Subscriber("symbols", SymbolicRepresentation, self.answer.received, queue_size=10)
        self.tf = tf2_ros.TransformBroadcaster()
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        # An attempt staged for move_base: its failure and outcome are move_base's results.
        rospy.Subscriber(
            "move_base/goal", MoveBaseActionGoal, self._queue(self._nav_goal), queue_size=100
        )
        self.nav_results = rospy.Subscriber(
            "move_base/result", MoveBaseActionResult, self._queue(self._nav_result), queue_size=100
        )
        rospy.Service("~next_attempt", NextAttempt, self._next_attempt)
        self.cmd_vel = rospy.Subscriber(
            "cmd_vel", rospy.AnyMsg, self._queue(self._cmd_vel), queue_size=10
        )
        rospy.Subscriber("say", String, self._queue(self._heard), queue_size=100)
        if self.record:
            self.record.parent.mkdir(parents=True, exist_ok=True)
            self.record.write_text("")
            rospy.Subscriber("recovery/experience", Experience, self._experience, queue_size=1000)
        self.recoveries = RecoveryServers(self.world, self._enqueue)
        self.recoveries.setup()
        rospy.Service("~save_frames", Trigger, self._in_loop(self._save_frames))
        rospy.Service("~render", Trigger, self._in_loop(self._render))
        frames = self.world.sensor_frames(_FRAMES)
        self.static_tf.sendTransform(
            [messages.transform("base_link", link, *frames[link], 0.0) for link in _FRAMES]
        )

    def _queue(self, handler: Callable[[Any], None]) -> Callable[[Any], None]:
        def cache(message: Any) -> None:
            self._enqueue(lambda: handler(message))

        return cache

    def _enqueue(self, job: Callable[[], None]) -> None:
        """Have the loop run ``job`` (pybullet is the loop's)."""
        with self.lock:
            self.inbox.append(job)

    def _in_loop(self, work: Callable[[], str]) -> Callable[[Any], TriggerResponse]:
        """A service handler that has the loop do `work` (pybullet is the loop's) and waits."""

        def serve(_request: Any) -> TriggerResponse:
            done = threading.Event()
            answer: dict[str, str | bool] = {}

            def job() -> None:
                try:
                    answer["message"], answer["success"] = work(), True
                except Exception as error:  # reported to the caller, the node goes on
                    answer["message"], answer["success"] = f"{type(error).__name__}: {error}", False
                done.set()

            with self.lock:
                self.inbox.append(job)
            if not done.wait(timeout=30.0):
                return TriggerResponse(success=False, message="the simulation loop is not running")
            return TriggerResponse(**answer)

        return serve

    def _next_attempt(self, request: NextAttemptRequest) -> NextAttemptResponse:
        """``~next_attempt``: the loop stages the attempt; the answer waits for it."""
        done = threading.Event()
        answer = NextAttemptResponse(success=False, message="the simulation loop is not running")

        def job() -> None:
            try:
                self.world.stage(request.instance, request.entrance)
                attempt = self.world.episode.attempt if self.world.episode else 0
                answer.success, answer.message = True, f"attempt {attempt} staged"
            except ValueError as error:
                rospy.logerr("rita_sim: cannot stage an attempt: %s", error)
                answer.message = str(error)
            done.set()

        self._enqueue(job)
        done.wait(timeout=30.0)
        return answer

    # -- inputs (run by the loop) -------------------------------------------------------
    def _nav_goal(self, message: MoveBaseActionGoal) -> None:
        self.navigation_goals.add(message.goal_id.id)
        self.world.navigation_started()

    def _nav_result(self, message: MoveBaseActionResult) -> None:
        self.navigation_goals.discard(message.status.goal_id.id)
        state = message.status.status
        self.world.navigation_ended(
            state == GoalStatus.SUCCEEDED,
            state in (GoalStatus.ABORTED, GoalStatus.REJECTED),
            message.status.text,
        )

    def _cmd_vel(self, raw: rospy.AnyMsg) -> None:
        kind = raw._connection_header.get("type", "?")
        sender = raw._connection_header.get("callerid", "?")
        if kind != "geometry_msgs/Twist":
            rospy.logerr_throttle(
                5.0,
                f"rita_sim: cmd_vel must be geometry_msgs/Twist; ignored a {kind} from {sender}",
            )
            return
        try:
            linear, angular = messages.twist_values(Twist().deserialize(raw._buff))
            if not self.world.drive_manual(linear, angular, self.config.drive.cmd_vel_hold):
                rospy.logwarn_throttle(5.0, "rita_sim: cmd_vel ignored while a behaviour drives")
        except Exception as error:  # a broken message must not stop the simulator
            rospy.logerr_throttle(2.0, f"rita_sim: ignored a cmd_vel from {sender}: {error}")

    def _heard(self, message: String) -> None:
        if message._connection_header.get("callerid") == rospy.get_name():
            return  # our own `ask` was heard when it was said
        moved = self.world.hear(message.data)
        if moved:
            rospy.loginfo("rita_sim: %s stepped aside after %r", ", ".join(moved), message.data)

    def _experience(self, message: Experience) -> None:  # subscriber thread: file only
        self._append(
            {
                "kind": "experience",
                "attempt": message.attempt,
                "solution": message.solution,
                "success": message.success,
                "duration": round(message.duration, 4),
                "reward": message.reward,
                "stamp": message.header.stamp.to_sec(),
            }
        )

    # -- the loop -----------------------------------------------------------------------
    def wait_for_peers(self, timeout: float = 60.0) -> None:
        """Hold time still until a brain (and `~truth_subscribers` test nodes) listen.

        Counted here, on the publishers' side: a subscriber may count its connection a second
        before the publisher does, and what is published meanwhile does not reach it. Test
        nodes listen to `world/truth` and `failure`, as the brain does to `failure`."""
        needed = rospy.get_param("~truth_subscribers", 0)
        deadline = time.monotonic() + timeout
        self.clock.publish(Clock(clock=messages.stamp(self.world.now)))
        while not self.stopped() and time.monotonic() < deadline:
            # A brain listens to failures, and move_base is up: its results and its cmd_vel.
            brain = (
                self.nav_results.get_num_connections()
                and self.cmd_vel.get_num_connections()
                and self.failure.get_num_connections() >= needed + 1
            )
            if (
                brain
                and self.truth.get_num_connections() >= needed
                and (not needed or self.failure.get_num_connections() >= needed + 1)
            ):
                time.sleep(0.5)  # let the remaining subscriptions settle
                return
            time.sleep(0.05)
        rospy.logwarn("rita_sim: starting although not every peer is connected")

    def spin(self) -> None:
        self.wait_for_peers()
        pacing = self.config.pacing
        while not self.stopped():
            began = time.monotonic()
            with self.lock:
                inbox, self.inbox = self.inbox, []
            for job in inbox:
                job()
            if self._awaits_controller(began):
                time.sleep(CONTROLLER_POLL)
                continue
            busy = self.world.busy
            dt = self.world.tick()
            self._publish_outbox()
            self._publish_sensors()
            self.clock.publish(Clock(clock=messages.stamp(self.world.now)))
            wall = (
                pacing.idle_wall
                if not busy
                else (dt / pacing.max_speed if pacing.max_speed else 0.0)
            )
            time.sleep(max(0.0, wall - (time.monotonic() - began)))

    def _awaits_controller(self, wall: float) -> bool:
        """Lock-step with move_base: while one of its goals is active and no command drives
        the robot, the clock stands still until the controller's next ``cmd_vel`` comes
        (``pacing.controller_wait`` wall seconds at most). Otherwise idle steps would run
        the controller's clock on while the physics stands still: its blocked patience would
        pass with a pushed ball still rolling, however the machine is loaded."""
        wait = self.config.pacing.controller_wait
        if (
            not self.navigation_goals
            or wait <= 0
            or self.world.busy
            or not self.cmd_vel.get_num_connections()  # no controller (it died): none to wait for
        ):
            self._awaiting = None
            return False
        if self._awaiting is None:
            self._awaiting, self._late = wall, False
        if wall - self._awaiting < wait:
            return True
        if not self._late:
            self._late = True
            rospy.logwarn(
                "rita_sim: no cmd_vel for %g s of wall time during a move_base goal; "
                "the clock goes on",
                wait,
            )
        return False

    def stop(self, *_signal: Any) -> None:
        """A signal handler: it only sets a flag. rospy's own handler would run the shutdown
        hooks and join threads in the main thread at whatever point the signal found it,
        e.g. inside a publish holding that topic's lock; roslaunch then escalated to SIGKILL
        before the node recorded its last episode and disconnected pybullet."""
        self._stop = True

    def stopped(self) -> bool:
        return self._stop or rospy.is_shutdown()

    def close(self) -> None:
        """After the loop (ROS shut down): record the last episode, disconnect pybullet."""
        self._write_episodes(final=True)
        self.world.close()
        rospy.loginfo(
            "rita_sim: shut down after %d episodes; pybullet disconnected", self.world.next_attempt
        )

    def _publish_outbox(self) -> None:
        items = self.world.take_outbox()
        if self.config.rates.camera_on_failure and self.config.truth_symbols:
            # The failure's frame before its status and event: a brain that decides on the
            # camera images (the non-symbolic recoverer) has them when it hears of it.
            if any(isinstance(item, FailureNotice) for item in items):
                if self._publish_camera().startswith("published"):
                    time.sleep(FRAME_DELIVERY)  # simulated time stands still meanwhile
        for item in items:
            if isinstance(item, Report):
                self._publish_report(item)
            elif isinstance(item, FailureNotice):
                self._publish_failure(item)
            elif isinstance(item, Said):
                self.say.publish(String(data=item.sentence))
        self.recoveries.end_orphans()
        self._write_episodes()

    def _publish_report(self, report: Report) -> None:
        """A served recovery goal's report ends or updates it; the task's own are move_base's
        (its result is what the brain reads)."""
        self.recoveries.report(report)

    def _publish_failure(self, notice: FailureNotice) -> None:
        episode = self.world.episode
        assert episode is not None  # a failure happens in an episode
        self.truth.publish(
            String(
                data=json.dumps(
                    {
                        "stamp": notice.stamp,
                        "attempt": notice.attempt,
                        "label": notice.label,
                        "best": notice.best,
                        "situation": episode.situation,
                        "entrance": episode.entrance,
                    }
                )
            )
        )
        self.label.publish(String(data=notice.label))
        if self.config.truth_symbols:
            # The ground truth's symbols, in base_link as perception's would be.
            concepts = self.world.failures[episode.attempt - 1].concepts
            head = messages.header("base_link", notice.stamp)
            self.symbols.publish(representation_msg(concepts, head))
        else:
            self._perceive_failure(notice)
        event = FailureEvent(
            behaviour_id=notice.id,
            behaviour=notice.behaviour.value,
            reason=notice.reason,
            label=notice.label,
            parameters=[KeyValue(k, v) for k, v in notice.parameters.items()],
        )
        event.header.stamp = messages.stamp(notice.stamp)
        self.failure.publish(event)
        if self.config.frames_dir and notice.attempt <= self.config.frames_at_failures:
            self.world.sim.save_frames(self.config.frames_dir, f"attempt_{notice.attempt:03d}")

    def _perceive_failure(self, notice: FailureNotice) -> None:
        """The failure's camera frame to symbol perception; simulated time stands still
        (the loop waits here) until its symbols come, so the brain decides on them."""
        self.answer.expect(messages.stamp(self.world.now))
        self._publish_pose()  # tf at the frame's stamp: time stands still until the answer
        self._publish_camera()
        if not self.answer.wait(self.config.perception_timeout):
            rospy.logwarn(
                "rita_sim: no symbols for the frame of attempt %d within %.1f s "
                "(is symbol_perception running?)",
                notice.attempt,
                self.config.perception_timeout,
            )

    def _publish_pose(self) -> None:
        """tf now, once per stamp: ``odom -> base_link`` and ``odom -> entrance``, the stand
        frame of the entrance the robot tries to enter, which the ground truth's locations
        are in (`en_sim.frames`)."""
        now = self.world.now
        if now == self._pose_stamp:
            return
        self._pose_stamp = now
        transforms = [messages.odom_transform(self.world.sim.odometry(), now)]
        episode = self.world.episode
        if episode is not None:
            stand = stand_frame(Entrance[episode.entrance.upper()], self.world.layout)
            position, orientation = on_floor(stand)
            transforms.append(
                messages.transform(WORLD_FRAME, ENTRANCE_FRAME, position, orientation, now)
            )
        self.tf.sendTransform(transforms)

    def _publish_sensors(self) -> None:
        world, now = self.world, self.world.now
        if self.schedules["odom"].due(now):
            pose, (v, omega) = world.sim.odometry(), world.velocity()
            self.odom.publish(messages.odometry(pose, v, omega, now))
            # The true pose in the same frame (the arena's world frame, where the wheel
            # odometry starts each attempt), as Stage's base_pose_ground_truth: a
            # localisation's stand-in for a controller that must not drift.
            self.ground_truth.publish(messages.odometry(world.pose(), v, omega, now))
            self._publish_pose()
        if self.schedules["joint_states"].due(now):
            self.joints.publish(messages.joint_state(world.sim.joint_states(), now))
        if self.schedules["scan"].due(now) and self.scan.get_num_connections():
            self.scan.publish(messages.laser_scan(world.scan(), now))
        if self.schedules["camera"].due(now):
            self._publish_camera()

    def _publish_camera(self) -> str:
        """Render the top camera if anyone listens (simulated time stands still meanwhile)."""
        publishers = (self.rgb, self.depth, self.rgb_info, self.depth_info, self.points)
        if not any(p.get_num_connections() for p in publishers):
            return "nobody subscribes to the camera topics"
        now, frame = self.world.now, self.world.sim.render("top")
        optical = frame.info.frame_id
        self.rgb.publish(image_msg(frame.rgb, "rgb8", messages.header(optical, now)))
        depth = frame.depth.astype("float32")
        self.depth.publish(image_msg(depth, "32FC1", messages.header(optical, now)))
        info = camera_info_msg(frame.info, messages.header(optical, now))
        self.rgb_info.publish(info)
        self.depth_info.publish(info)
        if self.points.get_num_connections():
            cloud = self.world.sim.point_cloud(frame).to_structured()
            self.points.publish(messages.point_cloud2(cloud, optical, now))
        return f"published a frame at {now:.2f} s"

    def _render(self) -> str:
        return self._publish_camera()

    def _save_frames(self) -> str:
        directory = self.config.frames_dir or "frames"
        attempt = self.world.episode.attempt if self.world.episode else 0
        prefix = f"attempt_{attempt:03d}_t{self.world.now:.1f}"
        paths = self.world.sim.save_frames(directory, prefix)
        return " ".join(str(path) for path in paths.values())

    # -- the record ---------------------------------------------------------------------
    def _write_episodes(self, final: bool = False) -> None:
        """Record every episode whose outcome is known, the current one as soon as it has
        one (a measurement may stop the launch right after the brain's last attempt)."""
        if not self.record:
            return
        episodes = list(self.world.finished_episodes)
        current = self.world.episode
        if current is not None and (final or current.success is not None):
            episodes.append(current)
        for episode in episodes:
            if episode.attempt not in self._recorded:
                self._append({"kind": "attempt", **episode.as_dict()})
                self._recorded.add(episode.attempt)

    def _append(self, record: dict[str, Any]) -> None:
        assert self.record is not None  # only a node with ~record writes one
        with self.lock, open(self.record, "a", encoding="utf-8") as stream:
            stream.write(json.dumps(record) + "\n")


def read_parameters(parameters: dict[str, Any], where: str) -> tuple[LiveConfig, SimConfig]:
    """The private parameters as a `LiveConfig` and the simulator's settings with the
    overrides of ``~sim/...`` (``~truth_subscribers`` is the test nodes', read later)."""
    parameters.pop("truth_subscribers", None)
    sim = dotted_keys(parameters.pop("sim", {}) or {})
    return load_config(parameters), load_sim_config(overrides=sim)


def settings(parameters: tuple[LiveConfig, SimConfig]) -> dict[str, Any]:
    """What the node logs: every setting by its dotted key, the simulator's under ``sim.``."""
    live, sim = parameters
    return {**flatten(live), **{f"sim.{key}": value for key, value in flatten(sim).items()}}


@entry_point("rita_sim", report=rospy.logfatal)
def main() -> None:
    """A bad parameter is one line in the log, and exit status 2."""
    config, sim = start_node("rita_sim", read_parameters, settings=settings, disable_signals=True)
    node = RitaSimNode(config, sim)
    for number in (signal.SIGINT, signal.SIGTERM):  # roslaunch's, in this order
        signal.signal(number, node.stop)
    node.setup()
    try:
        node.spin()
    finally:
        node.close()
        rospy.signal_shutdown("rita_sim: stopped")
