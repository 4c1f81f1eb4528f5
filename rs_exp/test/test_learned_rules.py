"""The symbolic recoverer's learned rules are shown per rule of a scenario over the scene."""

import pytest

from rs_behavior_recovery.solutions import Solution
from rs_exp.learned_rules import learn_and_ask, main, probes
from rs_exp.scenario import load_scenario


def test_every_rule_and_otherwise_gets_the_simplest_situation_it_decides():
    scenario = load_scenario("location")
    shown = probes(scenario)
    assert [rule for rule, _ in shown] == [
        *(str(w.formula) for w in scenario.best.when),
        "otherwise",
    ]
    for rule, situation in shown:
        assert scenario.best.of(situation) is (
            scenario.best.nothing
            if rule == "otherwise"
            else next(w.solution for w in scenario.best.when if str(w.formula) == rule)
        )
    assert shown[-1][1].label == "nothing"


def test_the_dynamic_representations_learn_both_distance_rules():
    learned = 0
    for seed in range(4):
        nearby, distant = learn_and_ask(load_scenario("distance"), seed=seed)
        assert nearby.best is Solution.PUSH and distant.best is Solution.CONTINUE
        learned += nearby.learned and distant.learned
    assert learned >= 3  # 8 of 8 seeds measured; a random choice would learn both in 1 of 16


def test_a_scenario_without_rules_over_the_scene_is_refused(capsys):
    assert main(["--scenario", "scenario1"]) == 2
    assert "no list of rules" in capsys.readouterr().err


@pytest.mark.parametrize("name", ["location", "distance"])
def test_the_cli_prints_a_table_per_scenario(capsys, name):
    assert main(["--scenario", name, "--attempts", "50", "--runs", "2"]) == 0
    assert "| rule | scene shown | best | learned in | explanation |" in capsys.readouterr().out
