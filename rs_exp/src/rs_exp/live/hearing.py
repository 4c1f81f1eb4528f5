"""What the people in the simulator understand of what is said on `say`.

Only a request to make way moves them: the brain also says its decisions ("I will ask,
because ..."), which must not. The ROS-free check keeps the node and the tests agreeing.
"""

from __future__ import annotations

import re

_REQUEST = re.compile(
    r"\b(step aside|make way|give way|let me (pass|through)|move aside)\b", re.IGNORECASE
)


def is_request_to_step_aside(sentence: str) -> bool:
    return bool(_REQUEST.search(sentence or ""))
