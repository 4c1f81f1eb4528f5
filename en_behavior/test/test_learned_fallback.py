"""The py_trees Fallback that orders its recoveries by the recoverer's choice.

A test tree: a Fallback of four recoveries, each a scripted behaviour that runs two ticks
and then succeeds only against the obstacles it clears; the failure at hand is drawn per
run with a seed and named by a status text. The Fallback must learn to put the right
child first.
"""

import numpy as np
import py_trees
import pytest

from en_behavior.clock import FakeClock
from en_behavior.experience import InMemoryExperienceStore
from en_behavior.learned_fallback import LearnedFallback
from rs_behavior_recovery.recoverer import FailureStatus
from rs_behavior_recovery.registry import create

CLEARS = {"open_door": {"door"}, "ask": {"person"}, "push": {"box"}, "wait": {"glitch"}}
TEXTS = {
    "door": "the door is closed",
    "person": "a person is in the way",
    "box": "a box blocks the way",
    "glitch": "the planner timed out",
}
BEST = {"door": "open_door", "person": "ask", "box": "push", "glitch": "wait"}


class Scripted(py_trees.behaviour.Behaviour):
    """Runs ``ticks`` ticks (the clock advancing a second each), then succeeds if it clears
    the world's obstacle."""

    def __init__(self, name, world, clock, ticks=2):
        super().__init__(name)
        self.world, self.clock, self.ticks, self.left = world, clock, ticks, 0

    def initialise(self):
        self.left = self.ticks

    def update(self):
        self.clock.advance(1.0)
        self.left -= 1
        if self.left > 0:
            return py_trees.common.Status.RUNNING
        if self.world["obstacle"] in CLEARS[self.name]:
            return py_trees.common.Status.SUCCESS
        return py_trees.common.Status.FAILURE


def make_tree(seed, store=None):
    clock, world = FakeClock(), {"obstacle": "door"}
    children = [Scripted(name, world, clock) for name in CLEARS]
    fallback = LearnedFallback(
        "recover",
        children,
        create("ground_truth", random_state=seed),
        failure=lambda: FailureStatus("aborted", TEXTS[world["obstacle"]]),
        clock=clock,
        store=store,
    )
    return fallback, world


def run_once(fallback):
    fallback.tick_once()
    while fallback.status == py_trees.common.Status.RUNNING:
        fallback.tick_once()
    return fallback.status


def first_children(seed, runs=100, store=None):
    fallback, world = make_tree(seed, store)
    rng = np.random.default_rng(seed)
    firsts = []
    for _ in range(runs):
        world["obstacle"] = str(rng.choice(list(TEXTS)))
        assert run_once(fallback) == py_trees.common.Status.SUCCESS
        firsts.append((world["obstacle"], fallback.order_[0]))
    return firsts


def test_the_best_child_comes_first_in_90_percent_of_the_last_20_runs():
    rates = []
    for seed in range(20):
        last = first_children(seed)[-20:]
        rates.append(sum(BEST[o] == first for o, first in last) / len(last))
    assert np.mean(rates) >= 0.93
    assert np.mean(np.array(rates) >= 0.9) >= 0.85


def test_every_child_tried_is_an_attempt_in_the_store_and_only_the_last_succeeded():
    store = InMemoryExperienceStore()
    fallback, world = make_tree(0, store)
    world["obstacle"] = "box"
    run_once(fallback)
    tried = [e.solution for e in store.experiences()]
    assert tried == fallback.order_[: tried.index("push") + 1]
    assert [e.success for e in store.experiences()] == [False] * (len(tried) - 1) + [True]
    assert store.experiences()[-1].state == "aborted: a box blocks the way"


def test_an_interrupted_fallback_learns_nothing():
    store = InMemoryExperienceStore()
    fallback, world = make_tree(0, store)
    fallback.tick_once()
    fallback.stop(py_trees.common.Status.INVALID)
    assert len(store) == 0


def test_children_need_distinct_names():
    clock, world = FakeClock(), {"obstacle": "door"}
    with pytest.raises(ValueError, match="distinct names"):
        LearnedFallback(
            "r",
            [Scripted("a", world, clock), Scripted("a", world, clock)],
            create("ground_truth"),
            failure=lambda: FailureStatus("aborted"),
        )
