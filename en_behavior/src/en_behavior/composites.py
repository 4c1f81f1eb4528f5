"""Behaviours that organise other behaviours."""

from __future__ import annotations

from collections.abc import Callable

from en_behavior.behaviour import Behaviour
from en_behavior.state import BehaviourState


class Repeat(Behaviour):
    """Runs ``make_child(n)`` for n = 0, 1, ... one after the other, until ``until()``.

    The top level of an experiment: each child is one episode (e.g. enter the room).
    A child that fails has already been through the failure handling, so a failed
    episode is counted and the next one starts; the parent of a top-level task is the
    person who gave it, and for an experiment that person wants the next episode.
    """

    def __init__(
        self,
        name: str,
        make_child: Callable[[int], Behaviour],
        until: Callable[[], bool] = lambda: False,
    ) -> None:
        super().__init__(name)
        self.make_child = make_child
        self.until = until
        self.episodes = 0
        self.finished = 0
        self.failed = 0
        self.current: Behaviour | None = None

    def on_start(self) -> None:
        self.episodes = self.finished = self.failed = 0
        self._next()

    def update(self) -> None:
        assert self.current is not None
        if not self.current.state.is_ended:
            return  # running, halted, or waiting for its precondition
        if self.current.state is BehaviourState.FINISHED:
            self.finished += 1
        else:
            self.failed += 1
        if self.until():
            self.finish()
        else:
            self._next()

    def _next(self) -> None:
        self.current = self.start_child(self.make_child(self.episodes))
        self.episodes += 1
