"""Bad input to ``sweep`` and the benchmarks and measurements: one line, exit 2, nothing written.

As ``test_bad_input_experiments``: each case runs the program's ``main`` in-process and
checks the exit status 2, the one line ``prog: error: ...`` naming the field, no
traceback, and that the output folder or metrics file does not exist afterwards.
"""

from __future__ import annotations

import importlib
import importlib.util
from pathlib import Path

import pytest
import yaml
from refusals import assert_refused, run

from rs_exp.sweep.cli import main as sweep

TOOLS = Path(__file__).resolve().parents[2] / "tools"
GRID = {
    "name": "study",
    "runs": 2,
    "attempts": 3,
    "scenarios": ["scenario1"],
    "methods": ["ground_truth/egreedy"],
}


def grid(**fields) -> str:
    data = {**GRID, **fields}
    return yaml.safe_dump({k: v for k, v in data.items() if v is not None}, sort_keys=False)


GRIDS = {
    "duplicate_key": (grid() + "runs: 5\n", "key 'runs' is given twice"),
    "alias": (grid(methods=None) + "m: &m [ground_truth/ie]\nmethods: *m\n", "anchor '&m'"),
    "deep": (grid() + "parameters: " + "[" * 200 + "]" * 200 + "\n", "nested more than"),
    "not_yaml": ("runs: [1\n", "not valid YAML"),
    "name_parent": (grid(name="../x"), "'name'"),
    "name_absolute": (grid(name="/tmp/x"), "'name'"),
    "runs_zero": (grid(runs=0), "'runs'"),
    "attempts_negative": (grid(attempts=-1), "'attempts'"),
    "seeds_negative": (grid(seeds=[-1]), "'seeds'"),
    "unknown_field": (grid(colour="red"), "'colour'"),
    "unknown_scenario": (grid(scenarios=["scenario9"]), "'scenarios[0]'"),
    "unknown_method": (grid(methods=["wizard/egreedy"]), "unknown recoverer 'wizard'"),
    "bad_override": (grid(parameters={"epsilon": ["lots"]}), "epsilon"),
    "missing_rewards": (grid(rewards="nowhere.yaml"), "'rewards'"),
}


@pytest.mark.parametrize("case", GRIDS)
def test_a_bad_grid_file_is_refused_in_one_line(tmp_path, capsys, case):
    text, words = GRIDS[case]
    path = tmp_path / "grid.yaml"
    path.write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    status = run(sweep, [str(path), "--serial", "--no-progress", "--out", str(out)])
    assert_refused(status, capsys.readouterr(), "sweep", words, out)


def test_sweep_arguments_are_checked(tmp_path, capsys):
    path = tmp_path / "grid.yaml"
    path.write_text(grid(), encoding="utf-8")
    out = tmp_path / "out"
    status = run(sweep, [str(path), "--workers", "0", "--out", str(out)])
    assert_refused(status, capsys.readouterr(), "sweep", "--workers", out)


def tool(name: str):
    spec = importlib.util.spec_from_file_location(name, TOOLS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.main


WITH_METRICS = (
    "benchmark_non_symbolic",
    "benchmark_symbolic",
    "benchmark_store",
    "benchmark_sweep",
)
TOOL_ARGUMENTS = [
    ("benchmark_fig41", ["--runs", "0"], "--runs"),
    ("benchmark_fig41", ["--repeats", "-2"], "--repeats"),
    ("benchmark_fig41", ["--jobs", "0"], "--jobs"),
    ("benchmark_non_symbolic", ["--states", "-1"], "--states"),
    ("benchmark_non_symbolic", ["--experiences", "0"], "--experiences"),
    ("benchmark_symbolic", ["--seed", "-1"], "--seed"),
    ("benchmark_symbolic", ["--decisions", "x"], "--decisions"),
    ("benchmark_store", ["--writes", "0"], "--writes"),
    ("benchmark_store", ["--repeats", "0"], "--repeats"),
    ("measure_non_symbolic", ["--jobs", "0"], "--jobs"),
    ("measure_non_symbolic", ["--runs", "-5"], "--runs"),
    ("benchmark_sweep", ["--workers", "0"], "--workers"),
    ("benchmark_sweep", ["--grid", "/nonexistent/grid.yaml"], "/nonexistent/grid.yaml"),
]


@pytest.mark.parametrize("name, argv, words", TOOL_ARGUMENTS)
def test_bad_arguments_of_the_tools_are_refused_in_one_line(tmp_path, capsys, name, argv, words):
    metrics = tmp_path / "metrics.csv"
    own = ["--metrics", str(metrics)] if name in WITH_METRICS else []
    status = run(tool(name), [*argv, *own])
    assert_refused(status, capsys.readouterr(), name, words, metrics)


def test_the_perception_figures_refuse_a_bad_count_and_a_missing_evaluation(tmp_path, capsys):
    from rs_exp.perception.figures import main

    out = tmp_path / "out"
    status = run(main, ["--examples", "0", "--out", str(out)])
    assert_refused(status, capsys.readouterr(), "perception_figures", "--examples", out)


def experience_file(tmp_path: Path, **arrays) -> Path:
    import numpy as np

    path = tmp_path / "experience.npz"
    default = {"features": np.zeros((3, 4)), "actions": np.zeros(3, int), "rewards": np.ones(3)}
    np.savez(path, **{k: v for k, v in {**default, **arrays}.items() if v is not None})
    return path


PLOTS = {
    "missing_array": (dict(rewards=None), ["--query", "0"], "no array 'rewards'"),
    "query_out_of_range": ({}, ["--query", "7"], "--query: 7 is not below the 3"),
    "query_negative": ({}, ["--query", "-1"], "--query"),
    "not_an_npz": (None, ["--query", "0"], "experience.npz"),
    "config_duplicate": ({}, ["--query", "0", "--config", "{dup}"], "given twice"),
}


@pytest.mark.parametrize("case", PLOTS)
def test_the_dissimilarity_plot_refuses_bad_files_in_one_line(tmp_path, capsys, case):
    from rs_behavior_recovery.non_symbolic.plot import main

    arrays, argv, words = PLOTS[case]
    if arrays is None:
        path = tmp_path / "experience.npz"
        path.write_bytes(b"not a zip file at all")
    else:
        path = experience_file(tmp_path, **arrays)
    dup = tmp_path / "ns.yaml"
    dup.write_text("window: 10\nwindow: 20\n", encoding="utf-8")
    out = tmp_path / "graph.png"
    argv = [a.replace("{dup}", str(dup)) for a in argv]
    status = run(main, [str(path), *argv, "--out", str(out)])
    prog = "python -m rs_behavior_recovery.non_symbolic.plot"
    assert_refused(status, capsys.readouterr(), prog, words, out)


MODULES = [
    ("en_sim.snapshot", "sim_snapshot", ["--seed", "-1"], "--seed"),
    ("en_sim.snapshot", "sim_snapshot", ["--frames", "x"], "--frames"),
    ("rs_exp.learned_rules", "learned_rules", ["--runs", "0"], "--runs"),
    ("rs_exp.learned_rules", "learned_rules", ["--attempts", "-4"], "--attempts"),
    ("rs_exp.perception.dataset_run", "perception_dataset_run", ["--failure-limit", "-1"], "limit"),
    ("rs_exp.perception.dataset_run", "perception_dataset_run", ["--dataset", "{none}"], "index"),
    ("rs_exp.perception.node_load", "benchmark_node_load", ["--templates", "{none}"], "templates"),
    ("rs_exp.perception.node_load", "benchmark_node_load", ["--rate", "0"], "--rate"),
]


NODE_LOAD = "rs_exp.perception.node_load"


@pytest.mark.parametrize("module, prog, argv, words", MODULES)
def test_bad_arguments_of_the_module_commands_are_refused(
    tmp_path, capsys, module, prog, argv, words
):
    main = importlib.import_module(module).main
    out, metrics = tmp_path / "out", tmp_path / "metrics.csv"
    argv = [a.replace("{none}", str(tmp_path / "none")) for a in argv]
    own = [] if module in ("rs_exp.learned_rules", NODE_LOAD) else ["--out", str(out)]
    own += ["--metrics", str(metrics)] if "dataset_run" in module else []
    status = run(main, [*argv, *own])
    assert_refused(status, capsys.readouterr(), prog, words, out, metrics)
