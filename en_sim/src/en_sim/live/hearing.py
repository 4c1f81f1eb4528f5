"""What the people in the simulator understand of what is said on `say`.

Only a request to make way moves them: the brain also says its decisions ("I will ask,
because ..."), which must not. The ROS-free check keeps the node and the tests agreeing.
With speech (`SpokenHearing`), what they hear of the robot's own sentences is its voice
through the speech recogniser, so a misheard request does not move them.
"""

from __future__ import annotations

import re

_REQUEST = re.compile(
    r"\b(step aside|make way|give way|let me (pass|through)|move aside)\b", re.IGNORECASE
)


def is_request_to_step_aside(sentence: str) -> bool:
    return bool(_REQUEST.search(sentence or ""))


class SpokenHearing:
    """What a person hears of a sentence the robot says aloud: the robot's voice
    (espeak-ng, rs_speech's settings) through the speech recogniser, in free dictation."""

    def __init__(self) -> None:
        from rs_speech.config import load_speech
        from rs_speech.recognition import Recogniser

        self.voice = load_speech().voice
        self.recogniser = Recogniser()

    def __call__(self, sentence: str) -> str:
        from rs_speech.synthesis import synthesise

        return self.recogniser.recognise(synthesise(sentence, self.voice)).sentence
