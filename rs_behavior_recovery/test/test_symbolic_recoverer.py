"""The live symbolic recoverer behind the Recoverer interface (thesis 6, SPEC 7)."""

import pytest
import yaml

from rs_behavior_recovery.methods import method_config
from rs_behavior_recovery.recoverer import FailureContext
from rs_behavior_recovery.symbolic.config import (
    SymbolicConfig,
    load_symbolic_config,
)
from rs_behavior_recovery.symbolic.errors import RepresentationError
from rs_behavior_recovery.symbolic.files import CONFIG_DIR
from rs_behavior_recovery.symbolic.recoverer import SymbolicRecoverer, create_symbolic
from rs_util.sentence import SentenceError

OPTIONS = ("continue", "push", "ask", "alternative_route")
PERSON = [
    {"type": "person", "colour": "red", "location": "middle", "distance": "nearby"},
    {"type": "ball", "colour": "blue", "location": "left", "distance": "distant"},
]


def context(observation, options=OPTIONS):
    return FailureContext("enter_room", options, observation=observation)


def teach(recoverer, observation, best, attempts):
    for _ in range(attempts):
        decision = recoverer.choose(context(observation))
        recoverer.learn(context(observation), decision, 0.1 if decision.solution == best else 0.0)
    return recoverer.choose(context(observation))


def test_ask_is_learned_for_a_person_in_the_way_within_ten_attempts():
    decision = teach(SymbolicRecoverer(random_state=0), PERSON, "ask", 10)
    assert decision.solution == "ask"
    assert decision.explanation.startswith("I will ask, because ")
    assert decision.state.split(":")[0] in [
        r["name"]
        for r in yaml.safe_load((CONFIG_DIR / "representations.yaml").read_text())[
            "representations"
        ]
    ]


def test_the_explanation_names_the_winning_symbol_as_a_sentence():
    recoverer = SymbolicRecoverer(SymbolicConfig(use=("nearby_middle",)), random_state=0)
    decision = teach(recoverer, PERSON, "ask", 10)
    assert decision.explanation == "I will ask, because a red person is nearby in the middle."
    assert decision.state == "nearby_middle:nearby-red-middle-person"


def test_a_first_decision_says_it_has_not_tried_the_solution_yet():
    decision = SymbolicRecoverer(random_state=0).choose(context("There is nothing."))
    assert "because I have not tried it yet when there is nothing." in decision.explanation


def test_observations_may_be_mappings_strings_or_a_sentence():
    forms = [
        PERSON,
        ["nearby-red-middle-person", "distant-blue-left-ball"],
        "There is a red person nearby in the middle and a distant blue ball on the left.",
    ]
    recoverer = SymbolicRecoverer(random_state=0)
    scenes = {recoverer._scene(context(form)) for form in forms}
    assert len(scenes) == 1
    with pytest.raises(SentenceError, match="unknown word 'purple'"):
        recoverer.choose(context("There is a purple ball."))


def test_only_the_behaviours_options_are_chosen_and_new_ones_are_learned():
    recoverer = SymbolicRecoverer(random_state=0)
    for _ in range(20):
        decision = recoverer.choose(context(PERSON, ("push", "wait")))
        assert decision.solution in ("push", "wait")
        recoverer.learn(context(PERSON), decision, 0.1 if decision.solution == "wait" else 0.0)
    assert recoverer.choose(context(PERSON, ("push", "wait"))).solution == "wait"


def test_statistics_list_each_symbol_with_the_solutions_tried():
    recoverer = SymbolicRecoverer(SymbolicConfig(use=("original",)), random_state=0)
    decision = recoverer.choose(context(PERSON))
    recoverer.learn(context(PERSON), decision, 0.1)
    rows = recoverer.statistics()
    assert ("original:nearby-red-middle-person", decision.solution, 1, 0.1, 0.0) in rows
    assert len(rows) == 2 and len(recoverer.experiences_) == 1


def test_the_config_file_holds_the_defaults_of_the_schema():
    assert load_symbolic_config(CONFIG_DIR / "symbolic.yaml") == SymbolicConfig()
    assert create_symbolic({"epsilon": 0.05}, 0).batch_.epsilon == 0.05
    assert len(create_symbolic(None, 0).batch_.representations) == 8


def test_an_unknown_representation_name_is_refused():
    with pytest.raises(RepresentationError, match="unknown representations"):
        create_symbolic({"use": ["original", "colour_only"]})


def test_an_exploration_step_says_so():
    recoverer = SymbolicRecoverer(SymbolicConfig(epsilon=1.0), random_state=0)
    assert recoverer.choose(context(PERSON)).explanation.endswith("to explore: a random choice.")


def test_the_experiment_presets_name_plain_and_dynamic_settings():
    assert method_config("symbolic/bayes") == {"use": ["original"]}
    assert method_config("symbolic/dynamic, epsilon=0.05") == {"epsilon": 0.05}
    assert load_symbolic_config(method_config("symbolic/bayes")).use == ("original",)
    with pytest.raises(ValueError, match="unknown symbolic preset 'greedy'"):
        method_config("symbolic/greedy")
