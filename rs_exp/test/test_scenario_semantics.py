"""Scenarios 1, 2, 3, custom and incremental draw the failures SPEC 3 describes."""

import numpy as np
import pytest

from rs_behavior_recovery.solutions import SOLUTIONS, Solution
from rs_exp.scenario import load_scenario

INDEX = {solution: SOLUTIONS.index(solution) for solution in Solution}


def draw(name, runs=400, seed=0):
    scenario = load_scenario(name)
    return scenario, scenario.draw_runs(runs, np.random.default_rng(seed))


def best_by_label(failures):
    """label -> set of best solutions seen, per run."""
    pairs = {}
    for run in range(failures.state.shape[0]):
        for s, b in zip(failures.state[run], failures.best[run], strict=True):
            pairs.setdefault((run, failures.labels[s]), set()).add(int(b))
    return pairs


def test_scenario1_has_four_states_with_fixed_best_solutions():
    scenario, failures = draw("scenario1")
    assert scenario.labels == ("ball", "box", "nothing", "person")
    expected = {
        "nothing": Solution.CONTINUE,
        "ball": Solution.PUSH,
        "box": Solution.ALTERNATIVE_ROUTE,
        "person": Solution.ASK,
    }
    for (_, label), best in best_by_label(failures).items():
        assert best == {INDEX[expected[label]]}
    assert failures.state.shape == (400, 200)


def test_scenario2_draws_one_solution_per_type_and_colour_at_the_start_of_each_run():
    scenario, failures = draw("scenario2")
    assert scenario.n_states == 13
    pairs = best_by_label(failures)
    assert all(len(best) == 1 for best in pairs.values())  # fixed within a run
    assert all(
        best == {INDEX[Solution.CONTINUE]}
        for (_, label), best in pairs.items()
        if label == "nothing"
    )
    drawn = [next(iter(best)) for (_, label), best in pairs.items() if label != "nothing"]
    frequencies = np.bincount(drawn, minlength=4) / len(drawn)
    assert frequencies[INDEX[Solution.CONTINUE]] == 0
    assert np.allclose(frequencies[1:], 1 / 3, atol=0.03)  # uniform over 3 choices
    red_ball = {next(iter(b)) for (run, label), b in pairs.items() if label == "red-ball"}
    assert len(red_ball) == 3  # it varies between runs


def test_a_random_choice_of_solution_makes_guessing_right_a_quarter_of_the_time():
    _, failures = draw("scenario2", runs=2000)
    guess = np.random.default_rng(1).integers(0, 4, failures.best.shape)
    assert (guess == failures.best).mean() == pytest.approx(0.25, abs=0.005)


def test_scenario3_labels_the_full_scene_and_its_best_solution_ignores_distractors():
    scenario, failures = draw("scenario3", runs=200)
    assert scenario.n_states > 700  # the thesis counts 741; see the report for ours
    from rs_exp.situations import build_situations

    situations = build_situations()
    for run in range(0, 200, 20):
        by_blocking = {}
        for index, best in zip(failures.situation[run], failures.best[run], strict=True):
            blocking = situations[index].blocking
            key = None if blocking is None else (blocking.type, blocking.colour)
            by_blocking.setdefault(key, set()).add(int(best))
        assert all(len(best) == 1 for best in by_blocking.values())
    assert any(situations[i].has_distractors for i in failures.situation.ravel())


def test_custom_has_twelve_states_and_the_colour_decides():
    scenario, failures = draw("custom")
    assert scenario.n_states == 12 and "nothing" not in scenario.labels
    for (_, label), best in best_by_label(failures).items():
        colour = label.split("-")[0]
        solution = Solution.PUSH if colour in ("blue", "green") else Solution.ASK
        assert best == {INDEX[solution]}


def test_incremental_introduces_one_new_state_every_70_attempts_in_random_order():
    scenario, failures = draw("incremental", runs=300)
    assert failures.state.shape == (300, 280)
    firsts = []
    for run in range(300):
        seen = [set(failures.state[run, start : start + 70]) for start in range(0, 280, 70)]
        introduced = [set().union(*seen[: k + 1]) for k in range(4)]
        # At most k + 1 states by phase k; with 70 draws a phase all of them show up
        # (nearly always; "nothing" has the smallest share).
        assert all(len(states) <= k + 1 for k, states in enumerate(introduced))
        assert len(seen[0]) == 1
        firsts.append(next(iter(seen[0])))
    assert len(set(firsts)) == 4  # the order is random per run
    assert scenario.n_states == 4
