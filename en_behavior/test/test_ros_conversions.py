"""The brain node's message conversions, offline (no ROS master needed)."""

import rospy

from en_behavior.clock import FakeClock
from en_behavior.config import PerceptionSource
from en_behavior.memory import Memory
from en_behavior.ros_perception import PerceptionCache, failure_report, symbols
from en_behavior.ros_reporter import sentence
from rs_msgs.msg import Concept, ConceptProperty, FailureEvent, KeyValue, SymbolicRepresentation

SYMBOLS = PerceptionSource("symbols", "rs_msgs/SymbolicRepresentation", "symbols")


def red_ball():
    return Concept(
        type="ball",
        properties=[
            ConceptProperty("colour", "red"),
            ConceptProperty("location", "middle"),
            ConceptProperty("distance", "nearby"),
        ],
    )


def test_a_symbolic_representation_becomes_observation_strings():
    assert symbols(SymbolicRepresentation(concepts=[red_ball()])) == ("nearby-red-middle-ball",)


def test_a_property_kind_that_is_no_facet_is_ignored_and_logged_once(monkeypatch):
    logged = []
    monkeypatch.setattr(rospy, "logwarn", lambda *args: logged.append(args[0] % args[1:]))
    ball = red_ball()
    ball.properties.append(ConceptProperty("shine", "glossy"))
    for _ in range(2):
        assert symbols(SymbolicRepresentation(concepts=[ball])) == ("nearby-red-middle-ball",)
    assert logged == [
        "symbols: ignored the concept property kind 'shine' (known: colour, location, distance)"
    ]


def test_a_representation_without_concepts_is_the_symbol_nothing():
    assert symbols(SymbolicRepresentation()) == ("nothing",)


def test_a_failure_event_keeps_behaviour_reason_label_and_parameters():
    event = FailureEvent(
        behaviour_id=4,
        behaviour="enter_room",
        reason="blocked",
        label="ball",
        parameters=[KeyValue("entrance", "2")],
    )
    report = failure_report(event)
    assert (report.behaviour, report.label, report.parameters) == (
        "enter_room",
        "ball",
        {"entrance": "2"},
    )


def test_perception_reaches_the_memory_only_at_sensor_integration_with_its_stamp():
    cache = PerceptionCache((SYMBOLS,))
    memory = Memory(FakeClock(start=20.0))
    message = SymbolicRepresentation(concepts=[red_ball()])
    message.header.stamp = rospy.Time.from_sec(12.5)
    cache._callback(message, (SYMBOLS, symbols))
    assert memory.last("symbols") is None
    cache.integrate(memory)
    observation = memory.last("symbols")
    assert (observation.value, observation.stamp) == (("nearby-red-middle-ball",), 12.5)


def test_a_message_that_cannot_be_read_is_dropped_and_the_next_one_is_kept():
    cache = PerceptionCache((SYMBOLS,))
    memory = Memory(FakeClock())
    broken = SymbolicRepresentation(concepts=[Concept(type="ball", properties=[None])])
    cache._callback(broken, (SYMBOLS, symbols))
    good = SymbolicRepresentation()
    good.header.stamp = rospy.Time.from_sec(1.0)
    cache._callback(good, (SYMBOLS, symbols))
    cache.integrate(memory)
    assert [o.value for o in memory.recent("symbols", window=10.0)] == [("nothing",)]


def test_what_the_robot_says_is_a_sentence():
    assert sentence("the entrance is blocked") == "The entrance is blocked."
    assert sentence("I will ask.") == "I will ask."
    assert sentence("") == ""
