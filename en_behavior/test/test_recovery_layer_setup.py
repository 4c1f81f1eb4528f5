"""The recovery layer node's start: its parameters, recoveries file and action types are
read and checked before it serves anything (a bad one: one line, exit status 2)."""

import pytest

from en_behavior.recovery_layer.node import read_setup
from en_behavior.recovery_layer.recoveries import RecoveriesError
from rs_util.config import ConfigError

GOOD = """recoveries:
  - name: wait
    retry: {delay: 0.5}
  - name: clear_costmaps
    service: {name: /move_base/clear_costmaps, type: std_srvs/Empty}
  - name: back_up
    action: {server: /push, type: actionlib/TestAction, goal: {goal: 3}}
  - name: beep
    topic: {name: /beep, type: std_msgs/String, message: {data: beep}}
"""


def parameters(path, **changes):
    values = {
        "action": "/rita/move_base",
        "server": "/move_base",
        "type": "move_base_msgs/MoveBaseAction",
        "recoveries": str(path),
    }
    values.update(changes)
    return values


@pytest.fixture
def recoveries(tmp_path):
    path = tmp_path / "recoveries.yaml"
    path.write_text(GOOD)
    return path


def test_a_good_setup_names_the_action_types_and_fills_the_recoveries_messages(recoveries):
    setup = read_setup(parameters(recoveries), "/recovery_layer")
    assert setup.types.goal.__name__ == "MoveBaseGoal"
    assert setup.runner.payloads["back_up"].goal == 3
    assert setup.runner.payloads["beep"].data == "beep"
    assert [r.name for r in setup.recoveries] == ["wait", "clear_costmaps", "back_up", "beep"]


@pytest.mark.parametrize(
    "changes, words",
    [
        (
            {"type": "move_base_msgs/NoSuchAction"},
            "unknown action type 'move_base_msgs/NoSuchAction'",
        ),
        ({"type": "no_such_msgs/MoveBaseAction"}, "no message package 'no_such_msgs'"),
        ({"type": "move_base_msgs/MoveBaseGoal"}, "no action type"),
        ({"server": ""}, "'server' must be given"),
        ({"max_attempts": 0}, "max_attempts must be at least 1"),
        ({"recoverer": "no_such"}, "unknown recoverer 'no_such'"),
    ],
)
def test_a_bad_parameter_or_unknown_action_type_is_refused_in_one_line(recoveries, changes, words):
    with pytest.raises((ValueError, ConfigError)) as raised:
        read_setup(parameters(recoveries, **changes), "/recovery_layer")
    assert words in str(raised.value) and "\n" not in str(raised.value)


@pytest.mark.parametrize(
    "text, words",
    [
        (
            "recoveries: [{name: x, service: {name: /s, type: std_srvs/NoSuch}}]",
            "unknown service type",
        ),
        (
            "recoveries: [{name: x, topic: {name: /t, type: std_msgs/String, message: {dat: 1}}}]",
            "recovery x",
        ),
        (
            "recoveries: [{name: x, action: {server: /a, type: actionlib/NoSuchAction}}]",
            "unknown action type",
        ),
        ("recoveries: [{name: x, retry: {delay: soon}}]", "recoveries[0] (x).retry.delay"),
        ("recoveries: [", "recoveries file"),
    ],
)
def test_a_bad_recoveries_file_is_refused_at_start(tmp_path, text, words):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises((RecoveriesError, ValueError)) as raised:
        read_setup(parameters(path), "/recovery_layer")
    assert words in str(raised.value) and "\n" not in str(raised.value)


def test_a_missing_recoveries_file_is_refused_naming_it(tmp_path):
    with pytest.raises(RecoveriesError, match="recoveries file .*missing.yaml"):
        read_setup(parameters(tmp_path / "missing.yaml"), "/recovery_layer")
