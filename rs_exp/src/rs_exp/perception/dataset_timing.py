"""Where the time of a dataset run (`dataset_run`) goes: wall seconds, and CPU seconds per
stage, so that a run on a busy machine still says what it would take on free cores.

- ``reading``: the worker processes reading the bags and decoding the PNGs;
- ``surfaces``: their perception up to the features (the core, its input checks);
- ``fit``: the templates (eq. 7.1 weights, k-means), in the main process;
- ``classify``: the templates on the failures' features, in the main process.

The wall time splits at the moment the templates are fitted: ``training_s`` before it,
``evaluation_s`` after (the failures are perceived from the start, beside the training).
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
import time
from collections.abc import Iterator


@dataclasses.dataclass
class Timing:
    jobs: int
    started: float
    """`time.perf_counter` at the start."""
    cpu_started: float
    """`time.process_time` of the main process at the start."""
    frames: dict[str, int] = dataclasses.field(default_factory=dict)
    cpu: dict[str, float] = dataclasses.field(default_factory=dict)
    """CPU seconds per stage (`STAGES`)."""
    trained: float | None = None
    ended: float | None = None
    main_cpu: float = 0.0
    load: tuple[float, float] = (float("nan"), float("nan"))
    """The machine's 1-minute load average at the start and at the end."""

    def __post_init__(self) -> None:
        self.load = (os.getloadavg()[0], float("nan"))

    def add_part(self, kind: str, frames: int, reading: float, perceiving: float) -> None:
        self.frames[kind] = self.frames.get(kind, 0) + frames
        self._add("reading", reading)
        self._add("surfaces", perceiving)

    @contextlib.contextmanager
    def main(self, stage: str) -> Iterator[None]:
        """Time a stage of the main process; the end of ``fit`` ends the training."""
        cpu = time.process_time()
        yield
        self._add(stage, time.process_time() - cpu)
        if stage == "fit":
            self.trained = time.perf_counter()

    def finish(self) -> None:
        self.ended = time.perf_counter()
        self.main_cpu = time.process_time() - self.cpu_started
        self.load = (self.load[0], os.getloadavg()[0])

    @property
    def wall_s(self) -> float:
        return (self.ended or time.perf_counter()) - self.started

    @property
    def training_s(self) -> float:
        return (self.trained or self.started) - self.started

    @property
    def cpu_s(self) -> float:
        """CPU seconds of the whole run: the workers' stages and the main process."""
        workers = self.cpu.get("reading", 0.0) + self.cpu.get("surfaces", 0.0)
        return workers + self.main_cpu if self.jobs > 1 else self.main_cpu

    def per_frame_ms(self, stage: str) -> float:
        frames = sum(self.frames.values())
        return 1000.0 * self.cpu.get(stage, 0.0) / frames if frames else float("nan")

    def summary(self) -> str:
        stages = ", ".join(f"{k} {v:.1f}" for k, v in self.cpu.items())
        return (
            f"training {self.training_s:.1f} s + evaluation {self.wall_s - self.training_s:.1f} s"
            f" = {self.wall_s:.1f} s wall on {self.jobs} process(es), load {self.load[0]:.1f}"
            f"-{self.load[1]:.1f}; CPU {self.cpu_s:.1f} s ({stages}), "
            f"{self.cpu_s / self.jobs:.1f} s on {self.jobs} free core(s); per frame: reading "
            f"{self.per_frame_ms('reading'):.1f} ms, surfaces {self.per_frame_ms('surfaces'):.1f}"
            f" ms ({sum(self.frames.values())} frames)"
        )

    def rows(self) -> list[tuple[str, str, str]]:
        return [
            ("perception.training_s", f"{self.training_s:.1f}", "s"),
            ("perception.evaluation_s", f"{self.wall_s - self.training_s:.1f}", "s"),
            ("perception.dataset_run_s", f"{self.wall_s:.1f}", "s"),
            ("perception.dataset_run_cpu_s", f"{self.cpu_s:.1f}", "s"),
            ("perception.dataset_run_jobs", str(self.jobs), "processes"),
            ("perception.dataset_run_load", f"{max(self.load):.1f}", "load average"),
            ("perception.reading_ms_per_frame", f"{self.per_frame_ms('reading'):.1f}", "ms"),
            ("perception.surfaces_ms_per_frame", f"{self.per_frame_ms('surfaces'):.1f}", "ms"),
            ("perception.fit_s", f"{self.cpu.get('fit', 0.0):.1f}", "s"),
            ("perception.classify_s", f"{self.cpu.get('classify', 0.0):.1f}", "s"),
        ]

    def _add(self, stage: str, seconds: float) -> None:
        self.cpu[stage] = self.cpu.get(stage, 0.0) + seconds
