"""A failure heard before its observation: the decision waits for an observation made while
the failing behaviour ran (perception and failures come on different topics), within a
bound."""

import time

from behaviour_doubles import RecordingListener, Scripted, ScriptedRecoverer, set_up

from en_behavior.clock import FakeClock
from en_behavior.failure_handling import FailureHandler
from en_behavior.recovering import Recovering, RecoveryDeclaration
from en_behavior.state import BehaviourState


def recovering(observation_wait):
    clock = FakeClock()
    listener = RecordingListener()
    handler = FailureHandler(
        ScriptedRecoverer(["push"]), listener=listener, observation_wait=observation_wait
    )
    original = Scripted(
        "enter_room", ("entrance blocked", "finish"), ticks=2, clock=clock, step=1.0
    )
    declaration = RecoveryDeclaration(
        recoveries={"push": lambda failed: Scripted("push", ["finish"], ticks=1, clock=clock)}
    )
    behaviour = set_up(Recovering(original, declaration, handler), clock)
    behaviour.start()
    return behaviour, original, listener


def tick_until_failed(behaviour, original):
    for _ in range(10):
        behaviour.tick()
        if original.state is BehaviourState.FAILED or original.failure is not None:
            return original.failure
    raise AssertionError("enter_room did not fail")


def test_the_decision_waits_for_symbols_seen_while_the_failing_behaviour_ran():
    behaviour, original, listener = recovering(observation_wait=60.0)
    behaviour.memory.add("symbols", ("before",), stamp=-1.0)
    failure = tick_until_failed(behaviour, original)
    for _ in range(5):
        behaviour.tick()
    assert listener.decisions == [], "decided before the failure's symbols came"
    behaviour.memory.add("symbols", ("at the failure",), stamp=failure.stamp)
    behaviour.tick()
    assert [a.context.observation for a in listener.decisions] == [("at the failure",)]


def test_after_the_wait_it_decides_on_the_newest_observation_there_is():
    behaviour, original, listener = recovering(observation_wait=0.05)
    behaviour.memory.add("symbols", ("before",), stamp=-1.0)
    tick_until_failed(behaviour, original)
    behaviour.tick()
    time.sleep(0.1)
    behaviour.tick()
    assert [a.context.observation for a in listener.decisions] == [("before",)]


def test_without_perception_it_decides_at_once():
    behaviour, original, listener = recovering(observation_wait=60.0)
    tick_until_failed(behaviour, original)
    behaviour.tick()
    assert len(listener.decisions) == 1 and listener.decisions[0].context.observation is None


def test_symbols_seen_on_the_way_to_the_failure_need_no_wait():
    behaviour, original, listener = recovering(observation_wait=60.0)
    behaviour.memory.add("symbols", ("on the way",), stamp=original.started_at + 0.5)
    tick_until_failed(behaviour, original)
    behaviour.tick()
    assert [a.context.observation for a in listener.decisions] == [("on the way",)]
