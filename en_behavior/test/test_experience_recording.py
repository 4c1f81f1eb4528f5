"""Experiences of thesis 4.4 behind the ExperienceStore interface."""

import pytest
from test_recovery_techniques import World

from en_behavior.experience import Experience, ExperienceStore, InMemoryExperienceStore


def make_experience(attempt, behaviour="enter_room", success=True, reward=0.1):
    return Experience(
        attempt=attempt,
        behaviour=behaviour,
        parameters={"entrance": 1},
        observation="nothing",
        state="none",
        solution="continue",
        technique="continue",
        success=success,
        duration=10.0,
        d_o=10.0,
        d_a=0.0,
        reward=reward,
        stamp=float(attempt),
    )


def test_every_attempt_is_recorded_with_what_thesis_4_4_names():
    world = World(["push"])
    world.recovering.memory.add("symbols", ("nearby-red-middle-ball",))
    world.run()
    (experience,) = world.handler.store.experiences()
    assert experience.behaviour == "enter_room"
    assert experience.parameters == {"entrance": 1}
    assert experience.observation == "nearby-red-middle-ball"
    assert (experience.state, experience.solution, experience.technique) == (
        "ball",
        "push",
        "halt_and_resume",
    )
    assert (experience.success, experience.stamp) == (True, 2.0)
    assert experience.reward == pytest.approx(1 / experience.duration)


def test_the_store_summarises_attempts_successes_and_mean_reward_per_behaviour():
    store = InMemoryExperienceStore()
    store.add(make_experience(1, reward=0.2))
    store.add(make_experience(2, success=False, reward=0.0))
    store.add(make_experience(3, behaviour="grasp", reward=0.5))
    summary = store.summary("enter_room")
    assert (summary.attempts, summary.successes) == (2, 1)
    assert summary.mean_reward == pytest.approx(0.1)
    assert len(store) == 3
    assert [e.attempt for e in store] == [1, 2, 3]


def test_an_empty_store_summarises_to_zeros():
    summary = InMemoryExperienceStore().summary()
    assert (summary.attempts, summary.successes, summary.mean_reward) == (0, 0, 0.0)


def test_any_store_implementing_the_interface_plugs_into_the_failure_handling():
    class ListStore(ExperienceStore):
        def __init__(self):
            self.kept = []

        def add(self, experience):
            self.kept.append(experience)

        def experiences(self, behaviour=None):
            return [e for e in self.kept if behaviour in (None, e.behaviour)]

    world = World(["continue"])
    world.handler.store = store = ListStore()
    world.run()
    assert [e.solution for e in store.kept] == ["continue"]
    assert store.summary().attempts == 1
