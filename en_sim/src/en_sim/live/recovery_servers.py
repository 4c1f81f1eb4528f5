"""Push, ask and the alternative route as actions of their own (``rs_msgs/RecoveryAction``).

Served by the ``rita_sim`` node beside its world, under the node's namespace:
``~push``, ``~ask`` and ``~alternative_route``. A goal names the entrance where the task
failed (and, for the alternative route, the entrances it may take instead); the world
carries the behaviour out in the physics as it does a commanded one (`ArenaWorld.command`),
and its end ends the goal:

- finished: SUCCEEDED, outcome ``SUCCESS``;
- failed: ABORTED, outcome ``FAILURE``, the reason as the status text and the message
  ("the obstacle did not move when pushed", "nobody gave way", ...);
- a goal the world cannot carry out (an unknown entrance, no other entrance): REJECTED,
  outcome ``BAD_GOAL``;
- cancelled by the client: PREEMPTED (RECALLED before it started), outcome ``CANCELED``;
  a goal whose behaviour the world ended with its episode (a new ``enter_room``): ABORTED.

Action callbacks run on rospy's threads: they only queue work for the simulation loop,
which owns pybullet (the node's inbox), as every other input of the node does.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from typing import Any

import actionlib
from actionlib_msgs.msg import GoalStatus

from en_sim.world_behaviours import BehaviourState, Command, WorldBehaviour
from rs_msgs.msg import RecoveryAction, RecoveryFeedback, RecoveryResult

from .world import ArenaWorld, Report

SERVED = (WorldBehaviour.PUSH, WorldBehaviour.ASK, WorldBehaviour.ALTERNATIVE_ROUTE)

FIRST_ID = 2**32
"""The world's instance ids of served goals: above the brain's (uint32), so that neither
takes the other's."""


class RecoveryServers:
    """The three recovery action servers over one `ArenaWorld`."""

    def __init__(self, world: ArenaWorld, queue: Callable[[Callable[[], None]], None]) -> None:
        self.world = world
        self.queue = queue
        """Runs a job in the simulation loop."""
        self.goals: dict[int, Any] = {}
        """Instance id -> the goal handle it carries out."""
        self._ids = itertools.count(FIRST_ID)

    def setup(self) -> None:
        self.servers = []
        for kind in SERVED:
            server = actionlib.ActionServer(
                f"~{kind.value}",
                RecoveryAction,
                goal_cb=self._goal_callback(kind),
                cancel_cb=lambda handle: self.queue(lambda: self._cancel(handle)),
                auto_start=False,
            )
            server.start()
            self.servers.append(server)

    # -- callbacks: queue only -----------------------------------------------------------
    def _goal_callback(self, kind: WorldBehaviour) -> Callable[[Any], None]:
        def received(handle: Any) -> None:
            self.queue(lambda: self._start(kind, handle))

        return received

    # -- in the loop ---------------------------------------------------------------------
    def _start(self, kind: WorldBehaviour, handle: Any) -> None:
        if handle.get_goal_status().status != GoalStatus.PENDING:
            return  # cancelled before the loop came to it (RECALLED)
        goal = handle.get_goal()
        parameters = {"entrance": goal.entrance or "1"}
        if goal.entrances:
            parameters["entrances"] = ",".join(goal.entrances)
        id = next(self._ids)
        try:
            self.world.command(id, kind, Command.START, parameters)
        except ValueError as error:
            result = RecoveryResult(outcome=RecoveryResult.BAD_GOAL, message=str(error))
            handle.set_rejected(result, str(error))
            return
        handle.set_accepted(f"{kind.value} started")
        self.goals[id] = handle

    def _cancel(self, handle: Any) -> None:
        for id, served in list(self.goals.items()):
            if served.get_goal_id().id == handle.get_goal_id().id:
                self.world.command(id, served_kind(self.world, id), Command.CANCEL, {})
                del self.goals[id]
                result = RecoveryResult(outcome=RecoveryResult.CANCELED, message="cancelled")
                handle.set_canceled(result, "cancelled")
                return
        if handle.get_goal_status().status in (GoalStatus.PENDING, GoalStatus.RECALLING):
            handle.set_canceled(
                RecoveryResult(outcome=RecoveryResult.CANCELED, message="cancelled"), "cancelled"
            )

    def report(self, report: Report) -> bool:
        """Ends or updates the goal ``report`` is on; False: not a served goal's."""
        handle = self.goals.get(report.id)
        if handle is None:
            return False
        if report.state is BehaviourState.FINISHED:
            del self.goals[report.id]
            handle.set_succeeded(RecoveryResult(outcome=RecoveryResult.SUCCESS), "succeeded")
        elif report.state is BehaviourState.FAILED:
            del self.goals[report.id]
            result = RecoveryResult(outcome=RecoveryResult.FAILURE, message=report.reason)
            handle.set_aborted(result, report.reason)
        else:
            handle.publish_feedback(RecoveryFeedback(state=report.state.value))
        return True

    def end_orphans(self) -> None:
        """Abort the goals whose behaviour the world ended unreported (a new episode)."""
        for id in [id for id in self.goals if id not in self.world.instances]:
            handle = self.goals.pop(id)
            text = "ended with its episode: a new enter_room started"
            handle.set_aborted(RecoveryResult(outcome=RecoveryResult.FAILURE, message=text), text)


def served_kind(world: ArenaWorld, id: int) -> WorldBehaviour:
    return world.instances[id].behaviour.kind
