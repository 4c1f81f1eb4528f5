"""The perception benchmark's workers: one frame at a time, each worker on a core of its
own, the results in the frames' order and equal to those of one process."""

import os

import numpy as np
import pytest

from rs_exp.perception.benchmark import mapped

CORES = sorted(os.sched_getaffinity(0))


def square_and_core(item: int) -> tuple[int, frozenset[int]]:
    return item * item, frozenset(os.sched_getaffinity(0))


def test_one_core_maps_in_this_process():
    assert mapped(lambda item: (item, os.getpid()), [1, 2], []) == [
        (1, os.getpid()),
        (2, os.getpid()),
    ]


@pytest.mark.skipif(len(CORES) < 2, reason="needs two cores")
def test_workers_keep_the_order_and_each_runs_on_one_core_of_its_own():
    cores = CORES[:2]
    results = mapped(square_and_core, list(range(20)), cores)
    assert [value for value, _ in results] == [item * item for item in range(20)]
    affinities = {core for _, core in results}
    assert all(len(core) == 1 for core in affinities)
    assert set().union(*affinities) <= set(cores)
    assert os.sched_getaffinity(0) == set(CORES)  # the caller's own cores are untouched


@pytest.mark.skipif(len(CORES) < 2, reason="needs two cores")
def test_a_closure_over_arrays_gives_what_one_process_gives():
    rng = np.random.default_rng(0)
    frames = [rng.random((48, 64)) for _ in range(7)]
    weights = rng.random(64)

    def work(frame):
        return frame @ weights

    serial, parallel = mapped(work, frames, []), mapped(work, frames, CORES[:2])
    assert all(np.array_equal(a, b) for a, b in zip(serial, parallel, strict=True))
