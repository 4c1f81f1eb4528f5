"""The recovery layer's core without ROS: a scripted server behind it, the real recoverer.

The scripted server fails a goal with a status text that names what is in the way; only
one recovery clears each obstacle (the door: opening it; a person: asking; a glitch:
anything, waiting the quickest). The layer must learn which, per status text.
"""

import numpy as np
import pytest

from en_behavior.clock import FakeClock
from en_behavior.experience import InMemoryExperienceStore
from en_behavior.failure_handling import FailureHandler
from en_behavior.recovery_layer.core import (
    GoalOutcome,
    RecoveryLayer,
    RecoveryOutcome,
    ServerReply,
    Verdict,
)
from en_behavior.recovery_layer.recoveries import (
    RecoveriesError,
    RecoveryKind,
    parse_recoveries,
)
from en_behavior.storage import replay
from rs_behavior_recovery.registry import create

RECOVERIES = parse_recoveries(
    {
        "recoveries": [
            {"name": "wait", "retry": {"delay": 0.5}},
            {"name": "open_door", "service": {"name": "/door/open", "type": "std_srvs/Trigger"}},
            {"name": "ask", "say": {"text": "Please let me pass.", "wait": 2.0}},
            {"name": "push", "action": {"server": "/push", "type": "actionlib/TestAction"}},
        ]
    }
)
OBSTACLES = {
    "door": "the door is closed",
    "person": "a person is in the way",
    "glitch": "the planner timed out",
}
CLEARS = {"door": {"open_door"}, "person": {"ask"}, "glitch": {"wait", "open_door", "ask", "push"}}
BEST = {"door": "open_door", "person": "ask", "glitch": "wait"}
SECONDS = {"wait": 0.5, "open_door": 1.0, "ask": 2.0, "push": 3.0}


class ScriptedPort:
    """One goal against the scripted server: fails while ``obstacle`` stands."""

    def __init__(self, clock: FakeClock, obstacle: str | None, cancel_during: str = ""):
        self.clock = clock
        self.obstacle = obstacle
        self.cancel_during = cancel_during
        self.is_cancelled = False
        self.told: list[str] = []

    def forward(self) -> ServerReply:
        self.clock.advance(1.0)
        if self.obstacle is None:
            return ServerReply(GoalOutcome.SUCCEEDED, "arrived")
        return ServerReply(GoalOutcome.ABORTED, OBSTACLES[self.obstacle])

    def recover(self, recovery):
        if recovery.name == self.cancel_during:
            self.is_cancelled = True
            return RecoveryOutcome.CANCELLED, ""
        self.clock.advance(SECONDS[recovery.name])
        if self.obstacle is not None and recovery.name in CLEARS[self.obstacle]:
            self.obstacle = None
        return RecoveryOutcome.DONE, ""

    def cancelled(self) -> bool:
        return self.is_cancelled

    def feedback(self, text: str) -> None:
        self.told.append(text)


def make_layer(seed: int, store=None, max_attempts: int = 3):
    clock = FakeClock()
    recoverer = create("ground_truth", random_state=seed)
    handler = FailureHandler(
        recoverer,
        store=store if store is not None else InMemoryExperienceStore(),
        max_attempts=max_attempts,
    )
    return RecoveryLayer("/rita/move_base", RECOVERIES, handler, clock), clock


def first_choices(seed: int, goals: int = 100) -> list[tuple[str, str]]:
    """(obstacle, first recovery chosen) of each goal."""
    layer, clock = make_layer(seed)
    rng = np.random.default_rng(seed)
    chosen = []
    for _ in range(goals):
        obstacle = str(rng.choice(list(OBSTACLES)))
        port = ScriptedPort(clock, obstacle)
        report = layer.run(port)
        chosen.append((obstacle, report.tried[0]))
    return chosen


def best_rate(chosen: list[tuple[str, str]]) -> float:
    return sum(BEST[o] == c for o, c in chosen) / len(chosen)


def test_the_best_recovery_per_status_text_is_chosen_in_90_percent_of_the_last_20_of_100_goals():
    rates = [best_rate(first_choices(seed)[-20:]) for seed in range(50)]
    # ε-greedy (ε = 0.05) explores 5% of the time: a mean near 0.96, most seeds >= 0.9.
    assert np.mean(rates) >= 0.93
    assert np.mean(np.array(rates) >= 0.9) >= 0.85


def test_a_goal_gets_the_final_result_and_the_recoveries_it_tried():
    layer, clock = make_layer(3, max_attempts=20)
    port = ScriptedPort(clock, "door")
    report = layer.run(port)
    assert report.verdict is Verdict.SUCCEEDED and "open_door" in report.tried
    assert report.text.endswith("tried: " + ", ".join(report.tried))
    assert port.told and all("trying" in text for text in port.told)
    experiences = layer.handler.store.experiences()
    assert [e.solution for e in experiences] == list(report.tried)
    assert experiences[-1].success and not any(e.success for e in experiences[:-1])
    assert experiences[-1].state == "aborted: the door is closed"


def test_a_goal_is_aborted_after_max_attempts_recoveries_with_the_servers_reason():
    layer, clock = make_layer(0, max_attempts=2)
    port = ScriptedPort(clock, "door")
    port.recover = lambda recovery: (clock.advance(0.1), (RecoveryOutcome.DONE, ""))[1]
    report = layer.run(port)
    assert report.verdict is Verdict.ABORTED and len(report.tried) == 2
    assert "the door is closed" in report.text
    assert len(layer.handler.store.experiences()) == 2


def test_cancelling_during_a_recovery_preempts_the_goal_and_stores_no_unfinished_attempt():
    layer, clock = make_layer(0)
    layer.run(ScriptedPort(clock, "door"))
    stored = len(layer.handler.store.experiences())
    port = ScriptedPort(clock, "person", cancel_during="ask")
    port.recover = lambda recovery: (
        setattr(port, "is_cancelled", True),
        (RecoveryOutcome.CANCELLED, ""),
    )[1]
    report = layer.run(port)
    assert report.verdict is Verdict.PREEMPTED and len(report.tried) == 1
    assert len(layer.handler.store.experiences()) == stored


@pytest.mark.parametrize("outcome", [GoalOutcome.PREEMPTED, GoalOutcome.RECALLED])
def test_a_cancellation_by_the_server_is_no_failure(outcome):
    layer, clock = make_layer(0)
    port = ScriptedPort(clock, None)
    port.forward = lambda: ServerReply(outcome, "cancelled")
    assert layer.run(port).verdict is Verdict.PREEMPTED
    assert layer.handler.attempts == 0


@pytest.mark.parametrize("outcome", [GoalOutcome.REJECTED, GoalOutcome.LOST, GoalOutcome.TIMEOUT])
def test_rejected_lost_and_timed_out_goals_are_failures_the_layer_recovers(outcome):
    layer, clock = make_layer(0)
    replies = iter([ServerReply(outcome, "gone"), ServerReply(GoalOutcome.SUCCEEDED)])
    port = ScriptedPort(clock, None)
    port.forward = lambda: next(replies)
    report = layer.run(port)
    assert report.verdict is Verdict.SUCCEEDED and len(report.tried) == 1
    assert layer.handler.store.experiences()[0].state == f"{outcome.value}: gone"


def test_the_status_text_and_outcome_code_reach_the_recoverer():
    layer, _ = make_layer(0)
    context = layer.context(ServerReply(GoalOutcome.ABORTED, "blocked", code=3), 1.0)
    assert context.status.text == "blocked" and context.status.code == 3
    assert context.label == "aborted: blocked (code 3)"
    assert context.options == ("wait", "open_door", "ask", "push")


def test_a_layer_restarted_from_its_store_goes_on_choosing_what_it_learned():
    store = InMemoryExperienceStore()
    layer, clock = make_layer(5, store=store)
    rng = np.random.default_rng(5)
    for _ in range(60):
        layer.run(ScriptedPort(clock, str(rng.choice(list(OBSTACLES)))))
    restarted, clock2 = make_layer(6)
    assert replay(store, restarted.handler.recoverer, behaviour="/rita/move_base") == len(store)
    fresh, clock3 = make_layer(6)
    chosen, fresh_chosen = [], []
    for _ in range(20):
        obstacle = str(rng.choice(list(OBSTACLES)))
        chosen.append((obstacle, restarted.run(ScriptedPort(clock2, obstacle)).tried[0]))
        fresh_chosen.append((obstacle, fresh.run(ScriptedPort(clock3, obstacle)).tried[0]))
    assert best_rate(chosen) >= 0.9
    assert best_rate(fresh_chosen) < best_rate(chosen)


@pytest.mark.parametrize(
    "document, words",
    [
        ({"recoveries": []}, "non-empty list"),
        ({"recovery": [{"name": "x", "retry": {}}]}, "one key 'recoveries'"),
        ({"recoveries": [{"name": "x"}]}, "exactly one of"),
        ({"recoveries": [{"name": "x", "retry": {}, "say": {"text": "a"}}]}, "exactly one of"),
        ({"recoveries": [{"name": "x y", "retry": {}}]}, "'name' must be a word"),
        ({"recoveries": [{"name": "x", "retry": {"delay": -1}}]}, "negative"),
        ({"recoveries": [{"name": "x", "retry": {"pause": 1}}]}, "unknown field 'pause'"),
        ({"recoveries": [{"name": "x", "service": {"name": "/s"}}]}, "'type' is missing"),
        (
            {"recoveries": [{"name": "x", "action": {"server": "/a", "type": "a/B"}}]},
            "no action type",
        ),
        ({"recoveries": [{"name": "x", "say": {"text": 3}}]}, "recoveries[0] (x).say.text"),
        ({"recoveries": [{"name": "x", "retry": {}}, {"name": "x", "retry": {}}]}, "given twice"),
    ],
)
def test_a_bad_recoveries_file_is_refused_naming_the_entry_and_field(document, words):
    with pytest.raises(RecoveriesError) as raised:
        parse_recoveries(document, "recoveries file r.yaml")
    assert words in str(raised.value) and str(raised.value).startswith("recoveries file r.yaml")
    assert "\n" not in str(raised.value)


def test_each_kind_of_recovery_is_read_with_its_technique():
    kinds = {recovery.name: recovery.kind for recovery in RECOVERIES}
    assert kinds == {
        "wait": RecoveryKind.RETRY,
        "open_door": RecoveryKind.SERVICE,
        "ask": RecoveryKind.SAY,
        "push": RecoveryKind.ACTION,
    }
    assert RECOVERIES[0].technique.value == "continue"
    assert RECOVERIES[1].technique.value == "halt_and_resume"
