"""Scenario files are validated; a malformed file's error names the file and the field."""

import pytest
import yaml

from rs_exp.scenario import (
    SCENARIO_DIR,
    BestRule,
    ScenarioError,
    SituationSet,
    StateLabel,
    available_scenarios,
    load_scenario,
)


def write(tmp_path, data, name="broken.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data))
    return path


def scenario1_data():
    return yaml.safe_load((SCENARIO_DIR / "scenario1.yaml").read_text())


def test_every_shipped_scenario_loads():
    assert {"scenario1", "scenario2", "scenario3", "custom", "incremental"} <= set(
        available_scenarios()
    )
    for name in available_scenarios():
        assert load_scenario(name).name == name


def test_scenario1_reads_as_written():
    scenario = load_scenario("scenario1")
    assert scenario.situations is SituationSet.BLOCKING
    assert scenario.state is StateLabel.BLOCKING_TYPE
    assert scenario.best.rule is BestRule.BY_TYPE
    assert scenario.attempts == 200 and scenario.introduce_every is None


def test_a_missing_field_is_named_with_the_file(tmp_path):
    data = scenario1_data()
    del data["attempts"]
    with pytest.raises(ScenarioError, match=r"broken\.yaml: missing field 'attempts'"):
        load_scenario(write(tmp_path, data))


def test_a_bad_value_is_named_with_the_file(tmp_path):
    data = scenario1_data()
    data["state"] = "blocking_shape"
    with pytest.raises(ScenarioError, match=r"broken\.yaml: field 'state' is 'blocking_shape'"):
        load_scenario(write(tmp_path, data))
    data = scenario1_data()
    data["attempts"] = -3
    with pytest.raises(ScenarioError, match=r"broken\.yaml: field 'attempts'"):
        load_scenario(write(tmp_path, data))


def test_an_unknown_solution_name_is_named_with_the_file_and_field(tmp_path):
    data = scenario1_data()
    data["best"]["solutions"]["ball"] = "kick"
    with pytest.raises(
        ScenarioError, match=r"broken\.yaml: field 'best\.solutions\.ball' .*'kick'"
    ):
        load_scenario(write(tmp_path, data))


def test_a_missing_solution_for_a_type_is_named(tmp_path):
    data = scenario1_data()
    del data["best"]["solutions"]["person"]
    with pytest.raises(ScenarioError, match=r"missing field 'best\.solutions\.person'"):
        load_scenario(write(tmp_path, data))


def test_an_unknown_field_is_named(tmp_path):
    data = scenario1_data()
    data["attemps"] = 10
    with pytest.raises(ScenarioError, match=r"broken\.yaml: field 'attemps' is unknown"):
        load_scenario(write(tmp_path, data))


def test_a_random_rule_needs_choices_and_a_solution_for_nothing(tmp_path):
    data = yaml.safe_load((SCENARIO_DIR / "scenario2.yaml").read_text())
    del data["best"]["nothing"]
    with pytest.raises(ScenarioError, match=r"missing field 'best\.nothing'"):
        load_scenario(write(tmp_path, data))
    data["best"]["nothing"] = "continue"
    data["best"]["choices"] = []
    with pytest.raises(ScenarioError, match=r"field 'best\.choices'"):
        load_scenario(write(tmp_path, data))


def test_an_unknown_scenario_name_lists_the_known_ones():
    with pytest.raises(ScenarioError, match="known scenarios: .*scenario1"):
        load_scenario("scenario9")


def test_a_new_scenario_file_runs_without_code_changes(tmp_path):
    data = scenario1_data()
    data.update(name="tiny", attempts=30, draw="state")
    data["best"]["solutions"]["ball"] = "ask"
    scenario = load_scenario(write(tmp_path, data, "tiny.yaml"))
    from rs_exp.methods import Method
    from rs_exp.runner import CurveSpec, run_curve

    curve = run_curve(
        CurveSpec(str(tmp_path / "tiny.yaml"), Method(), runs=20), jobs=1, progress=False
    )
    assert scenario.name == curve.scenario == "tiny"
    assert curve.performance.shape == (20, 30)
