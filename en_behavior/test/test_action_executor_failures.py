"""The action executor's task failures: the world's label and stamp, once per attempt.

The reports are written as the goal callbacks write them; the failure events are the
messages the world publishes. No master is needed: neither touches a connection.
"""

import time

import genpy
import pytest

from en_behavior.remote import ExecutorStatus
from en_behavior.ros_action_executor import ActionExecutor
from en_behavior.state import BehaviourState
from rs_msgs.msg import FailureEvent

TASK = "enter_room"


def failed(id, stamp, behaviour=TASK):
    return ExecutorStatus(id, behaviour, BehaviourState.FAILED, stamp, "blocked: ...")


def event(id, label, stamp):
    message = FailureEvent(behaviour_id=id, behaviour=TASK, label=label)
    message.header.stamp = genpy.Time.from_sec(stamp)
    return message


@pytest.fixture
def executor():
    return ActionExecutor(TASK, {"west": [[0.0, 0.0, 0.0]]}, label_wait=30.0)


def test_a_task_failure_waits_for_the_worlds_event_and_takes_its_label_and_stamp(executor):
    executor._reports[7] = failed(7, stamp=12.5)
    assert executor.status(7) is None  # the event is on its way
    executor._on_failure(event(7, "ball", stamp=12.0))
    released = executor.status(7)
    assert (released.label, released.stamp, released.reason) == ("ball", 12.0, "blocked: ...")
    assert executor.status(7) is released  # the same report from then on


def test_a_later_failure_of_the_attempt_keeps_the_label_with_its_own_stamp(executor):
    executor._reports[7] = failed(7, stamp=12.5)
    executor._on_failure(event(7, "ball", stamp=12.0))
    executor.status(7)
    executor._reports[7] = failed(7, stamp=30.0)  # Continue failed again: no new event
    again = executor.status(7)
    assert (again.label, again.stamp) == ("ball", 30.0)


def test_without_an_event_the_failure_goes_out_unlabelled_after_the_wait():
    executor = ActionExecutor(TASK, {}, label_wait=0.01)
    executor._reports[3] = failed(3, stamp=4.0)
    time.sleep(0.02)
    released = executor.status(3)
    assert (released.label, released.stamp) == ("", 4.0)


def test_a_recoverys_failure_does_not_wait_and_an_unstamped_event_keeps_the_report_stamp(
    executor,
):
    executor._reports[9] = failed(9, stamp=5.0, behaviour="push")
    assert executor.status(9).stamp == 5.0
    executor._reports[8] = failed(8, stamp=6.0)
    executor._on_failure(event(8, "box", stamp=0.0))
    assert (executor.status(8).label, executor.status(8).stamp) == ("box", 6.0)


def test_a_forgotten_instance_leaves_nothing_behind(executor):
    executor._reports[7] = failed(7, stamp=12.5)
    executor._on_failure(event(7, "ball", stamp=12.0))
    executor.status(7)
    executor.forget(7)
    assert executor.status(7) is None
    assert 7 not in executor._labels
