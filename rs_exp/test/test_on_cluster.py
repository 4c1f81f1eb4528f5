"""On a real Dask cluster (a scheduler and two workers on loopback): a sweep gives the
serial runner's curves bit for bit, a worker killed mid-sweep loses no cell, and the
dataset's bags are the bytes of a local run.

Needs the cluster: ``tools/test.sh`` starts it (``tools/start_dask.sh``) and sets
``RS_DASK_SCHEDULER``; by hand: ``eval "$(tools/start_dask.sh --export)"``. When the variable
is set, a cluster that cannot be reached fails these tests.
"""

import os
import signal
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from rs_exp.cluster import Engine, dask_client
from rs_exp.dataset.generate import GenerationOptions, generate
from rs_exp.runner import BLOCK_RUNS
from rs_exp.sweep import grid_cells, load_cell, load_grid, run_sweep
from rs_exp.sweep.cells import CELLS_DIR

ADDRESS = os.environ.get("RS_DASK_SCHEDULER")
pytestmark = pytest.mark.skipif(
    not ADDRESS,
    reason="RS_DASK_SCHEDULER is not set: run tools/start_dask.sh first "
    '(eval "$(tools/start_dask.sh --export)")',
)

GRID = f"""
name: on_cluster
runs: {BLOCK_RUNS + 30}
seeds: [0, 1]
scenarios: [scenario3]
parameters:
  epsilon: [0.05, 0.2]
methods: [ground_truth/egreedy, symbolic/bayes]
"""


def files(folder):
    return {path.name: path.read_bytes() for path in sorted(Path(folder).iterdir())}


def same_cells(grid, a, b):
    for cell in grid_cells(grid):
        x, y = load_cell(a, cell), load_cell(b, cell)
        assert x is not None and y is not None, cell
        assert np.array_equal(x, y), cell.method


def test_the_cluster_has_two_workers():
    with dask_client(ADDRESS) as client:
        client.wait_for_workers(2, timeout=60)
        assert len(client.scheduler_info()["workers"]) >= 2


def test_a_sweep_on_two_workers_gives_the_serial_curves_bit_for_bit(tmp_path):
    path = tmp_path / "grid.yaml"
    path.write_text(GRID, encoding="utf-8")
    grid = load_grid(path)
    remote = run_sweep(grid, tmp_path / "remote", Engine.SCHEDULER, ADDRESS, progress=False)
    serial = run_sweep(grid, tmp_path / "serial", Engine.SERIAL, progress=False)
    assert remote.ran == serial.ran == 8
    same_cells(grid, remote.folder, serial.folder)
    assert remote.table.read_bytes() == serial.table.read_bytes()


def test_a_worker_killed_mid_sweep_loses_no_cell_and_changes_no_curve(tmp_path):
    path = tmp_path / "grid.yaml"
    path.write_text(GRID.replace(f"runs: {BLOCK_RUNS + 30}", "runs: 600"), encoding="utf-8")
    grid = load_grid(path)
    outcome = {}

    def sweep():
        outcome["result"] = run_sweep(
            grid, tmp_path / "remote", Engine.SCHEDULER, ADDRESS, progress=False
        )

    with dask_client(ADDRESS) as client:
        client.wait_for_workers(2, timeout=60)
        pids = client.run(os.getpid)
        thread = threading.Thread(target=sweep)
        thread.start()
        cells = tmp_path / "remote" / grid.name / CELLS_DIR
        deadline = time.monotonic() + 300
        while len(list(cells.glob("*.npz"))) < 2 and time.monotonic() < deadline:
            time.sleep(0.05)
        os.kill(next(iter(pids.values())), signal.SIGKILL)  # its nanny starts a new one
        thread.join(600)
        client.wait_for_workers(2, timeout=120)  # back for the other tests
    result = outcome["result"]
    assert (result.ran, len(result.rows)) == (8, 8)
    serial = run_sweep(grid, tmp_path / "serial", Engine.SERIAL, progress=False)
    same_cells(grid, result.folder, serial.folder)


def test_the_dataset_rendered_on_the_cluster_is_the_local_bytes(tmp_path):
    small = {"failure_limit": 3, "training_limit": 2, "per_bag": 2}
    generate(GenerationOptions(tmp_path / "local", jobs=1, **small))
    generate(GenerationOptions(tmp_path / "cluster", scheduler=ADDRESS, **small))
    local, cluster = files(tmp_path / "local"), files(tmp_path / "cluster")
    assert sorted(local) == [
        ".generation.json",
        "failures_000.bag",
        "failures_001.bag",
        "index.json",
        "training_000.bag",
    ]
    assert cluster == local
