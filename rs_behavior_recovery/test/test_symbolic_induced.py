"""The induced symbolic learner: candidates from the ontology alone, a rule found, said
with its counts, and the same decisions after a replay of its experiences."""

import numpy as np
import pytest
import yaml

from rs_behavior_recovery import registry
from rs_behavior_recovery.methods import method_config
from rs_behavior_recovery.recoverer import Decision, FailureContext
from rs_behavior_recovery.symbolic.config import load_symbolic_config
from rs_behavior_recovery.symbolic.files import ONTOLOGY_FILE
from rs_behavior_recovery.symbolic.induced import InducedBatch
from rs_behavior_recovery.symbolic.induced_tests import (
    candidate_tests,
    facet_predicates,
    level_partitions,
)
from rs_util.concepts import Concept, Facet
from rs_util.input_files import load_yaml
from rs_util.ontology import Ontology

ONTOLOGY = Ontology.from_file(ONTOLOGY_FILE)
OPTIONS = ("continue", "push", "ask", "alternative_route")
INDUCED = load_symbolic_config(method_config("symbolic/induced"))
TYPES, COLOURS = ("box", "ball", "person"), ("red", "green", "blue", "yellow")
PLACES = [("middle", "nearby"), ("left", "distant"), ("right", "distant"), ("left", "nearby")]


def random_scene(rng):
    count = int(rng.integers(0, 3))
    spots = rng.choice(len(PLACES), size=count, replace=False)
    return [
        Concept(TYPES[rng.integers(3)], COLOURS[rng.integers(4)], *PLACES[spot]) for spot in spots
    ]


def best_of(scene):
    """A rule nobody wrote a representation for: a person on the left is asked."""
    return "ask" if any(c.type == "person" and c.location == "left" for c in scene) else "continue"


def reward(solution, scene, rng):
    if solution == "alternative_route":
        return 1 / 15 if rng.random() < 0.5 else 0.0
    return 1 / 10 if solution == best_of(scene) and rng.random() < 0.9 else 0.0


def play(recoverer, scenes, rng):
    decisions = []
    for scene in scenes:
        context = FailureContext("enter_room", OPTIONS, observation=[c.to_text() for c in scene])
        decision = recoverer.choose(context)
        recoverer.learn(context, decision, reward(decision.solution, scene, rng))
        decisions.append(decision)
    return decisions


def test_the_candidates_are_the_ontology_words_their_groups_and_conjunctions():
    colours = {p.name for p in facet_predicates(ONTOLOGY, Facet.COLOUR)}
    assert {"red", "blue", "red or yellow", "blue or green or red"} <= colours
    locations = {p.name for p in facet_predicates(ONTOLOGY, Facet.LOCATION)}
    assert locations == {"middle", "side", "left", "right"}
    tests = candidate_tests(ONTOLOGY)
    assert len(tests) == 5 * 15 * 5 * 3  # (none or each predicate) per facet
    assert tests[0].describe() == "something is there"


def test_a_new_group_in_the_ontology_file_is_a_new_candidate_without_code_or_config(tmp_path):
    data = load_yaml(ONTOLOGY_FILE)
    data["properties"]["colour"] = {
        "Colour": {"Warm": {"Red": None, "Yellow": None}, "Cold": {"Green": None, "Blue": None}}
    }
    path = tmp_path / "ontology.yaml"
    path.write_text(yaml.safe_dump(data))
    config = load_symbolic_config({**method_config("symbolic/induced"), "ontology": str(path)})
    grouped = registry.find("symbolic").recoverer(config, random_state=0)
    names = {t.describe() for t in grouped.batch_.tests if len(t.predicates) == 1}
    assert {"a warm thing is there", "a cold thing is there"} <= names
    assert "a red or yellow thing is there" not in names  # the tree names that group now
    plain = registry.find("symbolic").recoverer(INDUCED, random_state=0)
    assert "a warm thing is there" not in {t.describe() for t in plain.batch_.tests}


def test_the_rule_of_a_person_on_the_left_is_found_and_said_with_its_counts():
    recoverer = registry.find("symbolic").recoverer(INDUCED, random_state=3)
    rng = np.random.default_rng(0)
    play(recoverer, [random_scene(rng) for _ in range(300)], rng)
    scenes = [random_scene(rng) for _ in range(200)]
    decisions = play(recoverer, scenes, rng)
    right = [d.solution == best_of(s) for d, s in zip(decisions, scenes, strict=True)]
    assert np.mean(right) >= 0.9
    asked = [
        d
        for d, s in zip(decisions, scenes, strict=True)
        if best_of(s) == "ask" and d.solution == "ask"
    ]
    assert asked
    assert "person is there on the left" in asked[-1].explanation
    assert "asking worked" in asked[-1].explanation


@pytest.mark.parametrize("preset", ["induced", "induced_averaged"])
def test_a_recoverer_taught_the_same_experiences_decides_the_same(preset):
    config = load_symbolic_config(method_config(f"symbolic/{preset}"))
    rng = np.random.default_rng(1)
    first = registry.find("symbolic").recoverer(config, random_state=7)
    scenes = [random_scene(rng) for _ in range(150)]
    decisions = play(first, scenes, np.random.default_rng(2))
    rewards_rng = np.random.default_rng(2)
    again = registry.find("symbolic").recoverer(config, random_state=7)
    for scene, decision in zip(scenes, decisions, strict=True):
        context = FailureContext("enter_room", OPTIONS, observation=[c.to_text() for c in scene])
        again.learn(
            context, Decision(decision.solution), reward(decision.solution, scene, rewards_rng)
        )
    later = [random_scene(rng) for _ in range(40)]
    contexts = [
        FailureContext("enter_room", OPTIONS, observation=[c.to_text() for c in s]) for s in later
    ]
    chosen = [first.choose(c) for c in contexts]
    assert [d.solution for d in chosen] == [again.choose(c).solution for c in contexts]
    assert all(" worked " in d.explanation or "not tried" in d.explanation for d in chosen)


def test_a_tree_is_regrown_from_counts_alone_and_routes_every_scene():
    batch = InducedBatch(candidate_tests(ONTOLOGY), n_runs=2, random_state=0)
    rng = np.random.default_rng(4)
    scenes = [random_scene(rng) for _ in range(64)]
    ids = [batch.add_scene(s) for s in scenes]
    for scene, index in zip(scenes, ids, strict=True):
        asked = 0.1 if best_of(scene) == "ask" else 0.0  # asking works for a person on the left
        batch.learn([index, index], [OPTIONS.index("ask")] * 2, [asked, asked])
    assert batch.trees_[0].test == batch.trees_[1].test  # same counts, same tree
    root = batch.tests[batch.trees_[0].test[0]]
    assert root.describe() == "a person is there on the left"
    leaves = batch.leaf_of_[0, : len(ids)]
    assert set(leaves) <= set(batch.trees_[0].leaf)


def test_the_level_partitions_are_each_facet_and_pair_of_facets_at_its_leaves():
    tests = candidate_tests(ONTOLOGY)
    partitions = level_partitions(tests, 2)
    assert len(partitions) == 4 + 6  # every facet, every pair of facets
    by_type = {tests[t].describe() for t in partitions[0]}
    assert by_type == {"a box is there", "a ball is there", "a person is there"}
    assert "a red box is there" in {tests[t].describe() for p in partitions for t in p}


def best_by_type(scene):
    """One solution per type of the first thing: a rule of as many cells as types."""
    kind = scene[0].type if scene else None
    return {"box": "push", "ball": "continue", "person": "ask"}.get(kind, "alternative_route")


def test_one_solution_per_type_is_found_as_one_partition_and_said_with_its_counts():
    batch = InducedBatch(
        candidate_tests(ONTOLOGY),
        n_runs=1,
        random_state=0,
        partitions=level_partitions(candidate_tests(ONTOLOGY), 2),
        cell_cost=0.0,
    )
    rng = np.random.default_rng(5)
    for _ in range(120):
        scene = [Concept(TYPES[rng.integers(3)], COLOURS[rng.integers(4)], "middle", "nearby")]
        index = batch.add_scene(scene)
        action = int(rng.integers(len(OPTIONS)))
        worked = OPTIONS[action] == best_by_type(scene) and rng.random() < 0.9
        batch.learn([index], [action], [0.1 if worked else 0.0])
    assert int(np.argmax(batch.weights_[0])) == 1  # the partition by type, of all models
    box = batch.add_scene([Concept("box", "green", "middle", "nearby")])  # a new scene
    rule, successes, tries = batch.explain(0, box, OPTIONS.index("push"))
    assert rule == "a box is there"
    assert 0 < successes <= tries
    choices = [batch.choose(np.array([box])).action[0] for _ in range(50)]
    assert np.mean([OPTIONS[c] == "push" for c in choices]) >= 0.8
