"""Sweeps: a grid of methods x parameters x scenarios x seeds run as learning curves, on
this process, a local Dask cluster or any Dask scheduler, resumable cell by cell
(docs/sweeps.md)."""

from .cells import Cell, grid_cells, load_cell, run_cell
from .grid import Grid, GridError, load_grid
from .run import SweepResult, run_sweep

__all__ = [
    "Cell",
    "Grid",
    "GridError",
    "SweepResult",
    "grid_cells",
    "load_cell",
    "load_grid",
    "run_cell",
    "run_sweep",
]
