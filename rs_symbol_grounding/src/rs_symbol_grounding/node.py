"""The ``symbol_perception`` node: camera frames in, the symbolic representation out (7.6).

    rosrun rs_symbol_grounding symbol_perception _templates:=data/perception/templates.npz

Subscribes to a registered colour and depth image with the colour camera's info
(``camera/rgb/image_raw``, ``camera/depth/image_raw``, ``camera/rgb/camera_info``; ``~input:
images``) or to an organised cloud (``camera/depth/points`` with the camera info; ``~input:
cloud``), and publishes ``symbols`` (``rs_msgs/SymbolicRepresentation``), what the brain's
memory takes. Remap the topics as usual.

Perception takes 50-100 ms a frame, slower than a camera streams, so the callbacks only
put the newest frame into a one-slot mailbox and a worker perceives whatever is newest when
it is free: frames in between are dropped (``dropped``), and a frame older than
``~max_age`` seconds when the worker takes it is dropped as stale. ``~queue`` > 1 keeps that
many frames waiting, oldest first: a bag played at the camera's rate, every frame perceived.
``~workers`` > 1 perceives that many frames at once (the core releases the GIL), each with
the symbols one worker gives it, published in the order the frames came (`InOrder`).
Properties are read in ``~reference_frame`` (tf from the camera's optical frame at the
frame's stamp): ``base_link`` by default; ``entrance`` in the simulator and on replay, where
left, middle and right mean what they mean in the ground truth.

A frame perception cannot read (wrong encoding or fields, mismatched sizes, no transform)
is logged as an error naming the problem; the node goes on with the next frame. A frame
without usable depth (every pixel NaN or infinite, none above 0 m, or none within the
filter's depth range: -3 m, +inf, 1e30 m) is dropped, not published as an empty scene, with
one warning per reason (``unreadable`` counts them); so is a frame with fewer rows or columns
than the normals' window (a single pixel, row or column), with one warning per frame size
(``too_small``). Parameters (``NodeConfig``) are logged
at start (`rs_msgs.node.start_node`); a bad one, a bad settings file or ``~templates``
naming no file is one FATAL line, and exit status 2.
"""

from __future__ import annotations

import collections
import contextlib
import dataclasses
import enum
import gc
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from rs_msgs.concepts import representation_msg
from rs_util.concepts import Concept, sentence_of
from rs_util.config import load_config

from .messages import (
    DepthFrameError,
    Frame,
    FrameError,
    frame_from_cloud,
    frame_from_images,
    transform_matrix,
)
from .node_timing import FrameClock, StageTimes
from .perception import DepthImageError, DepthProblem, FrameTooSmallError, depth_problem
from .pipeline import SymbolPerception

IMAGE_BUFFER = 2**24
"""Bytes rospy reads from a camera topic's socket at once: more than a frame (640 x 480
colour is 0.9 MB), so that each read takes every message waiting and the subscriber's
queue keeps the newest. With rospy's default of 64 kB a read completes at most one
message, the queue has nothing to drop and the others wait in the socket, each frame
older than the last."""
CAMERA_TRANSPORT = {"buff_size": IMAGE_BUFFER, "tcp_nodelay": True}
"""How the camera topics are read: whole frames, and no Nagle delay of a frame's last
segment."""


MAX_WORKERS = 16
"""The most ``~workers``: more threads than a robot's cores only wait for each other."""


class InputKind(enum.Enum):
    """What the node subscribes to."""

    IMAGES = "images"
    """A colour image, a depth image and the camera info, synchronised by their stamps."""
    CLOUD = "cloud"
    """An organised XYZRGB cloud in the optical frame, and the newest camera info."""


@dataclasses.dataclass(frozen=True)
class NodeConfig:
    """The node's private parameters."""

    templates: str = "data/perception/templates.npz"
    """The templates file `rs_exp.perception.dataset_run` writes."""
    config: str = ""
    """A perception settings file (config/perception.yaml's keys); empty: the defaults."""
    input: InputKind = InputKind.IMAGES
    reference_frame: str = "base_link"
    """The frame properties are judged in (x forward, y left, z up); empty: the camera's
    nominal mounting, without tf."""
    tf_timeout: float = 0.2
    """Wall seconds to wait for the transform at a frame's stamp."""
    sync_slop: float = 0.02
    """Seconds the stamps of colour, depth and info may differ (``~input: images``)."""
    max_age: float = 1.0
    """A frame older than this (seconds of ROS time) when the worker takes it is stale."""
    wait_for_templates: float = 0.0
    """Launched beside training: wait up to this many wall seconds for a templates file
    written after the node started; 0: the file must be there."""
    queue: int = 1
    """Frames kept waiting for the worker, oldest first: 1 keeps only the newest (a live
    camera: perception is never behind); a recorded bag played at the camera's rate keeps
    every frame with as many as it has (each perceived, later than it came)."""
    workers: int = 1
    """Threads perceiving frames at once, each its own frame (the core works without the
    GIL), their symbols published in the order the frames came: 1 perceives one frame at a
    time; 2 on a two-core machine keeps up with a camera whose frames take a core longer
    than its frame period (a Kinect's 30 Hz in the object stage, docs/perception.md)."""


class LatestFrame:
    """A mailbox of `capacity` slots: `put` adds (replacing the oldest waiting item when
    full; with one slot, what is waiting), `take` waits for the oldest."""

    def __init__(self, capacity: int = 1) -> None:
        self._ready = threading.Condition()
        self._items: collections.deque[Any] = collections.deque()
        self._capacity = capacity
        self._closed = False
        self.dropped = 0
        """Items replaced before anyone took them."""

    def put(self, item: Any) -> None:
        with self._ready:
            if len(self._items) >= self._capacity:
                self._items.popleft()
                self.dropped += 1
            self._items.append(item)
            self._ready.notify()

    def take(self, timeout: float | None = None) -> Any:
        """The oldest waiting item (its slot is then empty), or None after `timeout` or
        `close`."""
        with self._ready:
            if not self._items and not self._closed:
                self._ready.wait(timeout)
            return self._items.popleft() if self._items else None

    def close(self) -> None:
        with self._ready:
            self._closed = True
            self._ready.notify_all()


class InOrder:
    """Items of a mailbox perceived by several workers and finished in the order they were
    taken: `take` hands out the oldest item with its ticket (0, 1, ...), ``with
    turn(ticket)`` waits until every earlier ticket's turn has ended. Every ticket taken
    must have its turn, or the later ones wait for ever."""

    def __init__(self, mailbox: LatestFrame) -> None:
        self._mailbox = mailbox
        self._taking = threading.Lock()
        self._turns = threading.Condition()
        self._issued = 0
        self._serving = 0

    def take(self, timeout: float | None = None) -> tuple[int, Any] | None:
        """(ticket, the oldest waiting item), or None after `timeout` or the mailbox's
        `close`."""
        with self._taking:
            item = self._mailbox.take(timeout)
            if item is None:
                return None
            ticket = self._issued
            self._issued += 1
        return ticket, item

    @contextlib.contextmanager
    def turn(self, ticket: int) -> Iterator[None]:
        with self._turns:
            self._turns.wait_for(lambda: self._serving == ticket)
        try:
            yield
        finally:
            with self._turns:
                self._serving += 1
                self._turns.notify_all()


@dataclasses.dataclass
class Outcome:
    """What perceiving one item gave: its symbols' message, or why it has none (one of the
    other fields)."""

    message: Any = None
    concepts: int = 0
    clock: FrameClock | None = None
    error: str | None = None
    """The frame could not be read or perceived (`error_text`)."""
    unreadable: DepthProblem | None = None
    too_small: tuple[tuple[int, ...], FrameTooSmallError] | None = None
    stale_age: float = 0.0
    """Without a message and any other reason: stale, this many seconds old."""


def error_text(error: Exception) -> str:
    """How a frame's error is logged: its message, with its type when unexpected."""
    if isinstance(error, (FrameError, ValueError, RuntimeError)):
        return str(error)
    return f"unexpected {type(error).__name__}: {error}"


@dataclasses.dataclass
class Counters:
    """What became of the frames the node received."""

    received: int = 0
    published: int = 0
    stale: int = 0
    errors: int = 0
    unreadable: int = 0
    """Frames dropped for their depth (`DepthProblem`)."""
    too_small: int = 0
    """Frames dropped for fewer rows or columns than the normals' window (`FrameTooSmallError`)."""


class SymbolPerceptionNode:
    """`SymbolPerception` on a camera's topics (py_trees' shape: configure, `setup`, run)."""

    def __init__(
        self,
        config: NodeConfig,
        perception: SymbolPerception,
        sentence: Callable[[Sequence[Concept]], str],
    ) -> None:
        self.config = config
        self.perception = perception
        self.sentence = sentence
        """Concepts -> the sentence they read as."""
        self.mailbox = LatestFrame(config.queue)
        self.order = InOrder(self.mailbox)
        """The workers take items in the order received and finish them in that order."""
        self.counters = Counters()
        self._info: Any = None
        """The newest camera info (``~input: cloud``)."""
        self._info_lock = threading.Lock()
        self.warned: set[DepthProblem] = set()
        """The depth problems already warned about (once each)."""
        self.warned_sizes: set[tuple[int, int]] = set()
        """The sizes of frames too small already warned about (once each)."""
        self.times = StageTimes()
        """The milliseconds of each frame's stages (`node_timing`)."""

    # -- middleware --------------------------------------------------------------------------
    def setup(self) -> None:
        import message_filters
        import rospy
        import tf2_ros
        from sensor_msgs.msg import CameraInfo, Image, PointCloud2

        from rs_msgs.msg import SymbolicRepresentation

        self.publisher = rospy.Publisher("symbols", SymbolicRepresentation, queue_size=10)
        if self.config.reference_frame:
            self.tf_buffer = tf2_ros.Buffer(cache_time=rospy.Duration(30.0))
            self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        if self.config.input is InputKind.IMAGES:
            topics = [
                message_filters.Subscriber(
                    topic, kind, queue_size=max(2, self.config.queue), **CAMERA_TRANSPORT
                )
                for topic, kind in (
                    ("camera/rgb/image_raw", Image),
                    ("camera/depth/image_raw", Image),
                    ("camera/rgb/camera_info", CameraInfo),
                )
            ]
            self.sync = message_filters.ApproximateTimeSynchronizer(
                topics, queue_size=max(5, self.config.queue), slop=self.config.sync_slop
            )
            self.sync.registerCallback(self._on_images)
        else:
            rospy.Subscriber("camera/rgb/camera_info", CameraInfo, self._on_info, queue_size=1)
            rospy.Subscriber(
                "camera/depth/points",
                PointCloud2,
                self._on_cloud,
                queue_size=self.config.queue,
                buff_size=4 * IMAGE_BUFFER,
                tcp_nodelay=True,
            )
        self.workers = [
            threading.Thread(target=self._work, name=f"symbol_perception_{k}", daemon=True)
            for k in range(self.config.workers)
        ]
        for worker in self.workers:
            worker.start()
        rospy.on_shutdown(self.mailbox.close)

    # -- callbacks: only cache (no perception here) -------------------------------------------
    def _on_images(self, rgb: Any, depth: Any, info: Any) -> None:
        self.counters.received += 1
        self.mailbox.put(("images", rgb, depth, info))

    def _on_info(self, info: Any) -> None:
        with self._info_lock:
            self._info = info

    def _on_cloud(self, cloud: Any) -> None:
        self.counters.received += 1
        with self._info_lock:
            info = self._info
        self.mailbox.put(("cloud", cloud, info))

    # -- the workers --------------------------------------------------------------------------
    def _work(self) -> None:
        import rospy

        while not rospy.is_shutdown():
            taken = self.order.take(timeout=0.5)
            if taken is None:
                continue
            ticket, item = taken
            try:
                outcome = self.perceive(item)
            except Exception as error:  # the node must survive whatever a frame holds
                outcome = Outcome(error=error_text(error))
            with self.order.turn(ticket):
                try:
                    self.finish(outcome)
                except Exception as error:
                    self.counters.errors += 1
                    rospy.logerr("%s: frame dropped: %s", rospy.get_name(), error_text(error))

    def process(self, item: tuple[Any, ...]) -> bool:
        """Perceive one mailbox item and publish its symbols; False if it was stale or its
        depth unreadable."""
        return self.finish(self.perceive(item))

    def perceive(self, item: tuple[Any, ...]) -> Outcome:
        """The work of one mailbox item (any worker, in parallel with the others): its
        symbols as a message, or why it has none. Counting, logging and publishing are
        `finish`'s, in the order the items were received."""
        import rospy

        clock = self.times.frame()
        try:
            frame = self.frame(item)
        except (DepthFrameError, DepthImageError) as error:
            return Outcome(unreadable=error.problem)
        clock.lap("conversion")
        age = (rospy.Time.now() - frame.header.stamp).to_sec()
        clock.add("waiting", 1000.0 * age)
        if age > self.config.max_age:
            return Outcome(stale_age=age)
        problem = depth_problem(frame.depth, self.perception.config)
        if problem is not None:
            return Outcome(unreadable=problem)
        clock.lap("checks")
        camera_pose = self.camera_pose(frame)
        clock.lap("transform")
        try:
            concepts = self.perception.perceive(
                frame.rgb, frame.depth, frame.intrinsics, camera_pose=camera_pose
            )
        except FrameTooSmallError as error:
            return Outcome(too_small=(frame.depth.shape, error))
        clock.lap("perception")
        header = type(frame.header)(
            stamp=frame.header.stamp, frame_id=self.config.reference_frame or frame.header.frame_id
        )
        message = representation_msg(concepts, header, self.sentence(concepts))
        clock.lap("message")
        return Outcome(message=message, concepts=len(concepts), clock=clock)

    def finish(self, outcome: Outcome) -> bool:
        """Publish an item's symbols or count why it has none; True if published."""
        import rospy

        if outcome.error is not None:
            self.counters.errors += 1
            rospy.logerr("%s: frame dropped: %s", rospy.get_name(), outcome.error)
            return False
        if outcome.unreadable is not None:
            return self._unreadable(outcome.unreadable)
        if outcome.too_small is not None:
            return self._too_small(*outcome.too_small)
        if outcome.message is None:
            self.counters.stale += 1
            rospy.logwarn_throttle(
                5.0,
                "%s: dropped a stale frame (%.2f s old, ~max_age %.2f)",
                rospy.get_name(),
                outcome.stale_age,
                self.config.max_age,
            )
            return False
        clock = outcome.clock
        assert clock is not None  # a message has its clock
        clock.lap("order")
        self.publisher.publish(outcome.message)
        clock.lap("publish")
        clock.done()
        self.counters.published += 1
        rospy.logdebug("%s: %d concepts; %s", rospy.get_name(), outcome.concepts, clock.text())
        return True

    def _unreadable(self, problem: DepthProblem) -> bool:
        """Count a frame dropped for its depth; warn the first time of each reason."""
        import rospy

        self.counters.unreadable += 1
        if problem not in self.warned:
            self.warned.add(problem)
            rospy.logwarn(
                "%s: dropped a frame that cannot be read: %s; further such frames are "
                "dropped without a word (counted as unreadable)",
                rospy.get_name(),
                problem.value,
            )
        return False

    def _too_small(self, size: tuple[int, ...], error: FrameTooSmallError) -> bool:
        """Count a frame dropped for its size; warn the first time of each size."""
        import rospy

        self.counters.too_small += 1
        key = (int(size[0]), int(size[1]))
        if key not in self.warned_sizes:
            self.warned_sizes.add(key)
            rospy.logwarn(
                "%s: dropped a frame too small to perceive: %s; further frames of this size are "
                "dropped without a word (counted as too_small)",
                rospy.get_name(),
                error,
            )
        return False

    def frame(self, item: tuple[Any, ...]) -> Frame:
        if item[0] == "images":
            _, rgb, depth, info = item
            return frame_from_images(rgb, depth, info)
        _, cloud, info = item
        return frame_from_cloud(cloud, info)

    def camera_pose(self, frame: Frame) -> np.ndarray | None:
        """The optical frame in the reference frame at the frame's stamp (tf), or None."""
        if not self.config.reference_frame:
            return None
        import rospy
        import tf2_ros

        source = frame.header.frame_id
        if not source:
            raise FrameError(
                "frame has no header.frame_id: cannot look up its pose in "
                f"'{self.config.reference_frame}'"
            )
        # Wait in wall time: a simulator or a replay may hold the clock still while it
        # waits for perception, and tf's own timeout counts ROS time.
        target, stamp = self.config.reference_frame, frame.header.stamp
        deadline = time.monotonic() + self.config.tf_timeout
        while not self.tf_buffer.can_transform(target, source, stamp) and (
            time.monotonic() < deadline and not rospy.is_shutdown()
        ):
            time.sleep(0.005)
        try:
            stamped = self.tf_buffer.lookup_transform(target, source, stamp)
        except (
            tf2_ros.LookupException,
            tf2_ros.ConnectivityException,
            tf2_ros.ExtrapolationException,
        ) as error:
            raise FrameError(
                f"no transform from '{source}' to "
                f"'{self.config.reference_frame}' at "
                f"{frame.header.stamp.to_sec():.3f}: {error}"
            ) from None
        return transform_matrix(stamped.transform)


def wait_for_new_file(path: Path, timeout: float) -> None:
    """Until ``path`` is a file written after now - 1 s, or ``timeout`` wall seconds."""
    import rospy

    started, deadline = time.time(), time.monotonic() + timeout
    while not rospy.is_shutdown() and time.monotonic() < deadline:
        if path.is_file() and path.stat().st_mtime >= started - 1.0:
            return
        time.sleep(0.2)


def read_config(parameters: dict[str, Any], where: str) -> NodeConfig:
    """The node's private parameters as its settings (`rs_msgs.node.start_node` logs them)."""
    return load_config(NodeConfig, parameters, where=where, check=_check)


def _check(key: str, value: Any) -> None:
    if key == "queue" and value < 1:
        raise ValueError("must be at least 1 (1: only the newest frame)")
    if key == "workers" and not 1 <= value <= MAX_WORKERS:
        raise ValueError(f"must be 1 to {MAX_WORKERS} (1: one frame at a time)")


def main(argv: list[str] | None = None) -> int:
    """The node; a bad parameter or settings file is one line in the log, and exit 2."""
    import rospy

    from rs_util.cli import entry_point

    return entry_point("symbol_perception", report=rospy.logfatal)(_main)(argv)


def _main(argv: list[str]) -> None:
    import sys

    import rospy

    from rs_msgs.node import refuse, start_node

    from .config import load_config as load_perception_config

    config = start_node("symbol_perception", read_config, [sys.argv[0], *argv])
    templates = Path(config.templates)
    if config.wait_for_templates > 0:
        wait_for_new_file(templates, config.wait_for_templates)
    if not templates.is_file():
        refuse(
            "symbol_perception",
            f"no templates at {templates.resolve()} (~templates): train them with "
            "`python -m rs_exp.perception.dataset_run`",
        )
    perception = SymbolPerception.load(templates, load_perception_config(config.config or None))
    node = SymbolPerceptionNode(config, perception, sentence_of)
    node.setup()
    # What is loaded now lives as long as the node: out of the collector's sight, so that a
    # full collection walks only what frames allocate (no pauses of every module's objects).
    gc.collect()
    gc.freeze()
    rospy.loginfo(
        "%s: templates of %s from %s; publishing %s",
        rospy.get_name(),
        ", ".join(perception.templates.classes_),
        templates,
        node.publisher.resolved_name,
    )
    rospy.spin()
    node.mailbox.close()
    c = node.counters
    rospy.loginfo(
        "%s: %d frames received, %d published, %d dropped for newer, %d stale, %d unreadable, "
        "%d errors",
        rospy.get_name(),
        c.received,
        c.published,
        node.mailbox.dropped,
        c.stale,
        c.unreadable,
        c.errors,
    )
    rospy.loginfo("%s: stage times: %s", rospy.get_name(), node.times.summary())
