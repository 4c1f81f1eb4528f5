"""The brain loop: sensor integration, then behaviours, then the body, at a fixed rate."""

import pytest
from behaviour_doubles import Scripted

from en_behavior.brain import Brain
from en_behavior.clock import FakeClock
from en_behavior.memory import Memory
from en_behavior.state import BehaviourState


def test_each_tick_integrates_sensors_then_ticks_behaviours_then_moves_the_body():
    order = []
    root = Scripted("root", ticks=1000)
    root.update = lambda: order.append("behaviours")
    brain = Brain(
        root,
        Memory(FakeClock()),
        sensors=[lambda memory: order.append("sensors")],
        body=[lambda: order.append("body")],
    )
    brain.start()
    brain.tick()
    brain.tick()
    assert order == ["sensors", "behaviours", "body"] * 2


def test_the_brain_ticks_at_its_configured_rate_on_its_clock():
    clock = FakeClock()
    stamps = []
    root = Scripted("root", ticks=1000)
    root.update = lambda: stamps.append(clock.now())
    brain = Brain(root, Memory(clock), rate=5.0)
    brain.run(sleep=clock.advance, should_stop=lambda: clock.now() >= 10.0 - 1e-9)
    assert brain.ticks == 50
    assert stamps[:3] == pytest.approx([0.0, 0.2, 0.4])


def test_a_tick_that_overruns_its_period_is_not_followed_by_a_burst_of_ticks():
    clock = FakeClock()
    stamps = []
    root = Scripted("root", ticks=1000)

    def slow_update():
        stamps.append(clock.now())
        if len(stamps) == 2:
            clock.advance(1.0)  # this tick takes ten periods

    root.update = slow_update
    brain = Brain(root, Memory(clock), rate=10.0)
    brain.run(sleep=clock.advance, should_stop=lambda: len(stamps) >= 5)
    assert stamps == pytest.approx([0.0, 0.1, 1.1, 1.2, 1.3])


def test_the_brain_stops_when_the_top_level_behaviour_ends():
    clock = FakeClock()
    brain = Brain(Scripted("root", ticks=3), Memory(clock), rate=10.0)
    brain.run(sleep=clock.advance)
    assert brain.root.state is BehaviourState.FINISHED
    assert brain.ticks == 3


def test_the_brain_refuses_a_rate_that_is_not_positive():
    with pytest.raises(ValueError, match="tick rate"):
        Brain(Scripted("root"), Memory(FakeClock()), rate=0.0)
