"""The ``symbol_perception`` node under camera-rate input: frames per second it keeps up with.

A master on a free port, the node pinned to one core (``taskset``), and this process on
another core playing colour + depth + camera info at ``--rate`` Hz for ``--seconds``
(dataset failure frames, round robin, stamped when sent; with ``--reference-frame`` also
the camera's static transform, which the node looks up for every frame) while it listens
to ``symbols``:

    .venv/bin/python tools/benchmark_node_load.py [--rate 30] [--seconds 60] [--repeats 3]

Per run it reports the frames sent (and the rate they went out at), the frames answered
and so the processed frames per second (symbols received / seconds), the frames the node
dropped (sent, not answered), the latency from a frame's stamp to its symbols (median,
p95), the node's resident memory after the warm-up and at the end, its CPU seconds over
the measurement (per answered frame: what one free core would take), the node's own
medians of its stages (its log) and the machine's load average; with ``--repeats`` the
median of each figure over the runs, printed and as ``perception.node_*`` metrics rows.
A benchmark, not a test: the figures depend on the machine and what else runs on it.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import re
import tempfile
import threading
import time
from collections.abc import Sequence
from multiprocessing.connection import Connection
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from rs_exp.dataset.errors import DatasetError
from rs_exp.perception.node_graph import (
    Graph,
    cpu_seconds,
    publish_camera_transform,
    resident_mb,
)
from rs_exp.perception.samples import dataset_samples
from rs_exp.results_io import update_metrics
from rs_util.cli import ArgumentParser, entry_point, positive_int

if TYPE_CHECKING:
    from rs_symbol_grounding.perception import Intrinsics

WARM_UP_S = 3.0
"""Seconds of input before the measurement starts (templates loaded, caches warm)."""
CAMERA_FRAME = "camera_rgb_optical_frame"


Frame = tuple[Any, Any, Any]
"""A frame's colour Image, depth Image and CameraInfo messages (genpy's, untyped)."""


def frames(dataset: Path, count: int, stamp_frame: str = CAMERA_FRAME) -> list[Frame]:
    """`count` failure frames as (rgb Image, depth Image, CameraInfo) messages, unstamped."""
    from rs_exp.dataset.messages import depth_image_msg, header, rgb_image_msg
    from rs_msgs.camera import camera_info_msg

    messages = []
    for rgb, depth, k, _, _ in dataset_samples(dataset, "failure", count):
        head = header(0.0, stamp_frame)
        mm = np.where(np.isfinite(depth), np.round(depth * 1000.0), 0).astype("<u2")
        info = IntrinsicsInfo(rgb.shape, k)
        messages.append(
            (rgb_image_msg(rgb, head), depth_image_msg(mm, head), camera_info_msg(info, head))
        )
    return messages


class IntrinsicsInfo:
    """What `camera_info_msg` reads of a camera info, from intrinsics (no distortion)."""

    def __init__(self, shape: tuple[int, ...], k: Intrinsics) -> None:
        self.height, self.width = shape[:2]
        self.distortion_model, self.D = "plumb_bob", [0.0] * 5
        self.K = [k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0]
        self.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
        self.P = [k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0]


def play(
    messages: Sequence[Frame], rate: float, seconds: float, node_pid: int, reference_frame: str
) -> dict[str, Any]:
    """Publish at `rate` Hz; latencies of the symbols of the frames sent after the warm-up."""
    import rospy
    from sensor_msgs.msg import CameraInfo, Image

    from rs_msgs.msg import SymbolicRepresentation

    rospy.init_node("node_load", anonymous=True, disable_signals=True)
    broadcaster = (
        publish_camera_transform(reference_frame, CAMERA_FRAME) if reference_frame else None
    )
    sent: set[float] = set()
    latencies: list[float] = []
    lock = threading.Lock()

    def on_symbols(msg: Any) -> None:
        now = time.time()
        with lock:
            if msg.header.stamp.to_sec() in sent:
                latencies.append(1000.0 * (now - msg.header.stamp.to_sec()))

    rospy.Subscriber(
        "symbols", SymbolicRepresentation, on_symbols, queue_size=100, tcp_nodelay=True
    )
    topics = ("camera/rgb/image_raw", "camera/depth/image_raw", "camera/rgb/camera_info")
    kinds = (Image, Image, CameraInfo)
    publishers = [rospy.Publisher(t, k, queue_size=2) for t, k in zip(topics, kinds, strict=True)]
    _wait_for_node(publishers)
    period, start = 1.0 / rate, time.monotonic()
    rss_start = cpu_start = None
    i = 0
    while time.monotonic() - start < WARM_UP_S + seconds:
        measuring = time.monotonic() - start >= WARM_UP_S
        if measuring and rss_start is None:
            rss_start, cpu_start, measured = resident_mb(node_pid), cpu_seconds(node_pid), i
            began = time.monotonic()
        stamp = rospy.Time.from_sec(time.time())
        for publisher, msg in zip(publishers, messages[i % len(messages)], strict=True):
            msg.header.stamp = stamp
            publisher.publish(msg)
        if measuring:
            with lock:
                sent.add(stamp.to_sec())
        i += 1
        time.sleep(max(0.0, start + i * period - time.monotonic()))
    assert rss_start is not None and cpu_start is not None  # measured after the warm-up
    sending = time.monotonic() - began
    cpu = cpu_seconds(node_pid) - cpu_start
    time.sleep(1.0)  # the last frames' symbols
    rss_end = resident_mb(node_pid)
    with lock:
        answered = list(latencies)
    del broadcaster
    return {
        "sent": len(sent),
        "send_rate_hz": (i - measured) / sending,
        "processed": len(answered),
        "processed_fps": len(answered) / seconds,
        "dropped": len(sent) - len(answered),
        "latency_median_ms": float(np.median(answered)) if answered else float("nan"),
        "latency_p95_ms": float(np.percentile(answered, 95)) if answered else float("nan"),
        "rss_start_mb": rss_start,
        "rss_end_mb": rss_end,
        "rss_growth": rss_end / rss_start - 1.0,
        "cpu_s": cpu,
        "cpu_ms_per_frame": 1000.0 * cpu / len(answered) if answered else float("nan"),
    }


def _wait_for_node(publishers: Sequence[Any], timeout: float = 120.0) -> None:
    deadline = time.monotonic() + timeout
    while any(p.get_num_connections() == 0 for p in publishers):
        if time.monotonic() > deadline:
            raise SystemExit("benchmark_node_load: symbol_perception did not subscribe")
        time.sleep(0.1)
    time.sleep(2.0)  # the node has loaded its templates once it subscribed; let it settle


def node_report(log: str) -> dict[str, str]:
    """The node's closing lines: its counters and its stage medians."""
    found = {}
    for key, pattern in (("counters", r"\d+ frames received.*"), ("stages", r"stage times: (.*)")):
        match = re.findall(pattern, log)
        found[key] = (match[-1] if match else "(not in the node's log)").strip()
    return found


def run_once(args: argparse.Namespace, messages: Sequence[Frame]) -> dict[str, Any]:
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="node_load_") as folder:
        graph = Graph(Path(folder), args.templates.resolve(), args.core, args.reference_frame)
        try:
            result = play(messages, args.rate, args.seconds, graph.node.pid, args.reference_frame)
            result.update(node_report(graph.stop_node()))
        finally:
            graph.close()
    result["load"] = max(load_before, os.getloadavg()[0])
    return result


def run_in_child(args: argparse.Namespace, messages: Sequence[Frame]) -> dict[str, Any]:
    """`run_once` in a forked process: rospy joins one master once per process, and each
    run has a master of its own."""
    context = multiprocessing.get_context("fork")
    receiver, sender = context.Pipe(duplex=False)
    process = context.Process(target=_child, args=(args, messages, sender), daemon=True)
    process.start()
    sender.close()
    try:
        result = receiver.recv() if receiver.poll(args.seconds + 600.0) else None
    except EOFError:
        result = None
    process.join(30.0)
    if not isinstance(result, dict):
        raise SystemExit(f"benchmark_node_load: {result or 'a run ended without a result'}")
    return result


def _child(args: argparse.Namespace, messages: Sequence[Frame], sender: Connection) -> None:
    try:
        sender.send(run_once(args, messages))
    except SystemExit as error:
        sender.send(str(error).removeprefix("benchmark_node_load: "))
    except Exception as error:  # the parent reports it in one line
        sender.send(f"{type(error).__name__}: {error}")


def line(result: dict[str, Any], args: argparse.Namespace) -> str:
    return (
        f"{args.rate:.0f} Hz for {args.seconds:.0f} s into symbol_perception on core "
        f"{args.core} (load {result['load']:.1f}): sent {result['sent']:.0f} "
        f"({result['send_rate_hz']:.1f} Hz), processed {result['processed']:.0f} "
        f"({result['processed_fps']:.1f} fps), dropped {result['dropped']:.0f}; latency "
        f"median {result['latency_median_ms']:.0f} ms, p95 {result['latency_p95_ms']:.0f} ms; "
        f"RSS {result['rss_start_mb']:.0f} MB at start, {result['rss_end_mb']:.0f} MB at end "
        f"({100 * result['rss_growth']:+.1f} %); node CPU {result['cpu_s']:.1f} s, "
        f"{result['cpu_ms_per_frame']:.1f} ms per processed frame "
        f"({1000.0 / result['cpu_ms_per_frame']:.1f} frames per CPU second)"
    )


METRICS = (
    ("processed_fps", "perception.node_fps", "fps", 1),
    ("dropped", "perception.node_dropped", "frames", 0),
    ("latency_median_ms", "perception.node_latency_median_ms", "ms", 0),
    ("latency_p95_ms", "perception.node_latency_p95_ms", "ms", 0),
    ("rss_start_mb", "perception.node_rss_start_mb", "MB", 0),
    ("rss_end_mb", "perception.node_rss_end_mb", "MB", 0),
    ("rss_growth", "perception.node_rss_growth", "fraction", 3),
    ("cpu_ms_per_frame", "perception.node_cpu_ms_per_frame", "ms", 1),
    ("load", "perception.node_load", "load average", 1),
)
"""The metrics rows: the median over the runs of each figure."""


@entry_point("benchmark_node_load", DatasetError)
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="benchmark_node_load", description=__doc__.splitlines()[0])
    parser.add_argument("--dataset", type=Path, default=Path("data/dataset"))
    parser.add_argument("--templates", type=Path, default=Path("data/perception/templates.npz"))
    parser.add_argument("--rate", type=float, default=30.0)
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--repeats", type=positive_int, default=1, help="runs; medians of them")
    parser.add_argument("--frames", type=positive_int, default=60, help="distinct frames played")
    parser.add_argument("--core", type=int, default=0, help="the core the node is pinned to")
    parser.add_argument(
        "--reference-frame",
        default="base_link",
        help="the node's ~reference_frame, published as the camera's static transform "
        "(empty: no tf, the nominal mounting)",
    )
    parser.add_argument("--metrics", type=Path, default=Path("results/metrics.csv"))
    args = parser.parse_args(argv)
    if not (args.rate > 0 and args.seconds > 0):
        parser.error(f"--rate and --seconds must be above 0, not {args.rate}, {args.seconds}")
    if not args.templates.is_file():
        parser.error(
            f"no templates at {args.templates} (--templates): train them with "
            "`python -m rs_exp.perception.dataset_run`"
        )
    cores = sorted(os.sched_getaffinity(0))
    if args.core not in cores:
        parser.error(f"--core {args.core} is not one of this process's cores {cores}")
    others = [c for c in cores if c != args.core] or cores
    os.sched_setaffinity(0, set(others))
    messages = frames(args.dataset, args.frames)
    results = []
    for _ in range(args.repeats):
        results.append(run_in_child(args, messages))
        print(line(results[-1], args), flush=True)
        print(f"  node: {results[-1]['counters']}; stages {results[-1]['stages']}", flush=True)
    median = {k: float(np.median([r[k] for r in results])) for k in results[0] if k in _NUMBERS}
    if len(results) > 1:
        print(f"median of {len(results)} runs: " + line(median, args))
    update_metrics(
        args.metrics,
        [(name, f"{median[key]:.{digits}f}", unit) for key, name, unit, digits in METRICS]
        + [("perception.node_runs", str(len(results)), "runs")],
    )
    return 0


_NUMBERS = {
    "sent",
    "send_rate_hz",
    "processed",
    "processed_fps",
    "dropped",
    "latency_median_ms",
    "latency_p95_ms",
    "rss_start_mb",
    "rss_end_mb",
    "rss_growth",
    "cpu_s",
    "cpu_ms_per_frame",
    "load",
}
