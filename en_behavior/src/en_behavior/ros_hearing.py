"""What people tell the robot (``heard``, `rs_msgs/Heard` from rs_speech's listen node) into
the brain (thesis 3.4): teaching by speech.

- A scene ("there is a blue box nearby in the middle") enters the central memory as the
  symbols perception would have given (observation strings under ``observation_key``),
  with the speaker as their source; the recoverer uses it like any observation.
- A command that names a recovery ("push it") is the next recovery the failure handler
  tries (for ``advice_age`` seconds); the experience is stored as advised. "Stop" gives
  up the next failure in that time instead: the behaviour fails for good, nothing is
  tried or learned.
- What was not understood changes nothing (the listen node apologises).

As with perception, a callback only caches; the sensor-integration step of a tick moves
the news into the memory and the failure handler.
"""

from __future__ import annotations

import threading
from typing import Any

import rospy

from en_behavior.failure_handling import STOP, FailureHandler
from en_behavior.memory import Memory
from en_behavior.ros_perception import symbols

SOLUTION_COMMANDS = ("continue", "push", "ask", "alternative_route")
"""The commands that name a recovery solution (rs_speech.commands.Command)."""


class HearingCache:
    """Subscribes to ``topic`` and hands what people said to the memory and the handler."""

    def __init__(
        self, topic: str, handler: FailureHandler, observation_key: str, advice_age: float
    ) -> None:
        self.topic = topic
        self.handler = handler
        self.observation_key = observation_key
        self.advice_age = advice_age
        self._lock = threading.Lock()
        self._pending: list[Any] = []

    def setup(self) -> None:
        from rs_msgs.msg import Heard

        rospy.Subscriber(self.topic, Heard, self._callback, queue_size=100)
        rospy.loginfo(
            "hearing: %s -> memory '%s' and the next recovery", self.topic, self.observation_key
        )

    def integrate(self, memory: Memory) -> None:
        with self._lock:
            pending, self._pending = self._pending, []
        for message in pending:
            self._take(message, memory)

    def _take(self, message: Any, memory: Memory) -> None:
        stamp = message.header.stamp.to_sec() or memory.clock.now()
        if message.meaning == "scene":
            try:
                value = symbols(message)
            except ValueError as error:
                rospy.logerr("hearing: cannot read the heard scene %r: %s", message.text, error)
                return
            memory.add(self.observation_key, value, stamp, source=message.speaker or "person")
            rospy.loginfo(
                'hearing: %s said "%s": %s', message.speaker, message.text, " ".join(value)
            )
        elif message.meaning == "command" and message.command in SOLUTION_COMMANDS:
            self.handler.advise(message.command, message.speaker, stamp + self.advice_age)
            rospy.loginfo(
                'hearing: %s said "%s": the next recovery is %s',
                message.speaker,
                message.text,
                message.command,
            )
        elif message.meaning == "command" and message.command == STOP:
            self.handler.advise(STOP, message.speaker, stamp + self.advice_age)
            rospy.loginfo(
                'hearing: %s said "%s": the next failure is given up', message.speaker, message.text
            )
        elif message.meaning == "command":
            rospy.loginfo('hearing: %s said "%s"', message.speaker, message.text)

    def _callback(self, message: Any) -> None:
        with self._lock:
            self._pending.append(message)
