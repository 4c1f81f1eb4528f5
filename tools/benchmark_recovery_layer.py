#!/usr/bin/python3
"""Benchmark: what the recovery layer adds to a goal that does not fail, and how long a
decision takes with 10,000 stored experiences.

Overhead: a ROS master, a server that succeeds every goal at once (in this process) and
the ``recovery_layer`` node in front of it; ``--goals`` goals (default 300) go to the
server directly and through the layer in turn, and the median of each is printed with
their difference, the layer's per-goal overhead (target: at most 5 ms). The client pauses
``--pause`` seconds (0.1) after each goal, then the same goals run again back to back:
an actionlib server lists every goal in each of its status messages for 5 s after the
goal ends (``status_list_timeout``), so back to back (about 100 goals a second) each
status message of the direct server and of the layer lists hundreds of goals, and the
layer, a server and a client, handles them twice. Needs ``source devel/setup.bash``.

Decision: ``--experiences`` (default 10,000) experiences over five status texts in an
SQLite store, replayed into the ground-truth recoverer (the restart's cost, printed), then
``--decisions`` decisions (default 1000) of the layer's core (the failure context, the
recoverer's choice, the attempt), the median printed. Records
``recovery_layer.overhead_ms`` (with the pause), ``recovery_layer.overhead_back_to_back_ms``
and ``recovery_layer.decision_ms`` in the metrics CSV.

Usage: ``tools/benchmark_recovery_layer.py [--goals 300] [--pause 0.1] [--experiences 10000]
[--decisions 1000] [--skip-ros] [--metrics results/metrics.csv]``
"""

from __future__ import annotations

import os
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
for _package in ("en_behavior", "rs_behavior_recovery", "rs_util", "rs_exp"):
    if str(ROOT / _package / "src") not in sys.path:
        sys.path.append(str(ROOT / _package / "src"))

from en_behavior.clock import FakeClock  # noqa: E402
from en_behavior.experience import Experience  # noqa: E402
from en_behavior.failure_handling import FailureHandler  # noqa: E402
from en_behavior.recovery_layer.core import GoalOutcome, RecoveryLayer, ServerReply  # noqa: E402
from en_behavior.recovery_layer.recoveries import parse_recoveries  # noqa: E402
from en_behavior.storage import Record, SqlExperienceStore, replay  # noqa: E402
from rs_behavior_recovery.registry import create  # noqa: E402
from rs_util.cli import (  # noqa: E402
    ArgumentParser,
    entry_point,
    non_negative_float,
    positive_int,
)

TARGET_MS = 5.0
STATUS_LIST_TIMEOUT = 5.0
"""Seconds an actionlib server keeps an ended goal in its status messages (its default)."""
TEXTS = (
    "the door is closed",
    "a person is in the way",
    "a box blocks the way",
    "the planner timed out",
    "no path",
)
NAMES = ("wait", "open_door", "ask", "push", "horn")
RECOVERIES = parse_recoveries(
    {"recoveries": [{"name": name, "retry": {"delay": 0.0}} for name in NAMES]}
)
BEHAVIOUR = "/rita/move_base"


def experience(n: int) -> Experience:
    text, solution = TEXTS[n % len(TEXTS)], NAMES[(n // len(TEXTS)) % len(NAMES)]
    seconds = 1.0 + n % 3
    return Experience(
        attempt=n + 1,
        behaviour=BEHAVIOUR,
        parameters={},
        observation="",
        state=f"aborted: {text}",
        solution=solution,
        technique="halt_and_resume",
        success=True,
        duration=seconds,
        d_o=seconds,
        d_a=0.0,
        reward=1.0 / seconds,
        stamp=float(n),
    )


def decision_times(folder: Path, experiences: int, decisions: int) -> tuple[float, float]:
    """(seconds to replay ``experiences`` from SQLite, median ms of a decision)."""
    with SqlExperienceStore(folder / "experience.db", robot="benchmark") as store:
        store.add_records(Record("benchmark", experience(n)) for n in range(experiences))
        recoverer = create("ground_truth", random_state=0)
        start = time.perf_counter()
        replayed = replay(store, recoverer, behaviour=BEHAVIOUR)
        replay_seconds = time.perf_counter() - start
        assert replayed == experiences
        clock = FakeClock()
        handler = FailureHandler(recoverer, store=store, max_attempts=3)
        layer = RecoveryLayer(BEHAVIOUR, RECOVERIES, handler, clock)
        times = []
        for n in range(decisions):
            reply = ServerReply(GoalOutcome.ABORTED, TEXTS[n % len(TEXTS)])
            start = time.perf_counter()
            attempt = layer.decide(reply, clock.advance(1.0))
            times.append((time.perf_counter() - start) * 1e3)
            assert attempt is not None
    return replay_seconds, statistics.median(times)


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def overhead(
    folder: Path, goals: int, pauses: tuple[float, ...]
) -> dict[float, tuple[float, float]]:
    """Median ms of a goal sent directly and through the layer, by the client's pause after
    each goal (the paces one after the other, ``STATUS_LIST_TIMEOUT`` apart)."""
    port = free_port()
    os.environ.update(ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_LOG_DIR=str(folder / "log"))
    recoveries = folder / "recoveries.yaml"
    recoveries.write_text("recoveries:\n  - name: wait\n    retry: {delay: 0.1}\n")
    log = (folder / "processes.log").open("w")
    processes = [subprocess.Popen(["rosmaster", "--core", "-p", str(port)], stdout=log, stderr=log)]
    try:
        import actionlib
        import rospy
        from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

        time.sleep(1.0)
        rospy.init_node("benchmark_recovery_layer")
        server = actionlib.SimpleActionServer(
            "/bench/server", MoveBaseAction, lambda goal: server.set_succeeded(), auto_start=False
        )
        server.start()
        processes.append(
            subprocess.Popen(
                [
                    "rosrun",
                    "en_behavior",
                    "recovery_layer",
                    "__name:=recovery_layer",
                    "_action:=/bench/layer",
                    "_server:=/bench/server",
                    "_type:=move_base_msgs/MoveBaseAction",
                    f"_recoveries:={recoveries}",
                ],
                stdout=log,
                stderr=log,
            )
        )
        clients = {
            name: actionlib.SimpleActionClient(f"/bench/{name}", MoveBaseAction)
            for name in ("server", "layer")
        }
        for name, client in clients.items():
            if not client.wait_for_server(rospy.Duration(60.0)):
                tail = (folder / "processes.log").read_text()[-2000:]
                raise SystemExit(f"benchmark_recovery_layer: no /bench/{name}:\n{tail}")
        goal = MoveBaseGoal()
        goal.target_pose.pose.orientation.w = 1.0
        medians = {}
        for pace, pause in enumerate(pauses):
            if pace:
                time.sleep(STATUS_LIST_TIMEOUT)  # the goals of the last pace leave the lists
            times: dict[str, list[float]] = {name: [] for name in clients}
            for n in range(goals + 20):  # the first 20 of each warm up
                for name, client in clients.items():
                    done = threading.Event()
                    start = time.perf_counter()
                    client.send_goal(goal, done_cb=lambda state, result, done=done: done.set())
                    if not done.wait(10.0):
                        raise SystemExit(f"benchmark_recovery_layer: a goal to /bench/{name} hangs")
                    if n >= 20:
                        times[name].append((time.perf_counter() - start) * 1e3)
                    time.sleep(pause)
            medians[pause] = statistics.median(times["server"]), statistics.median(times["layer"])
        return medians
    finally:
        for process in reversed(processes):
            process.terminate()
            process.wait(10)
        if "rospy" in sys.modules:
            sys.modules["rospy"].signal_shutdown("done")  # its threads would keep us alive


@entry_point("benchmark_recovery_layer")
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="benchmark_recovery_layer", description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--goals", type=positive_int, default=300, help="timed goals each way (300)"
    )
    parser.add_argument(
        "--pause",
        type=non_negative_float,
        default=0.1,
        help="seconds the client waits after each goal (0.1); back to back follows",
    )
    parser.add_argument(
        "--experiences", type=positive_int, default=10000, help="stored experiences (10000)"
    )
    parser.add_argument(
        "--decisions", type=positive_int, default=1000, help="timed decisions (1000)"
    )
    parser.add_argument("--skip-ros", action="store_true", help="only the decision time (no ROS)")
    parser.add_argument(
        "--metrics",
        type=Path,
        default=ROOT / "results" / "metrics.csv",
        help="metrics CSV to update (default results/metrics.csv)",
    )
    args = parser.parse_args(argv)
    metrics = []
    with tempfile.TemporaryDirectory(prefix="rs_layer_bench_") as folder:
        replay_seconds, decision = decision_times(Path(folder), args.experiences, args.decisions)
        print(f"replaying {args.experiences} stored experiences: {replay_seconds:.2f} s")
        print(
            f"recovery_layer.decision_ms = {decision:.3f} ms median over {args.decisions} "
            f"decisions with {args.experiences} experiences learned"
        )
        metrics.append(("recovery_layer.decision_ms", f"{decision:.3f}", "ms"))
        if not args.skip_ros:
            paces = (args.pause, 0.0) if args.pause else (0.0,)
            medians = overhead(Path(folder), args.goals, paces)
            for pause, (direct, layered) in medians.items():
                added = layered - direct
                pace = f"{pause:g} s after each goal" if pause else "back to back"
                print(
                    f"a goal directly: {direct:.2f} ms median; through the layer: "
                    f"{layered:.2f} ms (over {args.goals} goals each, {pace})"
                )
                name = "overhead_ms" if pause == args.pause else "overhead_back_to_back_ms"
                verdict = "within" if added <= TARGET_MS else "ABOVE"
                target = f" ({verdict} the {TARGET_MS:g} ms target)" if pause else ""
                print(f"recovery_layer.{name} = {added:.2f} ms per goal{target}")
                metrics.append((f"recovery_layer.{name}", f"{added:.2f}", "ms"))
    from rs_exp.results_io import update_metrics

    update_metrics(args.metrics, metrics)
    return 0


if __name__ == "__main__":
    sys.exit(main())
