"""The wall and CPU time of each stage of the main job, so that a slow stage shows.

A stage's CPU time is this process's and that of its children which ended within the
stage (the pool workers of the curves, the dataset's and the speech round trip's):
`resource.getrusage` of ``RUSAGE_SELF`` plus ``RUSAGE_CHILDREN``. A stage run beside the
others in a child process of its own (the live demo) is recorded with
:meth:`StageClock.record_beside` and that child's own CPU time, which is taken off the
stage that was running when the child ended (a child's time reaches the parent then).

The rows go to ``metrics.csv`` as ``reproduce.stage_<name>.wall_s`` and
``reproduce.stage_<name>.cpu_s``; :func:`stage_table` reads them back for the report.
"""

from __future__ import annotations

import contextlib
import dataclasses
import resource
import threading
import time
from collections.abc import Iterator, Mapping

PREFIX = "reproduce.stage_"
WALL, CPU = ".wall_s", ".cpu_s"


def cpu_seconds() -> float:
    """User and system CPU time of this process and its ended children."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


@dataclasses.dataclass
class StageClock:
    """Times the stages of one run; :meth:`rows` are their metrics rows, in run order."""

    times: dict[str, tuple[float, float]] = dataclasses.field(default_factory=dict)
    """Stage name -> (wall s, CPU s)."""
    _beside_cpu: float = 0.0
    """CPU seconds of the stages run beside the others, so far."""
    _lock: threading.Lock = dataclasses.field(default_factory=threading.Lock)

    @contextlib.contextmanager
    def stage(self, name: str) -> Iterator[None]:
        """Time the block as stage ``name`` (also when it raises)."""
        wall, cpu, beside = time.perf_counter(), cpu_seconds(), self._beside_cpu
        try:
            yield
        finally:
            with self._lock:
                own = cpu_seconds() - cpu - (self._beside_cpu - beside)
                self.times[name] = (time.perf_counter() - wall, own)

    def record_beside(self, name: str, wall_s: float, cpu_s: float) -> None:
        """A stage that ran beside the others in a child process which has just ended
        (and been waited for), ``cpu_s`` of CPU."""
        with self._lock:
            self._beside_cpu += cpu_s
            self.times[name] = (wall_s, cpu_s)

    def rows(self) -> list[tuple[str, str, str]]:
        rows = []
        for name, (wall, cpu) in self.times.items():
            rows += [(f"{PREFIX}{name}{WALL}", f"{wall:.2f}", "s")]
            rows += [(f"{PREFIX}{name}{CPU}", f"{cpu:.2f}", "s")]
        return rows


def stage_table(metrics: Mapping[str, str]) -> list[tuple[str, float, float | None]]:
    """(stage, wall s, CPU s or None) of the ``reproduce.stage_*`` rows of ``metrics``
    (name -> value), in the order the metrics list them."""
    table = []
    for name, value in metrics.items():
        if name.startswith(PREFIX) and name.endswith(WALL):
            stage = name[len(PREFIX) : -len(WALL)]
            cpu = metrics.get(f"{PREFIX}{stage}{CPU}")
            table.append((stage, float(value), float(cpu) if cpu is not None else None))
    return table
