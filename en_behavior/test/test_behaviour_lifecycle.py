"""The behaviour life cycle and the hierarchy (thesis 3.2, SPEC 1b)."""

import pytest
from behaviour_doubles import Scripted, set_up, tick_until_ended

from en_behavior.behaviour import Behaviour
from en_behavior.clock import FakeClock
from en_behavior.state import BehaviourState


class Parallel(Behaviour):
    """Starts all its children at once; finishes when all have finished."""

    def __init__(self, children):
        super().__init__("parallel")
        self.subs = children

    def on_start(self):
        for child in self.subs:
            self.start_child(child)

    def update(self):
        if any(child.state is BehaviourState.FAILED for child in self.subs):
            self.fail("a child failed")
        elif all(child.state is BehaviourState.FINISHED for child in self.subs):
            self.finish()


def test_a_behaviour_finishes_after_its_scripted_ticks():
    behaviour = set_up(Scripted("walk", ticks=3))
    behaviour.start()
    assert tick_until_ended(behaviour) == 3
    assert behaviour.state is BehaviourState.FINISHED


def test_a_failed_behaviour_keeps_its_reason_and_label():
    behaviour = set_up(Scripted("enter_room", outcomes=["entrance blocked"], label="ball"))
    behaviour.start()
    tick_until_ended(behaviour)
    assert behaviour.state is BehaviourState.FAILED
    assert behaviour.failure.reason == "entrance blocked"
    assert behaviour.failure.label == "ball"


def test_parallel_sub_behaviours_are_ticked_in_the_same_tick():
    children = [Scripted("look", ticks=2), Scripted("listen", ticks=3), Scripted("drive", ticks=1)]
    parent = set_up(Parallel(children))
    parent.start()
    parent.tick()
    assert [child.state for child in children] == [
        BehaviourState.RUNNING,
        BehaviourState.RUNNING,
        BehaviourState.FINISHED,
    ]
    assert tick_until_ended(parent) == 2  # the slowest child needs three ticks in all
    assert parent.state is BehaviourState.FINISHED


def test_a_sub_behaviour_waits_until_its_precondition_holds():
    child = Scripted("ask")
    child.precondition = lambda: child.memory.is_true("person_nearby")
    parent = set_up(Parallel([child]))
    parent.start()
    parent.tick()
    assert child.state is BehaviourState.IDLE
    parent.memory.add("person_nearby", True)
    parent.tick()
    assert child.state is BehaviourState.FINISHED


def test_a_behaviour_finishes_once_its_postcondition_holds():
    behaviour = set_up(Scripted("wait", ticks=1000))
    behaviour.postcondition = lambda: behaviour.memory.is_true("door_open")
    behaviour.start()
    behaviour.tick()
    behaviour.memory.add("door_open", True)
    behaviour.tick()
    assert behaviour.state is BehaviourState.FINISHED


def test_halting_a_parent_halts_its_children_and_resuming_resumes_them():
    child = Scripted("drive", ticks=5)
    parent = set_up(Parallel([child]))
    parent.start()
    parent.halt()
    assert child.state is BehaviourState.HALTED
    parent.tick()  # a halted behaviour is not ticked
    assert child.log == ["start", "halt"]
    parent.resume()
    assert child.state is BehaviourState.RUNNING


def test_cancelling_a_parent_cancels_its_running_children():
    child = Scripted("drive", ticks=5)
    parent = set_up(Parallel([child]))
    parent.start()
    parent.cancel()
    assert parent.state is BehaviourState.CANCELLED
    assert child.state is BehaviourState.CANCELLED


def test_a_failed_behaviour_starts_again():
    behaviour = set_up(Scripted("enter_room", outcomes=["blocked", "finish"]))
    behaviour.start()
    tick_until_ended(behaviour)
    behaviour.start()
    tick_until_ended(behaviour)
    assert behaviour.state is BehaviourState.FINISHED
    assert behaviour.failure is None


def test_ending_stamps_come_from_the_clock():
    clock = FakeClock(start=3.0)
    behaviour = set_up(Scripted("walk", ticks=2, clock=clock, step=0.5), clock)
    behaviour.start()
    tick_until_ended(behaviour)
    assert (behaviour.started_at, behaviour.ended_at) == (3.0, 4.0)


def test_a_behaviour_without_memory_and_clock_cannot_start():
    with pytest.raises(RuntimeError, match="setup"):
        Scripted("walk").start()


def test_a_running_behaviour_cannot_be_started_twice():
    behaviour = set_up(Scripted("walk"))
    behaviour.start()
    with pytest.raises(RuntimeError, match="already running"):
        behaviour.start()
