"""Bad input to the experiment command lines: one line naming the field, exit 2, nothing written.

Every case runs a command's ``main`` in-process (``run_experiment``, ``reproduce``,
``generate_dataset``, ``situation_features``, ``benchmark_perception``) and checks the exit
status 2, that the output is the one line ``prog: error: ...`` naming the field or the
file, that no traceback is shown, and that the output folder and metrics file it would
have written do not exist. A few cases run the real scripts on this interpreter, with and
without ``--debug``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from refusals import assert_refused, run

from rs_exp.dataset.cli import main as generate_dataset
from rs_exp.experiment import main as run_experiment
from rs_exp.live_demo import main as measure_live_demo
from rs_exp.perception.benchmark import main as benchmark_perception
from rs_exp.reproduce import main as reproduce
from rs_exp.scenario import SCENARIO_DIR
from rs_exp.situation_features import main as situation_features

SCRIPTS = Path(__file__).resolve().parents[1] / "scripts"
SCENARIO1 = yaml.safe_load((SCENARIO_DIR / "scenario1.yaml").read_text())
SCENARIO2 = yaml.safe_load((SCENARIO_DIR / "scenario2.yaml").read_text())
BASE = ["--runs", "2", "--jobs", "1", "--no-progress"]


def scenario(base=SCENARIO1, **fields):
    data = {**base, **fields}
    return yaml.safe_dump({k: v for k, v in data.items() if v is not None}, sort_keys=False)


def best(**fields):
    return {**SCENARIO1["best"], **fields}


SCENARIO_TEXTS = {
    "duplicate_key": (scenario() + "attempts: 300\n", "key 'attempts' is given twice"),
    "duplicate_nested_key": (
        scenario().replace("  solutions:\n", "  solutions:\n    ball: ask\n"),
        "key 'ball' is given twice",
    ),
    "anchor_and_alias": (
        scenario(description=None, thesis=None) + "description: &d x\nthesis: *d\n",
        "anchor '&d' refused",
    ),
    "alias": (
        scenario(description=None) + "x: &a 1\ndescription: *a\n",
        "anchor",
    ),
    "alias_bomb": (
        "a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n"
        + "".join(f"{chr(98 + i)}: &{chr(98 + i)} [*{chr(97 + i)}] \n" for i in range(8)),
        "anchor '&a' refused",
    ),
    "deep_nesting": ("best: " + "[" * 5000 + "]" * 5000 + "\n", "nested more than 32 deep"),
    "not_yaml": ("situations: [blocking\n", "not valid YAML"),
    "not_a_mapping": ("- situations\n- state\n", "expected a mapping"),
    "empty": ("", "expected a mapping"),
    "unknown_field": (scenario(colour="red"), "field 'colour' is unknown"),
    "missing_situations": (scenario(situations=None), "missing field 'situations'"),
    "missing_state": (scenario(state=None), "missing field 'state'"),
    "missing_best": (scenario(best=None), "missing field 'best'"),
    "missing_attempts": (scenario(attempts=None), "missing field 'attempts'"),
    "bad_situations": (scenario(situations="some"), "field 'situations'"),
    "bad_state": (scenario(state="colour_only"), "field 'state'"),
    "bad_draw": (scenario(draw="sometimes"), "field 'draw'"),
    "attempts_zero": (scenario(attempts=0), "field 'attempts'"),
    "attempts_negative": (scenario(attempts=-5), "field 'attempts'"),
    "attempts_text": (scenario(attempts="many"), "field 'attempts'"),
    "attempts_bool": (scenario(attempts=True), "field 'attempts'"),
    "attempts_float": (scenario(attempts=2.5), "field 'attempts'"),
    "attempts_huge": (scenario(attempts=1_000_000_000_000), ["attempts", "max_memory"]),
    "attempts_2_80": (scenario(attempts=2**80), ["attempts", "max_memory"]),
    "introduce_every_zero": (scenario(introduce_every=0), "field 'introduce_every'"),
    "name_parent": (scenario(name="../x"), "field 'name'"),
    "name_absolute": (scenario(name="/tmp/x"), "field 'name'"),
    "name_nested": (scenario(name="a/b"), "field 'name'"),
    "name_hidden": (scenario(name=".x"), "field 'name'"),
    "name_empty": (scenario(name=""), "field 'name'"),
    "name_backslash": (scenario(name="a\\b"), "field 'name'"),
    "name_number": (scenario(name=3), "field 'name'"),
    "two_nothing_solutions": (scenario(best=best(nothing="ask")), "two different solutions"),
    "unknown_solution": (
        scenario(best=best(solutions={**SCENARIO1["best"]["solutions"], "ball": "fly"})),
        "best.solutions.ball",
    ),
    "unknown_solution_key": (
        scenario(best=best(solutions={**SCENARIO1["best"]["solutions"], "cat": "push"})),
        "best.solutions.cat",
    ),
    "best_not_mapping": (scenario(best="push"), "field 'best'"),
    "best_without_rule": (scenario(best={"solutions": {}}), "best.rule"),
    "best_unknown_rule": (scenario(best=best(rule="by_mood")), "best.rule"),
    "best_unknown_field": (scenario(best=best(colour="red")), "best.colour"),
    "choices_empty": (scenario(SCENARIO2, best={**SCENARIO2["best"], "choices": []}), "choices"),
    "choices_unknown": (
        scenario(SCENARIO2, best={**SCENARIO2["best"], "choices": ["push", "dance"]}),
        "best.choices[1]",
    ),
    "nothing_missing": (
        scenario(SCENARIO2, best={"rule": "random_per_run", "choices": ["push"]}),
        "best.nothing",
    ),
}


@pytest.mark.parametrize("case", SCENARIO_TEXTS)
def test_a_bad_scenario_file_is_refused_in_one_line(tmp_path, capsys, case):
    text, words = SCENARIO_TEXTS[case]
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    status = run(run_experiment, [*BASE, "--scenario", str(path), "--out", str(out)])
    assert_refused(status, capsys.readouterr(), "run_experiment", words, out)


def test_a_scenario_file_over_the_size_limit_is_refused_unread(tmp_path, capsys):
    path = tmp_path / "big.yaml"
    path.write_text(scenario() + ("# padding" * 8 + "\n") * 120_000, encoding="utf-8")
    out = tmp_path / "out"
    status = run(run_experiment, [*BASE, "--scenario", str(path), "--out", str(out)])
    assert_refused(status, capsys.readouterr(), "run_experiment", ["big.yaml", "max_bytes"], out)


def test_a_scenario_file_that_is_not_text_is_refused(tmp_path, capsys):
    path = tmp_path / "bad.yaml"
    path.write_bytes(b"\xff\xfe\x00\x01" * 64)
    out = tmp_path / "out"
    status = run(run_experiment, [*BASE, "--scenario", str(path), "--out", str(out)])
    assert_refused(status, capsys.readouterr(), "run_experiment", "not UTF-8", out)


def bad_yaml(tmp_path: Path, text: str, name: str = "bad.yaml") -> str:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return str(path)


RUN_ARGUMENTS = {
    "attempts_zero": (["--attempts", "0"], "--attempts"),
    "attempts_negative": (["--attempts", "-1"], "--attempts"),
    "attempts_text": (["--attempts", "x"], "--attempts"),
    "attempts_2_80": (["--attempts", str(2**80)], ["attempts", "max_memory"]),
    "runs_zero": (["--runs", "0"], "--runs"),
    "runs_2_80": (["--runs", str(2**80)], ["runs", "max_memory"]),
    "jobs_negative": (["--jobs", "-3"], "--jobs"),
    "jobs_zero": (["--jobs", "0"], "--jobs"),
    "seed_negative": (["--seed", "-1"], "--seed"),
    "max_memory_small": (["--max-memory", "1000"], "max_memory"),
    "unknown_option": (["--attempt", "3"], "--attempt"),
    "unknown_scenario": (["--scenario", "scenario9"], "no such scenario file"),
    "missing_scenario_file": (["--scenario", "/nonexistent/s.yaml"], "no such scenario"),
    "unknown_recoverer": (["--recoverer", "wizard"], "unknown recoverer 'wizard'"),
    "unknown_preset": (["--exploration", "greedy"], "unknown ground_truth preset 'greedy'"),
    "bad_override_value": (["--exploration", "egreedy,epsilon=lots"], "epsilon"),
    "override_out_of_range": (["--exploration", "egreedy,epsilon=7"], "epsilon"),
    "unknown_override": (["--exploration", "egreedy,zeta=1"], "unknown key 'zeta'"),
    "override_twice": (["--exploration", "egreedy,epsilon=0.1,epsilon=0.2"], "given twice"),
    "override_without_value": (["--exploration", "egreedy,epsilon"], "not key=value"),
    "missing_rewards": (["--rewards", "/nonexistent/r.yaml"], "/nonexistent/r.yaml"),
}


@pytest.mark.parametrize("case", RUN_ARGUMENTS)
def test_bad_run_experiment_arguments_are_refused_in_one_line(tmp_path, capsys, case):
    argv, words = RUN_ARGUMENTS[case]
    out = tmp_path / "out"
    status = run(run_experiment, ["--jobs", "1", "--no-progress", "--out", str(out), *argv])
    assert_refused(status, capsys.readouterr(), "run_experiment", words, out)


DATA_FILES = {
    "rewards_duplicate_key": ("--rewards", "safe_option: ask\nsafe_option: push\n", "twice"),
    "rewards_not_mapping": ("--rewards", "[1, 2]\n", "expected a mapping"),
    "rewards_missing_field": ("--rewards", "solutions: {}\n", "safe_option"),
    "ontology_alias": ("ontology", "concepts: &c {Thing: {}}\nproperties: *c\n", "anchor"),
    "ontology_side_reads_left": ("ontology", None, "names the word 'left'"),
    "ontology_right_reads_left": ("ontology", "right", "'right', a word of the vocabulary"),
    "ontology_not_yaml": ("ontology", "concepts: [\n", "not valid YAML"),
    "formulas_duplicate": ("formulas", "a: Box\na: Ball\n", "key 'a' is given twice"),
    "formulas_bad_formula": ("formulas", "a: Box and (\n", "formula 'a'"),
    "representations_empty": ("representations", "representations: []\n", "non-empty list"),
    "representations_deep": ("representations", "r: " + "[" * 100 + "]" * 100, "deep"),
}


def ontology_with_phrase(word: str, phrase: str) -> str:
    from rs_behavior_recovery.symbolic.files import ONTOLOGY_FILE

    data = yaml.safe_load(ONTOLOGY_FILE.read_text())
    data["sentence"]["phrases"] = {word: phrase}
    return yaml.safe_dump(data)


@pytest.mark.parametrize("case", DATA_FILES)
def test_a_bad_data_file_of_a_recoverer_is_refused_in_one_line(tmp_path, capsys, case):
    option, text, words = DATA_FILES[case]
    if text in (None, "right"):
        text = ontology_with_phrase(text or "side", "on the left")
    path = bad_yaml(tmp_path, text)
    out = tmp_path / "out"
    if option == "--rewards":
        argv = ["--rewards", path]
    else:
        argv = ["--recoverer", "symbolic", "--exploration", f"bayes,{option}={path}"]
    status = run(run_experiment, [*BASE, "--attempts", "2", "--out", str(out), *argv])
    assert_refused(status, capsys.readouterr(), "run_experiment", words, out)


def perceived(**scenes):
    document = [[] for _ in range(2340)]
    for key, scene in scenes.items():
        document[int(key[1:])] = scene
    return json.dumps(document)


PERCEIVED_FILES = {
    "missing": (None, "no perceived scenes; symbol perception writes it"),
    "not_json": ("[[", "not valid JSON"),
    "not_a_list": ('{"0": []}', "expected a list of scenes, got dict"),
    "too_few_scenes": ("[[], []]", "holds 2 scenes, the dataset 2340 situations"),
    "scene_not_a_list": (perceived(s4=7), "situation 4: expected a list of concepts, got int"),
    "concept_not_a_mapping": (perceived(s5=["ball"]), "situation 5, concept 0: expected a map"),
    "unknown_colour": (
        perceived(s6=[{"type": "ball", "colour": "purple"}]),
        "situation 6, concept 0: unknown colour 'purple'",
    ),
    "unknown_facet": (perceived(s7=[{"type": "box", "size": 3}]), "no facet 'size'"),
    "no_type": (perceived(s8=[{"colour": "red"}]), "situation 8, concept 0"),
}


@pytest.mark.parametrize("case", PERCEIVED_FILES)
def test_a_bad_perceived_scenes_file_is_refused_in_one_line(tmp_path, capsys, monkeypatch, case):
    text, words = PERCEIVED_FILES[case]
    monkeypatch.setenv("RS_WORKSPACE", str(tmp_path))
    if text is not None:
        (tmp_path / "data" / "perception").mkdir(parents=True)
        (tmp_path / "data" / "perception" / "perceived.json").write_text(text)
    out = tmp_path / "out"
    argv = ["--recoverer", "symbolic", "--exploration", "dynamic+sp", "--attempts", "2"]
    status = run(run_experiment, [*BASE, "--out", str(out), *argv])
    assert_refused(status, capsys.readouterr(), "run_experiment", words, out)


def test_a_features_file_that_is_not_a_feature_matrix_is_refused_naming_it(tmp_path, capsys):
    bad = tmp_path / "features.npy"
    bad.write_bytes(b"\x93NUMPY not really")
    out = tmp_path / "out"
    method = f"dynamic,situation_features={bad}"
    argv = ["--recoverer", "non_symbolic", "--exploration", method, "--attempts", "2"]
    status = run(run_experiment, [*BASE, "--out", str(out), *argv])
    assert_refused(status, capsys.readouterr(), "run_experiment", [str(bad), "not a .npy"], out)


OTHER_COMMANDS = {
    "reproduce_unknown_figure": (reproduce, ["--figures", "fig99"], "--figures"),
    "reproduce_runs_zero": (reproduce, ["--runs", "0"], "--runs"),
    "reproduce_jobs_negative": (reproduce, ["--jobs", "-3"], "--jobs"),
    "reproduce_seed_negative": (reproduce, ["--seed", "-2"], "--seed"),
    "generate_jobs_zero": (generate_dataset, ["--jobs", "0"], "--jobs"),
    "generate_per_bag_zero": (generate_dataset, ["--per-bag", "0"], "--per-bag"),
    "generate_limit_negative": (generate_dataset, ["--limit", "-1"], "--limit"),
    "generate_unknown_noise": (generate_dataset, ["--noise", "wind=1"], "--noise"),
    "generate_bad_set": (generate_dataset, ["--set", "camera.fov=wide"], "--set"),
    "generate_unknown_variant": (generate_dataset, ["--variant", "sideways"], "--variant"),
    "features_jobs_zero": (situation_features, ["--jobs", "0"], "--jobs"),
    "benchmark_training_zero": (benchmark_perception, ["--training", "0"], "--training"),
    "benchmark_failures_negative": (benchmark_perception, ["--failures", "-1"], "--failures"),
    "benchmark_workers_too_many": (benchmark_perception, ["--workers", "4096"], "--workers"),
    "live_demo_unknown_recoverer": (measure_live_demo, ["--recoverer", "oracle"], "--recoverer"),
}


@pytest.mark.parametrize("case", OTHER_COMMANDS)
def test_bad_arguments_of_the_other_commands_are_refused_in_one_line(tmp_path, capsys, case):
    main, argv, words = OTHER_COMMANDS[case]
    prog = main.__module__.rpartition(".")[2]
    prog = {
        "cli": "generate_dataset",
        "benchmark": "benchmark_perception",
        "live_demo": "measure_live_demo",
    }.get(prog, prog)
    out, metrics = tmp_path / "out", tmp_path / "metrics.csv"
    extra = {
        reproduce: ["--out", str(out), "--no-progress"],
        generate_dataset: ["--out", str(out), "--metrics", str(metrics)],
        situation_features: ["--out", str(out)],
        benchmark_perception: ["--metrics", str(metrics)],
        measure_live_demo: ["--out", str(out), "--metrics", str(metrics)],
    }[main]
    status = run(main, [*extra, *argv])
    assert_refused(status, capsys.readouterr(), prog, words, out, metrics)


def index_folder(tmp_path: Path, text: str) -> Path:
    folder = tmp_path / "dataset"
    folder.mkdir()
    (folder / "index.json").write_text(text, encoding="utf-8")
    return folder


DATASET_INDEXES = {
    "no_index": (None, "no dataset index"),
    "not_json": ("{format: 1", "not valid JSON"),
    "nested_100000": ("[" * 100_000 + "]" * 100_000, "nested 100000 deep"),
    "foreign_format": ('{"format": "something else"}', "index format"),
    "a_list": ("[1, 2, 3]", "index format"),
}


@pytest.mark.parametrize("case", DATASET_INDEXES)
def test_a_bad_dataset_index_is_refused_in_one_line(tmp_path, capsys, case):
    text, words = DATASET_INDEXES[case]
    folder = tmp_path / "dataset"
    if text is None:
        folder.mkdir()
    else:
        index_folder(tmp_path, text)
    out = tmp_path / "features.npy"
    status = run(situation_features, ["--dataset", str(folder), "--out", str(out), "--jobs", "1"])
    assert_refused(status, capsys.readouterr(), "situation_features", words, out)


PERCEPTION_CONFIGS = {
    "neighbours_zero": ("segmentation:\n  neighbours: 0\n", "segmentation.neighbours"),
    "knn_zero": ("templates:\n  neighbours: 0\n", "templates.neighbours"),
    "min_above_max_depth": ("filter:\n  min_depth: 5.0\n  max_depth: 1.0\n", "filter.max_depth"),
    "stride_zero": ("filter:\n  stride: 0\n", "filter.stride"),
    "duplicate_key": ("filter:\n  stride: 2\n  stride: 3\n", "key 'stride' is given twice"),
    "unknown_key": ("filter:\n  strides: 2\n", "unknown key 'filter.strides'"),
    "cluster_sizes": (
        "segmentation:\n  min_cluster_pixels: 500\n  max_cluster_pixels: 10\n",
        "segmentation.max_cluster_pixels",
    ),
    "radius_order": ("features:\n  min_radius: 0.5\n  max_radius: 0.1\n", "features.max_radius"),
}


@pytest.mark.parametrize("case", PERCEPTION_CONFIGS)
def test_a_bad_perception_config_is_refused_before_any_frame(tmp_path, capsys, case):
    text, words = PERCEPTION_CONFIGS[case]
    path = bad_yaml(tmp_path, text)
    metrics = tmp_path / "metrics.csv"
    argv = ["--config", path, "--metrics", str(metrics), "--dataset", str(tmp_path / "none")]
    status = run(benchmark_perception, argv)
    assert_refused(status, capsys.readouterr(), "benchmark_perception", words, metrics)


@pytest.mark.parametrize(
    "script, argv, words",
    [
        ("run_experiment", ["--attempts", "0"], "--attempts"),
        ("run_experiment", ["--scenario", "{bad}"], "key 'attempts' is given twice"),
        ("generate_dataset", ["--jobs", "0"], "--jobs"),
        ("reproduce", ["--figures", "fig99"], "fig99"),
    ],
)
def test_the_scripts_say_one_line_and_the_traceback_only_with_debug(tmp_path, script, argv, words):
    bad = bad_yaml(tmp_path, scenario() + "attempts: 3\n")
    argv = [a.replace("{bad}", bad) for a in argv]
    command = [sys.executable, str(SCRIPTS / script), *argv, "--out", str(tmp_path / "out")]
    plain = subprocess.run(command, capture_output=True, text=True, cwd=tmp_path)
    assert plain.returncode == 2, plain.stderr
    lines = (plain.stdout + plain.stderr).strip().splitlines()
    assert len(lines) == 1 and words in lines[0] and lines[0].startswith(f"{script}: error: ")
    if script == "run_experiment":
        env = {**os.environ, "RS_DEBUG": "1"}
        debug = subprocess.run(command, capture_output=True, text=True, cwd=tmp_path, env=env)
        assert debug.returncode == 2
        if "--scenario" in argv:
            assert "Traceback" in debug.stderr and words in debug.stderr.splitlines()[-1]
    assert not (tmp_path / "out").exists()
