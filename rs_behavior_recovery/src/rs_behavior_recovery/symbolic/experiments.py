"""The fast batch path of the experiments: ``R`` independent runs of ``T`` attempts (3.7).

:func:`run_batch` plays given failures against fresh symbolic learners, one
vectorised step per attempt, with the simulated rewards of thesis 3.8.1 (SPEC 2), and
returns the 0/1 performance matrix. :class:`SymbolicBatchLearner` is the same learner
behind the array interface of the experiment runner (``choose(states, situations)``).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from rs_behavior_recovery.solutions import SOLUTIONS, Solution
from rs_behavior_recovery.symbolic.concepts import to_concepts
from rs_behavior_recovery.symbolic.config import SymbolicConfig, build
from rs_behavior_recovery.symbolic.learner import SymbolicBatch


def run_batch(
    observations: Any,
    best: Any,
    seed: Any = 0,
    *,
    scenes: Sequence[Any] | None = None,
    config: SymbolicConfig | None = None,
    reward_model: Any = None,
) -> np.ndarray:
    """The ``(R, T)`` performance matrix: 1 where the chosen solution is ``best``.

    ``observations`` is either an ``(R, T)`` array of indices into ``scenes`` (each scene
    anything :func:`~.concepts.to_concepts` reads, e.g. a dataset situation's concepts) or,
    without ``scenes``, ``R`` lists of ``T`` such observations. ``best`` is ``(R, T)``
    solution indices (into ``SOLUTIONS``) or names. ``reward_model`` has
    ``sample(chosen, best, rng) -> (success, duration)``; default: ``rs_exp.reward``'s
    thesis table. One generator seeded by ``seed`` draws every choice and reward.
    """
    config = config if config is not None else SymbolicConfig()
    ontology, representations = build(config)
    best = _solution_indices(best)
    n_runs, n_attempts = best.shape
    learner = SymbolicBatch(
        representations, n_runs=n_runs, epsilon=config.epsilon, random_state=seed
    )
    if scenes is not None:
        table = np.array([learner.add_scene(to_concepts(s, ontology)) for s in scenes])
        scene_ids = table[np.asarray(observations, dtype=np.int64)]
    else:
        scene_ids = np.array(
            [[learner.add_scene(to_concepts(o, ontology)) for o in run] for run in observations],
            dtype=np.int64,
        )
    if scene_ids.shape != best.shape:
        raise ValueError(f"observations {scene_ids.shape} and best {best.shape} differ in shape")
    if reward_model is None:
        from rs_exp.reward import RewardModel

        reward_model = RewardModel.from_file()
    rng = learner.rng_
    performance = np.zeros((n_runs, n_attempts), dtype=np.int8)
    for t in range(n_attempts):
        choice = learner.choose(scene_ids[:, t])
        success, duration = reward_model.sample(choice.action, best[:, t], rng)
        learner.learn(scene_ids[:, t], choice.action, np.where(success, 1.0 / duration, 0.0))
        performance[:, t] = choice.action == best[:, t]
    return performance


class SymbolicBatchLearner:
    """The runner's batch-learner interface over :class:`SymbolicBatch`.

    ``scenes[i]`` is what the robot sees in dataset situation ``i`` (e.g.
    ``situation.concepts``); the runner's state labels are not used: the symbolic
    recoverer interprets the scene itself.
    """

    def __init__(
        self,
        scenes: Sequence[Any],
        n_runs: int,
        config: SymbolicConfig | None = None,
        random_state: Any = None,
    ) -> None:
        config = config if config is not None else SymbolicConfig()
        ontology, representations = build(config)
        self.batch_ = SymbolicBatch(
            representations, n_runs=n_runs, epsilon=config.epsilon, random_state=random_state
        )
        self.scene_of_ = np.array(
            [self.batch_.add_scene(to_concepts(s, ontology)) for s in scenes], dtype=np.int64
        )

    def choose(self, states: np.ndarray, situations: np.ndarray) -> np.ndarray:
        return self.batch_.choose(self.scene_of_[situations]).action

    def learn(
        self, states: np.ndarray, situations: np.ndarray, actions: np.ndarray, rewards: np.ndarray
    ) -> None:
        self.batch_.learn(self.scene_of_[situations], actions, rewards)


def _solution_indices(best: Any) -> np.ndarray:
    array = np.asarray(best)
    if array.dtype.kind in "iu":
        return array.astype(np.int64)
    names = [solution.value for solution in SOLUTIONS]
    return np.vectorize(lambda name: names.index(Solution(name).value))(array).astype(np.int64)
