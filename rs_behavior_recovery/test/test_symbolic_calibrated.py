"""The calibrated symbolic learner: its evidence, its choice of representation, its words."""

import re

import numpy as np
import pytest

from rs_behavior_recovery import registry
from rs_behavior_recovery.methods import method_config
from rs_behavior_recovery.recoverer import FailureContext
from rs_behavior_recovery.symbolic import bayes
from rs_behavior_recovery.symbolic.calibrated import CalibratedBatch, ExploreBy
from rs_behavior_recovery.symbolic.calibrated_recoverer import CalibratedRecoverer
from rs_behavior_recovery.symbolic.config import (
    SymbolicConfig,
    SymbolicLearner,
    build,
    load_symbolic_config,
)
from rs_behavior_recovery.symbolic.files import ONTOLOGY_FILE
from rs_behavior_recovery.symbolic.representations import load_representations
from rs_util.concepts import Concept
from rs_util.ontology import Ontology

ONTOLOGY = Ontology.from_file(ONTOLOGY_FILE)
REPRESENTATIONS = load_representations(ontology=ONTOLOGY)
NAMES = [r.name for r in REPRESENTATIONS]
OPTIONS = ("continue", "push", "ask", "alternative_route")
CONTINUE, PUSH, ASK, ROUTE = range(4)
COLOURS = ("red", "green", "blue", "yellow")
CALIBRATED = load_symbolic_config(method_config("symbolic/calibrated"))


def blocking(kind, colour):
    return [Concept(kind, colour, "middle", "nearby")]


def with_distractor(kind, colour, rng):
    other = [t for t in ("box", "ball", "person") if t != kind][int(rng.integers(2))]
    where = ("left", "right")[int(rng.integers(2))]
    return blocking(kind, colour) + [Concept(other, COLOURS[rng.integers(4)], where, "distant")]


def test_a_solution_that_works_anywhere_keeps_its_success_rate_where_6_8_gives_it_zero():
    batch = CalibratedBatch(REPRESENTATIONS[:1], n_runs=1)
    rng = np.random.default_rng(0)
    scenes = [batch.add_scene(blocking("box", c)) for c in COLOURS]
    for t in range(400):
        success = rng.random() < 0.5
        batch.learn([scenes[t % 4]], [ROUTE], [0.07 if success else 0.0])
    a, b = batch.posterior(np.array([batch.cell_of(scenes[0], 0)]))
    assert a[0, ROUTE] / (a[0, ROUTE] + b[0, ROUTE]) == pytest.approx(0.5, abs=0.08)
    unseen = batch.add_scene(blocking("ball", "red"))
    a, b = batch.posterior(np.array([batch.cell_of(unseen, 0)]))
    assert a[0, ROUTE] / (a[0, ROUTE] + b[0, ROUTE]) == pytest.approx(0.5, abs=0.08)
    # Equation 6.8 on the same counts: the success shows no more often with the symbol
    # than the failure, so p*(o|s) = 0 and the solution scores about 0.
    n_s, n_f = int(batch.n_success_[0, ROUTE]), int(batch.n_failure_[0, ROUTE])
    faithful = bayes.score(
        np.array([[n_s // 4]]), np.array([[n_f // 4 + 5]]), np.array([[n_s]]), np.array([[n_f]])
    )
    assert faithful[0] < 0.1


def test_failures_count_against_a_solution_in_its_cell():
    batch = CalibratedBatch(REPRESENTATIONS[:1], n_runs=1)
    scene = batch.add_scene(blocking("person", "red"))
    other = batch.add_scene(blocking("ball", "red"))
    for _ in range(6):
        batch.learn([other], [PUSH], [0.1])
    cell = np.array([batch.cell_of(scene, 0)])
    before = batch.posterior(cell)
    for _ in range(3):
        batch.learn([scene], [PUSH], [0.0])
    after = batch.posterior(cell)
    mean = [a[0, PUSH] / (a[0, PUSH] + b[0, PUSH]) for a, b in (before, after)]
    assert mean[1] < mean[0] / 2
    assert batch.failure_[0, cell[0], PUSH] == 3


def test_the_log_loss_is_the_sum_of_the_predictions_it_made():
    batch = CalibratedBatch(REPRESENTATIONS, n_runs=1, prior_strength=1.0)
    scene = batch.add_scene(blocking("person", "red"))
    expected = np.zeros(len(REPRESENTATIONS))
    for reward in (0.1, 0.0, 0.1):
        cells = np.array([batch.cell_of(scene, i) for i in range(len(REPRESENTATIONS))])
        s = batch.success_[0, cells, ASK]
        f = batch.failure_[0, cells, ASK]
        prior = (batch.n_success_[0, ASK] + 1) / (
            batch.n_success_[0, ASK] + batch.n_failure_[0, ASK] + 2
        )
        p = (s + prior) / (s + f + 1.0)
        expected -= np.log(p if reward > 0 else 1 - p)
        batch.learn([scene], [ASK], [reward])
    np.testing.assert_allclose(batch.loss_[0], expected)


@pytest.mark.parametrize(
    "best, distractors, winner",
    [
        # Only the blocking concept decides; distractors make every full scene new.
        (
            lambda kind, colour: {"ball": PUSH, "box": ROUTE, "person": ASK}[kind],
            True,
            "nearby_middle",
        ),
        # Only the colour group decides (the custom scenario of 6.3.4).
        (lambda kind, colour: PUSH if colour in ("blue", "green") else ASK, False, "blue_or_green"),
    ],
)
def test_the_representation_that_predicts_the_outcomes_best_is_chosen(best, distractors, winner):
    batch = CalibratedBatch(REPRESENTATIONS, n_runs=1, random_state=1)
    rng = np.random.default_rng(2)
    for _ in range(300):
        kind, colour = ("box", "ball", "person")[rng.integers(3)], COLOURS[rng.integers(4)]
        concepts = with_distractor(kind, colour, rng) if distractors else blocking(kind, colour)
        scene = batch.add_scene(concepts)
        action = batch.choose([scene]).action[0]
        p = 0.9 if action == best(kind, colour) else 0.5 if action == ROUTE else 0.0
        batch.learn([scene], [action], [0.1 if rng.random() < p else 0.0])
    chosen = NAMES[int(batch.loss_[0].argmin())]
    if winner == "blue_or_green":
        assert chosen in ("blue_or_green", "red_or_yellow")  # the same two cells
    else:
        assert chosen == winner


def test_every_solution_is_tried_min_tries_times_in_a_cell_before_the_posterior_decides():
    batch = CalibratedBatch(REPRESENTATIONS[:1], n_runs=1, min_tries=2, random_state=0)
    scene = batch.add_scene(blocking("ball", "red"))
    chosen = []
    for _ in range(8):
        choice = batch.choose([scene])
        assert choice.untried[0]
        chosen.append(int(choice.action[0]))
        batch.learn([scene], choice.action, [0.1 if choice.action[0] == PUSH else 0.0])
    assert sorted(chosen) == [0, 0, 1, 1, 2, 2, 3, 3]
    choice = batch.choose([scene])
    assert not choice.untried[0] and choice.action[0] == PUSH


@pytest.mark.parametrize("explore_by", list(ExploreBy))
def test_each_way_of_exploring_settles_on_the_solution_that_works(explore_by):
    batch = CalibratedBatch(REPRESENTATIONS[:1], n_runs=200, explore_by=explore_by, random_state=4)
    scene = np.zeros(200, dtype=np.int64)
    batch.add_scene(blocking("box", "red"))
    rng = np.random.default_rng(5)
    for _ in range(40):
        action = batch.choose(scene).action
        success = (action == ROUTE) & (rng.random(200) < 0.5)
        batch.learn(scene, action, np.where(success, 1 / 15, 0.0))
    assert (batch.choose(scene).action == ROUTE).mean() > 0.85


def recoverer_that_learned(seed=0, attempts=80):
    recoverer = registry.create("symbolic", method_config("symbolic/calibrated"), random_state=seed)
    assert isinstance(recoverer, CalibratedRecoverer)
    rng = np.random.default_rng(seed)
    for _ in range(attempts):
        kind = ("box", "ball", "person")[rng.integers(3)]
        context = FailureContext("enter_room", OPTIONS, observation=blocking(kind, "red"))
        decision = recoverer.choose(context)
        best = {"ball": "push", "box": "alternative_route", "person": "ask"}[kind]
        p = 0.9 if decision.solution == best else 0.5 if decision.solution == OPTIONS[3] else 0
        recoverer.learn(context, decision, 0.1 if rng.random() < p else 0.0)
    return recoverer


def test_the_explanation_says_the_counts_that_decided():
    recoverer = recoverer_that_learned()
    context = FailureContext("enter_room", OPTIONS, observation=blocking("person", "red"))
    decision = recoverer.choose(context)
    assert decision.solution == "ask"
    successes, tries = recoverer.evidence(decision.state, decision.solution)
    assert tries >= 10
    name, _, symbols = decision.state.partition(":")
    assert name in NAMES + ["type_only"]
    match = re.fullmatch(
        r"I will ask, because when (.+), asking worked (\d+) of (\d+) times "
        r"\(representation (\w+)\)\.",
        decision.explanation,
    )
    assert match, decision.explanation
    assert (int(match[2]), int(match[3])) == (successes, tries)
    assert match[4] == name
    representation = next(r for r in recoverer.batch_.representations if r.name == name)
    assert match[1] == " and ".join(representation.describe(s) for s in symbols.split("+"))
    assert (decision.state, "ask") in {(row[0], row[1]) for row in recoverer.statistics()}


def test_a_first_explanation_says_the_solution_was_not_tried_yet():
    recoverer = registry.create("symbolic", method_config("symbolic/calibrated"), random_state=0)
    decision = recoverer.choose(FailureContext("enter_room", OPTIONS, observation=[]))
    assert decision.explanation.endswith("yet when there is nothing (representation original).")
    assert decision.state == "original:nothing"


def test_the_calibrated_preset_and_its_settings():
    assert CALIBRATED.learner is SymbolicLearner.CALIBRATED
    assert [r.name for r in build(CALIBRATED)[1]] == NAMES + ["type_only", "middle", "ball"]
    assert SymbolicConfig().learner is SymbolicLearner.NAIVE_BAYES
    with pytest.raises(ValueError, match="epsilon"):
        SymbolicConfig(learner=SymbolicLearner.CALIBRATED, epsilon=0.1)
    with pytest.raises(ValueError, match="prior_strength"):
        SymbolicConfig(prior_strength=0.0)
    with pytest.raises(ValueError, match="upper_quantile"):
        SymbolicConfig(upper_quantile=1.0)


def test_type_only_keeps_the_types_alone():
    type_only = next(r for r in build(CALIBRATED)[1] if r.name == "type_only")
    scene = blocking("person", "red") + [Concept("box", "blue", "left", "distant")]
    assert sorted(type_only.transform(scene)) == ["box", "person"]
    assert type_only.transform([]) == ("nothing",)
