"""Remote behaviours: life-cycle commands out, executor reports in."""

from behaviour_doubles import set_up

from en_behavior.clock import FakeClock
from en_behavior.remote import Executor, ExecutorStatus, RemoteBehaviour
from en_behavior.state import BehaviourState, Command


class InProcessExecutor(Executor):
    """Records commands; the test writes the reports."""

    def __init__(self):
        self.commands = []
        self.reports = {}

    def send(self, command, behaviour):
        self.commands.append((command, behaviour.name))

    def status(self, id):
        return self.reports.get(id)

    def report(self, behaviour, state, stamp, reason="", label=""):
        self.reports[behaviour.id] = ExecutorStatus(
            behaviour.id, behaviour.name, state, stamp, reason, label
        )


def test_the_life_cycle_of_a_remote_behaviour_becomes_commands():
    executor = InProcessExecutor()
    push = set_up(RemoteBehaviour("push", executor))
    push.start()
    push.halt()
    push.resume()
    push.cancel()
    assert executor.commands == [
        (Command.START, "push"),
        (Command.HALT, "push"),
        (Command.RESUME, "push"),
        (Command.CANCEL, "push"),
    ]


def test_a_remote_behaviour_ends_when_the_executor_reports_it_at_the_reported_time():
    clock = FakeClock()
    executor = InProcessExecutor()
    enter = set_up(RemoteBehaviour("enter_room", executor, {"entrance": 2}), clock)
    enter.start()
    enter.tick()
    assert enter.state is BehaviourState.RUNNING
    executor.report(enter, BehaviourState.FAILED, 4.5, "the entrance is blocked", "ball")
    clock.advance(5.0)
    enter.tick()
    assert enter.state is BehaviourState.FAILED
    assert (enter.failure.reason, enter.failure.label, enter.failure.stamp) == (
        "the entrance is blocked",
        "ball",
        4.5,
    )


def test_a_stale_failure_does_not_end_the_restarted_behaviour():
    executor = InProcessExecutor()
    enter = set_up(RemoteBehaviour("enter_room", executor))
    enter.start()
    executor.report(enter, BehaviourState.FAILED, 0.0, "blocked")
    enter.tick()
    enter.start()  # Continue
    enter.tick()
    assert enter.state is BehaviourState.RUNNING
    executor.report(enter, BehaviourState.FINISHED, 0.0)
    enter.tick()
    assert enter.state is BehaviourState.FINISHED
