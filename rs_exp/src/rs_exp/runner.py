"""Runs learning curves: any recoverer x exploration x scenario, N runs x M attempts (3.7).

Runs are split into fixed blocks of :data:`BLOCK_RUNS`; block ``i`` of a curve draws all
of its randomness from ``SeedSequence(seed).spawn(n_blocks)[i]``, so a seed gives the same
curve bit for bit whatever the number of worker processes. Every method of a seed faces
the same failures (common random numbers), which sharpens comparisons between methods.
Inside a block the runs are vectorised: one ``(R, A)`` numpy step per attempt.

:func:`play` is the one experiment loop: the curves (:func:`run_block`) and the batches of
given failures (:func:`run_batch`) both go through it, seeded alike.
"""

from __future__ import annotations

import dataclasses
import functools
import multiprocessing
import os
from collections.abc import Callable

import numpy as np
from tqdm import tqdm

from rs_behavior_recovery.plugins import BatchLearner
from rs_exp.curve import Curve
from rs_exp.learners import make_batch_learner
from rs_exp.memory_budget import check_memory
from rs_exp.methods import Method
from rs_exp.reward import RewardModel
from rs_exp.scenario import FailureSequence, Scenario, load_scenario
from rs_util.cli import InputError

BLOCK_RUNS = 250
"""Runs per block; part of the seeding contract (changing it changes the curves)."""


@dataclasses.dataclass(frozen=True)
class CurveSpec:
    """One learning curve to run."""

    scenario: str
    """Scenario name or file path."""
    method: Method
    runs: int = 1000
    attempts: int | None = None
    """Attempts per run; ``None``: the scenario's."""
    seed: int = 0


@dataclasses.dataclass(frozen=True)
class _Block:
    spec: CurveSpec
    index: int
    runs: int
    seed: np.random.SeedSequence


def run_curves(
    specs: list[CurveSpec],
    jobs: int | None = None,
    progress: bool = True,
    rewards: str | None = None,
    max_memory: int | None = None,
) -> list[Curve]:
    """Run every curve of ``specs`` over ``jobs`` processes (default: all cores).

    Refused before anything is allocated (`MemoryBudgetError`): curves that need more than
    ``max_memory`` bytes (default: the memory available now); `InputError`: a curve of no
    runs or no attempts, or fewer than one job.
    """
    if jobs is not None and jobs < 1:
        raise InputError(f"jobs must be at least 1, got {jobs}")
    # Every call reads the scenario and reward files anew, once, before the workers fork:
    # an edited file counts from the next call on, and never only for some of the blocks.
    _scenario.cache_clear()
    _rewards.cache_clear()
    _rewards(rewards)
    sizes = [(spec.runs, _attempts(spec)) for spec in specs]
    for spec, (runs, attempts) in zip(specs, sizes, strict=True):
        if runs < 1 or attempts < 1:
            raise InputError(
                f"{spec.scenario} {spec.method.name}: a curve needs at least 1 run and 1 "
                f"attempt (runs {runs}, attempts {attempts})"
            )
    workers = jobs or available_cores()
    check_memory(sizes, BLOCK_RUNS, workers, max_memory)
    blocks = [block for spec in specs for block in _blocks(spec)]
    jobs = max(1, min(workers, len(blocks)))
    work = functools.partial(run_block, rewards=rewards)
    bar = tqdm(
        total=sum(b.runs for b in blocks),
        unit="run",
        disable=not progress,
        desc="runs",
        leave=False,
    )
    results = []
    if jobs == 1:
        for block in blocks:
            results.append(work(block))
            bar.update(block.runs)
    else:
        with multiprocessing.get_context("fork").Pool(jobs) as pool:
            for result, block in zip(pool.imap(work, blocks), blocks, strict=True):
                results.append(result)
                bar.update(block.runs)
    bar.close()
    curves, start = [], 0
    for spec in specs:
        n_blocks = len(_blocks(spec))
        performance = np.concatenate(results[start : start + n_blocks], axis=0)
        start += n_blocks
        curves.append(Curve(_scenario(spec.scenario).name, spec.method.name, performance))
    return curves


def available_cores() -> int:
    """Cores this process may run on (its CPU affinity, where the OS reports one)."""
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1


def run_curve(spec: CurveSpec, jobs: int | None = None, progress: bool = True) -> Curve:
    """Run one curve (see :func:`run_curves`)."""
    return run_curves([spec], jobs, progress)[0]


def _blocks(spec: CurveSpec) -> list[_Block]:
    n_blocks = -(-spec.runs // BLOCK_RUNS)
    seeds = np.random.SeedSequence(spec.seed).spawn(n_blocks)
    return [
        _Block(spec, i, min(BLOCK_RUNS, spec.runs - i * BLOCK_RUNS), seeds[i])
        for i in range(n_blocks)
    ]


def _attempts(spec: CurveSpec) -> int:
    return _scenario(spec.scenario).attempts if spec.attempts is None else spec.attempts


@functools.cache
def _scenario(name: str) -> Scenario:
    return load_scenario(name)


@functools.cache
def _rewards(path: str | None) -> RewardModel:
    return RewardModel.from_file(path)


def run_block(block: _Block, rewards: str | None = None) -> np.ndarray:
    """Performance (runs, attempts) of one block: 1 where the best solution was chosen."""
    scenario = _scenario(block.spec.scenario)
    failure_seed, reward_seed, learner_seed = block.seed.spawn(3)
    failures = scenario.draw_runs(
        block.runs, np.random.default_rng(failure_seed), block.spec.attempts
    )
    learner = make_batch_learner(block.spec.method, block.runs, learner_seed, scenario)
    model = scenario.reward_model(_rewards(rewards))
    return play(learner, failures, model, np.random.default_rng(reward_seed))


def run_batch(
    make_learner: Callable[[np.random.SeedSequence], BatchLearner],
    failures: FailureSequence,
    seed: int = 0,
    reward_model: RewardModel | None = None,
) -> np.ndarray:
    """Performance (runs, attempts) of given failures played against a fresh learner.

    Seeded as the first block of a curve with ``seed``: ``make_learner`` gets that block's
    learner stream and the rewards come from its reward stream; ``failures`` take the place
    of those the block would draw. ``reward_model``: default the thesis table (3.8.1).
    """
    _failure_seed, reward_seed, learner_seed = first_block_seeds(seed)
    model = reward_model if reward_model is not None else _rewards(None)
    return play(make_learner(learner_seed), failures, model, np.random.default_rng(reward_seed))


def first_block_seeds(seed: int) -> list[np.random.SeedSequence]:
    """The failure, reward and learner streams of the first block of a curve with ``seed``
    (the only block of a curve of at most :data:`BLOCK_RUNS` runs)."""
    return np.random.SeedSequence(seed).spawn(1)[0].spawn(3)


def play(
    learner: BatchLearner,
    failures: FailureSequence,
    model: RewardModel,
    rng: np.random.Generator,
) -> np.ndarray:
    """The experiment loop (3.7): at every attempt each run's learner chooses, the reward
    model says how the attempt went and the learner learns its reward; 1 where the chosen
    solution was the best. ``failures.state`` may be None (states not known)."""
    performance = np.empty(failures.best.shape, dtype=bool)
    for t in range(failures.best.shape[1]):
        states = None if failures.state is None else failures.state[:, t]
        best, situations = failures.best[:, t], failures.situation[:, t]
        chosen = learner.choose(states, situations)
        success, duration = model.sample(chosen, best, rng)
        # Learning uses the rewards of 4.2; the 0/1 performance only measures (3.7).
        learner.learn(states, situations, chosen, model.reward(success, duration))
        performance[:, t] = chosen == best
    return performance
