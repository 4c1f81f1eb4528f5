"""The experiment path: learning curves from a per-situation feature matrix (5.5).

Until the dataset's snapshots exist, the feature matrix here comes from a stand-in:
:func:`stand_in_features` paints each situation's ground truth as flat coloured
rectangles at their depths in a small pinhole image and describes it with the real
feature extractor. It is a test double, not a model of the sensor.
"""

import functools

import numpy as np
import pytest

from rs_behavior_recovery.methods import method_config
from rs_behavior_recovery.non_symbolic import (
    NonSymbolicConfig,
    SituationDistances,
    SnapshotError,
    feature_matrix,
    load_non_symbolic_config,
    load_situation_distances,
    snapshot_features,
)
from rs_exp.batches import run_non_symbolic_batch
from rs_exp.methods import Method
from rs_exp.runner import CurveSpec, first_block_seeds, run_curve
from rs_exp.scenario import load_scenario
from rs_exp.situations import build_situations

RGB = {
    "red": (200, 40, 40),
    "green": (40, 170, 60),
    "blue": (40, 60, 200),
    "yellow": (220, 210, 40),
}
SIZE = {"box": (0.6, 0.6), "ball": (0.35, 0.35), "person": (0.5, 1.7)}  # width, height (m)


def stand_in_snapshot(situation, height=24, width=36, focal=18.0, camera_height=1.0):
    """A stand-in snapshot: grey floor and wall, each concept a coloured rectangle."""
    colour = np.empty((height, width, 3), dtype=np.uint8)
    depth = np.empty((height, width), dtype=np.float32)
    horizon = height // 2
    colour[:horizon], depth[:horizon] = (220, 220, 215), 4.8  # wall
    rows = np.arange(horizon, height) - height / 2 + 0.5
    colour[horizon:] = (120, 110, 100)  # floor
    depth[horizon:] = np.minimum(focal * camera_height / rows, 4.8)[:, None]
    robot = situation.robot
    placed = []
    for planned in situation.placed:
        dx, dy = planned.pose.x - robot.x, planned.pose.y - robot.y
        ahead = dx * np.cos(robot.yaw) + dy * np.sin(robot.yaw)
        left = -dx * np.sin(robot.yaw) + dy * np.cos(robot.yaw)
        placed.append((ahead, left, planned.concept))
    for ahead, left, concept in sorted(placed, key=lambda p: -p[0]):  # far ones first
        w, h = SIZE[concept.type.value]
        u = width / 2 - focal * left / ahead
        half = focal * w / 2 / ahead
        top = height / 2 - focal * (h - camera_height) / ahead
        bottom = height / 2 + focal * camera_height / ahead
        r0, r1 = int(max(top, 0)), int(min(bottom, height))
        c0, c1 = int(max(u - half, 0)), int(min(u + half, width))
        colour[r0:r1, c0:c1], depth[r0:r1, c0:c1] = RGB[concept.colour.value], ahead
    return colour, depth


@functools.cache
def stand_in_features():
    """The stand-in feature matrix: one row per dataset situation, (2340, 450)."""
    return feature_matrix(stand_in_snapshot(s) for s in build_situations())


def failures(scenario, runs, seed):
    return load_scenario(scenario).draw_runs(runs, np.random.default_rng(seed))


# -- the feature matrix ----------------------------------------------------------------------
def test_the_stand_in_gives_one_450_vector_per_situation_that_tells_states_apart():
    features = stand_in_features()
    assert features.shape == (2340, 450)
    scenario = load_scenario("scenario1")
    index = np.array([s.index for s in scenario.pool])
    label = np.array([scenario.labels.index(scenario.label_of(s)) for s in scenario.pool])
    distance = SituationDistances(features).rows(index)[:, index]
    np.fill_diagonal(distance, np.inf)
    # The nearest other situation is almost always of the same state (chance: ~0.3).
    assert (label[distance.argmin(axis=1)] == label).mean() > 0.9


def test_the_feature_matrix_holds_one_snapshots_features_per_row():
    snapshots = [stand_in_snapshot(s) for s in build_situations()[:3]]
    matrix = feature_matrix(snapshots)
    assert matrix.shape == (3, 450)
    assert np.array_equal(matrix[2], snapshot_features(*snapshots[2]))
    assert feature_matrix([]).shape == (0, 450)


def test_the_situation_distances_are_euclidean_and_zero_to_themselves():
    rng = np.random.default_rng(0)
    features = rng.random((50, 450))
    rows = SituationDistances(features).rows(np.array([3, 7, 3]))
    truth = np.linalg.norm(features[[3, 7, 3], None] - features[None], axis=2)
    assert np.allclose(rows, truth) and rows[0, 3] == 0.0 and rows[1, 7] == 0.0


def test_a_bad_feature_matrix_or_a_missing_file_is_refused(tmp_path):
    with pytest.raises(SnapshotError, match=r"\(n_situations, 450\)"):
        SituationDistances(np.zeros((10, 449)))
    with pytest.raises(SnapshotError, match="NaN"):
        SituationDistances(np.full((10, 450), np.nan))
    with pytest.raises(FileNotFoundError, match="situation_features"):
        load_situation_distances("")
    with pytest.raises(FileNotFoundError, match="no such file"):
        load_situation_distances(str(tmp_path / "missing.npy"))


# -- learning curves -------------------------------------------------------------------------
def test_the_same_seed_gives_the_same_batch_bit_for_bit():
    f = failures("scenario1", 20, 1)
    a = run_non_symbolic_batch(stand_in_features(), f.situation, f.best, f.state, seed=4)
    b = run_non_symbolic_batch(stand_in_features(), f.situation, f.best, f.state, seed=4)
    assert np.array_equal(a.performance, b.performance) and np.array_equal(a.k, b.k)


def test_scenario_1_is_learned_from_the_stand_in_features():
    # 100 seeded runs x 20 final attempts; random choice scores 0.25 (sd of the mean of
    # 2000 such trials ~0.01); on these features the learner ends near 0.5.
    f = failures("scenario1", 100, 2)
    result = run_non_symbolic_batch(stand_in_features(), f.situation, f.best, f.state, seed=2)
    final = result.performance[:, -20:].mean()
    assert final > 0.4, final


def test_dynamic_selection_beats_k_equal_n_in_the_incremental_scenario():
    # 60 seeded runs; over seeds the gap is 0.17-0.21 with a standard error of ~0.04.
    f = failures("incremental", 60, 3)
    final = {}
    for preset in ("dynamic", "all"):
        config = load_non_symbolic_config(method_config(f"non_symbolic/{preset}"))
        result = run_non_symbolic_batch(
            stand_in_features(), f.situation, f.best, f.state, config, seed=3
        )
        final[preset] = result.performance[:, -20:].mean()
    assert final["dynamic"] > final["all"] + 0.1, final


def test_a_state_with_fewer_than_a_window_of_experiences_is_mixed_with_its_neighbours():
    # SPEC 6: k = m + i >= m + 1, so while a state has fewer than m experiences of its own,
    # the rest of the selection belongs to other states; with enough it is mostly its own.
    f = failures("incremental", 40, 4)
    result = run_non_symbolic_batch(stand_in_features(), f.situation, f.best, f.state, seed=4)
    share, own = result.own_share, result.own_stored
    enabled = result.k > 10
    few = enabled & (own < 10)
    many = enabled & (own >= 40)
    assert few.sum() > 50 and many.sum() > 50
    assert (result.own_selected[few] <= own[few]).all()
    assert share[few].mean() < 0.6 < share[many].mean()


def test_the_first_ten_decisions_use_all_experience():
    f = failures("scenario1", 30, 6)
    result = run_non_symbolic_batch(stand_in_features(), f.situation, f.best, f.state, seed=6)
    assert (result.k[:, :11] == np.arange(11)).all()
    assert (result.k[:, 11:] >= 11).all()


def test_fixed_k_presets_select_at_most_k_experiences():
    f = failures("scenario1", 10, 5)
    for preset, k in (("k10", 10), ("k50", 50)):
        config = load_non_symbolic_config(method_config(f"non_symbolic/{preset}"))
        result = run_non_symbolic_batch(
            stand_in_features(), f.situation, f.best, config=config, seed=5
        )
        assert (result.k == np.minimum(np.arange(200), k)).all()
        assert (result.own_selected == -1).all()


def test_presets_name_the_selections_of_figure_5_4_and_take_overrides():
    assert method_config("non_symbolic/dynamic") == {"selection": "dynamic"}
    assert method_config("non_symbolic/k50") == {"selection": "fixed", "k": 50}
    assert method_config("non_symbolic/all,epsilon=0.1") == {
        "selection": "all",
        "exploration.epsilon": 0.1,
    }
    assert method_config("non_symbolic/ie") == {"exploration.scheme": "ie"}
    assert method_config("non_symbolic/naive25,window=16")["window"] == 16
    assert load_non_symbolic_config(method_config("non_symbolic/egreedy")) == NonSymbolicConfig()
    with pytest.raises(ValueError, match="unknown non_symbolic preset 'nearest'"):
        method_config("non_symbolic/nearest")


def test_the_experiment_runner_drives_it_through_a_method(tmp_path):
    path = tmp_path / "situation_features.npy"
    np.save(path, stand_in_features())
    method = Method("non_symbolic", f"dynamic,situation_features={path}")
    curve = run_curve(CurveSpec("scenario1", method, runs=20, seed=1), jobs=1, progress=False)
    assert curve.performance.shape == (20, 200) and curve.final_mean > 0.35


def test_the_batch_path_and_the_runner_make_the_same_decisions(tmp_path):
    path = tmp_path / "situation_features.npy"
    np.save(path, stand_in_features())
    method = Method("non_symbolic", f"dynamic,situation_features={path}")
    curve = run_curve(CurveSpec("incremental", method, runs=10, seed=2), jobs=1, progress=False)
    f = load_scenario("incremental").draw_runs(10, np.random.default_rng(first_block_seeds(2)[0]))
    config = load_non_symbolic_config(method_config("non_symbolic/dynamic"))
    result = run_non_symbolic_batch(stand_in_features(), f.situation, f.best, f.state, config, 2)
    assert np.array_equal(result.performance, curve.performance)
