"""``rosrun rs_exp generate_dataset``: render the dataset into bags, write its index and
the generation metrics.

    rosrun rs_exp generate_dataset --out data/dataset --jobs 2
    rosrun rs_exp generate_dataset --out /tmp/small --limit 20      # a quick subset
    rosrun rs_exp generate_dataset --variant facing   # data/dataset_facing (VARIANTS)
    rosrun rs_exp generate_dataset --scheduler tcp://host:8786   # on Dask workers
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from tqdm import tqdm

from en_sim.config import SimConfig
from rs_exp.results_io import update_metrics
from rs_exp.situations import SITUATION_SEED, PoseNoise
from rs_util.cli import ArgumentParser, entry_point
from rs_util.config import ConfigError, parse_overrides

from .errors import DatasetError
from .generate import GenerationOptions, GenerationResult, WorkerDiedError, generate, plan_bags
from .generate import is_current as generate_is_current
from .plan import ENTRANCES, SAMPLES_PER_BAG, SampleKind, Visibility

VARIANTS: dict[str, tuple[str, ...]] = {
    "facing": ("--noise", "robot_yaw=0", "--training-limit", "0"),
    "facing_west": ("--noise", "robot_yaw=0", "--training-limit", "0", "--entrances", "west"),
    "still_west": (
        "--noise",
        "robot_yaw=0",
        "--noise",
        "robot_position=0",
        "--training-limit",
        "0",
        "--entrances",
        "west",
    ),
}
"""Datasets beside the thesis's, by name: the options that make them, before the command
line's (which may override them). ``facing``: the robot without heading noise, looking
straight at the entrance; ``facing_west``: the same, every failure at the west entrance;
``still_west``: that robot without position noise as well, only the concepts' noise left;
failures only (docs/non_symbolic.md)."""


def parser() -> argparse.ArgumentParser:
    parser = ArgumentParser(
        prog="generate_dataset",
        description=__doc__.split("\n\n")[0],
        epilog="Writes OUT/failures_NNN.bag, OUT/training_NNN.bag and OUT/index.json "
        "(docs/dataset.md), and the dataset.* rows of the metrics file.",
    )
    parser.add_argument(
        "--out",
        type=Path,
        default=None,
        help="the dataset folder (default: data/dataset, or data/dataset_<variant>)",
    )
    parser.add_argument(
        "--variant",
        choices=sorted(VARIANTS),
        default=None,
        help="a dataset variant: its options first, its folder by default, "
        "its metrics as dataset_<variant>.*",
    )
    parser.add_argument(
        "--jobs",
        type=int,
        default=2,
        help="worker processes, one pybullet connection each (default: 2)",
    )
    parser.add_argument(
        "--seed",
        type=int,
        default=SITUATION_SEED,
        help="seed of the situation plan, the training plan and the sensor "
        "noise (default: %(default)s, the thesis-section seed)",
    )
    parser.add_argument(
        "--limit",
        type=int,
        default=None,
        metavar="N",
        help="at most N failure situations and N training samples, evenly "
        "spread over the plan (a quick subset)",
    )
    parser.add_argument(
        "--training-limit",
        type=int,
        default=None,
        metavar="N",
        help="at most N training samples (default: --limit; 0: failures only)",
    )
    parser.add_argument(
        "--noise",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a half width of the uniform pose noise: robot_position, "
        "concept_position (m), robot_yaw, concept_yaw (rad); default "
        "0.25 m and 0.5 rad (thesis 3.8), e.g. robot_yaw=0",
    )
    parser.add_argument(
        "--entrances",
        nargs="+",
        choices=[p.value for p in ENTRANCES],
        default=[p.value for p in ENTRANCES],
        metavar="PLACE",
        help="entrances the failures rotate over, situation i at the "
        "(i mod n)-th (default: west south east)",
    )
    parser.add_argument(
        "--min-visible-pixels",
        type=int,
        default=Visibility.min_pixels,
        metavar="N",
        help="pixels each concept of a sample must cover, else its pose noise "
        "is drawn again (default: %(default)s; 0: keep every first draw)",
    )
    parser.add_argument(
        "--max-redraws",
        type=int,
        default=Visibility.max_redraws,
        metavar="N",
        help="draws of a sample's pose noise after the first (default: "
        "%(default)s); then the draw that shows its concepts best is kept",
    )
    parser.add_argument(
        "--per-bag",
        type=int,
        default=SAMPLES_PER_BAG,
        metavar="N",
        help="samples per bag file (default: %(default)s)",
    )
    parser.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a simulator setting, e.g. camera.shadows=true (YAML value)",
    )
    parser.add_argument(
        "--metrics",
        type=Path,
        default=Path("results/metrics.csv"),
        help="the name,value,unit CSV to update (default: %(default)s)",
    )
    parser.add_argument(
        "--resume",
        action="store_true",
        help="keep the whole bags of an interrupted run with the same options "
        "in OUT and render only the others",
    )
    parser.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDRESS",
        help="render on the workers of a Dask scheduler, e.g. tcp://host:8786, or 'local' "
        "for a local Dask cluster of --jobs workers (docs/sweeps.md); the bags are the same",
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    return parser


def options_of(argv: Sequence[str]) -> tuple[GenerationOptions, argparse.Namespace]:
    """The generation options of a command line (`UsageError` if it has bad values)."""
    argv = list(argv)
    args = parser().parse_args(argv)
    noise = _overrides(args.noise, "--noise")
    if args.variant is not None:  # its options first; the command line's noise wins
        noise = {
            **_overrides(parser().parse_args(VARIANTS[args.variant]).noise, "--noise"),
            **noise,
        }
        args = parser().parse_args([*VARIANTS[args.variant], *argv])
    out = args.out or Path(
        "data/" + ("dataset" if args.variant is None else f"dataset_{args.variant}")
    )
    training_limit = args.limit if args.training_limit is None else args.training_limit
    if (
        args.jobs < 1
        or args.per_bag < 1
        or any(limit is not None and limit < 0 for limit in (args.limit, training_limit))
    ):
        raise UsageError("--jobs and --per-bag must be >= 1, --limit and --training-limit >= 0")
    try:
        pose_noise = PoseNoise.from_settings(noise)
    except (TypeError, ValueError) as error:
        raise UsageError(f"--noise: {error}") from None
    try:
        visibility = Visibility(args.min_visible_pixels, args.max_redraws)
    except ValueError as error:
        raise UsageError(f"--min-visible-pixels / --max-redraws: {error}") from None
    options = GenerationOptions(
        out,
        args.seed,
        args.jobs,
        args.limit,
        training_limit,
        args.per_bag,
        _overrides(args.set, "--set", SimConfig),
        args.resume,
        pose_noise,
        tuple(args.entrances),
        visibility,
        args.scheduler,
    )
    return options, args


class UsageError(ValueError):
    """A command line option with a bad value."""


def is_current(argv: Sequence[str] = ()) -> bool:
    """Whether the folder of the command line holds a whole dataset made with its options
    (`rs_exp.dataset.generate.is_current`)."""
    return generate_is_current(options_of(argv)[0])


@entry_point("generate_dataset", DatasetError, WorkerDiedError)
def main(argv: Sequence[str] | None = None) -> int:
    options, args = options_of(sys.argv[1:] if argv is None else argv)
    out = options.out
    total = sum(len(plan.samples) for plan in plan_bags(options))
    with tqdm(total=total, unit="sample", disable=args.no_progress) as bar:
        result = generate(options, bar.update)
        bar.update(total - bar.n)
    prefix = "dataset" if args.variant is None else f"dataset_{args.variant}"
    update_metrics(args.metrics, metrics(result, prefix))
    print(
        f"{result.samples} samples in {len(result.index.bags)} bags, "
        f"{result.size_bytes / 1e6:.1f} MB, {result.seconds:.1f} s "
        f"({result.samples / result.seconds:.2f} frames/s) -> {out}"
    )
    return 0


def metrics(result: GenerationResult, prefix: str = "dataset") -> list[tuple[str, object, str]]:
    """The ``dataset.*`` rows of the metrics file (``<prefix>.*``)."""
    entries = result.index.entries
    kinds = [entry.kind for entry in entries]
    least = int(result.index.generator.get("visibility", {}).get("min_pixels", 0))
    return [
        (f"{prefix}.failure_situations", kinds.count(SampleKind.FAILURE), "samples"),
        (f"{prefix}.training_samples", kinds.count(SampleKind.TRAINING), "samples"),
        (f"{prefix}.size_bytes", result.size_bytes, "bytes"),
        (f"{prefix}.generation_s", f"{result.seconds:.1f}", "s"),
        (f"{prefix}.frames_per_s", f"{result.samples / result.seconds:.2f}", "frames/s"),
        (f"{prefix}.redrawn_samples", sum(e.truth.redraws > 0 for e in entries), "samples"),
        (f"{prefix}.redraws", sum(e.truth.redraws for e in entries), "draws"),
        (
            f"{prefix}.concepts_below_min_pixels",
            sum(c.pixels < least for e in entries for c in e.truth.placed),
            "concepts",
        ),
    ]


def _overrides(items: Sequence[str], option: str, schema: type | None = None) -> dict[str, Any]:
    """The KEY=VALUE items of a repeatable option (`UsageError` if one is malformed)."""
    try:
        return parse_overrides(items, schema, option)
    except ConfigError as error:
        raise UsageError(str(error)) from None
