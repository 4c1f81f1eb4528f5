#!/usr/bin/python3
"""Time one decision of the live symbolic recoverers (thesis chapter 6).

Feeds each recoverer N stored experiences of random scenes of up to three concepts (the
layout of thesis 3.6), then times ``choose`` on further random scenes given as concept
mappings, the form the brain passes. Prints the median and the 95th percentile; the
target is a median of at most 2 ms with 8 representations and 10,000 experiences. Timed:
the faithful learner (``symbolic.decision_ms``, the 8 default representations) and the
calibrated one (``symbolic.calibrated.decision_ms``, the ``calibrated`` preset with its
11 representations; ``symbolic.calibrated8.decision_ms`` over the 8 defaults). Run from
the workspace root, with the devel space sourced or
``PYTHONPATH=rs_behavior_recovery/src:rs_util/src``.
"""

from __future__ import annotations

import pathlib
import sys
import time
from typing import Any

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
for package in ("rs_behavior_recovery", "rs_util"):
    sys.path.insert(0, str(ROOT / package / "src"))

from rs_behavior_recovery.methods import method_config  # noqa: E402
from rs_behavior_recovery.recoverer import FailureContext  # noqa: E402
from rs_behavior_recovery.solutions import SOLUTIONS  # noqa: E402
from rs_behavior_recovery.symbolic.recoverer import create_symbolic  # noqa: E402
from rs_util.cli import ArgumentParser, entry_point, non_negative_int, positive_int  # noqa: E402

OPTIONS = tuple(solution.value for solution in SOLUTIONS)
TYPES = ("box", "ball", "person")
COLOURS = ("red", "green", "blue", "yellow")
POSITIONS = [(d, loc) for d in ("nearby", "distant") for loc in ("left", "middle", "right")]


def random_scene(rng: np.random.Generator) -> list[dict]:
    """Up to three concepts, one per type, at distinct positions."""
    n = int(rng.integers(0, 4))
    types = rng.choice(3, size=n, replace=False)
    positions = rng.choice(len(POSITIONS), size=n, replace=False)
    return [
        {
            "type": TYPES[t],
            "colour": COLOURS[rng.integers(4)],
            "distance": POSITIONS[p][0],
            "location": POSITIONS[p][1],
        }
        for t, p in zip(types, positions, strict=True)
    ]


LEARNERS = {
    "symbolic": {},
    "symbolic.calibrated": method_config("symbolic/calibrated"),
    "symbolic.calibrated8": {
        **method_config("symbolic/calibrated"),
        "representations": "representations.yaml",
    },
}
"""Metric prefix -> config of the recoverer timed."""


def time_recoverer(name: str, config: dict, args: Any) -> float:
    """Feed ``args.experiences``, time ``args.decisions`` choices; the median in ms."""
    rng = np.random.default_rng(args.seed)
    recoverer = create_symbolic(config, random_state=args.seed)
    learn_times = []
    for _ in range(args.experiences):
        context = FailureContext("enter_room", OPTIONS, observation=random_scene(rng))
        decision = recoverer.choose(context)
        start = time.perf_counter()
        recoverer.learn(context, decision, float(rng.random() < 0.5) / 10.0)
        learn_times.append(time.perf_counter() - start)
    contexts = [
        FailureContext("enter_room", OPTIONS, observation=random_scene(rng))
        for _ in range(args.decisions)
    ]
    times = []
    for context in contexts:
        start = time.perf_counter()
        recoverer.choose(context)
        times.append(time.perf_counter() - start)
    times_ms = np.array(times) * 1e3
    batch = recoverer.batch_  # type: ignore[attr-defined]
    print(
        f"{name}: representations: {len(getattr(batch, 'representations', ()))}, "
        f"stored experiences: "
        f"{args.experiences}, scenes: {len(batch.scenes_)}"
    )
    print(
        f"  decision: median {np.median(times_ms):.3f} ms, 95th percentile "
        f"{np.percentile(times_ms, 95):.3f} ms over {len(times)} decisions; "
        f"learning: median {np.median(learn_times) * 1e3:.3f} ms, 95th percentile "
        f"{np.percentile(learn_times, 95) * 1e3:.3f} ms"
    )
    return float(np.median(times_ms))


@entry_point("benchmark_symbolic")
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="benchmark_symbolic", description=__doc__.splitlines()[0])
    parser.add_argument("--experiences", type=positive_int, default=10_000)
    parser.add_argument("--decisions", type=positive_int, default=2_000)
    parser.add_argument("--seed", type=non_negative_int, default=0)
    parser.add_argument(
        "--metrics",
        type=pathlib.Path,
        default=None,
        help="a name,value,unit CSV to set this benchmark's rows in",
    )
    args = parser.parse_args(argv)
    rows = [
        (f"{name}.decision_ms", f"{time_recoverer(name, config, args):.3f}", "ms")
        for name, config in LEARNERS.items()
    ]
    if args.metrics is not None:
        from rs_exp.results_io import update_metrics

        update_metrics(args.metrics, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
