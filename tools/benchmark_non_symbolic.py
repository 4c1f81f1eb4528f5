#!/usr/bin/python3
"""Time one decision of the live non-symbolic recoverer (thesis chapter 5).

Stores N experiences (default 10,000) whose feature vectors come from snapshots of a
number of failure states (default 13, as scenario 2): each state a fixed scene of
coloured blocks at their depths, each snapshot of it shifted by a few pixels and noisy,
described by ``snapshot_features`` (5.1). Then times ``choose`` on further snapshots of
those states, passed as feature vectors, over ``--decisions`` decisions, ``--repeats``
times (default 3). Prints each repeat's median and 95th percentile, the median over the
repeats, the selected k, and the time to describe one 640 x 480 snapshot. The target is
a median decision of at most 2 ms with 10,000 experiences, and a snapshot described in at
most 10 ms. ``--preset views`` times the recoverer of several
views of the heading-invariant features, ``--preset discovery`` the one of discovered
states on them (any non-symbolic preset works). Run from the workspace root,
with the devel space sourced or ``PYTHONPATH=rs_behavior_recovery/src:rs_util/src``.
"""

from __future__ import annotations

import pathlib
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
for package in ("rs_behavior_recovery", "rs_util"):
    sys.path.insert(0, str(ROOT / package / "src"))

from rs_behavior_recovery.methods import method_config  # noqa: E402
from rs_behavior_recovery.non_symbolic import NonSymbolicRecoverer, snapshot_features  # noqa: E402
from rs_behavior_recovery.non_symbolic.config import (  # noqa: E402
    load_non_symbolic_config,
)
from rs_behavior_recovery.non_symbolic.features import FeatureConfig  # noqa: E402
from rs_behavior_recovery.recoverer import Decision, FailureContext  # noqa: E402
from rs_behavior_recovery.solutions import SOLUTIONS  # noqa: E402
from rs_util.cli import ArgumentParser, entry_point, non_negative_int, positive_int  # noqa: E402

OPTIONS = tuple(solution.value for solution in SOLUTIONS)
HEIGHT, WIDTH = 48, 64


def state_scenes(n_states: int, rng: np.random.Generator) -> list[tuple[np.ndarray, np.ndarray]]:
    """One base snapshot per failure state: a floor and wall with 1-3 coloured blocks."""
    scenes = []
    for _ in range(n_states):
        colour = np.full((HEIGHT, WIDTH, 3), 200, dtype=np.uint8)
        depth = np.full((HEIGHT, WIDTH), 4.5, dtype=np.float32)
        depth[HEIGHT // 2 :] = np.linspace(4.0, 1.0, HEIGHT - HEIGHT // 2)[:, None]
        for _ in range(int(rng.integers(1, 4))):
            r, c = rng.integers(0, HEIGHT - 12), rng.integers(0, WIDTH - 12)
            h, w = rng.integers(8, 24), rng.integers(8, 24)
            colour[r : r + h, c : c + w] = rng.integers(0, 256, 3)
            depth[r : r + h, c : c + w] = rng.uniform(1.0, 4.0)
        scenes.append((colour, depth))
    return scenes


def snapshot(scene, rng: np.random.Generator, features: FeatureConfig) -> np.ndarray:
    """Features of a shifted, noisy snapshot of ``scene``."""
    colour, depth = (np.roll(image, tuple(rng.integers(-3, 4, 2)), axis=(0, 1)) for image in scene)
    colour = np.clip(colour + rng.integers(-20, 21, colour.shape), 0, 255).astype(np.uint8)
    depth = (depth + rng.normal(0.0, 0.02, depth.shape)).astype(np.float32)
    return snapshot_features(colour, np.maximum(depth, 0.0), features)


@entry_point("benchmark_non_symbolic")
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="benchmark_non_symbolic", description=__doc__.splitlines()[0])
    parser.add_argument("--experiences", type=positive_int, default=10_000)
    parser.add_argument("--states", type=positive_int, default=13)
    parser.add_argument("--decisions", type=positive_int, default=1_000)
    parser.add_argument("--repeats", type=positive_int, default=3)
    parser.add_argument("--seed", type=non_negative_int, default=0)
    parser.add_argument(
        "--preset", default="dynamic", help="non-symbolic preset (views, discovery)"
    )
    parser.add_argument(
        "--metrics",
        type=pathlib.Path,
        default=None,
        help="a name,value,unit CSV to set this benchmark's row in",
    )
    args = parser.parse_args(argv)

    rng = np.random.default_rng(args.seed)
    scenes = state_scenes(args.states, rng)
    best = rng.integers(0, len(OPTIONS), args.states)
    config = load_non_symbolic_config(method_config(f"non_symbolic/{args.preset}"))
    features = config.features
    recoverer = NonSymbolicRecoverer(config, random_state=args.seed)
    for _ in range(args.experiences):
        state, action = int(rng.integers(args.states)), int(rng.integers(len(OPTIONS)))
        observation = snapshot(scenes[state], rng, features)
        context = FailureContext("enter_room", OPTIONS, observation=observation)
        reward = 0.1 if action == best[state] and rng.random() < 0.9 else 0.0
        recoverer.learn(context, Decision(OPTIONS[action]), reward)

    medians = []
    for repeat in range(args.repeats):
        contexts = [
            FailureContext(
                "enter_room",
                OPTIONS,
                observation=snapshot(scenes[rng.integers(args.states)], rng, features),
            )
            for _ in range(args.decisions)
        ]
        times, ks = [], []
        for context in contexts:
            start = time.perf_counter()
            recoverer.choose(context)
            times.append(time.perf_counter() - start)
            if recoverer.last_choice_ is not None:
                ks.append(int(recoverer.last_choice_.cutoffs.k[0]))
        times_ms = np.array(times) * 1e3
        medians.append(float(np.median(times_ms)))
        print(
            f"repeat {repeat + 1}: median {medians[-1]:.3f} ms, 95th percentile "
            f"{np.percentile(times_ms, 95):.3f} ms over {args.decisions} decisions"
            + (f" (median k {int(np.median(ks))})" if ks else "")
        )
    learners = (recoverer.views_, recoverer.discovery_, recoverer.learner_)
    memory = next(learner for learner in learners if learner is not None).memory_
    print(
        f"{args.preset}: decision with {memory.n_} experiences: median "
        f"{np.median(medians):.3f} ms (median of {args.repeats} repeats; target 2 ms)"
    )

    colour = rng.integers(0, 256, (480, 640, 3), dtype=np.uint8)
    depth = rng.uniform(0.5, 6.0, (480, 640)).astype(np.float32)
    times = []
    for _ in range(20):
        start = time.perf_counter()
        snapshot_features(colour, depth, features)
        times.append(time.perf_counter() - start)
    features_ms = float(np.median(times) * 1e3)
    print(f"{features.kind.value} features of one 640 x 480 snapshot: median {features_ms:.2f} ms")

    if args.metrics is not None:
        from rs_exp.results_io import update_metrics

        prefix = "non_symbolic" if args.preset == "dynamic" else f"non_symbolic.{args.preset}"
        update_metrics(
            args.metrics,
            [
                (f"{prefix}.decision_ms", f"{np.median(medians):.3f}", "ms"),
                (f"{prefix}.features_ms", f"{features_ms:.2f}", "ms"),
            ],
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
