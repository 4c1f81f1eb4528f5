"""Run a sweep: the cells not stored yet go to the engine (`rs_exp.cluster`), each stored as
it finishes; then the table and the plots are written from every stored cell."""

from __future__ import annotations

import dataclasses
import time
from pathlib import Path

from tqdm import tqdm

from rs_exp.cluster import Engine, run_tasks

from .cells import grid_cells, load_cell, run_cell, save_cell
from .grid import Grid
from .plots import save_plots
from .table import TABLE_NAME, row, write_table


@dataclasses.dataclass(frozen=True)
class SweepResult:
    folder: Path
    rows: list[dict[str, str]]
    ran: int
    """Cells run now."""
    reused: int
    """Cells found stored from an earlier run."""
    seconds: float
    plots: list[Path]

    @property
    def table(self) -> Path:
        return self.folder / TABLE_NAME


def run_sweep(
    grid: Grid,
    out: Path = Path("results/sweeps"),
    engine: Engine = Engine.LOCAL_CLUSTER,
    scheduler: str | None = None,
    workers: int | None = None,
    progress: bool = True,
) -> SweepResult:
    """Complete the sweep ``grid`` in ``out/<name>`` (stored cells are not run again)."""
    start = time.perf_counter()
    folder = Path(out) / grid.name
    cells = list(dict.fromkeys(grid_cells(grid)))
    performance = {i: load_cell(folder, cell) for i, cell in enumerate(cells)}
    todo = [i for i, stored in performance.items() if stored is None]
    with tqdm(
        total=len(cells), initial=len(cells) - len(todo), unit="cell", disable=not progress
    ) as bar:
        finished = run_tasks(
            run_cell,
            [cells[i] for i in todo],
            [f"sweep-cell-{cells[i].key}" for i in todo],
            engine,
            scheduler,
            workers,
        )
        for position, result in finished:
            index = todo[position]
            save_cell(folder, cells[index], result)
            performance[index] = result
            bar.update(1)
    done = {i: stored for i, stored in performance.items() if stored is not None}
    assert len(done) == len(cells), "every cell was stored or has run"
    rows = [row(grid, cell, done[i]) for i, cell in enumerate(cells)]
    write_table(folder / TABLE_NAME, grid, rows)
    plots = save_plots(folder, grid.swept, rows)
    return SweepResult(
        folder, rows, len(todo), len(cells) - len(todo), time.perf_counter() - start, plots
    )
