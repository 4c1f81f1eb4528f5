"""The ``symbol_perception`` node on a real camera's bag played at its rate: what it keeps up
with, and its CPU per frame.

    nice -n 10 .venv/bin/python tools/benchmark_real_camera.py [--repeat 7] [--repeats 3] \
        [--workers 1,2]

The bag is mOSD's organised test frames (`camera_bag`, 30 Hz, ``--repeat`` times over), the
templates those of ``rs_exp/test/data/mosd_lessons.yaml`` (`teach`), the node's profile
``config/kinect.yaml``. Each run starts a master and the node (pinned to ``--core``,
`node_graph.Graph`), waits until the node has subscribed, plays the bag with ``rosbag play``
(on the other core) and listens to ``symbols`` and to the camera info (when each frame went
out). Two modes of the node:

- ``queue 1`` (a live camera): the newest frame only; figures: symbols per second while the
  bag plays, against the rate the frames went out at, and the frames dropped;
- ``queue all`` (``~queue`` as large as the bag): every frame perceived in order; figures:
  symbols per second from the first frame out to the last symbols (the node's throughput
  when it never idles), and that none is lost.

Each mode runs with each of ``--workers`` (the node's ``~workers``): with one the node is
pinned to ``--core`` and the player to the other, with more the node and the player share
both cores (the node's workers perceive frames at once).

Per run the node's CPU milliseconds per published frame (its process, all threads, /proc)
and its own closing lines (stage medians, worker CPU); with ``--repeats`` the median of each
figure. A benchmark, not a test: the figures depend on the machine and its load.
"""

from __future__ import annotations

import argparse
import dataclasses
import multiprocessing
import os
import statistics
import subprocess
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

from rs_exp.perception import camera_bag, teach
from rs_exp.perception.node_graph import Graph, cpu_seconds
from rs_exp.perception.node_load import node_report
from rs_exp.perception.real_depth import load_split
from rs_util.cli import ArgumentParser, entry_point, positive_int
from rs_util.files import package_path

LESSONS = ("rs_exp", "test", "data", "mosd_lessons.yaml")
QUIET = 5.0
"""Seconds without symbols after the bag's end that end a run."""
MODES = {"queue 1": 1, "queue all": 0}
"""The node's ``~queue`` per mode; 0: as many as the bag has frames."""


@dataclasses.dataclass
class Run:
    mode: str
    workers: int
    sent: int
    send_rate_hz: float
    published: int
    symbols_per_s: float
    cpu_ms_per_frame: float
    cores: float
    """The node's CPU seconds per second of the run's window: how many cores it had (at
    most 1 with one worker); with ``queue all`` symbols/s = cores x 1000 / CPU ms."""
    load: float
    counters: str
    stages: str

    def line(self) -> str:
        return (
            f"{self.mode}, workers {self.workers}: sent {self.sent} at "
            f"{self.send_rate_hz:.1f} Hz, published {self.published} "
            f"({self.sent - self.published} dropped), "
            f"{self.symbols_per_s:.1f} symbols/s, {self.cpu_ms_per_frame:.1f} CPU ms per "
            f"published frame on {self.cores:.2f} cores, load {self.load:.1f}"
        )


def listen_and_play(
    bag: Path, frames: int, node_pid: int, queue_all: bool, cores: set[int]
) -> dict[str, Any]:
    """In a process of its own (rospy joins one master once): play the bag, time the frames
    going out and the symbols coming in."""
    import rospy
    from sensor_msgs.msg import CameraInfo

    from rs_msgs.msg import SymbolicRepresentation

    rospy.init_node("bag_load", anonymous=True, disable_signals=True)
    lock = threading.Lock()
    out: list[float] = []
    symbols: list[float] = []

    def on_info(_: Any) -> None:
        with lock:
            out.append(time.monotonic())

    def on_symbols(_: Any) -> None:
        with lock:
            symbols.append(time.monotonic())

    rospy.Subscriber("camera/rgb/camera_info", CameraInfo, on_info, queue_size=1000)
    rospy.Subscriber("symbols", SymbolicRepresentation, on_symbols, queue_size=1000)
    deadline = time.monotonic() + 120.0
    while time.monotonic() < deadline:
        _, subscribers, _ = rospy.get_master().getSystemState()[2]
        if any(t == "/camera/rgb/image_raw" and "/symbol_perception" in n for t, n in subscribers):
            break
        time.sleep(0.2)
    time.sleep(2.0)  # templates loaded once subscribed; let it settle
    cpu_start = cpu_seconds(node_pid)
    player = ["rosbag", "play", "--clock", "-q", "--wait-for-subscribers", "-d", "1", str(bag)]
    # rosbag play drops the oldest of more than --queue messages waiting for a subscriber
    # (default 100): a node behind by more loses frames before it hears them.
    player += [f"--queue={max(100, frames)}"]
    subprocess.run(  # on `cores`; once each topic is connected, and a second more
        player,
        check=True,
        stdout=subprocess.DEVNULL,
        preexec_fn=lambda: os.sched_setaffinity(0, cores),
    )
    # Until every frame is answered (queue all), or no symbols came for QUIET seconds.
    while True:
        with lock:
            done = len(symbols) >= frames
            last = max([*symbols[-1:], *out[-1:]])
        if done or time.monotonic() - last > QUIET:
            break
        time.sleep(0.1)
    time.sleep(0.5)
    cpu = cpu_seconds(node_pid) - cpu_start
    with lock:
        sent, answered = list(out), list(symbols)
    window = (
        (answered[-1] if queue_all else sent[-1]) - sent[0] if sent and answered else float("nan")
    )
    return {
        "sent": len(sent),
        "send_rate_hz": (len(sent) - 1) / (sent[-1] - sent[0]) if len(sent) > 1 else float("nan"),
        "published": len(answered),
        "symbols_per_s": len(answered) / window if window > 0 else float("nan"),
        "cpu_ms_per_frame": 1000.0 * cpu / len(answered) if answered else float("nan"),
        "cores": cpu / window if window > 0 else float("nan"),
    }


def _child(bag: Path, frames: int, pid: int, queue_all: bool, cores: set[int], sender: Any) -> None:
    sender.send(listen_and_play(bag, frames, pid, queue_all, cores))


def run_once(mode: str, workers: int, bag: Path, frames: int, templates: Path, core: int) -> Run:
    load = os.getloadavg()[0]
    queue = MODES[mode] or frames
    parameters = [
        f"_config:={package_path(*teach.PROFILE)}",
        f"_queue:={queue}",
        f"_workers:={workers}",
    ]
    # One worker: the node on its core, the player on the other; more: both share both.
    node_cores, player_cores = (str(core), {1 - core}) if workers == 1 else ("0,1", {0, 1})
    if queue > 1:  # a frame waits up to the bag's length (its clock) to be perceived
        parameters.append("_max_age:=1000000.0")
    with tempfile.TemporaryDirectory(prefix="bag_load_") as folder:
        graph = Graph(Path(folder), templates, node_cores, "", parameters, sim_time=True)
        try:
            context = multiprocessing.get_context("fork")
            receiver, sender = context.Pipe(duplex=False)
            args = (bag, frames, graph.node.pid, MODES[mode] == 0, player_cores, sender)
            process = context.Process(target=_child, args=args, daemon=True)
            process.start()
            sender.close()
            result = receiver.recv() if receiver.poll(900.0) else None
            process.join(10.0)
            report = node_report(graph.stop_node())
        finally:
            graph.close()
    if result is None:
        raise SystemExit(f"benchmark_real_camera: the {mode} run gave no figures")
    load = max(load, os.getloadavg()[0])
    return Run(
        mode, workers, load=load, counters=report["counters"], stages=report["stages"], **result
    )


def worker_counts(text: str) -> tuple[int, ...]:
    """``1,2`` as (1, 2): each a count of workers, 1 or more."""
    counts = tuple(int(part) if part.strip().isdigit() else 0 for part in text.split(","))
    if not all(counts):
        raise argparse.ArgumentTypeError(f"not counts of workers of 1 or more: {text!r}")
    return counts


def main(argv: list[str] | None = None) -> int:
    return entry_point("benchmark_real_camera")(_main)(argv)


def _main(argv: list[str]) -> None:
    parser = ArgumentParser(prog="benchmark_real_camera", description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", default="data/mOSD", help="the mOSD folder")
    parser.add_argument("--repeat", type=positive_int, default=7, help="times over the frames")
    parser.add_argument("--repeats", type=positive_int, default=3, help="runs per mode")
    parser.add_argument("--rate", type=float, default=camera_bag.KINECT_RATE)
    parser.add_argument("--core", type=int, default=0, choices=(0, 1), help="the node's core")
    parser.add_argument(
        "--workers", type=worker_counts, default=(1, 2), help="the node's ~workers, e.g. 1,2"
    )
    args = parser.parse_args(argv)
    frames, skipped = load_split(args.data, "test")
    with tempfile.TemporaryDirectory(prefix="benchmark_real_camera_") as folder:
        bag, templates = Path(folder) / "camera.bag", Path(folder) / "taught.npz"
        stamps = camera_bag.write_camera_bag(frames, bag, args.rate, args.repeat)
        lessons = teach.load_lessons(package_path(*LESSONS), teach.ontology(), args.data)
        teach.teach(lessons, teach.taught_config(package_path(*teach.PROFILE))).save(templates)
        print(
            f"benchmark_real_camera: {len(stamps)} frames ({len(frames)} mOSD test frames, "
            f"{', '.join(skipped)} unorganised, x{args.repeat}) at {args.rate:g} Hz"
        )
        runs: dict[tuple[str, int], list[Run]] = {(m, w): [] for w in args.workers for m in MODES}
        for _ in range(args.repeats):
            for mode, workers in runs:
                run = run_once(mode, workers, bag, len(stamps), templates, args.core)
                runs[mode, workers].append(run)
                print(f"  {run.line()}\n    node: {run.counters}\n    stages: {run.stages}")
    for (mode, workers), done in runs.items():
        median = {
            f: statistics.median(getattr(r, f) for r in done)
            for f in (
                "send_rate_hz",
                "published",
                "symbols_per_s",
                "cpu_ms_per_frame",
                "cores",
                "load",
            )
        }
        m = median
        print(
            f"median of {len(done)}, {mode}, workers {workers}: sent {done[0].sent} at "
            f"{m['send_rate_hz']:.1f} Hz, "
            f"published {m['published']:g}, {m['symbols_per_s']:.1f} symbols/s, "
            f"{m['cpu_ms_per_frame']:.1f} CPU ms per published frame on {m['cores']:.2f} "
            f"cores, load {m['load']:.1f}"
        )
