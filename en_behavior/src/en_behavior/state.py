"""The life cycle of a behaviour and the commands that drive it (thesis 3.2, SPEC 1b).

A behaviour is started, runs until it ends by ``finished`` or ``failed(reason)``, and
may in between be halted and resumed (Halt and resume, thesis 4.1 (c)) or cancelled
(Cancel and replace, 4.1 (b)). The worlds read the same vocabulary
(``en_sim.world_behaviours``), so the strings are part of the interface.
"""

from __future__ import annotations

import enum


class BehaviourState(enum.Enum):
    """Where a behaviour is in its life cycle."""

    IDLE = "idle"
    """Created (or queued under its parent) but not started yet."""
    RUNNING = "running"
    """Started: ticked by the brain until it ends."""
    HALTED = "halted"
    """Paused on purpose, e.g. while a recovery behaviour works; may be resumed."""
    FINISHED = "finished"
    """Ended well: its postcondition holds."""
    FAILED = "failed"
    """Ended badly, with a reason (``failed(reason)``)."""
    CANCELLED = "cancelled"
    """Ended on request of its parent or of the failure handling; never resumed."""

    @property
    def is_active(self) -> bool:
        """Started and not ended yet (running or halted)."""
        return self in (BehaviourState.RUNNING, BehaviourState.HALTED)

    @property
    def is_ended(self) -> bool:
        """Finished, failed or cancelled."""
        return self in (BehaviourState.FINISHED, BehaviourState.FAILED, BehaviourState.CANCELLED)


class Command(enum.Enum):
    """What a parent (or the failure handling) may ask of a behaviour."""

    START = "start"
    """Begin (or begin again, for Continue) from the start."""
    HALT = "halt"
    """Pause without losing progress."""
    RESUME = "resume"
    """Carry on after a halt."""
    CANCEL = "cancel"
    """Stop for good."""
