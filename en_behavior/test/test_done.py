"""The brain's end: the attempt budget, the last attempt closed, the summary it logs."""

import numpy as np
import pytest
from behaviour_doubles import RecordingListener, ScriptedRecoverer
from test_experience_recording import make_experience

from en_behavior.brain import Brain
from en_behavior.clock import FakeClock
from en_behavior.config import ConfigError, TaskConfig, load_config
from en_behavior.experience import best_solutions, describe
from en_behavior.failure_handling import FailureHandler
from en_behavior.memory import Memory
from en_behavior.remote import Executor, ExecutorStatus
from en_behavior.state import BehaviourState, Command
from en_behavior.task import attempt_budget, build_task


class BlockedEntrances(Executor):
    """Every new ``enter_room`` fails (the entrance is blocked, a ball); a push finishes two
    seconds after its start, and so does the resumed ``enter_room``."""

    def __init__(self, clock):
        self.clock = clock
        self.commands = []
        self.names = {}
        self.due = {}  # id -> (state, stamp, reason, label)
        self.reports = {}

    def send(self, command, behaviour):
        self.commands.append((command, behaviour.name, behaviour.id))
        self.names[behaviour.id] = behaviour.name
        now = self.clock.now()
        if command is Command.START and behaviour.name == "enter_room":
            self.due[behaviour.id] = (BehaviourState.FAILED, now + 1.0, "blocked", "ball")
        elif command in (Command.START, Command.RESUME):
            self.due[behaviour.id] = (BehaviourState.FINISHED, now + 2.0, "", "")

    def status(self, id):
        due = self.due.get(id)
        if due is not None and due[1] <= self.clock.now():
            state, stamp, reason, label = self.due.pop(id)
            self.reports[id] = ExecutorStatus(id, self.names[id], state, stamp, reason, label)
        return self.reports.get(id)


def run_brain(attempts):
    clock = FakeClock()
    executor = BlockedEntrances(clock)
    listener = RecordingListener()
    handler = FailureHandler(ScriptedRecoverer(["push"] * (attempts + 5)), listener=listener)
    root = build_task(
        TaskConfig(),
        executor,
        handler,
        np.random.default_rng(0),
        until=attempt_budget(handler, attempts),
    )
    brain = Brain(root, Memory(clock), rate=10.0)
    brain.run(sleep=clock.advance, should_stop=lambda: clock.now() > 1000.0)
    return brain, handler, listener, executor


def test_the_brain_stops_once_its_last_attempt_is_closed_and_starts_no_further_episode():
    brain, handler, listener, executor = run_brain(3)
    assert brain.root.state is BehaviourState.FINISHED
    assert handler.attempts == 3
    # Closed: learned from, stored and reported before run() returned.
    assert [e.attempt for e in handler.store.experiences()] == [1, 2, 3]
    assert [e.attempt for e in listener.experiences] == [1, 2, 3]
    assert all(e.success for e in listener.experiences)
    assert len(handler.recoverer.learned) == 3
    episodes = {i for command, name, i in executor.commands if name == "enter_room"}
    assert len(episodes) == 3, "no fourth episode was started"
    last_enter = max(episodes)
    assert executor.commands[-1] == (Command.RESUME, "enter_room", last_enter)


def test_the_budget_counts_the_handlers_attempts_none_means_no_end_negative_is_refused():
    handler = FailureHandler(ScriptedRecoverer([]))
    spent = attempt_budget(handler, 3)
    handler.attempts = 2
    assert not spent()
    handler.attempts = 3
    assert spent()  # asked by Repeat only once an episode ended: see the test above
    forever = attempt_budget(handler, 0)
    handler.attempts = 10**6
    assert not forever()
    with pytest.raises(ValueError, match="attempts"):
        attempt_budget(handler, -1)


def test_exit_when_done_is_off_by_default_and_must_be_a_bool():
    assert load_config().exit_when_done is False
    assert load_config({"exit_when_done": True, "attempts": 5}).exit_when_done is True
    with pytest.raises(ConfigError, match="exit_when_done"):
        load_config({"exit_when_done": "yes"})


def experience(attempt, state, solution, reward):
    base = make_experience(attempt, success=reward > 0, reward=reward)
    return type(base)(**{**base.__dict__, "state": state, "solution": solution})


def test_the_summary_names_each_states_best_solution_by_mean_reward():
    kept = [
        experience(1, "ball", "ask", 0.0),
        experience(2, "ball", "push", 0.09),
        experience(3, "box", "push", 0.0),
        experience(4, "ball", "push", 0.11),
        experience(5, "ball", "continue", 0.095),
        experience(6, "box", "ask", 0.0),
    ]
    best = best_solutions(kept)
    assert list(best) == ["ball", "box"]
    assert best["ball"] == ("push", 2, pytest.approx(0.1))
    assert best["box"] is None
    assert describe(kept) == (
        "6 attempts, 3 resolved, mean reward 0.0492; best by mean reward: "
        "ball: push (2 tries, 0.1000); box: none resolved (2 attempts)"
    )
    assert describe(kept[1:2]).startswith("1 attempt, 1 resolved")
    assert describe(kept[1:2]).endswith("ball: push (1 try, 0.0900)")
    assert describe([]) == "no attempts"
