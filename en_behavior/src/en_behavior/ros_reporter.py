"""What the failure handling does, told to ROS (brain node side).

Publishes ``rs_msgs/RecoveryDecision`` on ``recovery/decision`` and ``rs_msgs/Experience``
on ``recovery/experience``, says what the robot does as ``std_msgs/String`` on ``say``,
and logs every attempt.
"""

from __future__ import annotations

import rospy
from std_msgs.msg import String

from en_behavior.behaviour import Behaviour, Failure
from en_behavior.experience import Experience
from en_behavior.failure_handling import Attempt, RecoveryListener
from rs_msgs.msg import Experience as ExperienceMsg
from rs_msgs.msg import KeyValue, RecoveryDecision


def sentence(text: str) -> str:
    """``text`` with a capital first letter and a final full stop."""
    text = text.strip()
    if not text:
        return ""
    text = text[0].upper() + text[1:]
    return text if text[-1] in ".!?" else text + "."


class RosRecoveryReporter(RecoveryListener):
    """Publishes, speaks and logs the failure handling's reports."""

    def __init__(self) -> None:
        self._decisions: rospy.Publisher | None = None
        self._experiences: rospy.Publisher | None = None
        self._say: rospy.Publisher | None = None

    def setup(self) -> None:
        """Create the publishers."""
        self._decisions = rospy.Publisher("recovery/decision", RecoveryDecision, queue_size=100)
        self._experiences = rospy.Publisher("recovery/experience", ExperienceMsg, queue_size=100)
        self._say = rospy.Publisher("say", String, queue_size=100)

    def on_decision(self, attempt: Attempt) -> None:
        assert self._decisions is not None and self._say is not None, "setup() first"
        context, decision = attempt.context, attempt.decision
        message = RecoveryDecision(
            attempt=attempt.number,
            behaviour=context.behaviour,
            solution=decision.solution,
            technique=attempt.technique.value,
            explanation=decision.explanation,
        )
        message.header.stamp = rospy.Time.from_sec(context.stamp)
        self._decisions.publish(message)
        failure = sentence(attempt.reason)
        explanation = decision.explanation or f"I will {decision.solution.replace('_', ' ')}."
        self._say.publish(String(data=f"{failure} {sentence(explanation)}".strip()))
        rospy.loginfo(
            "attempt %d: %s failed in state %r; chose %s (%s)",
            attempt.number,
            context.behaviour,
            context.label or decision.state,
            decision.solution,
            attempt.technique.value,
        )

    def on_experience(self, attempt: Attempt, experience: Experience) -> None:
        assert self._experiences is not None, "setup() first"
        message = ExperienceMsg(
            attempt=experience.attempt,
            behaviour=experience.behaviour,
            observation=experience.observation,
            state=experience.state,
            solution=experience.solution,
            technique=experience.technique,
            success=experience.success,
            duration=experience.duration,
            d_o=experience.d_o,
            d_a=experience.d_a,
            reward=experience.reward,
            advised=experience.advised,
        )
        message.header.stamp = rospy.Time.from_sec(experience.stamp)
        message.parameters = [
            KeyValue(key=str(k), value=str(v)) for k, v in sorted(experience.parameters.items())
        ]
        self._experiences.publish(message)
        rospy.loginfo(
            "attempt %d: %s %s after %.2f s (d_o %.2f s, d_a %.2f s), reward %.4f",
            experience.attempt,
            experience.solution,
            "resolved the failure" if experience.success else "did not resolve it",
            experience.duration,
            experience.d_o,
            experience.d_a,
            experience.reward,
        )

    def on_give_up(self, behaviour: Behaviour, failure: Failure, why: str) -> None:
        assert self._say is not None, "setup() first"
        self._say.publish(
            String(data=f"I give up on {behaviour.name.replace('_', ' ')}: {failure.reason}.")
        )
        rospy.loginfo("%s gives up: %s (%s)", behaviour.name, failure.reason, why)

    def on_error(self, message: str) -> None:
        rospy.logerr("failure handling: %s", message)

    def store_fault(self, text: str, speak: bool) -> None:
        """The experience store refused a write, or accepts them again."""
        rospy.logwarn("experience store: %s", text)
        if speak and self._say is not None:
            self._say.publish(String(data=sentence(f"my experience store: {text}")))
