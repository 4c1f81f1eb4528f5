"""A brain that dies and restarts while its world lives on stores only what the world
caused: the real brain pieces (task, failure handling, ground-truth recoverer, SQLite
store with replay) against the dataset world's logic, with the world as the clock.

A new brain process numbers its instances from a new random start
(``en_behavior.remote.first_id``). The journal of the world's outcomes is the
truth every stored experience is checked against."""

import itertools
import subprocess
import sys

import numpy as np
import pytest

from en_behavior import remote
from en_behavior.brain import Brain
from en_behavior.clock import Clock
from en_behavior.config import TaskConfig
from en_behavior.failure_handling import FailureHandler
from en_behavior.memory import Memory
from en_behavior.remote import Executor, ExecutorStatus
from en_behavior.storage import SqlExperienceStore, replay
from en_behavior.task import attempt_budget, build_task
from rs_behavior_recovery import registry
from rs_exp.replay_world import Command, ReplayWorld, plan_attempts
from rs_exp.reward import RewardModel
from rs_exp.scenario import load_scenario


class WorldClock(Clock):
    def __init__(self, world):
        self.world = world

    def now(self):
        return self.world.now


class WorldExecutor(Executor):
    """One brain life's executor: commands to the world, the world's reports on the ids
    this life issued (a report on any other id is dropped: the action executor hears only
    of the goals it sent)."""

    def __init__(self):
        self.names, self.reports, self.outbox = {}, {}, []

    def send(self, command, behaviour):
        self.names[behaviour.id] = behaviour.name
        parameters = tuple((str(k), str(v)) for k, v in sorted(behaviour.parameters.items()))
        self.outbox.append(Command.parse(behaviour.id, behaviour.name, command.value, parameters))

    def status(self, id):
        return self.reports.get(id)

    def forget(self, id):
        self.reports.pop(id, None)

    def take(self):
        taken, self.outbox = self.outbox, []
        return taken

    def report(self, command, state, stamp, reason, label):
        if self.names.get(command.id) == command.behaviour.value:
            self.reports[command.id] = ExecutorStatus(
                command.id, command.behaviour.value, state, stamp, reason, label
            )


class Wire:
    """The world's output, to whichever brain life listens now."""

    executor: WorldExecutor | None = None

    def perceive(self, attempt, stamp):
        pass

    def failure(self, command, attempt, stamp):
        pass

    def status(self, command, state, stamp, reason="", label=""):
        if self.executor is not None:
            self.executor.report(command, state, stamp, reason, label)


def make_world(seed):
    plan = plan_attempts(load_scenario("scenario1"), None, seed, attempts=100)
    wire, journal = Wire(), []
    world = ReplayWorld(
        plan,
        wire,
        RewardModel.from_file(),
        np.random.default_rng(seed + 1),
        approach=1.0,
        journal=journal.append,
    )
    return world, wire, journal


def live(world, wire, path, seed, stop=lambda: False, attempts=0):
    """One life of the brain on the store at ``path``, until ``stop()`` or ``attempts``."""
    executor = wire.executor = WorldExecutor()
    store = SqlExperienceStore(path, robot="amigo")
    recoverer = registry.create("ground_truth", {}, random_state=seed)
    handler = FailureHandler(recoverer, store=store)
    replay(store, recoverer)
    handler.attempts = store.last_attempt()
    budget = attempt_budget(handler, handler.attempts + attempts) if attempts else stop
    root = build_task(TaskConfig(), executor, handler, np.random.default_rng(seed), until=budget)
    brain = Brain(root, Memory(WorldClock(world)), rate=10.0)
    brain.run(
        sleep=lambda seconds: world.advance(seconds, executor.take()),
        should_stop=lambda: stop() or world.now > 10_000,
    )
    store.close()


def dies_at_failure(world, number):
    """True once the world reported failure ``number`` and the brain has not yet chosen."""
    pending = world.pending
    return pending is not None and pending.attempt.number == number and pending.chosen is None


def false_experiences(path, journal):
    caused = {round(o.failed_at, 6): (o.solution, o.success) for o in journal if not o.abandoned}
    with SqlExperienceStore(path, robot="reader") as store:
        kept = store.experiences()
    assert kept, "the brain stored experiences"
    return [e for e in kept if caused.get(round(e.stamp, 6)) != (e.solution, e.success)], kept


@pytest.mark.parametrize("dies_at", [1, 3])
def test_a_restarted_brain_stores_only_outcomes_its_world_caused(tmp_path, monkeypatch, dies_at):
    world, wire, journal = make_world(seed=4)
    path = tmp_path / "experience.db"
    live(world, wire, path, seed=4, stop=lambda: dies_at_failure(world, dies_at))
    monkeypatch.setattr(remote, "_ids", itertools.count(remote.first_id()))  # a new process
    live(world, wire, path, seed=5, attempts=6)
    false, kept = false_experiences(path, journal)
    assert false == []
    assert [o.attempt for o in journal if o.abandoned] == [dies_at], "the dead brain's failure"
    assert len(kept) == dies_at - 1 + 6


def test_with_ids_that_restart_the_old_failure_is_taken_for_the_new_brains_and_stored_falsely(
    tmp_path, monkeypatch
):
    """The check above bites: ids restarting where the dead brain's did (the fault it
    guards against) store an experience the world never caused."""
    world, wire, journal = make_world(seed=4)
    path = tmp_path / "experience.db"
    first = remote.FIRST_ID
    monkeypatch.setattr(remote, "_ids", itertools.count(first))
    live(world, wire, path, seed=4, stop=lambda: dies_at_failure(world, 1))
    monkeypatch.setattr(remote, "_ids", itertools.count(first))  # the new brain: the same ids
    live(world, wire, path, seed=5, attempts=6)
    false, _ = false_experiences(path, journal)
    assert false, "a failed recovery the world never reported was stored"


def test_every_brain_process_starts_its_ids_at_another_random_number():
    code = "from en_behavior import remote; print(remote.FIRST_ID)"
    starts = {
        int(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).stdout)
        for _ in range(3)
    }
    assert len(starts) == 3
    assert all(1 <= start < remote.ID_SPACE - remote.ID_RUN for start in starts)
