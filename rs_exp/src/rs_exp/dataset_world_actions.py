"""The dataset world's behaviours as actions: what the brain's action executor drives.

The ``dataset_world`` node serves, as RITA's world does (``rita_sim`` with en_nav's
move_base):

- ``~move_base`` (``move_base``; ``move_base_msgs/MoveBaseAction``): each goal is a leg of
  the task ``enter_room`` of the instance the last ``next_attempt`` staged. It starts the
  attempt (approach, the replayed situation, the failure), is its Continue, or resumes it
  after a push or an ask (`ReplayWorld.enter_command`). The failure is ABORTED with
  "the entrance is blocked"; the target pose is not read (the replayed entrance is the
  scenario's). A goal with no staged instance is an attempt of its own.
- ``~push``, ``~ask``, ``~alternative_route`` (``rs_msgs/RecoveryAction``): the solutions.
  They end SUCCEEDED (outcome ``SUCCESS``) or ABORTED (``FAILURE``, with the world's reason
  as status text and message) when the reward model says, counted from the goal.
- ``~next_attempt`` (``rs_msgs/NextAttempt``): the instance and entrance of the next
  ``enter_room``; it answers at once.

What the world cannot carry out (resuming an instance that did not fail, a second
solution under way) is ABORTED with the reason, and so are the goals of an attempt
abandoned mid-recovery. A cancelled goal is PREEMPTED at once; the world's outcome of it
is dropped. Every goal ends (the property test of the replay world).
The failure event on ``failure`` names the instance, as the executor waits for it.

Callbacks run on rospy's threads and only queue: the clock loop takes the goals
(`ActionFront.take`), which own the world, and the world's reports end them from there.
"""

from __future__ import annotations

import itertools
import threading
from collections.abc import Callable
from typing import Any

import actionlib
import rospy
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseResult

from en_sim.world_behaviours import BehaviourState, WorldBehaviour
from en_sim.world_behaviours import Command as Verb
from rs_exp.replay_world import Command, ReplayWorld
from rs_msgs.msg import RecoveryAction, RecoveryResult
from rs_msgs.srv import NextAttempt, NextAttemptRequest, NextAttemptResponse

SOLUTIONS = (WorldBehaviour.PUSH, WorldBehaviour.ASK, WorldBehaviour.ALTERNATIVE_ROUTE)

FIRST_ID = 2**32
"""The world's own instance ids (goals without a staged instance, solutions): above the
brain's (uint32), so that neither takes the other's."""

Job = Callable[[ReplayWorld], "Command | None"]
"""Queued work for the clock loop; a command for the world, or None."""


class ActionFront:
    """The action servers and the staging service over one `ReplayWorld`."""

    def __init__(self, move_base: str = "move_base") -> None:
        self.move_base = move_base
        self._lock = threading.Lock()
        self._jobs: list[Job] = []
        self._ids = itertools.count(FIRST_ID)
        self._staged: tuple[int, tuple[tuple[str, str], ...]] | None = None
        self._tasks: dict[int, Any] = {}
        """``enter_room`` instance id -> the goal handle of its newest leg."""
        self._solutions: dict[int, Any] = {}
        """Solution instance id -> its goal handle."""
        self._servers: list[actionlib.ActionServer] = []

    def setup(self) -> None:
        task = actionlib.ActionServer(
            self.move_base,
            MoveBaseAction,
            goal_cb=lambda handle: self._queue(lambda world: self._task(world, handle)),
            cancel_cb=self._cancel_callback(MoveBaseResult()),
            auto_start=False,
        )
        self._servers.append(task)
        cancelled = RecoveryResult(outcome=RecoveryResult.CANCELED, message="cancelled")
        for kind in SOLUTIONS:
            self._servers.append(
                actionlib.ActionServer(
                    f"~{kind.value}",
                    RecoveryAction,
                    goal_cb=self._solution_callback(kind),
                    cancel_cb=self._cancel_callback(cancelled),
                    auto_start=False,
                )
            )
        for server in self._servers:
            server.start()
        rospy.Service("~next_attempt", NextAttempt, self._next_attempt)

    def connected(self) -> bool:
        """Every server has a client that sends goals and reads results."""
        return all(
            server.goal_sub.get_num_connections() and server.result_pub.get_num_connections()
            for server in self._servers
        )

    # -- callbacks: queue only -----------------------------------------------------------
    def _queue(self, job: Job) -> None:
        with self._lock:
            self._jobs.append(job)

    def _solution_callback(self, kind: WorldBehaviour) -> Callable[[Any], None]:
        def received(handle: Any) -> None:
            self._queue(lambda world: self._solution(kind, handle))

        return received

    def _cancel_callback(self, result: Any) -> Callable[[Any], None]:
        """Cancels end a goal of this server with ``result``."""

        def received(handle: Any) -> None:
            self._queue(lambda world: self._cancel(handle, result))

        return received

    def _next_attempt(self, request: NextAttemptRequest) -> NextAttemptResponse:
        parameters = (("entrance", request.entrance),) if request.entrance else ()
        with self._lock:
            self._staged = (int(request.instance), parameters)
        return NextAttemptResponse(success=True, message=f"instance {request.instance} staged")

    # -- in the clock loop ---------------------------------------------------------------
    def take(self, world: ReplayWorld) -> list[Command]:
        """The commands of the goals that came since the last call, their goals accepted."""
        with self._lock:
            jobs, self._jobs = self._jobs, []
        return [command for job in jobs if (command := job(world)) is not None]

    def _task(self, world: ReplayWorld, handle: Any) -> Command | None:
        if handle.get_goal_status().status != GoalStatus.PENDING:
            return None  # cancelled before the loop came to it (RECALLED)
        with self._lock:
            staged = self._staged
        id, parameters = staged if staged is not None else (next(self._ids), ())
        older = self._tasks.get(id)
        if older is not None and _active(older):
            older.set_canceled(MoveBaseResult(), "superseded by a newer goal of the attempt")
        handle.set_accepted("enter_room")
        self._tasks[id] = handle
        return world.enter_command(id, parameters)

    def _solution(self, kind: WorldBehaviour, handle: Any) -> Command | None:
        if handle.get_goal_status().status != GoalStatus.PENDING:
            return None
        goal = handle.get_goal()
        parameters = (("entrance", goal.entrance),) if goal.entrance else ()
        if goal.entrances:
            parameters += (("entrances", ",".join(goal.entrances)),)
        id = next(self._ids)
        handle.set_accepted(f"{kind.value} started")
        self._solutions[id] = handle
        return Command(id, kind, Verb.START, parameters)

    def _cancel(self, handle: Any, result: Any) -> None:
        goal_id = handle.get_goal_id().id
        for served in (self._tasks, self._solutions):
            for id, current in list(served.items()):
                if current.get_goal_id().id == goal_id:
                    del served[id]
        if handle.get_goal_status().status in (
            GoalStatus.PENDING,
            GoalStatus.ACTIVE,
            GoalStatus.RECALLING,
            GoalStatus.PREEMPTING,
        ):
            handle.set_canceled(result, "cancelled")

    # -- the world's reports -------------------------------------------------------------
    def status(self, command: Command, state: BehaviourState, reason: str = "") -> None:
        """End the goal ``command`` came from as the world reports it."""
        task = command.behaviour is WorldBehaviour.ENTER_ROOM
        handle = (self._tasks if task else self._solutions).pop(command.id, None)
        if handle is None or not _active(handle):
            return  # cancelled or superseded meanwhile
        if state is BehaviourState.FINISHED:
            result = MoveBaseResult() if task else RecoveryResult(outcome=RecoveryResult.SUCCESS)
            handle.set_succeeded(result, "succeeded")
        else:
            result = (
                MoveBaseResult()
                if task
                else RecoveryResult(outcome=RecoveryResult.FAILURE, message=reason)
            )
            handle.set_aborted(result, reason or state.value)

    def refuse(self, command: Command) -> None:
        """The world cannot carry ``command`` out: its goal is ABORTED, saying so."""
        self.status(
            command,
            BehaviourState.FAILED,
            f"the world cannot {command.command.value} {command.behaviour.value} here",
        )


def _active(handle: Any) -> bool:
    return handle.get_goal_status().status in (GoalStatus.ACTIVE, GoalStatus.PREEMPTING)
