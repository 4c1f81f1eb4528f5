"""Object-level features: a snapshot's segments, compared as sets; states on evidence."""

import itertools

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment
from test_doorway_features import entrance

from rs_behavior_recovery.non_symbolic import snapshot_features
from rs_behavior_recovery.non_symbolic.config import OBJECTS as PRESET
from rs_behavior_recovery.non_symbolic.errors import SnapshotError
from rs_behavior_recovery.non_symbolic.evidence import evidence_states
from rs_behavior_recovery.non_symbolic.features import FeatureConfig
from rs_behavior_recovery.non_symbolic.object_sets import (
    ObjectView,
    SetDistances,
    SetWeights,
    StoredSets,
    segment_points,
    set_distance_rows,
)
from rs_behavior_recovery.non_symbolic.objects import ObjectsConfig

OBJECTS = FeatureConfig("objects")

SLOTS = OBJECTS.objects
H = SLOTS.hue_bins


def segments(vector):
    """The present slots of a segment vector, each (hue share, lateral, out, width)."""
    slots = vector.reshape(SLOTS.max_segments, SLOTS.slot_size)
    return [
        (slot[1 : 1 + H] ** 2, slot[H + 5], slot[H + 6], slot[1 + H])
        for slot in slots
        if slot[0] > 0.5
    ]


@pytest.mark.parametrize("yaw", [-0.4, 0.0, 0.3])
def test_each_object_is_one_segment_placed_relative_to_the_door(yaw):
    found = segments(snapshot_features(*entrance(yaw, 0.1, height=240, width=320), OBJECTS))
    assert len(found) == 2
    by_hue = {int(np.argmax(share)): (lateral, out, width) for share, lateral, out, width in found}
    red, blue = by_hue[0], by_hue[5]  # red in sector 0, blue in sector 5 of 8
    # The red box stands in front of the door's centre, the blue 0.85 m beside it, both
    # 2 m out from the wall, each 0.5 m wide, whatever the robot's heading and offset.
    assert abs(red[0]) < 0.1 and abs(abs(blue[0]) - 0.85) < 0.12
    assert abs(red[1] - 2.0) < 0.15 and abs(blue[1] - 2.0) < 0.15
    assert abs(red[2] - 0.5) < 0.1


def test_a_grey_scene_has_no_segments_and_bad_frames_are_refused_in_one_line():
    colour, depth = entrance(blocking=False, beside=False)
    assert not snapshot_features(colour, depth, OBJECTS).any()
    with pytest.raises(SnapshotError, match=r"^depth: .*received shape \(120, 160\), dtype uint16"):
        snapshot_features(colour, np.nan_to_num(depth).astype(np.uint16), OBJECTS)
    with pytest.raises(SnapshotError, match="no finite depth"):
        snapshot_features(colour, np.full(depth.shape, np.nan, np.float32), OBJECTS)


def random_sets(rng, n, slots=4, dims=5):
    points = rng.normal(size=(n, slots, dims))
    present = rng.random((n, slots)) < 0.6
    return np.where(present[:, :, None], points, 0.0), present


def test_stored_sets_answer_in_the_stored_order_whatever_the_slots_order():
    rng = np.random.default_rng(5)
    points, present = random_sets(rng, 40)
    stored = StoredSets(points, present)
    slots = rng.permuted(np.tile(np.arange(4), (40, 1)), axis=1)
    shuffled = StoredSets(
        np.take_along_axis(points, slots[:, :, None], axis=1),
        np.take_along_axis(present, slots, axis=1),
    )
    got = stored.distances(points[:6], present[:6], 0.9)
    np.testing.assert_allclose(shuffled.distances(points[:6], present[:6], 0.9), got)
    np.testing.assert_allclose(np.diag(got[:, :6]), 0.0, atol=1e-6)  # each set is itself
    assert got.shape == (6, 40)


def test_the_set_distance_is_the_optimal_assignment_with_unmatched_segments():
    rng = np.random.default_rng(3)
    points, present = random_sets(rng, 30)
    missing = 1.1
    got = set_distance_rows(points[:5], present[:5], points, present, missing)
    for q, n in itertools.product(range(5), range(30)):
        a, b = points[q][present[q]], points[n][present[n]]
        # The padded cost matrix: real pairs capped at 2 * missing, a dummy costs missing.
        size = a.shape[0] + b.shape[0]
        cost = np.zeros((size, size))
        cost[: a.shape[0], : b.shape[0]] = np.minimum(
            np.linalg.norm(a[:, None] - b[None], axis=2), 2 * missing
        )
        cost[: a.shape[0], b.shape[0] :] = missing
        cost[a.shape[0] :, : b.shape[0]] = missing
        rows, cols = linear_sum_assignment(cost)
        assert got[q, n] == pytest.approx(cost[rows, cols].sum(), abs=1e-6)


def test_a_distractor_on_the_side_costs_one_segment_and_the_door_view_drops_it():
    with_beside = snapshot_features(*entrance(0.2, height=240, width=320), OBJECTS)
    alone = snapshot_features(*entrance(0.2, beside=False, height=240, width=320), OBJECTS)
    features = np.stack([with_beside, alone])
    weights = SetWeights()
    scene = SetDistances(features, ObjectsConfig(), weights, ObjectView.SCENE).rows([0])[0, 1]
    door = SetDistances(features, ObjectsConfig(), weights, ObjectView.DOOR).rows([0])[0, 1]
    assert scene == pytest.approx(weights.missing, abs=1e-9)
    assert door < 0.1
    _, kept = segment_points(features, ObjectsConfig(), weights, ObjectView.DOOR)
    assert kept.sum(axis=1).tolist() == [1, 1]


def test_evidence_joins_the_state_with_the_most_near_snapshots_not_the_nearest_one():
    # One snapshot of state 0 at 0.1, four of state 1 at 0.3: the radius rule takes state
    # 0; on evidence (bandwidth 0.3, alpha 1.5) state 1's four votes outweigh it.
    distance = np.array([[0.1, 0.3, 0.3, 0.3, 0.3]])
    states = np.array([[0, 1, 1, 1, 1]])
    state, new = evidence_states(distance, states, np.array([2]), 0.3, 1.5)
    assert state.tolist() == [1] and not new[0]
    # A lone near snapshot of an old state cannot pull a failure in: a new state.
    state, new = evidence_states(distance[:, :1], states[:, :1], np.array([1]), 0.3, 1.5)
    assert state.tolist() == [1] and new[0]
    # No experience: the first state.
    state, new = evidence_states(np.zeros((2, 0)), np.zeros((2, 0), int), np.zeros(2, int), 0.3, 1)
    assert state.tolist() == [0, 0] and new.all()


def test_sets_of_one_segment_take_the_short_way_to_the_same_distance():
    rng = np.random.default_rng(5)
    points, present = random_sets(rng, 40)
    first = np.argmax(present, axis=1)
    one = present & (np.arange(4)[None] == first[:, None])
    points = np.where(one[:, :, None], points, 0.0)
    short = set_distance_rows(points[:6], one[:6], points, one, 0.9)
    # The full programme: one more stored set of four segments sends every row through it.
    many = np.concatenate([one, np.ones((1, 4), bool)])
    full = set_distance_rows(points[:6], one[:6], np.concatenate([points, points[:1]]), many, 0.9)
    full = full[:, :40]
    np.testing.assert_allclose(short, full, atol=1e-6)


def one_segment_features(hues, rng, lateral=0.0):
    """One segment per row, of hue sector ``hues[i]``, a box's size, a little noise."""
    config = ObjectsConfig()
    rows = np.zeros((len(hues), config.n_features))
    for i, hue in enumerate(hues):
        slot = rows[i, : config.slot_size]
        slot[0] = 1.0
        slot[1 + hue] = 1.0
        slot[1 + H :] = [0.5, 0.5, 0.55, 0.9, lateral, 1.8] + rng.normal(0, 0.02, 6)
    return rows


def test_the_objects_batch_learns_each_state_once_and_decides_by_it():
    from rs_behavior_recovery.ground_truth.exploration import make_exploration
    from rs_behavior_recovery.non_symbolic.config import load_non_symbolic_config
    from rs_behavior_recovery.non_symbolic.experiments import batch_learner

    rng = np.random.default_rng(7)
    hues = np.repeat([0, 2, 5], 40)  # three states of 40 situations each, by colour
    features = one_segment_features(hues, rng)
    config = load_non_symbolic_config({**PRESET, "features.kind": "objects"})
    learner = batch_learner(config, 20, random_state=1, distances=features)
    assert make_exploration(config.exploration) is not None
    best_of = {0: 0, 2: 1, 5: 3}
    runs, attempts = 20, 120
    hits = np.zeros((runs, attempts))
    for t in range(attempts):
        situations = rng.integers(0, hues.size, size=runs)
        best = np.array([best_of[h] for h in hues[situations]])
        chosen = learner.choose(None, situations)
        learner.learn(None, situations, chosen, (chosen == best).astype(float))
        hits[:, t] = chosen == best
    assert hits[:, -40:].mean() > 0.9
    found = [batch.n_states_ for batch in learner.batches_]
    assert (found[0] == 3).all()  # the scene view: one state per colour


def test_bad_object_views_are_refused_in_one_line():
    from rs_behavior_recovery.non_symbolic.config import load_non_symbolic_config

    with pytest.raises(ValueError, match="object_views: unknown view 'sides'"):
        load_non_symbolic_config({"object_views": "scene+sides"})
    with pytest.raises(ValueError, match="bandwidth of 'front' is not a number"):
        load_non_symbolic_config({"object_views": "front:wide"})
