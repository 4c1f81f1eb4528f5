"""Random-rule scenario files: the branch oracle of ``decisive: rule``, seeded files whose
every branch decides, and the peer and the induced learner through the runner."""

import numpy as np
import pytest

from rs_exp.methods import Method
from rs_exp.random_rules import main, write_rule_files
from rs_exp.runner import CurveSpec, run_curves
from rs_exp.scenario import DecisiveLabel, ScenarioError, load_scenario

RULE = """name: two_rules
situations: all
state: full_scene
decisive: rule
best:
  - when: ∃x(Person(x) ∧ Left(x))
    solution: ask
  - when: ∃x(Red(x) ∨ Yellow(x))
    solution: push
  - otherwise: continue
attempts: 20
"""


def test_decisive_rule_labels_each_situation_by_its_first_branch_that_holds(tmp_path):
    path = tmp_path / "two_rules.yaml"
    path.write_text(RULE)
    scenario = load_scenario(path)
    assert scenario.decisive is DecisiveLabel.RULE
    assert scenario.decisive_labels == ("rule0", "rule1", "rule2")
    for situation in scenario.pool[:200]:
        label = scenario.decisive_labels[scenario.decisive_state[situation.index]]
        person_left = any(c.type == "person" and c.location == "left" for c in situation.concepts)
        warm = any(c.colour in ("red", "yellow") for c in situation.concepts)
        assert label == ("rule0" if person_left else "rule1" if warm else "rule2")


def test_decisive_rule_needs_a_list_of_when_rules(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(
        "situations: blocking\nstate: blocking_type\ndecisive: rule\nattempts: 5\n"
        "best: {rule: by_type, solutions: {nothing: continue, ball: push, box: ask, "
        "person: ask}}\n"
    )
    with pytest.raises(ScenarioError, match="'decisive' is 'rule'"):
        load_scenario(path)


def test_the_generator_is_seeded_and_every_branch_and_otherwise_decide(tmp_path):
    first = write_rule_files(tmp_path / "a", 6, seed=3)
    again = write_rule_files(tmp_path / "b", 6, seed=3)
    assert [p.read_text() for p in first] == [p.read_text() for p in again]
    for path in first:
        scenario = load_scenario(path)
        assert 1 <= len(scenario.best.when) <= 3
        assert len(scenario.decisive_labels) == len(scenario.best.when) + 1
        solutions = [w.solution for w in scenario.best.when] + [scenario.best.nothing]
        assert len(set(solutions)) == len(solutions)


def test_the_generator_refuses_a_bad_count_in_one_line(tmp_path, capsys):
    with pytest.raises(SystemExit) as exited:
        main(["--out", str(tmp_path), "--files", "0"])
    assert exited.value.code == 2
    err = capsys.readouterr().err.strip()
    assert err == "random_rules: error: argument --files: must be a positive integer, got 0"


def test_the_induced_learner_and_the_peer_learn_a_random_rule_through_the_runner(tmp_path):
    path = tmp_path / "two_rules.yaml"
    path.write_text(RULE.replace("attempts: 20", "attempts: 120"))
    methods = ["symbolic/induced", "peer/vw", "oracle/ie"]
    curves = run_curves(
        [CurveSpec(str(path), Method.parse(m), runs=20, seed=0) for m in methods],
        jobs=1,
        progress=False,
    )
    final = {c.method: c.final_mean for c in curves}
    # 20 runs: a chance learner is at about 0.25 (4 solutions); the oracle near 0.95.
    assert final["oracle/ie"] > 0.85
    assert final["symbolic/induced"] > 0.7
    assert final["peer/vw"] > 0.4
    assert np.isfinite(list(final.values())).all()
