"""The simulated rewards of thesis 3.8.1 (SPEC 2), vectorised over runs.

A recovery attempt with solution ``a`` in a state whose designated best solution is
``b`` succeeds with probability ``p[a]`` if ``a == b`` or ``a`` is the safe option
(``alternative_route``, "a save option ... if it does not know any better", 3.6.1), and
fails otherwise. It lasts ``d[a] + U(-alpha[a], alpha[a])`` seconds; the reward is the
inverse of that duration on success (thesis 4.2) and 0 on failure.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from rs_behavior_recovery.solutions import SOLUTIONS, Solution
from rs_util.files import package_path
from rs_util.input_files import InputFileError, load_yaml

DEFAULT_PATH = package_path("rs_exp", "config", "rewards.yaml")
"""``rs_exp/config/rewards.yaml``: the table of thesis 3.8.1."""
FIELDS = ("d", "alpha", "p")
"""A solution's row: base duration, noise half width, success probability."""


class RewardModelError(ValueError):
    """The reward file is malformed; the message names the file and the field."""


@dataclasses.dataclass(frozen=True)
class RewardModel:
    """Base durations, noise half widths and success probabilities, indexed like SOLUTIONS."""

    duration: np.ndarray
    """Base duration d in seconds, (A,)."""
    noise: np.ndarray
    """Half width alpha of the uniform duration noise, (A,)."""
    success: np.ndarray
    """Success probability p, (A,)."""
    safe: int
    """Index of the safe option, which succeeds with its p in every state."""

    @classmethod
    def from_file(cls, path: str | os.PathLike | None = None) -> RewardModel:
        """Read the reward table (the thesis's, by default)."""
        path = Path(path) if path is not None else DEFAULT_PATH
        try:
            data = load_yaml(path) or {}
        except InputFileError as error:
            raise RewardModelError(str(error)) from None
        if not isinstance(data, dict):
            raise RewardModelError(f"{path}: expected a mapping with 'solutions' and 'safe_option'")
        try:
            rows = data["solutions"]
            safe = Solution(data["safe_option"])
        except KeyError as error:
            raise RewardModelError(f"{path}: missing field '{error.args[0]}'") from None
        except ValueError:
            raise RewardModelError(f"{path}: field 'safe_option' names no solution") from None
        values = {}
        for solution in SOLUTIONS:
            row = rows.get(solution.value) if isinstance(rows, dict) else None
            if not isinstance(row, dict):
                raise RewardModelError(f"{path}: missing field 'solutions.{solution.value}'")
            for key in FIELDS:
                value = row.get(key)
                if isinstance(value, bool) or not isinstance(value, (int, float)):
                    raise RewardModelError(
                        f"{path}: field 'solutions.{solution.value}.{key}' must be a number"
                    )
                values[solution, key] = float(value)
            if (
                not 0.0 <= values[solution, "p"] <= 1.0
                or values[solution, "alpha"] >= values[solution, "d"]
            ):
                raise RewardModelError(
                    f"{path}: field 'solutions.{solution.value}' needs 0 <= p <= 1 and alpha < d"
                )
        column = [[values[s, key] for s in SOLUTIONS] for key in FIELDS]
        duration, noise, success = (np.array(c) for c in column)
        return cls(duration, noise, success, safe=SOLUTIONS.index(safe))

    def with_overrides(
        self, overrides: Mapping[Solution, Mapping[str, float]], where: str = "rewards"
    ) -> RewardModel:
        """This table with some solutions' ``d``, ``alpha`` or ``p`` replaced."""
        columns = {"d": self.duration.copy(), "alpha": self.noise.copy(), "p": self.success.copy()}
        for solution, row in overrides.items():
            for key, value in row.items():
                columns[key][SOLUTIONS.index(solution)] = float(value)
            i = SOLUTIONS.index(solution)
            if (
                not 0.0 <= columns["p"][i] <= 1.0
                or not 0.0 <= columns["alpha"][i] < columns["d"][i]
            ):
                raise RewardModelError(
                    f"{where}: field 'rewards.{solution.value}' needs 0 <= p <= 1 and "
                    "0 <= alpha < d (with the reward table's values for what it leaves out)"
                )
        return dataclasses.replace(
            self, duration=columns["d"], noise=columns["alpha"], success=columns["p"]
        )

    def success_probability(self, chosen: np.ndarray, best: np.ndarray) -> np.ndarray:
        """P(success) of ``chosen`` where ``best`` is the designated solution (SPEC 2)."""
        chosen = np.asarray(chosen)
        works = (chosen == np.asarray(best)) | (chosen == self.safe)
        return np.where(works, self.success[chosen], 0.0)

    def sample(
        self, chosen: np.ndarray, best: np.ndarray, rng: np.random.Generator
    ) -> tuple[np.ndarray, np.ndarray]:
        """``(success, duration)`` of each attempt; arrays shaped like ``chosen``.

        The duration ``d + U(-alpha, alpha)`` is drawn for failures too, so that a world
        simulator can advance its clock by it.
        """
        chosen = np.asarray(chosen)
        success = rng.random(chosen.shape) < self.success_probability(chosen, best)
        noise = self.noise[chosen]
        duration = self.duration[chosen] + rng.uniform(-1.0, 1.0, chosen.shape) * noise
        return success, duration

    @staticmethod
    def reward(success: np.ndarray, duration: np.ndarray) -> np.ndarray:
        """Thesis 3.8.1: ``1 / duration`` on success, 0 on failure."""
        return np.where(success, 1.0 / duration, 0.0)

    def expected_reward(self, chosen: np.ndarray, best: np.ndarray) -> np.ndarray:
        """E[reward]: ``p * E[1 / (d + U)] = p * ln((d + alpha) / (d - alpha)) / (2 alpha)``."""
        chosen = np.asarray(chosen)
        d, a = self.duration[chosen], self.noise[chosen]
        with np.errstate(divide="ignore", invalid="ignore"):
            inverse = np.where(a > 0, np.log((d + a) / (d - a)) / (2 * a), 1.0 / d)
        return self.success_probability(chosen, best) * inverse
