"""The recovery commands a person may say ("push it"), and what each asks of the robot."""

from __future__ import annotations

import enum
from collections.abc import Mapping

from rs_behavior_recovery.solutions import Solution


class Command(enum.Enum):
    """What a spoken command asks: one of the recovery solutions, or to stop recovering."""

    CONTINUE = "continue"
    PUSH = "push"
    ASK = "ask"
    ALTERNATIVE_ROUTE = "alternative_route"
    STOP = "stop"
    """Give up the recovery: the failing behaviour fails for good."""

    @property
    def solution(self) -> Solution | None:
        """The solution the command names, None for stop."""
        return None if self is Command.STOP else Solution(self.value)


def read_commands(data: object) -> dict[str, Command]:
    """``{phrase: command}`` of a configuration's ``commands`` mapping; the phrases are
    lower-cased, one space between words."""
    if not isinstance(data, Mapping) or not data:
        raise ValueError("commands must map each spoken phrase to a command")
    known = ", ".join(command.value for command in Command)
    commands: dict[str, Command] = {}
    for phrase, name in data.items():
        said = normalise(str(phrase))
        if not said:
            raise ValueError("commands: an empty phrase")
        try:
            commands[said] = Command(str(name))
        except ValueError:
            raise ValueError(
                f"commands.'{phrase}': unknown command '{name}' (known: {known})"
            ) from None
    return commands


def normalise(text: str) -> str:
    """Lower case, no punctuation, one space between words: how the grammar writes text."""
    kept = "".join(c if c.isalnum() or c in " '" else " " for c in text.lower())
    return " ".join(kept.split())
