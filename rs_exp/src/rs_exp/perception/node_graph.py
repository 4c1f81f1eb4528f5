"""A ROS master and the ``symbol_perception`` node in a folder of their own, for the load
benchmark (`node_load`): started on a free port, the node pinned to one core, and what the
node's process uses (resident memory, CPU seconds) read from /proc, and the camera's
static transform the node looks up."""

from __future__ import annotations

import os
import signal
import subprocess
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from rs_util.network import free_port

CLOCK_TICKS = os.sysconf("SC_CLK_TCK")


def resident_mb(pid: int) -> float:
    """VmRSS of a process, MB."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    return float("nan")


def cpu_seconds(pid: int) -> float:
    """User and system CPU seconds of a process (all its threads) so far."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / CLOCK_TICKS  # utime, stime


def publish_camera_transform(reference_frame: str, camera_frame: str) -> Any:
    """The camera's nominal mounting as the static transform reference -> optical frame;
    returns the tf2_ros broadcaster, which must be kept for as long as it is published."""
    import rospy
    import tf2_ros
    from geometry_msgs.msg import TransformStamped

    from rs_symbol_grounding.perception import nominal_camera_pose

    pose = nominal_camera_pose()
    message = TransformStamped()
    message.header.stamp = rospy.Time.now()
    message.header.frame_id, message.child_frame_id = reference_frame, camera_frame
    t, q = message.transform.translation, message.transform.rotation
    t.x, t.y, t.z = (float(v) for v in pose[:3, 3])
    q.x, q.y, q.z, q.w = quaternion(pose[:3, :3])
    broadcaster = tf2_ros.StaticTransformBroadcaster()
    broadcaster.sendTransform(message)
    return broadcaster


def quaternion(rotation: np.ndarray) -> tuple[float, float, float, float]:
    """(x, y, z, w) of a rotation matrix (the largest of w, x, y, z first, for precision)."""
    r = np.asarray(rotation, dtype=float)
    w = np.sqrt(max(0.0, 1.0 + r[0, 0] + r[1, 1] + r[2, 2])) / 2.0
    x = np.copysign(np.sqrt(max(0.0, 1.0 + r[0, 0] - r[1, 1] - r[2, 2])) / 2.0, r[2, 1] - r[1, 2])
    y = np.copysign(np.sqrt(max(0.0, 1.0 - r[0, 0] + r[1, 1] - r[2, 2])) / 2.0, r[0, 2] - r[2, 0])
    z = np.copysign(np.sqrt(max(0.0, 1.0 - r[0, 0] - r[1, 1] + r[2, 2])) / 2.0, r[1, 0] - r[0, 1])
    return float(x), float(y), float(z), float(w)


class Graph:
    """A master and the node in their own ROS home, ended by `close`."""

    def __init__(
        self,
        folder: Path,
        templates: Path,
        core: int | str,
        reference_frame: str = "",
        parameters: Sequence[str] = (),
        sim_time: bool = False,
    ) -> None:
        """``parameters``: more of the node's, as ``_name:=value``; ``sim_time``: the node
        reads the clock of ``/clock`` (a bag played with ``--clock``)."""
        port = free_port()
        self.folder = folder
        self.env = {
            **os.environ,
            "ROS_MASTER_URI": f"http://127.0.0.1:{port}",
            "ROS_HOME": str(folder),
            "ROS_LOG_DIR": str(folder / "log"),
        }
        os.environ.update(ROS_MASTER_URI=self.env["ROS_MASTER_URI"], ROS_HOME=str(folder))
        self.processes = [self._spawn(["rosmaster", "--core", "-p", str(port)], "master")]
        self._wait_for_master()
        if sim_time:
            subprocess.run(["rosparam", "set", "/use_sim_time", "true"], env=self.env, check=True)
        node = ["rosrun", "rs_symbol_grounding", "symbol_perception", f"_templates:={templates}"]
        node += [f'_reference_frame:="{reference_frame}"', "_input:=images"]
        node += list(parameters)
        self.node = self._spawn(["taskset", "-c", str(core), *node], "node")
        self.processes.append(self.node)

    @property
    def node_log(self) -> Path:
        return self.folder / "node.log"

    def _spawn(self, command: list[str], name: str) -> subprocess.Popen:
        log = (self.folder / f"{name}.log").open("w")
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

    def stop_node(self) -> str:
        """Stop the node as roslaunch does (SIGINT), so that it logs its counters and
        stage times; its log."""
        if self.node.poll() is None:
            self.node.send_signal(signal.SIGINT)
            try:
                self.node.wait(15.0)
            except subprocess.TimeoutExpired:
                self.node.kill()
        return self.node_log.read_text(errors="replace")

    def close(self) -> None:
        for process in reversed(self.processes):
            if process.poll() is None:
                process.terminate()
                try:
                    process.wait(10.0)
                except subprocess.TimeoutExpired:
                    process.kill()
