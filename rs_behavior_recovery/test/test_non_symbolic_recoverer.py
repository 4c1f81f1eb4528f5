"""The robot's non-symbolic recoverer: memory search, decisions, learning, the interface."""

import numpy as np
import pytest

from rs_behavior_recovery import registry
from rs_behavior_recovery.ground_truth.exploration import EpsilonGreedy, Reason
from rs_behavior_recovery.non_symbolic import (
    ExperienceMemory,
    ExperienceSelector,
    NonSymbolicBatch,
    NonSymbolicLearner,
    NonSymbolicRecoverer,
    SelectionMode,
    SituationDistances,
    SnapshotError,
    snapshot_features,
)
from rs_behavior_recovery.recoverer import FailureContext
from rs_behavior_recovery.solutions import SOLUTIONS, Solution
from rs_util.config import ConfigError

OPTIONS = tuple(solution.value for solution in SOLUTIONS)
PUSH, ASK = SOLUTIONS.index(Solution.PUSH), SOLUTIONS.index(Solution.ASK)
SAFE = SOLUTIONS.index(Solution.ALTERNATIVE_ROUTE)


def reward_of(action, best, rng):
    """SPEC 2 in a few lines: the best succeeds with 0.9, the safe option with 0.5."""
    p = 0.9 if action == best else 0.5 if action == SAFE else 0.0
    duration = (7.0, 10.0, 10.0, 15.0)[action] + rng.uniform(-2.5, 2.5)
    return 1.0 / duration if rng.random() < p else 0.0


def two_states(n_situations=40, seed=0, noise=0.05):
    """Synthetic features of two failure states (a stand-in for snapshots): centre + noise."""
    rng = np.random.default_rng(seed)
    centres = rng.random((2, 450))
    state = np.arange(n_situations) % 2
    return centres[state] + noise * rng.standard_normal((n_situations, 450)), state


# -- memory ----------------------------------------------------------------------------------
def test_the_memory_orders_experience_exactly_by_euclidean_distance():
    rng = np.random.default_rng(1)
    features = rng.random((3000, 450))
    memory = ExperienceMemory(450, 4, capacity=16)  # grows by doubling
    for x in features:
        memory.add(x, int(rng.integers(4)), float(rng.random()))
    query = rng.random(450)
    truth = np.linalg.norm(features - query, axis=1)
    for prefix in (1, 50, 3000):
        index, experience = memory.nearest(query, prefix)
        assert np.array_equal(index, np.argsort(truth, kind="stable")[:prefix])
        assert np.allclose(experience.distance[0], np.sort(truth)[:prefix], atol=1e-5)
        assert experience.distance_total[0] == pytest.approx(truth.sum(), rel=1e-5)
    assert memory.n_ == 3000 and np.allclose(memory.features(), features, atol=1e-6)
    assert memory.count_total_.sum() == 3000


def test_equal_experiences_keep_their_order_of_storage():
    memory = ExperienceMemory(450, 4)
    x = np.full(450, 0.5)
    for action in (3, 1, 2, 0):
        memory.add(x, action, 0.1)
    index, experience = memory.nearest(x, 4)
    assert index.tolist() == [0, 1, 2, 3] and experience.action[0].tolist() == [3, 1, 2, 0]
    assert (experience.distance == 0.0).all()


def test_an_empty_memory_has_no_distances_to_any_query():
    memory = ExperienceMemory(450, 4)
    assert memory.squared_distances(np.ones(450)).shape == (0,)
    assert memory.features().shape == (0, 450)


# -- deciding --------------------------------------------------------------------------------
def test_with_no_experience_every_solution_is_untried():
    learner = NonSymbolicLearner(ExperienceSelector(), EpsilonGreedy(0.0), 450, 4, random_state=0)
    choice = learner.choose(np.zeros(450))
    assert choice.selection.reason_of(0) is Reason.UNTRIED and int(choice.cutoffs.k[0]) == 0


def test_a_solution_absent_from_the_selected_experience_counts_as_untried():
    features, state = two_states()
    learner = NonSymbolicLearner(
        ExperienceSelector(mode=SelectionMode.FIXED, k=10),
        EpsilonGreedy(0.0),
        450,
        4,
        random_state=0,
    )
    # State 0 tried only push; state 1 tried everything. Near state 0, the others are untried.
    for i in range(40):
        learner.learn(features[i], PUSH if state[i] == 0 else i % 4, 0.1)
    choice = learner.choose(features[0])
    assert choice.selection.reason_of(0) is Reason.UNTRIED
    assert int(choice.selection.action[0]) != PUSH
    assert choice.arms.count[0].tolist() == [0, 10, 0, 0]


@pytest.mark.parametrize(
    "mode,k,expected",
    [(SelectionMode.ALL, 10, 40), (SelectionMode.FIXED, 10, 10), (SelectionMode.FIXED, 50, 40)],
)
def test_fixed_k_variants_select_k_experiences(mode, k, expected):
    features, _ = two_states()
    learner = NonSymbolicLearner(ExperienceSelector(mode=mode, k=k), EpsilonGreedy(), 450, 4)
    for i, x in enumerate(features):
        learner.learn(x, i % 4, 0.1)
    choice = learner.choose(features[3])
    assert int(choice.cutoffs.k[0]) == expected == choice.neighbours.size


def test_the_dynamic_selection_keeps_the_failures_own_state_when_it_has_enough_experience():
    features, state = two_states(200)
    learner = NonSymbolicLearner(ExperienceSelector(), EpsilonGreedy(), 450, 4, prefix=16)
    for i, x in enumerate(features):
        learner.learn(x, PUSH if state[i] == 0 else ASK, 0.1)
    choice = learner.choose(features[0] + 0.01)
    selected = choice.neighbours
    assert 100 <= selected.size <= 110  # 100 own, then within a window
    assert (state[selected[:100]] == 0).all()


def test_learning_stores_the_experience_and_counts_attempts():
    learner = NonSymbolicLearner(ExperienceSelector(), EpsilonGreedy(), 450, 4)
    learner.learn(np.zeros(450), 2, 0.25)
    assert learner.memory_.n_ == 1 and learner.attempts_[0] == 1
    assert learner.memory_.rewards.tolist() == [0.25] and learner.memory_.actions.tolist() == [2]


# -- learning (statistically) ----------------------------------------------------------------
def test_a_two_state_problem_is_learned_within_200_attempts():
    # 30 seeded runs; push is best in state 0, ask in state 1. With epsilon = 0.05 the
    # ceiling is 0.95 + 0.05 / 4 and chance is 0.25; seeds give means of 0.89-0.94 with a
    # standard error of about 0.03, so the last 50 attempts must average above 0.8.
    features, state = two_states(60, seed=5)
    best = np.where(state == 0, PUSH, ASK)
    final = []
    for run in range(30):
        rng = np.random.default_rng(run)
        recoverer = NonSymbolicRecoverer(random_state=run)
        hits = []
        for situation in rng.integers(0, 60, 200):
            context = FailureContext("enter_room", OPTIONS, observation=features[situation])
            decision = recoverer.choose(context)
            action = OPTIONS.index(decision.solution)
            recoverer.learn(context, decision, reward_of(action, best[situation], rng))
            hits.append(action == best[situation])
        final.append(np.mean(hits[-50:]))
    assert np.mean(final) > 0.8, np.mean(final)


def test_the_robot_and_the_batch_path_make_the_same_decisions():
    features, state = two_states(30, seed=2)
    best = np.where(state == 0, PUSH, ASK)
    selector, rng = ExperienceSelector(), np.random.default_rng(7)
    robot = NonSymbolicLearner(selector, EpsilonGreedy(), 450, 4, prefix=8, random_state=3)
    batch = NonSymbolicBatch(
        SituationDistances(features), selector, EpsilonGreedy(), n_runs=1, random_state=3
    )
    for situation in rng.integers(0, 30, 120):
        a = int(robot.choose(features[situation]).selection.action[0])
        b = int(batch.decide(np.array([situation])).selection.action[0])
        assert a == b
        reward = reward_of(a, best[situation], rng)
        robot.learn(features[situation], a, reward)
        batch.learn(None, np.array([situation]), np.array([a]), np.array([reward]))


# -- the Recoverer interface -----------------------------------------------------------------
def test_the_recoverer_reads_snapshots_and_explains_its_choice():
    rng = np.random.default_rng(0)
    colour = rng.integers(0, 256, (30, 30, 3), dtype=np.uint8)
    depth = rng.uniform(0.5, 4.0, (30, 30)).astype(np.float32)
    recoverer = NonSymbolicRecoverer(random_state=1)
    context = FailureContext("enter_room", OPTIONS, observation=(colour, depth))
    decision = recoverer.choose(context)
    assert decision.solution in OPTIONS and "no failure like this" in decision.explanation
    recoverer.learn(context, decision, 0.1)
    assert np.allclose(
        recoverer.learner_.memory_.features()[0], snapshot_features(colour, depth), atol=1e-6
    )
    assert recoverer.statistics()[0][:3] == ("all", decision.solution, 1)
    decision = recoverer.choose(context)
    assert decision.state == "nearest 1 of 1" and decision.explanation.startswith("I will")


def test_a_recoverer_restarted_from_its_experience_chooses_as_the_uninterrupted_one():
    features, state = two_states(60, seed=4)
    best = np.where(state == 0, PUSH, ASK)
    rng = np.random.default_rng(0)
    situations = rng.integers(0, 60, 120)
    rewards = rng.random(120)
    first, history = NonSymbolicRecoverer(random_state=9), []
    for t, situation in enumerate(situations):
        context = FailureContext("enter_room", OPTIONS, observation=features[situation])
        decision = first.choose(context)
        reward = float(OPTIONS.index(decision.solution) == best[situation]) * rewards[t]
        first.learn(context, decision, reward)
        history.append((context, decision, reward))
    restarted = NonSymbolicRecoverer(random_state=9)
    for context, decision, reward in history[:80]:
        restarted.learn(context, decision, reward)
    for context, decision, reward in history[80:]:
        assert restarted.choose(context).solution == decision.solution
        restarted.learn(context, decision, reward)


def test_the_recoverer_only_chooses_among_the_declared_options():
    features, _ = two_states()
    recoverer = NonSymbolicRecoverer(random_state=0)
    for i in range(30):
        context = FailureContext("enter_room", ("push", "wait"), observation=features[i])
        decision = recoverer.choose(context)
        assert decision.solution in ("push", "wait")
        recoverer.learn(context, decision, 0.1)
    assert "wait" in recoverer.actions_


def test_a_bad_observation_raises_a_snapshot_error():
    recoverer = NonSymbolicRecoverer()
    with pytest.raises(SnapshotError, match="450"):
        recoverer.choose(FailureContext("enter_room", OPTIONS, observation=np.zeros(10)))


def test_the_registry_creates_it_from_a_config_mapping():
    recoverer = registry.create(
        "non_symbolic", {"selection": "fixed", "k": 50, "exploration.epsilon": 0.1}, random_state=0
    )
    assert isinstance(recoverer, NonSymbolicRecoverer)
    assert recoverer.config.k == 50 and recoverer.config.exploration.epsilon == 0.1
    assert recoverer.learner_.selector.mode is SelectionMode.FIXED
    with pytest.raises(ConfigError, match="selection"):
        registry.create("non_symbolic", {"selection": "nearest"})


# -- saving and drawing the experience -------------------------------------------------------
def test_saved_experience_loads_back_the_same(tmp_path):
    features, state = two_states()
    memory = ExperienceMemory(450, 4)
    for i, x in enumerate(features):
        memory.add(x, int(state[i]), 0.1 * i)
    memory.save(tmp_path / "experience.npz")
    loaded = ExperienceMemory.load(tmp_path / "experience.npz", n_actions=4)
    assert loaded.n_ == 40 and loaded.n_actions == 4
    assert np.allclose(loaded.features(), memory.features(), atol=1e-6)
    assert np.array_equal(loaded.actions, memory.actions)
    assert np.array_equal(loaded.rewards, memory.rewards)


def test_the_dissimilarity_graph_of_figure_5_2_is_drawn_from_the_command_line(tmp_path, capsys):
    from rs_behavior_recovery.non_symbolic import plot

    features, state = two_states(80)
    memory = ExperienceMemory(450, 4)
    for i, x in enumerate(features):
        memory.add(x, PUSH if state[i] == 0 else ASK, 0.1 if i % 3 else 0.0)
    memory.save(tmp_path / "experience.npz")
    out = tmp_path / "graph.png"
    assert plot.main([str(tmp_path / "experience.npz"), "--query", "4", "--out", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    printed = capsys.readouterr().out
    assert "of 79 experiences" in printed and "score cut-off" in printed
    np.save(tmp_path / "query.npy", features[5])
    cutoffs = plot.plot_dissimilarity(memory, features[5], tmp_path / "b.png")
    assert int(cutoffs.k[0]) == min(int(cutoffs.dissimilarity[0]), int(cutoffs.score[0]))
