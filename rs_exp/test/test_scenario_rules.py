"""Scenario rules over the scene: formulas decide the pool, the state and the best solution."""

import hashlib
import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from rs_behavior_recovery.solutions import SOLUTIONS, Solution
from rs_exp.methods import Method
from rs_exp.reward import RewardModel
from rs_exp.runner import CurveSpec, run_curves
from rs_exp.scenario import SCENARIO_DIR, BestRule, ScenarioError, load_scenario
from rs_exp.scene_formulas import SceneFormula

REFERENCE = Path(__file__).parent / "data" / "scenario_reference.json"
"""Digests of the five thesis scenarios' failures and ground-truth curves (30 runs), as
they were before scenarios could hold formulas."""
THESIS_SCENARIOS = ("scenario1", "scenario2", "scenario3", "custom", "incremental")


def write(tmp_path, data, name="rules.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, allow_unicode=True), encoding="utf-8")
    return path


def location_data():
    return yaml.safe_load((SCENARIO_DIR / "location.yaml").read_text(encoding="utf-8"))


def test_the_thesis_scenarios_draw_and_learn_bit_identically_to_before():
    reference = json.loads(REFERENCE.read_text())
    for name in THESIS_SCENARIOS:
        failures = load_scenario(name).draw_runs(30, np.random.default_rng(7))
        digest = hashlib.sha256()
        for array in (failures.state, failures.best, failures.situation):
            digest.update(np.ascontiguousarray(array, dtype=np.int64).tobytes())
        digest.update("|".join(failures.labels).encode())
        assert digest.hexdigest() == reference[f"{name} failures"], name
    methods = ("ground_truth/egreedy", "ground_truth/ie")
    specs = [
        CurveSpec(n, Method.parse(m), runs=30, seed=5) for n in THESIS_SCENARIOS for m in methods
    ]
    for curve in run_curves(specs, jobs=1, progress=False):
        digest = hashlib.sha256(curve.performance.astype(np.uint8).tobytes()).hexdigest()
        assert digest == reference[f"{curve.scenario} {curve.method}"], curve.method


def by_decisive(scenario):
    """decisive state label -> the designated best solutions of its situations."""
    decisive = scenario.decisive_state[scenario._arrays["index"]]
    seen = {}
    for state, best in zip(decisive, scenario._arrays["fixed"], strict=True):
        seen.setdefault(scenario.decisive_labels[state], set()).add(SOLUTIONS[best])
    return seen


def test_location_rules_decide_by_what_stands_in_the_middle():
    scenario = load_scenario("location")
    assert isinstance(scenario.situations, SceneFormula) and scenario.best.rule is BestRule.WHEN
    assert len(scenario.pool) == 180 and len(scenario.decisive_labels) == 13
    assert all(s.blocking is None for s in scenario.pool)
    for label, best in by_decisive(scenario).items():
        expected = {"person": Solution.ASK, "box": Solution.ALTERNATIVE_ROUTE}.get(
            label.rsplit("-", 1)[-1], Solution.PUSH if label.endswith("ball") else Solution.CONTINUE
        )
        assert best == {expected}, label
    # A person on the side is ignored; the same person in the middle must be asked.
    middle = [s for s in scenario.pool if any(c.location == "middle" for c in s.concepts)]
    people = [s for s in scenario.pool if any(c.type == "person" for c in s.concepts)]
    side = [s for s in people if s not in middle]
    middle = [s for s in middle if any(c.label.endswith("middle-red-person") for c in s.concepts)]
    assert side and middle
    assert {scenario.best.of(s) for s in side} == {Solution.CONTINUE}
    assert {scenario.best.of(s) for s in middle} == {Solution.ASK}


def test_distance_rules_push_a_nearby_ball_and_ignore_a_distant_one():
    scenario = load_scenario("distance")
    assert len(scenario.decisive_labels) == 18
    for label, best in by_decisive(scenario).items():
        assert label.endswith("-ball")
        assert best == {Solution.PUSH if label.startswith("nearby") else Solution.CONTINUE}


@pytest.mark.parametrize("name", ["location", "distance"])
def test_the_new_scenarios_are_learnable_by_the_oracle(name):
    oracle, chance = run_curves(
        [
            CurveSpec(name, Method.parse(m), runs=200, seed=3)
            for m in ("oracle/ie", "ground_truth/naive200")
        ],
        jobs=1,
        progress=False,
    )
    assert oracle.final_mean > 0.75  # measured 0.82 and 0.81 with 200 runs
    assert oracle.final_mean > chance.final_mean + 0.2  # a random choice in every attempt


def test_the_first_rule_that_holds_wins(tmp_path):
    data = location_data()
    data["state"] = data.pop("decisive")
    data["best"] = [
        {"when": "∃x Middle(x)", "solution": "push"},
        {"when": "∃x(Person(x) ∧ Middle(x))", "solution": "ask"},  # never reached
        {"otherwise": "continue"},
    ]
    scenario = load_scenario(write(tmp_path, data))
    assert Solution.ASK not in {SOLUTIONS[b] for b in scenario._arrays["fixed"]}
    failures = scenario.draw_runs(20, np.random.default_rng(0))
    for state, best in zip(failures.state.ravel(), failures.best.ravel(), strict=True):
        expected = Solution.CONTINUE if failures.labels[state] == "nothing" else Solution.PUSH
        assert SOLUTIONS[best] is expected


def test_a_named_formula_labels_the_state_by_the_concepts_it_selects(tmp_path):
    data = location_data()
    data["situations"], data["state"] = "all", "nearby_middle"
    del data["decisive"]
    scenario = load_scenario(write(tmp_path, data))
    assert scenario.n_states == 13  # the blocking concept, as blocking_type_colour tells it
    assert "nearby-middle-red-ball" in scenario.labels and "nothing" in scenario.labels


@pytest.mark.parametrize(
    "field, value, position",
    [
        ("best[1].when", "∃x(Box(x) ∧ Midle(x))", 12),
        ("best[0].when", "∃x(Person(x) ∧ Middle(x)", 24),
        ("situations", "Person(x)", 7),
        ("state", "∃x Middle(x) ∧", 14),
        ("decisive", "∃x Midle(x)", 3),
    ],
)
def test_a_malformed_formula_names_the_file_the_field_and_the_position(
    tmp_path, field, value, position
):
    data = location_data()
    if field.startswith("best"):
        data["best"][int(field[5])]["when"] = value
    else:
        data[field] = value
    with pytest.raises(ScenarioError) as error:
        load_scenario(write(tmp_path, data))
    message = str(error.value)
    assert "\n" not in message
    assert message.startswith(f"{tmp_path / 'rules.yaml'}: field '{field}': ")
    assert message.endswith(f"at position {position}")


def test_a_state_formula_must_select_concepts(tmp_path):
    data = location_data()
    data["decisive"] = "¬∃x Middle(x)"
    with pytest.raises(ScenarioError, match=r"field 'decisive': .*∃x φ\(x\) at position 0$"):
        load_scenario(write(tmp_path, data))


def test_an_unknown_name_is_not_read_as_a_formula(tmp_path):
    data = location_data()
    data["state"] = "blocking_kind"
    with pytest.raises(ScenarioError, match=r"'blocking_kind', expected one of blocking_type"):
        load_scenario(write(tmp_path, data))


@pytest.mark.parametrize(
    "best, message",
    [
        ([{"when": "∃x Box(x)", "solution": "push"}], r"needs a last entry \{otherwise"),
        ([{"otherwise": "push"}], "lists no"),
        ([{"otherwise": "push"}, {"when": "∃x Box(x)", "solution": "ask"}], r"best\[1\]' follows"),
        ([{"when": "∃x Box(x)", "solution": "jump"}, {"otherwise": "ask"}], r"best\[0\]\.solution"),
        ([{"when": "∃x Box(x)"}, {"otherwise": "ask"}], r"best\[0\]' must be"),
    ],
)
def test_a_malformed_rule_list_is_named(tmp_path, best, message):
    data = location_data()
    data["best"] = best
    with pytest.raises(ScenarioError, match=message):
        load_scenario(write(tmp_path, data))


def test_situations_that_select_nothing_are_refused(tmp_path):
    data = location_data()
    data["situations"] = "∃x(Ball(x) ∧ ¬Object(x))"
    with pytest.raises(ScenarioError, match="selects none of the dataset situations"):
        load_scenario(write(tmp_path, data))


def test_a_reward_override_changes_the_table_the_runs_use(tmp_path):
    data = yaml.safe_load((SCENARIO_DIR / "scenario1.yaml").read_text())
    data["rewards"] = {"push": {"p": 0.0}, "ask": {"d": 12.0, "alpha": 1.0}}
    scenario = load_scenario(write(tmp_path, data))
    model = scenario.reward_model(RewardModel.from_file())
    push, ask = SOLUTIONS.index(Solution.PUSH), SOLUTIONS.index(Solution.ASK)
    assert model.success[push] == 0.0 and model.success[ask] == 0.9
    assert (model.duration[ask], model.noise[ask]) == (12.0, 1.0)
    # Pushing the ball never works now: the learner finds no best solution for balls.
    specs = [
        CurveSpec(str(path), Method.parse("ground_truth/ie"), runs=100, seed=1)
        for path in (write(tmp_path, data), SCENARIO_DIR / "scenario1.yaml")
    ]
    overridden, thesis = run_curves(specs, jobs=1, progress=False)
    assert overridden.final_mean < thesis.final_mean - 0.2


@pytest.mark.parametrize(
    "rewards, message",
    [
        ({"jump": {"p": 0.5}}, r"rewards\.jump' names unknown solution"),
        ({"push": {"q": 0.5}}, r"rewards\.push\.q' is unknown"),
        ({"push": {"p": 1.5}}, r"rewards\.push\.p' is a probability"),
        ({"push": {"alpha": 11.0}}, r"rewards\.push' needs 0 <= p <= 1 and 0 <= alpha < d"),
        ({"push": "fast"}, r"rewards\.push' must map"),
    ],
)
def test_a_malformed_reward_override_is_named(tmp_path, rewards, message):
    data = location_data()
    data["rewards"] = rewards
    with pytest.raises(ScenarioError, match=message):
        load_scenario(write(tmp_path, data))


def test_a_decisive_formula_that_does_not_decide_is_refused(tmp_path):
    data = location_data()
    data["decisive"] = "∃x(Middle(x) ∧ ¬Ball(x))"  # a ball in the middle reads as nothing
    with pytest.raises(ScenarioError, match=r"field 'decisive' does not decide .* 'nothing'"):
        load_scenario(write(tmp_path, data))
