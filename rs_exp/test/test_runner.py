"""The runner is seeded: the same seed gives the same curve, whatever the number of jobs."""

import csv

import numpy as np

from rs_exp import experiment
from rs_exp.methods import Method
from rs_exp.runner import BLOCK_RUNS, CurveSpec, run_curve, run_curves


def test_the_same_seed_gives_the_same_curve_bit_for_bit():
    spec = CurveSpec("scenario2", Method("ground_truth", "ie"), runs=60, seed=4)
    a = run_curve(spec, jobs=1, progress=False)
    b = run_curve(spec, jobs=1, progress=False)
    assert np.array_equal(a.performance, b.performance)


def test_the_curve_does_not_depend_on_the_number_of_jobs():
    specs = [
        CurveSpec("scenario1", Method("ground_truth", preset), runs=BLOCK_RUNS + 30, seed=9)
        for preset in ("egreedy", "naive25")
    ]
    serial = run_curves(specs, jobs=1, progress=False)
    parallel = run_curves(specs, jobs=2, progress=False)
    for a, b in zip(serial, parallel, strict=True):
        assert np.array_equal(a.performance, b.performance)
        assert a.performance.shape == (BLOCK_RUNS + 30, 200)


def test_a_scenario_file_edited_between_two_calls_is_read_anew(tmp_path):
    import yaml

    from rs_exp.scenario import SCENARIO_DIR

    data = yaml.safe_load((SCENARIO_DIR / "scenario1.yaml").read_text())
    path = tmp_path / "mine.yaml"
    for attempts in (7, 4):
        path.write_text(yaml.safe_dump({**data, "attempts": attempts}))
        spec = CurveSpec(str(path), Method(), runs=3, seed=1)
        assert run_curve(spec, jobs=1, progress=False).performance.shape == (3, attempts)


def test_different_seeds_give_different_runs():
    a = run_curve(CurveSpec("scenario1", Method(), runs=30, seed=1), jobs=1, progress=False)
    b = run_curve(CurveSpec("scenario1", Method(), runs=30, seed=2), jobs=1, progress=False)
    assert not np.array_equal(a.performance, b.performance)


def test_exploration_presets_name_the_thesis_settings_and_take_overrides():
    def config(text):
        return Method.parse(text).config()

    assert config("ground_truth/naive100") == {"exploration.scheme": "naive", "exploration.n": 100}
    assert config("ground_truth/egreedy,epsilon=0.1") == {
        "exploration.scheme": "egreedy",
        "exploration.epsilon": 0.1,
    }
    assert config("ground_truth/ie,quantile=z") == {
        "exploration.scheme": "ie",
        "exploration.quantile": "z",
    }


def test_the_cli_writes_a_csv_per_curve_a_plot_and_a_summary(tmp_path):
    experiment.main(
        [
            "--scenario",
            "scenario1",
            "--exploration",
            "egreedy",
            "ie",
            "--runs",
            "20",
            "--jobs",
            "1",
            "--out",
            str(tmp_path),
            "--no-progress",
        ]
    )
    with open(tmp_path / "scenario1__ground_truth-ie.csv") as stream:
        rows = list(csv.DictReader(stream))
    assert len(rows) == 200 and list(rows[0]) == ["attempt", "mean", "ci_low", "ci_high"]
    assert all(float(r["ci_low"]) <= float(r["mean"]) <= float(r["ci_high"]) for r in rows)
    assert (tmp_path / "curves.png").stat().st_size > 0
    with open(tmp_path / "summary.csv") as stream:
        assert len(list(csv.DictReader(stream))) == 2
