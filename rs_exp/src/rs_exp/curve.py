"""A learning curve: 0/1 performance of every run and attempt, and its summaries (3.7, SPEC 4)."""

from __future__ import annotations

import csv
import dataclasses
import os

import numpy as np

from rs_util.atomic_files import atomic_output
from rs_util.stats import MeanInterval, mean_ci

FINAL_ATTEMPTS = 20
"""The final mean averages the last 20 attempts (181-200 of 200), SPEC 4."""


@dataclasses.dataclass(frozen=True)
class Curve:
    """Performance ``(runs, attempts)``: 1 where the designated best solution was chosen."""

    scenario: str
    method: str
    performance: np.ndarray

    @property
    def runs(self) -> int:
        return self.performance.shape[0]

    @property
    def attempts(self) -> int:
        return self.performance.shape[1]

    def interval(self, confidence: float = 0.95) -> MeanInterval:
        """Mean performance per attempt with its confidence band over runs."""
        return mean_ci(self.performance, confidence=confidence, axis=0)

    @property
    def final_means(self) -> np.ndarray:
        """Per run, the mean of the last 20 attempts (for Welch's t-test, SPEC 4)."""
        return self.performance[:, -FINAL_ATTEMPTS:].mean(axis=1)

    @property
    def final_mean(self) -> float:
        return float(self.final_means.mean())

    @property
    def auc(self) -> float:
        """Area under the curve: the mean over all attempts and runs."""
        return float(self.performance.mean())

    def write_csv(self, path: str | os.PathLike) -> None:
        """``attempt,mean,ci_low,ci_high`` rows, attempts counted from 1."""
        interval = self.interval()
        with atomic_output(path, newline="", encoding="utf-8") as stream:
            writer = csv.writer(stream)
            writer.writerow(["attempt", "mean", "ci_low", "ci_high"])
            for t in range(self.attempts):
                writer.writerow(
                    [
                        t + 1,
                        f"{interval.mean[t]:.6f}",
                        f"{interval.low[t]:.6f}",
                        f"{interval.high[t]:.6f}",
                    ]
                )

    def file_stem(self) -> str:
        """A file name for this curve, e.g. ``scenario1__ground_truth-egreedy``."""
        safe = "".join(c if c.isalnum() or c in "-_." else "-" for c in self.method)
        return f"{self.scenario}__{safe}"
