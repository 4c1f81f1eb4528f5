"""``rosrun rs_exp sweep GRID.yaml``: learning curves over a grid of methods, parameters,
scenarios and seeds, written to ``results/sweeps/<name>/`` (docs/sweeps.md).

    rosrun rs_exp sweep rs_exp/sweeps/epsilon.yaml                # a local Dask cluster
    rosrun rs_exp sweep grid.yaml --scheduler tcp://host:8786     # the workers of a scheduler
    rosrun rs_exp sweep grid.yaml --serial                        # in this process

Finished cells are stored one file each (``cells/``); running the same grid again runs only
the missing ones. A cell's curve is the same, bit for bit, on every engine.
"""

from __future__ import annotations

import sys
from argparse import RawDescriptionHelpFormatter
from collections.abc import Sequence
from pathlib import Path

from rs_exp.cluster import engine_of
from rs_util.cli import ArgumentParser, entry_point, positive_int

from .grid import GridError, load_grid
from .run import run_sweep


def parser() -> ArgumentParser:
    parser = ArgumentParser(
        prog="sweep",
        description=__doc__.split("\n\n")[0],
        epilog=__doc__.split("\n\n", 1)[1],
        formatter_class=RawDescriptionHelpFormatter,
    )
    parser.add_argument("grid", type=Path, help="the grid file (YAML)")
    parser.add_argument(
        "--out", type=Path, default=Path("results/sweeps"), help="folder of the sweeps' folders"
    )
    parser.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDRESS",
        help="a Dask scheduler, e.g. tcp://host:8786 (default: a local cluster of the cores)",
    )
    parser.add_argument(
        "--workers",
        type=positive_int,
        default=None,
        help="worker processes of the local cluster (default: the cores)",
    )
    parser.add_argument("--serial", action="store_true", help="run the cells in this process")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    return parser


@entry_point("sweep", GridError)
def main(argv: Sequence[str] | None = None) -> int:
    args = parser().parse_args(argv)
    grid = load_grid(args.grid)
    result = run_sweep(
        grid,
        args.out,
        engine_of(args.scheduler, args.serial),
        args.scheduler,
        args.workers,
        progress=not args.no_progress,
    )
    print(
        f"{len(result.rows)} cells ({result.ran} run, {result.reused} stored before) in "
        f"{result.seconds:.1f} s -> {result.table}"
    )
    for path in result.plots:
        print(f"plot: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
