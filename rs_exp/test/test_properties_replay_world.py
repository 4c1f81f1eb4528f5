"""Property test of the dataset world as its action servers drive it
(`rs_exp.dataset_world_actions`): whatever goals any client sends, in any order, from any
instance, every goal ends.

A client here is anyone: the brain, a restarted brain, a test, a user with `rostopic`.
Each goal becomes one command, as the node's servers make it: a move_base goal of an
instance is `ReplayWorld.enter_command`, a Recovery goal a start of its solution under a
fresh id. The servers end a goal at the world's first report on its command (a task's by
its instance: the newest goal of the instance; a newer one cancels the older). Left
alone long enough, the world must have reported on every goal still open, or the client
waits for ever (the brain only until its result timeout).
"""

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from en_sim.world_behaviours import Command as Verb
from en_sim.world_behaviours import WorldBehaviour
from rs_behavior_recovery.solutions import SOLUTIONS, Solution
from rs_exp.replay_world import Command, PlannedAttempt, ReplayWorld
from rs_exp.reward import RewardModel

KINDS = (WorldBehaviour.PUSH, WorldBehaviour.ASK, WorldBehaviour.ALTERNATIVE_ROUTE)
GOALS = st.one_of(
    st.tuples(st.just("task"), st.integers(1, 3)),
    st.tuples(st.just("solution"), st.sampled_from(KINDS)),
    st.tuples(st.just("wait"), st.floats(0.0, 30.0)),
)


class Servers:
    """The goals the node's servers hold open, ended by the world's reports."""

    def __init__(self):
        self.tasks, self.solutions, self.ended = {}, set(), []

    # WorldOutput
    def perceive(self, attempt, stamp):
        pass

    def failure(self, command, attempt, stamp):
        pass

    def status(self, command, state, stamp, reason="", label=""):
        if command.behaviour is WorldBehaviour.ENTER_ROOM:
            if self.tasks.pop(command.id, None) is not None:
                self.ended.append((command.id, state))
        elif command.id in self.solutions:
            self.solutions.remove(command.id)
            self.ended.append((command.id, state))


@given(
    bests=st.lists(st.sampled_from(SOLUTIONS), min_size=1, max_size=4),
    goals=st.lists(GOALS, max_size=25),
    seed=st.integers(0, 2**16),
)
def test_every_goal_of_any_client_ends(bests, goals, seed):
    plan = [PlannedAttempt(n + 1, n, n, n, b.value, b) for n, b in enumerate(bests)]
    servers = Servers()
    world = ReplayWorld(
        plan, servers, RewardModel.from_file(), np.random.default_rng(seed), start=0.0
    )
    ids = iter(range(1000, 2000))
    for kind, value in goals:
        if kind == "wait":
            world.advance(value)
            continue
        if kind == "task":
            command = world.enter_command(value, (("entrance", "1"),))
            servers.tasks[value] = command  # a newer goal of the instance cancels the older
        else:
            command = Command(next(ids), value, Verb.START)
            servers.solutions.add(command.id)
        for refused in world.advance(0.0, [command]):
            servers.status(refused, None, world.now, "refused")
    for _ in range(40):  # long enough for any solution (SPEC 2's durations) to end
        world.advance(5.0)
    assert not servers.tasks and not servers.solutions, (servers.tasks, servers.solutions)


def test_the_property_runs_the_cases_it_is_about():
    """A push resumed before its failure, and an attempt abandoned mid-recovery, both end."""
    failing = RewardModel(
        duration=np.full(len(SOLUTIONS), 10.0),
        noise=np.zeros(len(SOLUTIONS)),
        success=np.zeros(len(SOLUTIONS)),
        safe=SOLUTIONS.index(Solution.ALTERNATIVE_ROUTE),
    )
    plan = [PlannedAttempt(n + 1, n, n, n, "ball", Solution.PUSH) for n in range(3)]
    servers = Servers()
    world = ReplayWorld(plan, servers, failing, np.random.default_rng(0), start=0.0)
    servers.tasks[1] = world.enter_command(1)
    world.advance(0.0, [servers.tasks[1]])
    world.advance(3.0)  # failed
    servers.solutions.add(50)
    world.advance(0.0, [Command(50, WorldBehaviour.PUSH, Verb.START)])
    servers.tasks[1] = world.enter_command(1)  # resumed before the push ended
    assert servers.tasks[1].command is Verb.RESUME
    world.advance(0.0, [servers.tasks[1]])
    world.advance(20.0)
    assert not servers.tasks and not servers.solutions
    servers.tasks[2] = world.enter_command(2)
    world.advance(0.0, [servers.tasks[2]])
    world.advance(3.0)
    servers.solutions.add(51)
    world.advance(0.0, [Command(51, WorldBehaviour.ASK, Verb.START)])
    servers.tasks[3] = world.enter_command(3)  # a restarted brain: attempt 2 is abandoned
    world.advance(0.0, [servers.tasks[3]])
    assert 51 not in servers.solutions
