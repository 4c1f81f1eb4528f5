#!/usr/bin/python3
"""Time one decision of the induced symbolic recoverer (``symbolic/induced``).

As ``tools/benchmark_symbolic.py`` (its random scenes and timing): N stored experiences,
then ``choose`` timed on further random scenes; the target is a median of at most 1 ms
with 10,000 experiences. Learning is timed too: it regrows the tree every 4-16
experiences, so its median is one count and its 95th percentile a regrowth.
"""

from __future__ import annotations

import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

from benchmark_symbolic import time_recoverer  # noqa: E402
from rs_behavior_recovery.methods import method_config  # noqa: E402
from rs_util.cli import ArgumentParser, entry_point, non_negative_int, positive_int  # noqa: E402


@entry_point("benchmark_induced")
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="benchmark_induced", description=__doc__.splitlines()[0])
    parser.add_argument("--experiences", type=positive_int, default=10_000)
    parser.add_argument("--decisions", type=positive_int, default=2_000)
    parser.add_argument("--seed", type=non_negative_int, default=0)
    parser.add_argument(
        "--preset", default="induced", help="of the symbolic recoverer (induced_averaged)"
    )
    args = parser.parse_args(argv)
    name = f"symbolic.{args.preset}"
    median = time_recoverer(name, method_config(f"symbolic/{args.preset}"), args)
    print(f"{name}.decision_ms,{median:.3f},ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
