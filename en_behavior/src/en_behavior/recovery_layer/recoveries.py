"""The recoveries file: what the recovery layer may do when a goal fails (ROS-free).

A YAML file lists the recoveries, each with a name and exactly one kind::

    recoveries:
      - name: wait
        retry: {delay: 2.0}                       # the goal again, after a delay
      - name: clear_costmaps
        service: {name: /move_base/clear_costmaps, type: std_srvs/Empty}
      - name: ask
        say: {text: "Please let me pass.", wait: 3.0}
      - name: back_up
        action: {server: /back_up, type: my_msgs/BackUpAction, goal: {distance: 0.3}}
      - name: beep
        topic: {name: /beep, type: std_msgs/String, message: {data: beep}}

After any recovery but ``retry`` the failed goal is sent again (Halt and resume, thesis
4.1); ``retry`` is Continue. A bad file is refused with one line naming the file, the
entry and the field (:class:`RecoveriesError`).
"""

from __future__ import annotations

import dataclasses
import enum
import os
import re
from collections.abc import Mapping
from typing import Any

from rs_behavior_recovery.solutions import Technique
from rs_util.input_files import InputFileError, load_yaml


class RecoveriesError(ValueError):
    """A recoveries file or entry that cannot be used."""


class RecoveryKind(enum.Enum):
    """What a recovery does."""

    ACTION = "action"
    """Send a goal to an action server and wait for its result."""
    SERVICE = "service"
    """Call a service."""
    TOPIC = "topic"
    """Publish one message on a topic."""
    SAY = "say"
    """Say a request on ``say`` and wait for it to be heeded."""
    RETRY = "retry"
    """Only wait, then send the goal again."""

    @property
    def technique(self) -> Technique:
        return Technique.CONTINUE if self is RecoveryKind.RETRY else Technique.HALT_AND_RESUME


FIELDS: dict[RecoveryKind, dict[str, tuple[type, ...]]] = {
    RecoveryKind.ACTION: {
        "server": (str,),
        "type": (str,),
        "goal": (dict,),
        "timeout": (int, float),
    },
    RecoveryKind.SERVICE: {
        "name": (str,),
        "type": (str,),
        "request": (dict,),
        "timeout": (int, float),
    },
    RecoveryKind.TOPIC: {"name": (str,), "type": (str,), "message": (dict,), "wait": (int, float)},
    RecoveryKind.SAY: {"text": (str,), "wait": (int, float)},
    RecoveryKind.RETRY: {"delay": (int, float)},
}
"""The fields of each kind and their YAML types."""
REQUIRED: dict[RecoveryKind, tuple[str, ...]] = {
    RecoveryKind.ACTION: ("server", "type"),
    RecoveryKind.SERVICE: ("name", "type"),
    RecoveryKind.TOPIC: ("name", "type"),
    RecoveryKind.SAY: ("text",),
    RecoveryKind.RETRY: (),
}
NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
TYPE = re.compile(r"^[A-Za-z][A-Za-z0-9_]*/[A-Za-z][A-Za-z0-9_]*$")


@dataclasses.dataclass(frozen=True)
class Recovery:
    """One recovery of the file."""

    name: str
    kind: RecoveryKind
    target: str = ""
    """The action server, service or topic (empty for ``say`` and ``retry``)."""
    type: str = ""
    """``package/Name`` of the action (``...Action``), service or message."""
    fields: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    """The goal, request or message fields (``say``: ``{"text": ...}``)."""
    seconds: float = 0.0
    """``action``/``service``: the timeout (0: none); ``topic``/``say``: the wait after;
    ``retry``: the delay."""

    @property
    def technique(self) -> Technique:
        return self.kind.technique


def load_recoveries(path: str | os.PathLike) -> tuple[Recovery, ...]:
    """The recoveries of the file at ``path``; raises :class:`RecoveriesError`."""
    try:
        document = load_yaml(path)
    except (InputFileError, OSError) as error:
        raise RecoveriesError(f"recoveries file {os.fspath(path)}: {error}") from None
    return parse_recoveries(document, f"recoveries file {os.fspath(path)}")


def parse_recoveries(document: Any, where: str = "recoveries") -> tuple[Recovery, ...]:
    """The recoveries of a parsed document ``{"recoveries": [...]}``."""
    if not isinstance(document, Mapping) or set(document) != {"recoveries"}:
        raise RecoveriesError(f"{where}: expected a mapping with the one key 'recoveries'")
    entries = document["recoveries"]
    if not isinstance(entries, list) or not entries:
        raise RecoveriesError(f"{where}: 'recoveries' must be a non-empty list")
    recoveries = [_recovery(entry, f"{where}: recoveries[{n}]") for n, entry in enumerate(entries)]
    names = [recovery.name for recovery in recoveries]
    for name in names:
        if names.count(name) > 1:
            raise RecoveriesError(f"{where}: the name {name!r} is given twice")
    return tuple(recoveries)


def _recovery(entry: Any, where: str) -> Recovery:
    if not isinstance(entry, Mapping):
        raise RecoveriesError(f"{where}: expected a mapping, got {entry!r}")
    name = entry.get("name")
    if not isinstance(name, str) or not NAME.match(name):
        raise RecoveriesError(f"{where}: 'name' must be a word (letters, digits, _), got {name!r}")
    kinds = [key for key in entry if key != "name"]
    known = [kind.value for kind in RecoveryKind]
    if len(kinds) != 1 or kinds[0] not in known:
        raise RecoveriesError(
            f"{where} ({name}): expected exactly one of {', '.join(known)} besides 'name', "
            f"got {', '.join(kinds) or 'none'}"
        )
    kind = RecoveryKind(kinds[0])
    where = f"{where} ({name}).{kind.value}"
    body = entry[kind.value] if entry[kind.value] is not None else {}
    if not isinstance(body, Mapping):
        raise RecoveriesError(f"{where}: expected a mapping of {', '.join(FIELDS[kind])}")
    for key, value in body.items():
        kinds_of = FIELDS[kind].get(key)
        if kinds_of is None:
            raise RecoveriesError(
                f"{where}: unknown field {key!r} (known: {', '.join(FIELDS[kind])})"
            )
        if isinstance(value, bool) or not isinstance(value, kinds_of):
            what = "number" if float in kinds_of else kinds_of[0].__name__
            raise RecoveriesError(f"{where}.{key}: {value!r} is no {what}")
    for key in REQUIRED[kind]:
        if not body.get(key):
            raise RecoveriesError(f"{where}: the field {key!r} is missing")
    type_ = body.get("type", "")
    if type_ and not TYPE.match(type_):
        raise RecoveriesError(f"{where}.type: {type_!r} is not package/Name")
    if kind is RecoveryKind.ACTION and not type_.endswith("Action"):
        raise RecoveriesError(f"{where}.type: {type_!r} is no action type (package/NameAction)")
    seconds = float(
        body.get(
            {"action": "timeout", "service": "timeout", "retry": "delay"}.get(kind.value, "wait"),
            0.0,
        )
    )
    if seconds < 0:
        raise RecoveriesError(f"{where}: a time cannot be negative, got {seconds}")
    target = body.get("server") or body.get("name") or ""
    fields = body.get("goal") or body.get("request") or body.get("message") or {}
    if kind is RecoveryKind.SAY:
        fields = {"text": body["text"]}
    return Recovery(name, kind, target, type_, dict(fields), seconds)
