"""Time ``non_symbolic/objects``: describing one 640 x 480 snapshot, and one decision's
work with 10,000 stored experiences.

::

    .venv/bin/python tools/benchmark_objects.py --repeats 5

The snapshot is a rendered entrance (a wall with a door, a box in front of it and one
beside it, the floor) at 640 x 480, or ``--frames FILE.npz`` with ``rgb<i>`` / ``d<i>``
arrays (dataset frames). A decision with ``N`` stored experiences is, per view of the
``objects`` preset (scene, front, front_shape), the matching distance from the failure's
segments to every stored snapshot's (:meth:`.object_sets.StoredSets.distances`, the
stored sets laid out as they are stored) and the state placed on their evidence
(:func:`.evidence.evidence_states`), then the deciding view's action values and the
exploration's choice. Each figure is the median of ``--repeats`` medians.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from rs_behavior_recovery.ground_truth.action_values import ArmStatistics
from rs_behavior_recovery.ground_truth.exploration import (
    ExplorationConfig,
    ExplorationScheme,
    make_exploration,
)
from rs_behavior_recovery.non_symbolic.config import OBJECTS as OBJECTS_PRESET
from rs_behavior_recovery.non_symbolic.config import load_non_symbolic_config
from rs_behavior_recovery.non_symbolic.doorway import DoorwayConfig, column_focal
from rs_behavior_recovery.non_symbolic.evidence import evidence_states
from rs_behavior_recovery.non_symbolic.features import FeatureConfig, snapshot_features
from rs_behavior_recovery.non_symbolic.object_sets import (
    SetWeights,
    StoredSets,
    segment_points,
)

OBJECTS = FeatureConfig("objects")
CLOCK = time.perf_counter
"""Wall time; ``--cpu``: the process's CPU time (on a machine shared with other jobs)."""


def entrance(
    height: int = 480, width: int = 640, yaw: float = 0.2
) -> tuple[np.ndarray, np.ndarray]:
    """A wall 3.8 m away with a 1 m opening, a red box 1.8 m away in front of it and a
    blue one 0.85 m beside it, the floor in the bottom rows."""
    t = (np.arange(width) - (width - 1) / 2.0) / column_focal(width, DoorwayConfig())
    facing = t * np.sin(yaw) + np.cos(yaw)
    lateral = (t * np.cos(yaw) - np.sin(yaw)) / facing
    colour = np.full((height, width, 3), (200, 198, 190), dtype=np.uint8)
    depth = np.repeat((3.8 / facing)[None, :], height, axis=0).astype(np.float32)
    depth[:, np.abs(3.8 * lateral) < 0.5] = np.nan
    for centre, rgb in ((0.0, (220, 20, 20)), (0.85, (25, 50, 220))):
        hit = np.abs(1.8 * lateral - centre) < 0.25
        rows = slice(height * 5 // 12, height * 5 // 6)
        depth[rows, hit] = (1.8 / facing)[hit]
        colour[rows, hit] = rgb
    depth[height * 5 // 6 :] = 2.5
    return colour, depth


def time_describe(frames: list[tuple[np.ndarray, np.ndarray]], repeats: int) -> float:
    medians = []
    for _ in range(repeats):
        times = []
        for _ in range(max(1, 60 // len(frames))):
            for colour, depth in frames:
                start = CLOCK()
                snapshot_features(colour, depth, OBJECTS)
                times.append(CLOCK() - start)
        medians.append(float(np.median(times)))
    return float(np.median(medians)) * 1e3


def time_decide(stored: np.ndarray, query: np.ndarray, repeats: int, decisions: int) -> float:
    rng = np.random.default_rng(0)
    weights = SetWeights()
    views = []
    for view, _ in load_non_symbolic_config(OBJECTS_PRESET).object_view_list():
        points, present = segment_points(
            np.vstack([query[None], stored]), OBJECTS.objects, weights, view
        )
        # The stored snapshots' sets are made as each is stored, not per decision.
        views.append((points[:1], present[:1], StoredSets(points[1:], present[1:])))
    n_states = 13
    states = rng.integers(0, n_states, size=(1, stored.shape[0]))
    exploration = make_exploration(
        ExplorationConfig(scheme=ExplorationScheme.EGREEDY, epsilon=0.02)
    )
    table = rng.random((n_states + 1, 4))
    medians = []
    for _ in range(repeats):
        times = []
        for _ in range(decisions):
            start = CLOCK()
            found = []
            for points, present, sets in views:
                distance = sets.distances(points, present, weights.missing)
                found.append(evidence_states(distance, states, np.array([n_states]), 0.3, 1.5))
            state = int(found[0][0][0])
            arms = ArmStatistics(np.ones((1, 4), np.int64), table[state][None], table[state][None])
            exploration.select(arms, np.array([stored.shape[0]]), rng)
            times.append(CLOCK() - start)
        medians.append(float(np.median(times)))
    return float(np.median(medians)) * 1e3


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--decisions", type=int, default=200)
    parser.add_argument("--experiences", type=int, default=10_000)
    parser.add_argument("--frames", type=Path, help="an .npz of rgb<i> and d<i> frames")
    parser.add_argument("--features", type=Path, help="stored segment vectors (n, 60) .npy")
    parser.add_argument("--cpu", action="store_true", help="time by process CPU time")
    args = parser.parse_args(argv)
    global CLOCK
    CLOCK = time.process_time if args.cpu else time.perf_counter
    if args.frames:
        data = np.load(args.frames)
        frames = [(data[k], data["d" + k[3:]]) for k in data.files if k.startswith("rgb")]
    else:
        frames = [entrance()]
    describe = time_describe(frames, args.repeats)
    if args.features:
        pool = np.load(args.features).astype(np.float64)
    else:
        pool = np.stack([snapshot_features(c, d, OBJECTS) for c, d in frames])
    rng = np.random.default_rng(1)
    stored = pool[rng.integers(0, pool.shape[0], size=args.experiences)]
    stored = stored + np.where(stored != 0, rng.normal(0, 0.02, stored.shape), 0.0)
    decide = time_decide(stored, pool[0], args.repeats, args.decisions)
    print(
        f"describe one {frames[0][1].shape[1]}x{frames[0][1].shape[0]} snapshot: "
        f"{describe:.2f} ms median"
    )
    print(f"one decision with {args.experiences} stored experiences: {decide:.2f} ms median")
    return 0


if __name__ == "__main__":
    sys.exit(main())
