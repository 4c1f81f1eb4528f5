"""The vectorised learner: incremental counts, equation 6.9, ties and exploration."""

import numpy as np
import pytest

from rs_behavior_recovery.symbolic.files import ONTOLOGY_FILE
from rs_behavior_recovery.symbolic.learner import SymbolicBatch
from rs_behavior_recovery.symbolic.representations import load_representations
from rs_util.concepts import Concept, Facet
from rs_util.ontology import Ontology

ONTOLOGY = Ontology.from_file(ONTOLOGY_FILE)
REPRESENTATIONS = load_representations(ontology=ONTOLOGY)


def random_scene(rng):
    types = ONTOLOGY.words(Facet.TYPE)
    chosen = rng.choice(len(types), size=rng.integers(0, 4), replace=False)
    return [
        Concept(
            types[i],
            rng.choice(ONTOLOGY.words(Facet.COLOUR)),
            rng.choice(ONTOLOGY.words(Facet.LOCATION)),
            rng.choice(ONTOLOGY.words(Facet.DISTANCE)),
        )
        for i in chosen
    ]


def scanned_score(experiences, representation, scene, solution):
    """p(s|r(O)) by scanning the stored experiences, as 6.2-6.8 read (the reference)."""
    tries = [(representation.transform(o), r) for o, s, r in experiences if s == solution]
    if not tries:
        return 0.5
    p_s = np.mean([r > 0 for _, r in tries])
    for_s = against = 1.0
    for symbol in representation.transform(scene):
        p_os = np.mean([symbol in o and r > 0 for o, r in tries])  # 6.4
        p_ou = np.mean([symbol in o and r == 0 for o, r in tries])  # 6.5
        p_star = min(max(p_os - p_ou, 0.0), 1.0)  # 6.8
        total = p_star * p_s + p_ou * (1 - p_s)  # 6.3
        p_so = p_star * p_s / total if total > 0 else 0.5
        for_s, against = for_s * p_so, against * (1 - p_so)
    return for_s / (for_s + against) if for_s + against > 0 else 0.5  # 6.2


def test_the_incremental_counts_give_the_scores_of_a_scan_of_all_experiences():
    rng = np.random.default_rng(3)
    learner = SymbolicBatch(REPRESENTATIONS, n_runs=1, random_state=0)
    experiences = []
    for _ in range(300):
        scene = random_scene(rng)
        solution = int(rng.integers(4))
        reward = float(rng.random() < 0.5) * 0.1
        learner.learn([learner.add_scene(scene)], [solution], [reward])
        experiences.append((scene, solution, reward))
    for _ in range(20):
        scene = random_scene(rng)
        scores, _, _ = learner.scores([learner.add_scene(scene)])
        expected = [
            [scanned_score(experiences, r, scene, s) for s in range(4)] for r in REPRESENTATIONS
        ]
        np.testing.assert_allclose(scores[0], expected, atol=1e-12)


def test_without_experience_every_solution_scores_one_half():
    learner = SymbolicBatch(REPRESENTATIONS, n_runs=2, random_state=0)
    scores, _, _ = learner.scores([learner.add_scene(random_scene(np.random.default_rng(1)))] * 2)
    assert np.all(scores == 0.5)


def test_ties_break_uniformly_at_random():
    learner = SymbolicBatch(REPRESENTATIONS, n_runs=8000, random_state=0)
    scene = learner.add_scene([])
    counts = np.bincount(learner.choose(np.full(8000, scene)).action, minlength=4)
    # Each of 4 tied solutions: 2000 expected, binomial sd ~39; allow 5 sd.
    assert np.all(np.abs(counts - 2000) < 5 * 39)


def test_only_the_available_solutions_are_chosen():
    learner = SymbolicBatch(REPRESENTATIONS, n_runs=500, random_state=0)
    available = np.array([False, True, False, True])
    actions = learner.choose(np.full(500, learner.add_scene([])), available[None]).action
    assert set(actions) == {1, 3}


def test_the_highest_probability_over_all_representations_wins():
    learner = SymbolicBatch(REPRESENTATIONS, n_runs=1, random_state=0)
    blue = learner.add_scene([Concept("ball", "blue", "middle", "nearby")])
    red = learner.add_scene([Concept("box", "red", "middle", "nearby")])
    for scene, solution, reward in [(blue, 1, 0.1), (red, 1, 0.0), (red, 2, 0.1), (blue, 2, 0.0)]:
        learner.learn([scene], [solution], [reward])
    green = learner.add_scene([Concept("person", "green", "left", "distant")])
    choice = learner.choose([green])
    # Only the label blue_or_green knows anything about a green person: push succeeded
    # with it and ask failed with it.
    assert choice.action[0] == 1
    assert REPRESENTATIONS[choice.representation[0]].name == "blue_or_green"
    assert learner.symbols_[choice.symbol[0]] == (6, "blue_or_green")
    assert choice.score[0] == 1.0


def test_epsilon_greedy_is_off_by_default_and_random_at_epsilon_one():
    learner = SymbolicBatch(REPRESENTATIONS, n_runs=4000, random_state=0)
    scene = np.full(4000, learner.add_scene([]))
    learner.learn(scene, np.zeros(4000, dtype=int), np.full(4000, 0.1))
    assert np.all(learner.choose(scene).action == 0)
    learner.epsilon = 1.0
    choice = learner.choose(scene)
    assert choice.explored.all()
    assert np.abs(np.bincount(choice.action, minlength=4) - 1000).max() < 5 * 28


def test_a_bad_epsilon_is_refused():
    with pytest.raises(ValueError, match="epsilon"):
        SymbolicBatch(REPRESENTATIONS, epsilon=1.5)
