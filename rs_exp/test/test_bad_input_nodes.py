"""Nodes with a bad parameter or file at start: one FATAL line naming the field, exit status 2.

A real ROS master runs on a free port; each node is started as ``rosrun`` would start it,
on this interpreter, and must end by itself with status 2, its log holding exactly one
FATAL line ``<node>: error: ...`` that names the field, and no traceback. Every node starts
with `rs_msgs.node.start_node`, which reads, logs and refuses its parameters.
"""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.skipif(shutil.which("rosmaster") is None, reason="no ROS master")


@pytest.fixture(scope="module")
def master():
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    uri = f"http://127.0.0.1:{port}"
    process = subprocess.Popen(
        ["rosmaster", "--core", "-p", str(port)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        with socket.socket() as probe:
            if probe.connect_ex(("127.0.0.1", port)) == 0:
                break
        time.sleep(0.1)
    yield {**os.environ, "ROS_MASTER_URI": uri, "ROS_HOME": os.environ.get("ROS_HOME", "/tmp")}
    process.terminate()
    process.wait(timeout=10)


def write(tmp_path: Path, name: str, text: str) -> str:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return str(path)


NODES = {
    "dataset_world_duplicate_key": (
        "rs_exp/nodes/dataset_world",
        lambda t: ["_scenario:=" + write(t, "s.yaml", "situations: all\nsituations: blocking\n")],
        "dataset_world: error:",
        "key 'situations' is given twice",
    ),
    "rita_sim_bad_parameter": (
        "en_sim/nodes/rita_sim",
        lambda t: ["_seed:=many"],
        "rita_sim: error:",
        "'seed'",
    ),
    "rita_sim_unknown_failure_plan": (
        "en_sim/nodes/rita_sim",
        lambda t: ["_episode/failures:=rs_exp.no_such_module:Plan"],
        "rita_sim: error:",
        "episode.failures: cannot import 'rs_exp.no_such_module'",
    ),
    "symbol_perception_bad_parameter": (
        "rs_symbol_grounding/nodes/symbol_perception",
        lambda t: ["_max_age:=soon"],
        "symbol_perception: error:",
        "'max_age' must be a number",
    ),
    "symbol_perception_no_queue": (
        "rs_symbol_grounding/nodes/symbol_perception",
        lambda t: ["_queue:=0"],
        "symbol_perception: error:",
        "'queue' must be at least 1",
    ),
    "symbol_perception_no_templates": (
        "rs_symbol_grounding/nodes/symbol_perception",
        lambda t: ["_templates:=" + str(t / "missing.npz")],
        "symbol_perception: error:",
        "no templates at",
    ),
    "listen_bad_parameter": (
        "rs_speech/nodes/listen",
        lambda t: ["_max_seconds:=1000.0"],
        "listen: error:",
        "'max_seconds' must be 0.5-600 s",
    ),
    "listen_bad_settings": (
        "rs_speech/nodes/listen",
        lambda t: [
            "_config:="
            + write(t, "speech.yaml", "commands: {push it: push}\nmin_confidence: 2.0\n")
        ],
        "listen: error:",
        "'min_confidence' must be within [0, 1]",
    ),
    "speak_bad_parameter": (
        "rs_speech/nodes/speak",
        lambda t: ["_queue_size:=0"],
        "speak: error:",
        "'queue_size' must be at least 1",
    ),
    "speak_bad_output": (
        "rs_speech/nodes/speak",
        lambda t: ["_output:=radio"],
        "speak: error:",
        "'output' is 'radio', expected one of auto, sound_card, files",
    ),
    "move_base_bad_parameter": (
        "en_nav/nodes/move_base",
        lambda t: ["_blocked/patience:=-1.0"],
        "move_base: error:",
        "blocked.patience",
    ),
    "move_base_unknown_parameter": (
        "en_nav/nodes/move_base",
        lambda t: ["_goal/tolerance:=0.2"],
        "move_base: error:",
        "goal.tolerance",
    ),
    "brain_bad_parameter": (
        "en_behavior/nodes/brain",
        lambda t: ["_rate:=fast"],
        "brain: error:",
        "'rate' must be a number",
    ),
    "dataset_world_bad_parameter": (
        "rs_exp/nodes/dataset_world",
        lambda t: ["_speed:=0.0"],
        "dataset_world: error:",
        "'speed' must be positive",
    ),
    "symbol_perception_bad_settings": (
        "rs_symbol_grounding/nodes/symbol_perception",
        lambda t: [
            "_templates:=" + write(t, "templates.npz", ""),
            "_config:=" + write(t, "p.yaml", "segmentation:\n  neighbours: 0\n"),
        ],
        "symbol_perception: error:",
        "segmentation.neighbours",
    ),
}


@pytest.mark.parametrize("case", NODES)
def test_a_node_with_a_bad_start_logs_one_fatal_line_and_exits_2(master, tmp_path, case):
    script, arguments, prefix, words = NODES[case]
    name = f"__name:=bad_{case}"
    done = subprocess.run(
        [sys.executable, str(ROOT / script), *arguments(tmp_path), name],
        capture_output=True,
        text=True,
        env=master,
        timeout=120,
    )
    output = done.stdout + done.stderr
    fatal = [line for line in output.splitlines() if "[FATAL]" in line]
    assert done.returncode == 2, output
    assert len(fatal) == 1 and prefix in fatal[0] and words in fatal[0], output
    assert "Traceback" not in output
