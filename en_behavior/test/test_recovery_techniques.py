"""Failure handling (thesis 4.1) with the reward of 4.2 measured on a fake clock.

Every scripted behaviour moves the fake clock by one second per tick, so each expected
duration below can be counted in ticks.
"""

import types

import pytest
from behaviour_doubles import (
    RecordingListener,
    Scripted,
    ScriptedRecoverer,
    set_up,
    tick_until_ended,
)

from en_behavior.behaviour import Behaviour
from en_behavior.clock import FakeClock
from en_behavior.failure_handling import FailureHandler
from en_behavior.recovering import Recovering, RecoveryDeclaration
from en_behavior.reward import TimingOrigin
from en_behavior.state import BehaviourState


class World:
    """A fake clock, a failure-prone enter_room, and its declared solutions."""

    def __init__(
        self,
        solutions,
        enter_room_outcomes=("entrance blocked", "finish"),
        recovery_outcome="finish",
        alternative_outcome="finish",
        recoverer=True,
        max_attempts=1,
        timing_origin=TimingOrigin.FAILURE,
    ):
        self.clock = FakeClock()
        self.recoverer = ScriptedRecoverer(solutions) if recoverer else None
        self.listener = RecordingListener()
        self.handler = FailureHandler(
            self.recoverer,
            listener=self.listener,
            max_attempts=max_attempts,
            timing_origin=timing_origin,
        )
        self.original = Scripted(
            "enter_room", enter_room_outcomes, ticks=2, clock=self.clock, step=1.0, label="ball"
        )
        self.original.parameters = {"entrance": 1}
        self.helpers = []
        self.declaration = RecoveryDeclaration(
            recoveries={
                "push": lambda failed: self._helper("push", recovery_outcome, 3),
                "ask": lambda failed: self._helper("ask", recovery_outcome, 3),
            },
            alternatives={
                "alternative_route": lambda failed: self._helper(
                    "alternative_route", alternative_outcome, 4
                )
            },
        )
        self.recovering = set_up(
            Recovering(self.original, self.declaration, self.handler), self.clock
        )

    def _helper(self, name, outcome, ticks):
        helper = Scripted(name, [outcome], ticks=ticks, clock=self.clock, step=1.0)
        self.helpers.append(helper)
        return helper

    def run(self):
        self.recovering.start()
        tick_until_ended(self.recovering)
        return self.listener.experiences


def test_halt_and_resume_resumes_the_halted_behaviour_after_the_recovery_behaviour_finishes():
    world = World(["push"])
    (experience,) = world.run()
    push = world.helpers[0]
    assert world.original.log == ["start", "halt", "resume"]
    assert push.state is BehaviourState.FINISHED
    # enter_room fails at t=2, push runs t=2..5, enter_room resumes and finishes at t=7.
    assert (push.started_at, push.ended_at, world.original.ended_at) == (2.0, 5.0, 7.0)
    assert world.recovering.state is BehaviourState.FINISHED
    assert (experience.technique, experience.success) == ("halt_and_resume", True)
    assert experience.d_o == pytest.approx(5.0)
    assert experience.reward == pytest.approx(1 / 5.0)


def test_cancel_and_replace_cancels_the_behaviour_and_runs_the_alternative():
    world = World(["alternative_route"])
    (experience,) = world.run()
    alternative = world.helpers[0]
    assert world.original.log == ["start", "cancel"]
    assert world.original.state is BehaviourState.CANCELLED
    assert (alternative.started_at, alternative.ended_at) == (2.0, 6.0)
    assert world.recovering.state is BehaviourState.FINISHED
    assert (experience.d_o, experience.d_a) == pytest.approx((0.0, 4.0))
    assert experience.reward == pytest.approx(1 / (0.0 + 4.0))


def test_cancel_and_replace_counts_the_original_from_its_start_when_so_configured():
    world = World(["alternative_route"], timing_origin=TimingOrigin.START)
    (experience,) = world.run()
    assert (experience.d_o, experience.d_a) == pytest.approx((2.0, 4.0))
    assert experience.reward == pytest.approx(1 / 6.0)


def test_continue_runs_the_failed_behaviour_again():
    world = World(["continue"])
    (experience,) = world.run()
    assert world.original.log == ["start", "start"]
    assert world.recovering.state is BehaviourState.FINISHED
    assert (experience.technique, experience.duration) == ("continue", pytest.approx(2.0))
    assert experience.reward == pytest.approx(1 / 2.0)


def test_without_a_recoverer_the_behaviour_gives_up_and_the_parent_sees_the_failure():
    world = World([], recoverer=False)

    class Parent(Behaviour):
        def on_start(self):
            self.start_child(world.recovering)

        def update(self):
            if world.recovering.state is BehaviourState.FAILED:
                self.fail(f"child failed: {world.recovering.failure.reason}")

    parent = set_up(Parent("serve"), world.clock)
    parent.start()
    tick_until_ended(parent)
    assert parent.failure.reason == "child failed: entrance blocked"
    assert world.recovering.failure.label == "ball"
    assert world.listener.give_ups == [("enter_room", "entrance blocked")]
    assert world.listener.experiences == []


def test_an_unresolved_attempt_earns_nothing_and_gives_up_when_attempts_are_spent():
    world = World(["continue"], enter_room_outcomes=["entrance blocked"])
    (experience,) = world.run()
    assert world.recovering.state is BehaviourState.FAILED
    assert (experience.success, experience.reward) == (False, 0.0)
    assert world.recoverer.learned == [("continue", 0.0)]


def test_a_failing_recovery_behaviour_leaves_the_failure_unresolved():
    world = World(["ask"], recovery_outcome="person does not move")
    (experience,) = world.run()
    assert (experience.solution, experience.success, experience.reward) == ("ask", False, 0.0)
    assert world.original.state is BehaviourState.CANCELLED  # halted, then given up
    assert world.recovering.state is BehaviourState.FAILED


def test_a_second_attempt_is_made_when_the_first_did_not_resolve_the_failure():
    world = World(["push", "alternative_route"], recovery_outcome="ball too heavy", max_attempts=2)
    first, second = world.run()
    assert (first.solution, first.success) == ("push", False)
    assert (second.solution, second.success) == ("alternative_route", True)
    assert [first.attempt, second.attempt] == [1, 2]
    assert world.recovering.state is BehaviourState.FINISHED


def test_halt_and_resume_after_a_cancel_and_replace_starts_the_cancelled_behaviour_again():
    world = World(["alternative_route", "push"], alternative_outcome="blocked too", max_attempts=2)
    first, second = world.run()
    assert (first.solution, first.success) == ("alternative_route", False)
    assert (second.solution, second.success) == ("push", True)
    assert world.original.log == ["start", "cancel", "start"]


def test_a_solution_the_behaviour_does_not_declare_is_an_error_and_gives_up():
    world = World(["fly"])
    assert world.run() == []
    assert world.recovering.state is BehaviourState.FAILED
    assert "'fly'" in world.listener.errors[0] and "alternative_route" in world.listener.errors[0]


def test_the_recoverer_sees_the_options_label_parameters_and_observation():
    world = World(["continue"])
    world.recovering.memory.add("symbols", ("nearby-red-middle-ball",))
    world.run()
    (context,) = world.recoverer.contexts
    assert tuple(context.options) == ("continue", "push", "ask", "alternative_route")
    assert (context.behaviour, context.label, dict(context.parameters)) == (
        "enter_room",
        "ball",
        {"entrance": 1},
    )
    assert context.observation == ("nearby-red-middle-ball",)
    assert context.stamp == 2.0


def test_without_a_label_in_the_failure_the_label_of_a_failure_event_in_memory_is_used():
    world = World(["continue"])
    world.original.label = None
    report = types.SimpleNamespace(behaviour="enter_room", label="person")
    world.recovering.memory.add("failure", report, stamp=2.0)
    world.run()
    assert world.recoverer.contexts[0].label == "person"


def test_a_declaration_refuses_a_solution_named_continue():
    with pytest.raises(ValueError, match="continue"):
        RecoveryDeclaration(recoveries={"continue": lambda failed: failed})


def test_a_failure_event_about_another_instance_lends_no_label():
    """A world that outlived a dead brain may still report on that brain's instances."""
    for about, label in ((8, None), (7, "person")):
        world = World(["continue"])
        world.original.label = None
        world.original.id = 7
        report = types.SimpleNamespace(behaviour="enter_room", behaviour_id=about, label="person")
        world.recovering.memory.add("failure", report, stamp=2.0)
        world.run()
        assert world.recoverer.contexts[0].label == label
