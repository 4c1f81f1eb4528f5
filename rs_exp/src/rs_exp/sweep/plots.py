"""The plots of a sweep, from its table: the final mean against each swept parameter
(``final_mean_vs_<parameter>.png``: a panel per scenario, a line per method, averaged over
seeds and the other parameters, bars the mean 95% interval), and for two swept parameters
a heatmap of the final mean (``heatmap_<a>_<b>.png``: a panel per method and scenario)."""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def save_plots(folder: Path, swept: Sequence[str], rows: Sequence[dict[str, str]]) -> list[Path]:
    """Write the plots of ``rows`` (``curves.csv`` rows) into ``folder``; their paths."""
    written = []
    for parameter in swept:
        path = folder / f"final_mean_vs_{_safe(parameter)}.png"
        _parameter_figure(parameter, rows, path)
        written.append(path)
    if len(swept) >= 2:
        path = folder / f"heatmap_{_safe(swept[0])}_{_safe(swept[1])}.png"
        if _heatmap(swept[0], swept[1], rows, path):
            written.append(path)
    return written


def _parameter_figure(parameter: str, rows: Sequence[dict[str, str]], path: Path) -> None:
    scenarios = list(dict.fromkeys(row["scenario"] for row in rows))
    figure, axes = plt.subplots(
        1, len(scenarios), figsize=(5.0 * len(scenarios), 4.0), squeeze=False
    )
    for ax, scenario in zip(axes[0], scenarios, strict=True):
        lines: dict[str, dict[str, list[dict[str, str]]]] = defaultdict(lambda: defaultdict(list))
        for row in rows:
            if row["scenario"] == scenario and row[parameter] != "":
                lines[row["method"]][row[parameter]].append(row)
        for method, by_value in lines.items():
            labels = _ordered(list(by_value))
            x = _positions(labels)
            mean, low, high = (
                np.array([np.mean([float(r[c]) for r in by_value[v]]) for v in labels])
                for c in ("final_mean", "final_ci_low", "final_ci_high")
            )
            ax.errorbar(
                x, mean, yerr=[mean - low, high - mean], marker="o", capsize=3, label=method
            )
            if not _numeric(labels):
                ax.set_xticks(x, labels)
        ax.set_title(scenario)
        ax.set_xlabel(parameter)
        ax.set_ylabel("final mean (last 20 attempts)")
        ax.set_ylim(0.0, 1.02)
        ax.grid(alpha=0.3)
        ax.legend(loc="lower right", fontsize="small")
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def _heatmap(a: str, b: str, rows: Sequence[dict[str, str]], path: Path) -> bool:
    panels: dict[tuple[str, str], list[dict[str, str]]] = defaultdict(list)
    for row in rows:
        if row[a] != "" and row[b] != "":
            panels[(row["method"], row["scenario"])].append(row)
    if not panels:
        return False
    figure, axes = plt.subplots(1, len(panels), figsize=(4.5 * len(panels), 4.0), squeeze=False)
    for ax, ((method, scenario), cells) in zip(axes[0], panels.items(), strict=True):
        xs = _ordered(list(dict.fromkeys(r[a] for r in cells)))
        ys = _ordered(list(dict.fromkeys(r[b] for r in cells)))
        grid = np.full((len(ys), len(xs)), np.nan)
        for j, y in enumerate(ys):
            for i, x in enumerate(xs):
                found = [float(r["final_mean"]) for r in cells if r[a] == x and r[b] == y]
                if found:
                    grid[j, i] = np.mean(found)
        image = ax.imshow(grid, origin="lower", vmin=0.0, vmax=1.0, cmap="viridis")
        for j in range(len(ys)):
            for i in range(len(xs)):
                colour = "k" if grid[j, i] > 0.6 else "w"  # readable on viridis
                ax.text(i, j, f"{grid[j, i]:.2f}", ha="center", va="center", color=colour)
        ax.set_xticks(range(len(xs)), xs)
        ax.set_yticks(range(len(ys)), ys)
        ax.set_xlabel(a)
        ax.set_ylabel(b)
        ax.set_title(f"{method}\n{scenario}", fontsize="small")
    figure.colorbar(image, ax=axes[0].tolist(), label="final mean")
    figure.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(figure)
    return True


def _numeric(labels: Sequence[str]) -> bool:
    try:
        [float(label) for label in labels]
    except ValueError:
        return False
    return True


def _ordered(labels: list[str]) -> list[str]:
    return sorted(labels, key=float) if _numeric(labels) else labels


def _positions(labels: Sequence[str]) -> np.ndarray:
    if _numeric(labels):
        return np.array([float(label) for label in labels])
    return np.arange(len(labels), dtype=float)


def _safe(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_" else "-" for c in name)
