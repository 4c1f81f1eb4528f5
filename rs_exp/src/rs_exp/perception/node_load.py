"""The ``symbol_perception`` node under camera-rate input: frames per second it keeps up with.

A master on a free port, the node pinned to one core (``taskset``), and this process on
another core playing colour + depth + camera info at ``--rate`` Hz for ``--seconds``
(dataset failure frames, round robin, stamped when sent) while it listens to ``symbols``:

    .venv/bin/python tools/benchmark_node_load.py [--rate 30] [--seconds 60] [--core 0]

It reports the processed frames per second (symbols received / seconds), the frames the
node dropped (sent, not answered), the latency from a frame's stamp to its symbols (median,
p95), and the node's resident memory after the warm-up and at the end. A benchmark, not a
test: the figures depend on the machine and what else runs on it.
"""

from __future__ import annotations

import argparse
import os
import socket
import subprocess
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

from rs_exp.perception.samples import dataset_samples

WARM_UP_S = 3.0
"""Seconds of input before the measurement starts (templates loaded, caches warm)."""


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def resident_mb(pid: int) -> float:
    """VmRSS of a process, MB."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    return float("nan")


class Graph:
    """A master and the node in their own ROS home, ended by `close`."""

    def __init__(self, folder: Path, templates: Path, core: int) -> None:
        port = free_port()
        self.env = {
            **os.environ,
            "ROS_MASTER_URI": f"http://127.0.0.1:{port}",
            "ROS_HOME": str(folder),
            "ROS_LOG_DIR": str(folder / "log"),
        }
        os.environ.update(ROS_MASTER_URI=self.env["ROS_MASTER_URI"], ROS_HOME=str(folder))
        self.processes = [self._spawn(["rosmaster", "--core", "-p", str(port)], folder, "master")]
        self._wait_for_master()
        node = ["rosrun", "rs_symbol_grounding", "symbol_perception", f"_templates:={templates}"]
        node += ['_reference_frame:=""', "_input:=images"]
        self.node = self._spawn(["taskset", "-c", str(core), *node], folder, "node")
        self.processes.append(self.node)

    def _spawn(self, command: list[str], folder: Path, name: str) -> subprocess.Popen:
        log = (folder / f"{name}.log").open("w")
        return subprocess.Popen(
            command, env=self.env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True
        )

    def _wait_for_master(self) -> None:
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline:
            if not subprocess.run(
                ["rosparam", "list"], env=self.env, capture_output=True
            ).returncode:
                return
            time.sleep(0.2)
        raise SystemExit("benchmark_node_load: the ROS master did not start")

    def close(self) -> None:
        for process in reversed(self.processes):
            process.terminate()
            try:
                process.wait(10.0)
            except subprocess.TimeoutExpired:
                process.kill()


def frames(dataset: Path, count: int, stamp_frame: str = "camera_rgb_optical_frame"):
    """`count` failure frames as (rgb Image, depth Image, CameraInfo) messages, unstamped."""
    from rs_exp.dataset.messages import camera_info_msg, depth_image_msg, header, rgb_image_msg

    messages = []
    for rgb, depth, k, _, _ in dataset_samples(dataset, "failure", count):
        head = header(0.0, stamp_frame)
        mm = np.where(np.isfinite(depth), np.round(depth * 1000.0), 0).astype("<u2")
        info = _Info(rgb.shape, k)
        messages.append(
            (rgb_image_msg(rgb, head), depth_image_msg(mm, head), camera_info_msg(info, head))
        )
    return messages


class _Info:
    """What `camera_info_msg` reads of a camera info, from intrinsics."""

    def __init__(self, shape, k) -> None:
        self.height, self.width = shape[:2]
        self.distortion_model, self.D = "plumb_bob", [0.0] * 5
        self.K = [k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0]
        self.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
        self.P = [k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0]


def play(messages, rate: float, seconds: float, node_pid: int) -> dict:
    """Publish at `rate` Hz; latencies of the symbols of the frames sent after the warm-up."""
    import rospy
    from sensor_msgs.msg import CameraInfo, Image

    from rs_msgs.msg import SymbolicRepresentation

    rospy.init_node("node_load", anonymous=True, disable_signals=True)
    sent: dict[float, float] = {}
    latencies: list[float] = []
    lock = threading.Lock()

    def on_symbols(msg) -> None:
        now = time.time()
        with lock:
            if msg.header.stamp.to_sec() in sent:
                latencies.append(1000.0 * (now - msg.header.stamp.to_sec()))

    rospy.Subscriber("symbols", SymbolicRepresentation, on_symbols, queue_size=100)
    topics = ("camera/rgb/image_raw", "camera/depth/image_raw", "camera/rgb/camera_info")
    kinds = (Image, Image, CameraInfo)
    publishers = [rospy.Publisher(t, k, queue_size=2) for t, k in zip(topics, kinds, strict=True)]
    _wait_for_node(publishers)
    period, start = 1.0 / rate, time.monotonic()
    rss_start = None
    i = 0
    while time.monotonic() - start < WARM_UP_S + seconds:
        measuring = time.monotonic() - start >= WARM_UP_S
        if measuring and rss_start is None:
            rss_start = resident_mb(node_pid)
        stamp = rospy.Time.from_sec(time.time())
        for publisher, msg in zip(publishers, messages[i % len(messages)], strict=True):
            msg.header.stamp = stamp
            publisher.publish(msg)
        if measuring:
            with lock:
                sent[stamp.to_sec()] = time.monotonic()
        i += 1
        time.sleep(max(0.0, start + i * period - time.monotonic()))
    time.sleep(1.0)  # the last frames' symbols
    rss_end = resident_mb(node_pid)
    with lock:
        answered = list(latencies)
    return {
        "sent": len(sent),
        "processed": len(answered),
        "processed_fps": len(answered) / seconds,
        "dropped": len(sent) - len(answered),
        "latency_median_ms": float(np.median(answered)) if answered else float("nan"),
        "latency_p95_ms": float(np.percentile(answered, 95)) if answered else float("nan"),
        "rss_start_mb": rss_start,
        "rss_end_mb": rss_end,
    }


def _wait_for_node(publishers, timeout: float = 120.0) -> None:
    deadline = time.monotonic() + timeout
    while any(p.get_num_connections() == 0 for p in publishers):
        if time.monotonic() > deadline:
            raise SystemExit("benchmark_node_load: symbol_perception did not subscribe")
        time.sleep(0.1)
    time.sleep(2.0)  # the node has loaded its templates once it subscribed; let it settle


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dataset", type=Path, default=Path("data/dataset"))
    parser.add_argument("--templates", type=Path, default=Path("data/perception/templates.npz"))
    parser.add_argument("--rate", type=float, default=30.0)
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--frames", type=int, default=60, help="distinct failure frames played")
    parser.add_argument("--core", type=int, default=0, help="the core the node is pinned to")
    args = parser.parse_args(argv)
    cores = sorted(os.sched_getaffinity(0))
    others = [c for c in cores if c != args.core] or cores
    os.sched_setaffinity(0, set(others))
    messages = frames(args.dataset, args.frames)
    with tempfile.TemporaryDirectory(prefix="node_load_") as folder:
        graph = Graph(Path(folder), args.templates.resolve(), args.core)
        try:
            result = play(messages, args.rate, args.seconds, graph.node.pid)
        finally:
            graph.close()
    print(
        f"{args.rate:.0f} Hz for {args.seconds:.0f} s into symbol_perception on core {args.core}: "
        f"sent {result['sent']}, processed {result['processed']} "
        f"({result['processed_fps']:.1f} fps), dropped {result['dropped']}; latency median "
        f"{result['latency_median_ms']:.0f} ms, p95 {result['latency_p95_ms']:.0f} ms; "
        f"RSS {result['rss_start_mb']:.0f} MB at start, {result['rss_end_mb']:.0f} MB at end"
    )
    return 0
