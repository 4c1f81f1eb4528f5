"""Learning-curve figures drawn like the thesis's (x: attempts, y: mean performance 0-1)."""

from __future__ import annotations

import os
from collections.abc import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402

from rs_exp.curve import Curve  # noqa: E402
from rs_util.atomic_files import atomic_output  # noqa: E402


def plot_panel(axes: Axes, curves: Sequence[Curve], title: str = "") -> None:
    """One panel: a mean line with a shaded 95% band per method."""
    for curve in curves:
        interval = curve.interval()
        attempts = range(1, curve.attempts + 1)
        (line,) = axes.plot(attempts, interval.mean, linewidth=1.2, label=curve.method)
        axes.fill_between(
            attempts, interval.low, interval.high, color=line.get_color(), alpha=0.25, linewidth=0
        )
    axes.set_xlim(1, max(c.attempts for c in curves))
    axes.set_ylim(0.0, 1.02)
    axes.set_xlabel("attempts")
    axes.set_ylabel("mean performance")
    axes.set_title(title)
    axes.grid(alpha=0.3)
    axes.legend(loc="lower right", fontsize="small")


def save_figure(
    panels: Sequence[tuple[str, Sequence[Curve]]], path: str | os.PathLike, title: str = ""
) -> None:
    """A row of panels, one per ``(title, curves)``, written to ``path``."""
    figure, axes = plt.subplots(1, len(panels), figsize=(5.0 * len(panels), 4.0), squeeze=False)
    for ax, (panel_title, curves) in zip(axes[0], panels, strict=True):
        plot_panel(ax, curves, panel_title)
    if title:
        figure.suptitle(title)
    figure.tight_layout()
    with atomic_output(path, "wb") as stream:
        figure.savefig(stream, dpi=110, format="png")
    plt.close(figure)
