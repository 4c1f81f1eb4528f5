"""The oracle: ground truth told the decisive state, and every learner's share of it."""

import numpy as np
import pytest
import yaml

from rs_exp.methods import Method
from rs_exp.oracle_share import share_rows, write_share
from rs_exp.report import render_report
from rs_exp.results_io import SUMMARY_COLUMNS, merge_rows, read_rows
from rs_exp.runner import CurveSpec, run_curves
from rs_exp.scenario import SCENARIO_DIR, ScenarioError, StateLabel, load_scenario

DECISIVE = {
    "scenario1": (StateLabel.BLOCKING_TYPE, 4),
    "incremental": (StateLabel.BLOCKING_TYPE, 4),
    "scenario2": (StateLabel.BLOCKING_TYPE_COLOUR, 13),
    "scenario3": (StateLabel.BLOCKING_TYPE_COLOUR, 13),
    "custom": (StateLabel.BLOCKING_COLOUR, 4),
}


def write(tmp_path, name, **changes):
    data = yaml.safe_load((SCENARIO_DIR / f"{name}.yaml").read_text())
    data.update(changes)
    path = tmp_path / "changed.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize("name", sorted(DECISIVE))
def test_every_thesis_scenario_declares_the_state_that_decides_its_best_solution(name):
    scenario = load_scenario(name)
    label, count = DECISIVE[name]
    assert scenario.decisive is label
    assert len(scenario.decisive_labels) == count
    assert scenario.undecided_state() is None
    in_pool = np.zeros(len(scenario.decisive_state), dtype=bool)
    in_pool[[s.index for s in scenario.pool]] = True
    assert (scenario.decisive_state[in_pool] >= 0).all()
    assert (scenario.decisive_state[~in_pool] == -1).all()


def test_a_decisive_state_that_does_not_decide_the_best_solution_is_refused(tmp_path):
    path = write(tmp_path, "scenario3", decisive="blocking_type")
    with pytest.raises(ScenarioError, match=r"changed\.yaml: field 'decisive' does not decide"):
        load_scenario(path)
    path = write(tmp_path, "custom", decisive="blocking_type")
    with pytest.raises(
        ScenarioError, match=r"field 'decisive' does not decide.*of state '(ball|box|person)'"
    ):
        load_scenario(path)


def test_an_unknown_decisive_state_is_named(tmp_path):
    with pytest.raises(ScenarioError, match=r"field 'decisive' is 'shape', expected one of"):
        load_scenario(write(tmp_path, "scenario1", decisive="shape"))


def test_without_decisive_the_oracle_is_told_the_state(tmp_path):
    data = yaml.safe_load((SCENARIO_DIR / "scenario2.yaml").read_text())
    del data["decisive"]
    path = tmp_path / "plain.yaml"
    path.write_text(yaml.safe_dump(data))
    scenario = load_scenario(path)
    assert scenario.decisive is None and scenario.decisive_labels == scenario.labels


def curves(scenario, *methods, runs=250):
    specs = [CurveSpec(scenario, Method.parse(m), runs=runs, seed=3) for m in methods]
    return run_curves(specs, jobs=1, progress=False)


def test_where_the_state_decides_the_oracle_is_ground_truth_with_interval_estimation():
    oracle, ground_truth = curves("scenario1", "oracle/ie", "ground_truth/ie", runs=100)
    np.testing.assert_array_equal(oracle.performance, ground_truth.performance)


def test_told_the_decisive_state_the_oracle_learns_scenario_3_that_ground_truth_cannot():
    # 250 seeded runs: the final means' standard errors are about 0.02.
    oracle, ground_truth = curves("scenario3", "oracle/ie", "ground_truth/egreedy")
    assert oracle.final_mean > 0.8
    assert ground_truth.final_mean < 0.5
    assert oracle.final_mean - ground_truth.final_mean > 0.3


def summary(tmp_path, rows):
    merge_rows(
        tmp_path / "summary.csv",
        SUMMARY_COLUMNS,
        [
            {"figure": f, "scenario": s, "method": m, "final_mean": v, "auc": 0.5}
            | {"runs": 10, "attempts": 200}
            for f, s, m, v in rows
        ],
        key=("figure", "scenario", "method"),
    )


def test_each_learner_is_given_as_a_share_of_the_oracle_on_its_scenario(tmp_path):
    summary(
        tmp_path,
        [
            ("oracle", "scenario1", "oracle/ie", 0.8),
            ("fig4.1", "scenario1", "ground_truth/egreedy", 0.6),
            ("fig5.3", "scenario1", "ground_truth/egreedy", 0.6),
            ("fig5.3", "scenario1", "non_symbolic/dynamic", 0.2),
            ("fig6.3", "custom", "symbolic/dynamic", 0.9),
        ],
    )
    rows = share_rows(read_rows(tmp_path / "summary.csv"))
    assert [(r["method"], r["share"]) for r in rows] == [
        ("ground_truth/egreedy", "0.7500"),
        ("non_symbolic/dynamic", "0.2500"),
    ]
    write_share(tmp_path)
    assert (tmp_path / "oracle_share.png").stat().st_size > 0
    report = render_report(tmp_path)
    assert "## Share of the oracle" in report
    assert "| non_symbolic/dynamic | 0.200 (25%) |" in report


def test_without_an_oracle_row_there_is_no_share_table(tmp_path):
    summary(tmp_path, [("fig4.1", "scenario1", "ground_truth/egreedy", 0.6)])
    assert write_share(tmp_path) == []
    assert not (tmp_path / "oracle_share.csv").exists()
    assert "Share of the oracle" not in render_report(tmp_path)
