"""Runs x attempts x curves checked against memory before anything is allocated.

A curve keeps a 0/1 performance cell per run and attempt, and every worker draws a block
of failures (several integer arrays of :data:`~rs_exp.runner.BLOCK_RUNS` x attempts) at a
time. :func:`check_memory` adds these up with Python integers (no overflow, whatever the
numbers) and refuses, naming the fields, what would not fit in ``max_bytes`` (default: the
memory the system has available now).
"""

from __future__ import annotations

import os
from collections.abc import Sequence

from rs_util.cli import InputError

CELL_BYTES = 2
"""Bytes per run and attempt a finished curve holds (its performance, once concatenated)."""
BLOCK_CELL_BYTES = 96
"""Bytes per run and attempt of a block being played (drawn failures, states, masks)."""


class MemoryBudgetError(InputError):
    """The curves asked for need more memory than there is."""


def available_memory() -> int:
    """Bytes of memory available to a new allocation now (``MemAvailable``), else all RAM."""
    try:
        with open("/proc/meminfo", encoding="ascii") as stream:
            for line in stream:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def needed_bytes(curves: Sequence[tuple[int, int]], block_runs: int, jobs: int) -> int:
    """Bytes to run ``curves`` (runs, attempts each) with ``jobs`` blocks in flight."""
    kept = sum(runs * attempts for runs, attempts in curves) * CELL_BYTES
    longest = max((attempts for _runs, attempts in curves), default=0)
    return kept + jobs * min(block_runs, max(r for r, _a in curves)) * longest * BLOCK_CELL_BYTES


def check_memory(
    curves: Sequence[tuple[int, int]],
    block_runs: int,
    jobs: int,
    max_bytes: int | None = None,
) -> None:
    """`MemoryBudgetError` if ``curves`` (runs, attempts each) need more than ``max_bytes``."""
    limit = available_memory() if max_bytes is None else max_bytes
    need = needed_bytes(curves, block_runs, jobs)
    if need > limit:
        runs = sorted({r for r, _a in curves})
        attempts = sorted({a for _r, a in curves})
        raise MemoryBudgetError(
            f"{_list(runs)} runs x {_list(attempts)} attempts x {len(curves)} curves need "
            f"{_size(need)}, more than the {_size(limit)} of memory allowed (max_memory): "
            "lower --runs or --attempts (or the scenario's 'attempts')"
        )


def _list(values: list[int]) -> str:
    return "/".join(str(v) for v in values[:3]) + ("/..." if len(values) > 3 else "")


def _size(n_bytes: int) -> str:
    if n_bytes >= 1024**7:
        return "more than 1 ZiB"
    value = float(n_bytes)
    for unit in ("B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"):
        if value < 1024 or unit == "EiB":
            return f"{value:.1f} {unit}"
        value /= 1024
    return f"{n_bytes} B"
