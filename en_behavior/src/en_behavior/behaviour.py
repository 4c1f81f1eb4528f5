"""Hierarchical behaviours (thesis 3.2, SPEC 1b; after the BORG architecture).

A :class:`Behaviour` is ticked by its parent (the top-level one by the brain) while it
runs. It may start sub-behaviours, which run in parallel and are ticked before their
parent, so a parent sees in the same tick what its children did. A sub-behaviour is
started when its precondition holds; a behaviour finishes by itself once its
postcondition holds. A behaviour ends by ``finished`` or ``failed(reason)``; its parent
or the failure handling may halt, resume and cancel it (thesis 4.1).

Shape as in py_trees: ``__init__`` configures, :meth:`setup` binds the memory and the
clock, the hooks (:meth:`on_start`, :meth:`update`, ...) never block.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

from en_behavior.clock import Clock
from en_behavior.memory import Memory
from en_behavior.state import BehaviourState
from rs_behavior_recovery.recoverer import FailureStatus


@dataclasses.dataclass(frozen=True)
class Failure:
    """Why and when a behaviour failed."""

    reason: str
    """Human-readable cause, e.g. ``entrance blocked``."""
    stamp: float
    """When the failure happened, in seconds of the brain's clock."""
    label: str | None = None
    """Ground-truth failure state, when the world tells it (thesis 4)."""
    status: FailureStatus | None = None
    """What the server said, for a behaviour carried out as an action goal."""


class Behaviour:
    """A node of the behaviour hierarchy. Subclasses override the hooks."""

    def __init__(self, name: str, parameters: Mapping[str, Any] | None = None) -> None:
        self.name = name
        self.parameters: dict[str, Any] = dict(parameters or {})
        self.state = BehaviourState.IDLE
        self.failure: Failure | None = None
        self.started_at: float | None = None
        self.ended_at: float | None = None
        self.parent: Behaviour | None = None
        self.memory: Memory | None = None
        self.clock: Clock | None = None
        self._children: list[Behaviour] = []

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.name!r}, {self.state.value})"

    # -- configuration -------------------------------------------------------------------
    def setup(self, memory: Memory, clock: Clock) -> None:
        """Bind the central memory and the clock (done by the parent or the brain)."""
        self.memory = memory
        self.clock = clock

    # -- hooks for subclasses (none may block) -------------------------------------------
    def precondition(self) -> bool:
        """May this behaviour start now? A queued sub-behaviour waits until it holds."""
        return True

    def postcondition(self) -> bool:
        """Is the goal reached? Checked every tick; when true the behaviour finishes."""
        return False

    def on_start(self) -> None:
        """Called when the behaviour (re)starts."""

    def update(self) -> None:
        """One tick of work; call :meth:`finish` or :meth:`fail` to end."""

    def on_halt(self) -> None:
        """Called when halted."""

    def on_resume(self) -> None:
        """Called when resumed after a halt."""

    def on_cancel(self) -> None:
        """Called when cancelled."""

    # -- life cycle, driven from outside -------------------------------------------------
    def start(self) -> None:
        """Start from the beginning; a failed or halted behaviour starts again (Continue)."""
        if self.state is BehaviourState.RUNNING:
            raise RuntimeError(f"{self!r} is already running")
        self._require_setup()
        self._cancel_children()
        self._children.clear()
        self.state = BehaviourState.RUNNING
        self.failure = None
        self.started_at, self.ended_at = self.now(), None
        self.on_start()

    def halt(self) -> None:
        """Pause a running (or just failed, for Halt and resume) behaviour."""
        if self.state not in (BehaviourState.RUNNING, BehaviourState.FAILED):
            raise RuntimeError(f"cannot halt {self!r}")
        for child in self._children:
            if child.state is BehaviourState.RUNNING:
                child.halt()
        self.state = BehaviourState.HALTED
        self.on_halt()

    def resume(self) -> None:
        """Carry on after :meth:`halt`; the failure that led to the halt is cleared."""
        if self.state is not BehaviourState.HALTED:
            raise RuntimeError(f"cannot resume {self!r}")
        self.state = BehaviourState.RUNNING
        self.failure = None
        for child in self._children:
            if child.state is BehaviourState.HALTED:
                child.resume()
        self.on_resume()

    def cancel(self) -> None:
        """Stop for good (Cancel and replace); a finished behaviour stays finished."""
        if self.state in (BehaviourState.FINISHED, BehaviourState.CANCELLED):
            return
        self._cancel_children()
        self.state = BehaviourState.CANCELLED
        self.ended_at = self.now()
        self.on_cancel()

    def tick(self) -> None:
        """Start waiting children, tick running ones, then this behaviour itself."""
        if self.state is not BehaviourState.RUNNING:
            return
        for child in list(self._children):
            if child.state is BehaviourState.IDLE and child.precondition():
                child.start()
            if child.state is BehaviourState.RUNNING:
                child.tick()
        if self.state is BehaviourState.RUNNING:
            if self.postcondition():
                self.finish()
            else:
                self.update()
        # Finished and cancelled children are done with; failed ones stay, because the
        # failure handling may still halt and resume them.
        self._children = [
            child
            for child in self._children
            if child.state not in (BehaviourState.FINISHED, BehaviourState.CANCELLED)
        ]

    # -- ending, done by the behaviour itself --------------------------------------------
    def finish(self, stamp: float | None = None) -> None:
        """End well (at ``stamp``, default now); running sub-behaviours are cancelled."""
        self._end(BehaviourState.FINISHED, stamp)

    def fail(
        self,
        reason: str,
        label: str | None = None,
        stamp: float | None = None,
        status: FailureStatus | None = None,
    ) -> None:
        """End badly with ``reason`` (``failed(reason)``); running sub-behaviours are cancelled."""
        ended_at = self._end(BehaviourState.FAILED, stamp)
        self.failure = Failure(reason=reason, stamp=ended_at, label=label, status=status)

    # -- sub-behaviours ------------------------------------------------------------------
    def start_child(self, child: Behaviour) -> Behaviour:
        """Adopt ``child``; it starts now if its precondition holds, else once it does."""
        assert self.memory is not None and self.clock is not None
        child.setup(self.memory, self.clock)
        child.parent = self
        if child not in self._children:
            self._children.append(child)
        if child.state is not BehaviourState.RUNNING and child.precondition():
            child.start()
        elif child.state is not BehaviourState.RUNNING:
            child.state = BehaviourState.IDLE
        return child

    @property
    def children(self) -> tuple[Behaviour, ...]:
        """The sub-behaviours that are queued, active, or failed and not yet dealt with."""
        return tuple(self._children)

    def now(self) -> float:
        """The time of the brain's clock."""
        self._require_setup()
        assert self.clock is not None
        return self.clock.now()

    def _end(self, state: BehaviourState, stamp: float | None) -> float:
        """End in ``state``; returns when (``ended_at``)."""
        if not self.state.is_active:
            raise RuntimeError(f"{self!r} cannot become {state.value}: it is not active")
        self._cancel_children()
        self.state = state
        self.ended_at = self.now() if stamp is None else stamp
        return self.ended_at

    def _cancel_children(self) -> None:
        for child in self._children:
            if child.state.is_active or child.state is BehaviourState.IDLE:
                child.cancel()

    def _require_setup(self) -> None:
        if self.clock is None or self.memory is None:
            raise RuntimeError(f"{self!r} has no memory and clock: call setup() first")
