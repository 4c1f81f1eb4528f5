"""Learning curves of the symbolic recoverer in the scenarios of thesis 3.6 and 6.3.4.

Statistical claims with fixed seeds and reduced runs; the thesis figures (SPEC 10) are
custom 0.985 and scenario 3 0.54 for dynamic representations (final means).
"""

import numpy as np

from rs_behavior_recovery.methods import method_config
from rs_behavior_recovery.solutions import SOLUTIONS, Solution
from rs_behavior_recovery.symbolic.config import (
    SymbolicConfig,
    load_symbolic_config,
)
from rs_behavior_recovery.symbolic.files import CONFIG_DIR
from rs_exp import runner, scenario, situations
from rs_exp.batches import run_symbolic_batch
from rs_exp.methods import Method
from rs_util.concepts import Concept

SCENES = [s.concepts for s in situations.build_situations()]
DYNAMIC = SymbolicConfig()
BAYES = SymbolicConfig(use=("original",))
CALIBRATED = load_symbolic_config(method_config("symbolic/calibrated"))


def final_means(name, config, runs, seed=0):
    """Per-run mean performance over the last 20 of 200 attempts."""
    failures = scenario.load_scenario(name).draw_runs(runs, np.random.default_rng(seed))
    performance = run_symbolic_batch(
        failures.situation, failures.best, seed + 1, scenes=SCENES, config=config
    )
    assert performance.shape == (runs, 200)
    return performance[:, -20:].mean(axis=1)


def test_dynamic_representations_reach_095_in_the_custom_scenario():
    # Thesis 0.985; measured 0.998 at 1000 runs. 200 runs: standard error < 0.005.
    assert final_means("custom", DYNAMIC, runs=200).mean() >= 0.95


def test_dynamic_representations_beat_plain_bayes_in_scenario_3():
    dynamic = final_means("scenario3", DYNAMIC, runs=400)
    plain = final_means("scenario3", BAYES, runs=400)
    difference = dynamic - plain  # the same failures for both (common random numbers)
    standard_error = difference.std(ddof=1) / np.sqrt(len(difference))
    assert dynamic.mean() >= 0.5
    assert difference.mean() > 3 * standard_error


def test_the_calibrated_learner_learns_the_safe_option_of_scenario_1():
    # Measured 0.97 at 1000 runs (ground-truth symbols); the faithful plain Bayes 0.76.
    assert final_means("scenario1", CALIBRATED, runs=150).mean() >= 0.92


def test_the_calibrated_learner_beats_dynamic_representations_in_scenario_3():
    # Measured 0.93 against 0.63 at 1000 runs; the same failures for both.
    calibrated = final_means("scenario3", CALIBRATED, runs=150)
    difference = calibrated - final_means("scenario3", DYNAMIC, runs=150)
    standard_error = difference.std(ddof=1) / np.sqrt(len(difference))
    assert calibrated.mean() >= 0.85
    assert difference.mean() > 5 * standard_error


def test_the_calibrated_learner_reaches_095_in_the_custom_scenario():
    assert final_means("custom", CALIBRATED, runs=150).mean() >= 0.95


def test_the_same_seed_gives_the_same_matrix_bit_for_bit():
    failures = scenario.load_scenario("scenario2").draw_runs(20, np.random.default_rng(5))
    first = run_symbolic_batch(failures.situation, failures.best, 7, scenes=SCENES)
    assert np.array_equal(
        first, run_symbolic_batch(failures.situation, failures.best, 7, scenes=SCENES)
    )
    assert not np.array_equal(
        first, run_symbolic_batch(failures.situation, failures.best, 8, scenes=SCENES)
    )


def test_a_batch_of_the_failures_a_curve_draws_is_that_curve_bit_for_bit():
    # One loop, one seeding: the batch path and the runner make the same decisions.
    method = Method.parse("symbolic/dynamic")
    spec = runner.CurveSpec("scenario2", method, runs=30, seed=3)
    curve = runner.run_curve(spec, jobs=1, progress=False)
    failure_seed = runner.first_block_seeds(3)[0]
    failures = scenario.load_scenario("scenario2").draw_runs(
        30, np.random.default_rng(failure_seed)
    )
    config = load_symbolic_config(method.config())
    batch = run_symbolic_batch(failures.situation, failures.best, 3, scenes=SCENES, config=config)
    assert np.array_equal(batch, curve.performance)


def test_symbolic_dynamic_reaches_095_in_the_custom_scenario_through_the_runner():
    curve = runner.run_curve(
        runner.CurveSpec("custom", Method.parse("symbolic/dynamic"), runs=100),
        jobs=1,
        progress=False,
    )
    assert curve.final_mean >= 0.95


def test_the_registry_builds_the_symbolic_recoverer():
    from rs_behavior_recovery import registry
    from rs_behavior_recovery.recoverer import FailureContext

    recoverer = registry.create("symbolic", {"use": ["original"]}, random_state=0)
    context = FailureContext(
        "enter_room", [s.value for s in SOLUTIONS], observation=["nearby-red-middle-ball"]
    )
    assert recoverer.choose(context).solution in context.options


# -- a formula added through the data files only -------------------------------------------
BALL_LEFT = "exists x (Ball(x) and Left(x))"


def ball_on_the_left_scenes(runs, attempts, rng):
    """Random scenes of 1-3 concepts anywhere; push if a ball is on the left, else ask."""
    types, colours = ["box", "ball", "person"], ["red", "green", "blue", "yellow"]
    locations, distances = ["left", "middle", "right"], ["nearby", "distant"]
    observations, best = [], np.empty((runs, attempts), dtype=int)
    for r in range(runs):
        row = []
        for t in range(attempts):
            chosen = rng.choice(3, size=rng.integers(1, 4), replace=False)
            scene = [
                Concept(
                    types[i],
                    colours[rng.integers(4)],
                    locations[rng.integers(3)],
                    distances[rng.integers(2)],
                )
                for i in chosen
            ]
            ball_left = any(c.type == "ball" and c.location == "left" for c in scene)
            best[r, t] = SOLUTIONS.index(Solution.PUSH if ball_left else Solution.ASK)
            row.append(scene)
        observations.append(row)
    return observations, best


def test_a_formula_added_in_the_data_files_is_learned_and_decides(tmp_path):
    formulas = tmp_path / "formulas.yaml"
    formulas.write_text((CONFIG_DIR / "formulas.yaml").read_text() + f"ball_left: {BALL_LEFT}\n")
    representations = tmp_path / "representations.yaml"
    representations.write_text(
        (CONFIG_DIR / "representations.yaml").read_text()
        + "  - {name: ball_left, kind: label, formula: ball_left}\n"
    )
    files = dict(formulas=str(formulas), representations=str(representations))
    observations, best = ball_on_the_left_scenes(150, 200, np.random.default_rng(11))

    def final(**config):
        performance = run_symbolic_batch(
            observations, best, 1, config=SymbolicConfig(**files, **config)
        )
        return performance[:, -20:].mean(axis=1)

    # The label alone carries everything the scenario needs (measured 0.988).
    assert final(use=("ball_left",)).mean() >= 0.95
    # Next to the original representation it lifts 0.65 to 0.88 (equation 6.9 picks it).
    difference = final(use=("original", "ball_left")) - final(use=("original",))
    assert difference.mean() > 3 * difference.std(ddof=1) / np.sqrt(len(difference))

    # The new label is what the robot names when a ball on the left decides.
    from rs_behavior_recovery.recoverer import FailureContext
    from rs_behavior_recovery.symbolic.recoverer import SymbolicRecoverer

    options = [s.value for s in SOLUTIONS]
    recoverer = SymbolicRecoverer(
        SymbolicConfig(**files, use=("original", "ball_left")), random_state=0
    )
    for scene, solution in zip(observations[0], best[0], strict=True):
        context = FailureContext("enter_room", options, observation=scene)
        decision = recoverer.choose(context)
        recoverer.learn(
            context, decision, 0.1 if decision.solution == SOLUTIONS[solution].value else 0.0
        )
    ball = FailureContext(
        "enter_room", options, observation="There is a green ball on the left and a red box."
    )
    decision = recoverer.choose(ball)
    assert decision.solution == "push"
    assert decision.state == "ball_left:ball_left"
    assert decision.explanation == "I will push, because something is a ball and on the left."
