"""The behaviours the experiment worlds carry out for the brain, and how a command's text
is read.

The dataset world (`rs_exp.replay_world`) and the live demo's world (`en_sim.live.world`)
execute the same four behaviours (thesis 3.6.1): the task ``enter_room`` and the
behaviours of its solutions. Commands and states are the brain's vocabulary
(`en_behavior.state`). A behaviour's or a command's name becomes these enums once, where
it comes in (`behaviour_of`, `command_of`); a name outside them is a ValueError that says
what is known.
"""

from __future__ import annotations

import enum
from typing import TypeVar

from en_behavior.state import BehaviourState, Command
from rs_behavior_recovery.solutions import Solution

__all__ = ["BehaviourState", "Command", "WorldBehaviour", "behaviour_of", "command_of"]

E = TypeVar("E", bound=enum.Enum)


class WorldBehaviour(enum.Enum):
    """A behaviour the worlds carry out, by its name in the messages."""

    ENTER_ROOM = "enter_room"
    """The task: into the room through an entrance; it fails where the entrance is blocked."""
    PUSH = "push"
    """Halt and resume: push what blocks the entrance out of the way."""
    ASK = "ask"
    """Halt and resume: ask whoever blocks the entrance to step aside."""
    ALTERNATIVE_ROUTE = "alternative_route"
    """Cancel and replace: drive to another entrance and in there."""

    @property
    def solution(self) -> Solution:
        """The solution this behaviour carries out when it starts after a failure
        (``enter_room`` again: Continue)."""
        return Solution.CONTINUE if self is WorldBehaviour.ENTER_ROOM else Solution(self.value)


def behaviour_of(name: str) -> WorldBehaviour:
    """The behaviour a command names (ValueError: not one of the worlds')."""
    return _member(WorldBehaviour, name, "behaviour")


def command_of(text: str) -> Command:
    """The command ``text`` names (ValueError: not start, halt, resume or cancel)."""
    return _member(Command, text, "command")


def _member(kind: type[E], text: str, what: str) -> E:
    try:
        return kind(text)
    except ValueError:
        known = ", ".join(str(member.value) for member in kind)
        raise ValueError(f"unknown {what} {text!r} (known: {known})") from None
