"""Milliseconds of the ``symbol_perception`` node's stages, per frame (no rospy).

```python
times = StageTimes()
clock = times.frame()            # at the start of a frame
clock.lap("conversion")          # after each stage: the milliseconds since the last lap
times.summary()                  # "conversion 1.2, ... ms (median of 300 frames)"
```
The worker logs each frame's laps at debug level and the medians when it stops, so that a
run under load says where a frame's time went outside perception itself; and the CPU
seconds of the worker thread against those of the whole process, whose other threads
receive, deserialise and synchronise every message, perceived or not.
"""

from __future__ import annotations

import collections
import time

import numpy as np

STAGES: tuple[str, ...] = (
    "waiting",
    "conversion",
    "checks",
    "transform",
    "perception",
    "message",
    "order",
    "publish",
)
"""A frame's stages in the node: ``waiting`` from its stamp until a worker took it (ROS
time: the transport, the synchroniser and the mailbox), then the worker's own; ``order``
is the wait for the earlier frames' symbols to go out (``~workers`` > 1)."""

KEPT = 3000
"""Frames whose laps are kept for the medians (the newest: two minutes at 25 Hz, under 1 MB)."""


class FrameClock:
    """The laps of one frame."""

    def __init__(self, times: StageTimes) -> None:
        self._times = times
        self._last = time.perf_counter()
        self._cpu = time.thread_time()
        self.laps: dict[str, float] = {}

    def lap(self, stage: str) -> float:
        now = time.perf_counter()
        self.laps[stage] = 1000.0 * (now - self._last)
        self._last = now
        return self.laps[stage]

    def add(self, stage: str, ms: float) -> None:
        self.laps[stage] = ms

    def done(self) -> None:
        """The frame went through every stage: keep its laps."""
        self._times.worker_cpu += time.thread_time() - self._cpu
        self._times.keep(self.laps)

    def text(self) -> str:
        return ", ".join(f"{k} {v:.1f}" for k, v in self.laps.items()) + " ms"


class StageTimes:
    """Per stage the milliseconds of the newest `KEPT` frames."""

    def __init__(self) -> None:
        self._laps: dict[str, collections.deque[float]] = {
            s: collections.deque(maxlen=KEPT) for s in STAGES
        }
        self.frames = 0
        self.worker_cpu = 0.0
        """CPU seconds of the worker threads in the frames they perceived."""
        self._process_cpu = time.process_time()

    def frame(self) -> FrameClock:
        return FrameClock(self)

    def keep(self, laps: dict[str, float]) -> None:
        self.frames += 1
        for stage, ms in laps.items():
            self._laps.setdefault(stage, collections.deque(maxlen=KEPT)).append(ms)

    def medians(self) -> dict[str, float]:
        return {s: float(np.median(list(v))) for s, v in self._laps.items() if v}

    def summary(self) -> str:
        medians = self.medians()
        if not medians:
            return "no frame perceived"
        parts = ", ".join(f"{k} {v:.1f}" for k, v in medians.items())
        process = time.process_time() - self._process_cpu
        return (
            f"{parts} ms (medians of the newest {min(self.frames, KEPT)} frames); CPU "
            f"{1000.0 * process / self.frames:.1f} ms per perceived frame, of which the "
            f"workers {1000.0 * self.worker_cpu / self.frames:.1f} ms (the rest: receiving "
            "and synchronising every frame)"
        )
