"""The thesis figures to reproduce, as data: scenarios x methods, and what the thesis says.

A new figure is one more :class:`FigureSpec` in :data:`FIGURES`; the runner, the plots,
``summary.csv`` and ``REPORT.md`` all follow from it.
"""

from __future__ import annotations

import dataclasses

from rs_exp.methods import Method


@dataclasses.dataclass(frozen=True)
class Claim:
    """What the thesis reports for one curve (SPEC 10), and the range that agrees with it."""

    scenario: str
    method: str
    thesis: str
    """The thesis's statement, shown beside the measured final mean."""
    low: float = 0.0
    high: float = 1.0
    """Final means within ``[low, high]`` count as agreeing."""

    def agrees(self, final_mean: float) -> bool:
        return self.low <= final_mean <= self.high


@dataclasses.dataclass(frozen=True)
class FigureSpec:
    """One figure: a panel per scenario, a curve per method."""

    key: str
    """Name in files and ``summary.csv``, e.g. ``fig4.1``."""
    title: str
    scenarios: tuple[str, ...]
    methods: tuple[Method, ...]
    claims: tuple[Claim, ...] = ()
    reference: str = ""
    """Method the others are compared with by Welch's t-test (SPEC 4)."""
    note: str = ""
    """Markdown shown under the figure in the report."""


def _ground_truth(*presets: str) -> tuple[Method, ...]:
    return tuple(Method("ground_truth", preset) for preset in presets)


FIG_4_1 = FigureSpec(
    key="fig4.1",
    title="Figure 4.1: ground-truth recovery, exploration schemes",
    scenarios=("scenario1", "scenario2", "scenario3"),
    methods=_ground_truth("naive25", "naive100", "egreedy", "ie"),
    reference="ground_truth/egreedy",
    claims=(
        Claim("scenario1", "ground_truth/naive25", "> 0.8 (all schemes)", 0.8),
        Claim("scenario1", "ground_truth/naive100", "> 0.8 (all schemes)", 0.8),
        Claim("scenario1", "ground_truth/egreedy", "> 0.8, stays below 1.0", 0.8, 0.99),
        Claim("scenario1", "ground_truth/ie", "reaches 1.0", 0.97),
        Claim("scenario3", "ground_truth/egreedy", "≈ 0.315 (table 8.1)", 0.2, 0.45),
    ),
    note=("Thesis 4.5: all schemes exceed 0.8 in scenario 1, IE reaches 1.0, ε-greedy stays "
          "below 1.0 (5% random choices); scenarios 2 and 3 are much harder (more states). "
          "Thesis 4.6 calls IE the best scheme overall: compare the scenario 3 rows, where "
          "each new full-scene state costs IE two tries of every solution."),
)

NAIVE_LEARNING = FigureSpec(
    key="naive-learning",
    title="Naive: learning on while exploiting vs. frozen after training (scenario 1)",
    scenarios=("scenario1",),
    methods=_ground_truth("naive25", "naive25,keep_learning=false", "naive100",
                          "naive100,keep_learning=false"),
    reference="ground_truth/naive25",
    note=("After its N random attempts the Naive scheme only exploits (SPEC 5); by default "
          "it keeps updating the means of what it exploits. `keep_learning=false` freezes "
          "them after training, the strictest reading of the thesis: with N = 25 that "
          "leaves the best solution untried in about one state in five."),
)

FIGURES: tuple[FigureSpec, ...] = (FIG_4_1, NAIVE_LEARNING)
"""Every figure ``reproduce`` knows, in report order."""


def figure(key: str) -> FigureSpec:
    """The figure called ``key``."""
    for spec in FIGURES:
        if spec.key == key:
            return spec
    raise ValueError(f"unknown figure {key!r} (known: {', '.join(f.key for f in FIGURES)})")
