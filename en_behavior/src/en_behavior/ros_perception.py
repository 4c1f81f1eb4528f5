"""Perception topics into the central memory (brain node side).

One subscriber per configured :class:`~en_behavior.config.PerceptionSource`. A callback
only converts the message and caches it under a lock; the brain's sensor-integration
step moves the cache into the memory, so the memory changes only between ticks' phases
in a fixed order. Known message types get a converter to plain Python values (what the
recoverers read); other types are kept as messages.
"""

from __future__ import annotations

import dataclasses
import threading
from collections.abc import Callable
from typing import Any

import numpy as np
import roslib.message
import rospy

from en_behavior.config import PerceptionSource
from en_behavior.memory import Memory
from rs_msgs.concepts import PROPERTY_KINDS, concepts_of
from rs_util.concepts import symbols_of

_IGNORED_KINDS: set[str] = set()
"""``rs_msgs/ConceptProperty`` kinds that are no property facet, each logged once."""


@dataclasses.dataclass(frozen=True)
class FailureReport:
    """An ``rs_msgs/FailureEvent`` as kept in the memory."""

    behaviour_id: int
    behaviour: str
    parameters: dict[str, str]
    reason: str
    label: str


def failure_report(message: Any) -> FailureReport:
    return FailureReport(
        message.behaviour_id,
        message.behaviour,
        {p.key: p.value for p in message.parameters},
        message.reason,
        message.label,
    )


def symbols(message: Any) -> tuple[str, ...]:
    """An ``rs_msgs/SymbolicRepresentation`` as its observation strings (SPEC 7), e.g.
    ``("nearby-red-middle-ball",)``; ``("nothing",)`` when no concept was seen. A property
    of a kind that is no facet is ignored (logged once)."""
    return symbols_of(concepts_of(message, other_kind=_ignored))


def _ignored(kind: str) -> None:
    """Log once that ``ConceptProperty`` kind ``kind`` names no property facet."""
    if kind not in _IGNORED_KINDS:
        _IGNORED_KINDS.add(kind)
        known = ", ".join(PROPERTY_KINDS)
        rospy.logwarn("symbols: ignored the concept property kind %r (known: %s)", kind, known)


def camera_image(message: Any) -> np.ndarray:
    """A ``sensor_msgs/Image`` as an array: colour (``rgb8``, ``bgr8``, ...) as H x W x 3
    ``uint8`` RGB, depth (``32FC1`` metres, ``16UC1`` millimetres) as H x W ``float32``
    metres with NaN where there is no return (what the non-symbolic recoverer reads)."""
    from rs_symbol_grounding.messages import colour_image, depth_image

    if message.encoding.upper() in ("32FC1", "16UC1", "MONO16"):
        return depth_image(message)
    return colour_image(message)


CONVERTERS: dict[str, Callable[[Any], Any]] = {
    "rs_msgs/FailureEvent": failure_report,
    "rs_msgs/SymbolicRepresentation": symbols,
    "sensor_msgs/Image": camera_image,
}


class PerceptionCache:
    """Subscribes to the perception topics and hands their news to the memory."""

    def __init__(self, sources: tuple[PerceptionSource, ...]) -> None:
        self.sources = sources
        self._lock = threading.Lock()
        self._pending: list[tuple[str, Any, float]] = []

    def setup(self) -> None:
        """Create one subscriber per source; an unknown message type is an error."""
        for source in self.sources:
            message_class = roslib.message.get_message_class(source.type)
            if message_class is None:
                raise ValueError(
                    f"perception topic {source.topic!r}: unknown message type {source.type!r}"
                )
            convert = CONVERTERS.get(source.type, lambda message: message)
            rospy.Subscriber(
                source.topic,
                message_class,
                self._callback,
                callback_args=(source, convert),
                queue_size=100,
            )
            rospy.loginfo(
                "perception: %s (%s) -> memory '%s'", source.topic, source.type, source.key
            )

    def integrate(self, memory: Memory) -> None:
        """Sensor integration: move everything received since the last tick into memory."""
        with self._lock:
            pending, self._pending = self._pending, []
        for key, value, stamp in pending:
            memory.add(key, value, stamp)

    def _callback(self, message: Any, args: tuple[PerceptionSource, Callable[[Any], Any]]) -> None:
        source, convert = args
        try:
            value = convert(message)
        except Exception as error:  # a malformed message must not stop the brain
            rospy.logerr(
                "perception topic %s: cannot read %s message: %r", source.topic, source.type, error
            )
            return
        header = getattr(message, "header", None)
        stamp = header.stamp.to_sec() if header is not None else 0.0
        with self._lock:
            self._pending.append((source.key, value, stamp or rospy.get_time()))
