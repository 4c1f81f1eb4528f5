"""Where independent tasks run: in this process, on a local Dask cluster, or on any Dask
scheduler (``dask.distributed``).

The sweeps (`rs_exp.sweep`) and the dataset renderer (`rs_exp.dataset.generate`) hand
their tasks to :func:`run_tasks`; each result comes back to the caller, which stores it.
A task is a plain function of its item, importable on the worker (the worker runs the
stack's environment: ``source devel/setup.bash`` and the workspace's ``.venv/bin/python``,
see docs/sweeps.md), so its result does not depend on where it ran.

A worker that dies takes its running task with it; the scheduler gives that task to
another worker, so the caller sees every result once.
"""

from __future__ import annotations

import contextlib
import enum
import logging
from collections.abc import Callable, Iterator, Sequence
from typing import Any

LOCAL = "local"
"""The ``--scheduler`` value for a local cluster of this machine's cores."""


CONNECT_TIMEOUT = "20s"
"""How long to try to reach a scheduler (and its workers to reach each other)."""


class Engine(enum.Enum):
    """How tasks run."""

    SERIAL = "serial"
    """One after another in this process."""
    LOCAL_CLUSTER = "local_cluster"
    """A ``LocalCluster``: one single-threaded worker process per core."""
    SCHEDULER = "scheduler"
    """The workers of a running Dask scheduler (``tcp://host:port``)."""


def engine_of(scheduler: str | None, serial: bool = False) -> Engine:
    """The engine a command line asks for: ``--serial``, ``--scheduler ADDRESS`` (``local``:
    a local cluster) or, by default, a local cluster."""
    if serial:
        return Engine.SERIAL
    if scheduler in (None, LOCAL):
        return Engine.LOCAL_CLUSTER
    return Engine.SCHEDULER


@contextlib.contextmanager
def dask_client(scheduler: str | None, workers: int | None = None) -> Iterator[Any]:
    """A ``distributed.Client`` of the scheduler at ``scheduler``, or of a new local cluster
    of ``workers`` single-threaded processes (default: the cores) when it is None or
    ``local``; closed (the local cluster shut down) at the end."""
    import dask
    from distributed import Client, LocalCluster

    from rs_exp.runner import available_cores

    if scheduler not in (None, LOCAL):
        with (
            dask.config.set({"distributed.comm.timeouts.connect": CONNECT_TIMEOUT}),
            Client(scheduler, timeout=CONNECT_TIMEOUT) as client,
        ):
            yield client
        return
    with (
        LocalCluster(
            n_workers=workers or available_cores(),
            threads_per_worker=1,
            processes=True,
            dashboard_address=":0",
            silence_logs=logging.ERROR,
        ) as cluster,
        Client(cluster) as client,
    ):
        yield client


def run_tasks(
    function: Callable[[Any], Any],
    items: Sequence[Any],
    keys: Sequence[str],
    engine: Engine = Engine.SERIAL,
    scheduler: str | None = None,
    workers: int | None = None,
) -> Iterator[tuple[int, Any]]:
    """``(i, function(items[i]))`` for every item, as each finishes; ``keys`` name the
    tasks on the scheduler (unique, stable: the same key is the same task)."""
    if engine is Engine.SERIAL:
        for index, item in enumerate(items):
            yield index, function(item)
        return
    from distributed import as_completed

    with dask_client(None if engine is Engine.LOCAL_CLUSTER else scheduler, workers) as client:
        futures = [
            client.submit(function, item, key=key, pure=False)
            for item, key in zip(items, keys, strict=True)
        ]
        index_of = {future.key: i for i, future in enumerate(futures)}
        for future in as_completed(futures):
            yield index_of[future.key], future.result()
            future.release()
