"""A py_trees Fallback that learns which child recovers the failure at hand.

:class:`LearnedFallback` is a ``py_trees.composites.Selector`` (with memory) whose
children are recoveries. Each time it starts, it reads the failure at hand (a
:class:`~rs_behavior_recovery.recoverer.FailureStatus`, e.g. the status text of the
action that failed, and an observation), and orders its children by the recoverer's
choice: the chosen child first, then the recoverer's choice among the rest, and so on.
It then runs them as a Fallback does. When it ends, every child it tried is an attempt
closed as the brain closes one (:meth:`en_behavior.failure_handling.FailureHandler.close`):
the child that succeeded is rewarded by the inverse of the time since the Fallback
started (thesis 4.2: ``d_o`` from the failure), those that failed earn 0; each attempt is
learned and stored. An interrupted Fallback (stopped INVALID) learns nothing.

As py_trees asks: ``__init__`` configures, ``update`` never blocks (the children do the
work over ticks); the recoverer's choice is made in ``initialise``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from typing import Any

import py_trees

from en_behavior.clock import Clock, MonotonicClock
from en_behavior.experience import ExperienceStore
from en_behavior.failure_handling import Attempt, FailureHandler, RecoveryListener
from en_behavior.recovery_layer.core import begin_attempt
from rs_behavior_recovery.recoverer import FailureContext, FailureStatus, Recoverer
from rs_behavior_recovery.solutions import Technique


class LearnedFallback(py_trees.composites.Selector):
    """Children are recoveries, tried in the order the recoverer chooses for the failure.

    ``failure()`` says what failed when the Fallback starts; ``observation()`` what is
    seen (the newest symbols or camera snapshot, for recoverers that read them).
    """

    def __init__(
        self,
        name: str,
        children: Sequence[py_trees.behaviour.Behaviour],
        recoverer: Recoverer,
        failure: Callable[[], FailureStatus],
        observation: Callable[[], Any] = lambda: None,
        clock: Clock | None = None,
        store: ExperienceStore | None = None,
        listener: RecoveryListener | None = None,
    ) -> None:
        super().__init__(name, memory=True, children=list(children))
        self.children: list[Any]
        names = [child.name for child in self.children]
        if len(set(names)) != len(names) or not names:
            raise ValueError(f"{name}: the children need distinct names, got {names}")
        self.failure = failure
        self.observation = observation
        self.clock = clock or MonotonicClock()
        self.handler = FailureHandler(
            recoverer, store=store, listener=listener, max_attempts=len(names)
        )
        self.order_: list[str] = []
        """The children's names in the order of the current (or last) run."""
        self._attempts: dict[str, Attempt] = {}

    def initialise(self) -> None:
        """Order the children by the recoverer's choices for the failure at hand."""
        status = self.failure()
        context = FailureContext(
            behaviour=self.name,
            options=tuple(child.name for child in self.children),
            label=status.state,
            observation=self.observation(),
            stamp=self.clock.now(),
            status=status,
        )
        by_name = {child.name: child for child in self.children}
        remaining, self._attempts = list(by_name), {}
        recoverer = self.handler.recoverer
        assert recoverer is not None
        while remaining:
            asked = dataclasses.replace(context, options=tuple(remaining))
            decision = recoverer.choose(asked)
            name = decision.solution if decision.solution in remaining else remaining[0]
            self._attempts[name] = Attempt(
                0,
                context,
                dataclasses.replace(decision, solution=name),
                Technique.HALT_AND_RESUME,
                status.text,
                context.stamp,
                context.stamp,
            )
            remaining.remove(name)
        self.order_ = list(self._attempts)
        self.children = [by_name[name] for name in self.order_]
        self.current_child = self.children[0]

    def terminate(self, new_status: py_trees.common.Status) -> None:
        """Learn from the run: the children tried before the one that succeeded failed."""
        if new_status not in (py_trees.common.Status.SUCCESS, py_trees.common.Status.FAILURE):
            return
        succeeded = (
            self.current_child.name if new_status == py_trees.common.Status.SUCCESS else None
        )
        now = self.clock.now()
        for name in self.order_:
            planned = self._attempts[name]
            attempt = begin_attempt(
                self.handler, planned.context, planned.decision, planned.technique, planned.reason
            )
            self.handler.close(attempt, name == succeeded, now)
            if name == succeeded:
                break
        self._attempts = {}
