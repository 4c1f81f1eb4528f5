"""The experiment's top-level behaviour, driven through an in-process executor."""

import numpy as np
from behaviour_doubles import RecordingListener, ScriptedRecoverer, set_up
from test_remote_behaviour import InProcessExecutor

from en_behavior.clock import FakeClock
from en_behavior.config import TaskConfig
from en_behavior.failure_handling import FailureHandler
from en_behavior.state import BehaviourState, Command
from en_behavior.task import build_task


def test_episodes_run_until_the_attempt_budget_is_spent_and_alternatives_get_the_entrances():
    clock = FakeClock()
    executor = InProcessExecutor()
    started = {}
    executor.send = lambda command, b: (
        executor.commands.append((command, b.name)),
        started.setdefault(b.name, b),
    )
    handler = FailureHandler(ScriptedRecoverer(["alternative_route"]), listener=RecordingListener())
    root = set_up(
        build_task(
            TaskConfig(),
            executor,
            handler,
            np.random.default_rng(0),
            until=lambda: handler.attempts >= 1,
        ),
        clock,
    )
    root.start()
    enter = started["enter_room"]
    assert enter.parameters["entrance"] in {"1", "2", "3"}
    executor.report(enter, BehaviourState.FAILED, 0.0, "the entrance is blocked", "box")
    root.tick()
    alternative = started["alternative_route"]
    assert alternative.parameters == {**enter.parameters, "entrances": "1,2,3"}
    executor.report(alternative, BehaviourState.FINISHED, 15.0)
    root.tick()
    assert root.state is BehaviourState.FINISHED
    assert executor.commands == [
        (Command.START, "enter_room"),
        (Command.CANCEL, "enter_room"),
        (Command.START, "alternative_route"),
    ]
    assert handler.store.experiences()[0].reward == 1 / 15.0
