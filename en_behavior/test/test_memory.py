"""The central memory (SPEC 1b): last, recent, is-it-now-true, thread safety."""

import threading

import pytest

from en_behavior.clock import FakeClock
from en_behavior.memory import Memory


@pytest.fixture
def clock():
    return FakeClock(start=100.0)


def test_the_last_observation_is_the_newest_one(clock):
    memory = Memory(clock)
    memory.add("symbols", ("ball",))
    clock.advance(1.0)
    memory.add("symbols", ("box",))
    assert memory.last("symbols").value == ("box",)
    assert memory.last("symbols").stamp == 101.0


def test_an_unknown_name_has_no_last_observation(clock):
    assert Memory(clock).last("symbols") is None


def test_the_last_observation_is_none_when_older_than_max_age(clock):
    memory = Memory(clock)
    memory.add("symbols", ("ball",))
    clock.advance(2.0)
    assert memory.last("symbols", max_age=2.0) is not None
    assert memory.last("symbols", max_age=1.9) is None


def test_recent_observations_are_those_within_the_window_oldest_first(clock):
    memory = Memory(clock)
    for value in range(5):
        memory.add("range", value)
        clock.advance(1.0)
    assert [o.value for o in memory.recent("range", window=2.5)] == [3, 4]


def test_a_late_observation_is_kept_in_stamp_order(clock):
    memory = Memory(clock)
    memory.add("range", "new", stamp=100.0)
    memory.add("range", "old", stamp=99.0)
    assert [o.value for o in memory.recent("range", window=10)] == ["old", "new"]
    assert memory.last("range").value == "new"


def test_is_true_asks_the_predicate_of_a_recent_enough_observation(clock):
    memory = Memory(clock)
    memory.add("distance", 0.4)
    assert memory.is_true("distance", lambda d: d < 0.5, max_age=1.0)
    assert not memory.is_true("distance", lambda d: d > 0.5, max_age=1.0)
    clock.advance(1.5)
    assert not memory.is_true("distance", lambda d: d < 0.5, max_age=1.0)
    assert memory.is_true("distance", lambda d: d < 0.5)  # no age limit


def test_is_true_is_false_for_what_was_never_observed(clock):
    assert not Memory(clock).is_true("door_open")


def test_the_memory_keeps_at_most_its_capacity_per_name(clock):
    memory = Memory(clock, capacity=3)
    for value in range(10):
        memory.add("range", value)
    assert [o.value for o in memory.recent("range", window=1)] == [7, 8, 9]


def test_concurrent_writers_and_readers_lose_nothing_and_never_fail(clock):
    memory = Memory(clock, capacity=100_000)
    errors = []

    def write(name):
        for value in range(2000):
            memory.add(name, value)

    def read():
        try:
            for _ in range(2000):
                memory.recent("a", window=1.0)
                memory.is_true("b", lambda v: v >= 0)
        except Exception as error:  # pragma: no cover - reported below
            errors.append(error)

    threads = [threading.Thread(target=write, args=(n,)) for n in "ab"]
    threads += [threading.Thread(target=read) for _ in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert not errors
    assert len(memory.recent("a", window=1.0)) == 2000
    assert len(memory.recent("b", window=1.0)) == 2000
