"""Experiences and observations for the storage tests."""

from __future__ import annotations

import numpy as np

from en_behavior.experience import Experience
from en_behavior.storage import FeatureSet, Observation


def make_experience(
    attempt: int,
    behaviour: str = "enter_room",
    state: str = "ball",
    solution: str = "push",
    success: bool = True,
    reward: float | None = None,
) -> Experience:
    duration = 10.0 + attempt / 7
    if reward is None:
        reward = 1.0 / duration if success else 0.0
    return Experience(
        attempt=attempt,
        behaviour=behaviour,
        parameters={"entrance": 1, "speed": 0.25, "names": ["a", "b"]},
        observation="nearby-red-middle-ball",
        state=state,
        solution=solution,
        technique="halt_and_resume",
        success=success,
        duration=duration,
        d_o=duration,
        d_a=0.0,
        reward=reward,
        stamp=100.0 + attempt / 3,
    )


def make_observation(seed: int = 0, surfaces: int = 3, label: str = "") -> Observation:
    rng = np.random.default_rng(seed)
    return Observation(
        stamp=12.5 + seed,
        label=label,
        feature_sets=(
            FeatureSet(
                "surface",
                rng.random((surfaces, 28)),
                tuple(f"segment-{i}" for i in range(surfaces)),
            ),
            FeatureSet("histogram", rng.random((1, 450))),
        ),
    )
