"""Sweeps: the grid is checked with one-line errors, every cell is stored as it finishes,
a killed sweep resumes with only the missing cells, and a cell's curve is the runner's,
bit for bit, whatever runs it (in this process or a local Dask cluster)."""

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from rs_exp.cluster import Engine
from rs_exp.methods import Method
from rs_exp.runner import BLOCK_RUNS, CurveSpec, run_curves
from rs_exp.sweep import GridError, grid_cells, load_cell, load_grid, run_sweep
from rs_exp.sweep import cli as sweep_cli
from rs_exp.sweep.cells import CELLS_DIR

SMALL = """
name: small
runs: 40
seeds: [0, 3]
scenarios: [scenario1, scenario2]
parameters:
  epsilon: [0.05, 0.2]
methods:
  - ground_truth/egreedy
  - method: ground_truth/naive25
    parameters: {n: [10, 25]}
"""


def write(tmp_path, text, name="grid.yaml"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def table(path):
    with open(path, newline="", encoding="utf-8") as stream:
        return list(csv.DictReader(stream))


def test_a_grid_gives_one_cell_per_method_value_scenario_and_seed(tmp_path):
    grid = load_grid(write(tmp_path, SMALL))
    cells = grid_cells(grid)
    assert len(cells) == 2 * 2 * 2 * 2
    assert len({cell.key for cell in cells}) == len(cells)
    assert grid.swept == ["epsilon", "n"]
    assert {c.method for c in cells} == {
        "ground_truth/egreedy,epsilon=0.05",
        "ground_truth/egreedy,epsilon=0.2",
        "ground_truth/naive25,n=10",
        "ground_truth/naive25,n=25",
    }


def test_the_table_has_every_curve_with_its_parameters_and_plots(tmp_path):
    result = run_sweep(load_grid(write(tmp_path, SMALL)), tmp_path, Engine.SERIAL, progress=False)
    rows = table(result.table)
    assert len(rows) == 16 and result.ran == 16 and result.reused == 0
    assert list(rows[0])[:5] == ["cell", "scenario", "method", "epsilon", "n"]
    first = rows[0]
    spec = CurveSpec("scenario1", Method.parse(first["curve_method"]), 40, None, 0)
    curve = run_curves([spec], jobs=1, progress=False)[0]
    assert float(first["final_mean"]) == pytest.approx(curve.final_mean, abs=1e-6)
    assert float(first["auc"]) == pytest.approx(curve.auc, abs=1e-6)
    assert float(first["final_ci_low"]) <= curve.final_mean <= float(first["final_ci_high"])
    naive = [r for r in rows if r["method"] == "ground_truth/naive25"]
    assert {r["epsilon"] for r in naive} == {""} and {r["n"] for r in naive} == {"10", "25"}
    names = sorted(path.name for path in result.plots)
    assert names == ["final_mean_vs_epsilon.png", "final_mean_vs_n.png"]
    assert all(path.stat().st_size > 10_000 for path in result.plots)


def test_a_second_run_runs_no_cell_and_writes_the_same_table(tmp_path):
    grid = load_grid(write(tmp_path, SMALL))
    first = run_sweep(grid, tmp_path, Engine.SERIAL, progress=False)
    before = first.table.read_bytes()
    again = run_sweep(grid, tmp_path, Engine.SERIAL, progress=False)
    assert (again.ran, again.reused) == (0, 16)
    assert again.table.read_bytes() == before


def test_a_killed_sweep_keeps_its_finished_cells_and_the_rerun_runs_only_the_rest(tmp_path):
    grid_path = write(
        tmp_path,
        SMALL.replace("runs: 40", "runs: 400").replace("ground_truth/egreedy", "symbolic/bayes"),
    )
    out = tmp_path / "out"
    process = subprocess.Popen(
        [sys.executable, "-m", "rs_exp.sweep.cli", str(grid_path), "--out", str(out)]
        + ["--serial", "--no-progress"],
        env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)},
    )
    cells_dir = out / "small" / CELLS_DIR
    deadline = time.monotonic() + 120
    while len(list(cells_dir.glob("*.npz"))) < 3 and time.monotonic() < deadline:
        assert process.poll() is None, "the sweep ended before it was killed"
        time.sleep(0.05)
    process.send_signal(signal.SIGKILL)
    process.wait()
    grid = load_grid(grid_path)
    stored = [c for c in grid_cells(grid) if load_cell(out / "small", c) is not None]
    assert 3 <= len(stored) < 16
    resumed = run_sweep(grid, out, Engine.SERIAL, progress=False)
    assert (resumed.ran, resumed.reused) == (16 - len(stored), len(stored))
    clean = run_sweep(grid, tmp_path / "clean", Engine.SERIAL, progress=False)
    assert table(resumed.table) == table(clean.table)


def test_a_local_cluster_of_one_worker_gives_the_serial_curves_bit_for_bit(tmp_path):
    text = SMALL.replace("runs: 40", f"runs: {BLOCK_RUNS + 20}").replace(
        "seeds: [0, 3]", "seeds: [5]"
    )
    grid = load_grid(write(tmp_path, text.replace("scenario1, ", "")))
    serial = run_sweep(grid, tmp_path / "serial", Engine.SERIAL, progress=False)
    local = run_sweep(grid, tmp_path / "local", Engine.LOCAL_CLUSTER, workers=1, progress=False)
    for cell in grid_cells(grid):
        a, b = load_cell(serial.folder, cell), load_cell(local.folder, cell)
        assert a is not None and b is not None and a.shape == (BLOCK_RUNS + 20, 200)
        assert np.array_equal(a, b)
    assert table(serial.table) == table(local.table)


@pytest.mark.parametrize(
    ("change", "expected"),
    [
        ("methods: [ground_truth/egreedy, 3]", "'methods[1]' must be a method name"),
        (
            "methods: [ground_truth/bogus]",
            "'methods[0]' 'ground_truth/bogus': unknown ground_truth preset",
        ),
        ("parameters: {epsilon: [0.1], delta: [1]}", "'methods[0]'"),
        ("parameters: {epsilon: []}", "'parameters.epsilon' must be a non-empty list"),
        ("scenarios: [nowhere]", "'scenarios[0]' 'nowhere'"),
        ("seeds: [-1]", "'seeds' must be a non-empty list of integers >= 0"),
        ("runs: 0", "'runs' must be a positive integer"),
        ("colour: red", "'colour' is not a grid field"),
    ],
)
def test_a_bad_grid_is_one_line_naming_the_file_and_the_field(tmp_path, capsys, change, expected):
    base = {
        "name": "bad",
        "scenarios": "[scenario1]",
        "methods": "[ground_truth/egreedy]",
    }
    field = change.split(":")[0]
    lines = [f"{k}: {v}" for k, v in base.items() if k != field] + [change]
    path = write(tmp_path, "\n".join(lines) + "\n")
    with pytest.raises(GridError, match=expected.replace("[", r"\[").replace("]", r"\]")):
        load_grid(path)
    assert sweep_cli.main([str(path), "--serial", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"sweep: error: {path}: ") and "\n" not in err and "Traceback" not in err


def test_an_unknown_override_key_names_the_method_and_the_known_keys(tmp_path):
    path = write(
        tmp_path, "scenarios: [scenario1]\nmethods: [symbolic/bayes]\nparameters: {n: [3]}\n"
    )
    with pytest.raises(GridError, match=r"'methods\[0\]' 'symbolic/bayes,n=3': .*unknown key 'n'"):
        load_grid(path)


def test_a_scenario_file_beside_the_grid_is_found_and_its_bytes_key_the_cell(tmp_path):
    scenario = (Path(__file__).resolve().parents[1] / "scenarios" / "scenario2.yaml").read_text()
    write(tmp_path, scenario, "mine.yaml")
    grid_path = write(tmp_path, "runs: 5\nscenarios: [mine.yaml]\nmethods: [ground_truth/ie]\n")
    before = grid_cells(load_grid(grid_path))[0].key
    write(tmp_path, scenario.replace("attempts: 200", "attempts: 50"), "mine.yaml")
    assert grid_cells(load_grid(grid_path))[0].key != before


def test_the_example_grid_is_the_48_cell_study_of_the_docs():
    grid = load_grid(Path(__file__).resolve().parents[1] / "sweeps" / "epsilon.yaml")
    cells = grid_cells(grid)
    assert len(cells) == 4 * 3 * 2 * 2 and {c.runs for c in cells} == {1000}
    assert grid.swept == ["epsilon", "n"]


def test_two_parameters_of_one_method_give_a_heatmap(tmp_path):
    grid = load_grid(
        write(
            tmp_path,
            "runs: 20\nscenarios: [scenario1]\nmethods:\n  - method: ground_truth/ie\n"
            "    parameters: {alpha: [0.05, 0.2], quantile: [t, z]}\n",
        )
    )
    result = run_sweep(grid, tmp_path, Engine.SERIAL, progress=False)
    assert len(result.rows) == 4
    assert {r["quantile"] for r in result.rows} == {"t", "z"}
    heatmap = tmp_path / "grid" / "heatmap_alpha_quantile.png"
    assert heatmap in result.plots and heatmap.stat().st_size > 10_000
