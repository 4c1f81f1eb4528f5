"""The dissimilarity graph of one failure, as thesis figure 5.2.

All experience in order of dissimilarity to the failure (left axis, a line), the score
of each experience as a marker per solution (right axis; failures score 0, at the very
bottom), and the two cut-offs of 5.4 as vertical lines: the decision uses the
experiences left of the leftmost one. From the command line::

    python -m rs_behavior_recovery.non_symbolic.plot experience.npz --query 17 --out fig.png

``experience.npz`` is what :meth:`ExperienceMemory.save` writes (``features``,
``actions``, ``rewards``); ``--query`` is a stored experience whose failure is drawn
(it is left out of the experience), or ``--features query.npy`` a feature vector.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from rs_behavior_recovery.non_symbolic.config import load_non_symbolic_config
from rs_behavior_recovery.non_symbolic.memory import ExperienceMemory
from rs_behavior_recovery.non_symbolic.selection import (
    Cutoffs,
    ExperienceSelector,
    SortedExperience,
)
from rs_behavior_recovery.solutions import SOLUTIONS
from rs_util.cli import ArgumentParser, InputError, entry_point, non_negative_int

if TYPE_CHECKING:
    from matplotlib.figure import Figure

MARKERS = ("D", "o", "*", "s", "^", "v", "P", "X")
"""Diamond, circle, star, square as in figure 5.2, then more for extra solutions."""


def dissimilarity_graph(
    experience: SortedExperience,
    cutoffs: Cutoffs,
    names: Sequence[str] | None = None,
    title: str = "",
) -> Figure:
    """A matplotlib figure of run 0 of ``experience`` (its whole ordering: ``L = N``)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(names) if names is not None else [s.value for s in SOLUTIONS]
    distance, action, reward = experience.distance[0], experience.action[0], experience.reward[0]
    rank = np.arange(1, distance.size + 1)
    figure, left = plt.subplots(figsize=(8, 5))
    left.plot(rank, distance, color="0.3", linewidth=1.2, label="dissimilarity")
    left.set_xlabel("training samples, ordered by dissimilarity")
    left.set_ylabel("dissimilarity (Euclidean)")
    right = left.twinx()
    for a in range(experience.n_actions):
        mask = action == a
        if mask.any():
            right.scatter(
                rank[mask],
                reward[mask],
                marker=MARKERS[a % len(MARKERS)],
                s=22,
                label=names[a].replace("_", " "),
                alpha=0.8,
            )
    right.set_ylabel("score (reward)")
    right.set_ylim(bottom=-0.005)
    for k, style, label in (
        (int(cutoffs.dissimilarity[0]), "--", "dissimilarity cut-off"),
        (int(cutoffs.score[0]), ":", "score cut-off"),
    ):
        left.axvline(k + 0.5, color="black", linestyle=style, label=f"{label} (k = {k})")
    handles = [h for axis in (left, right) for h in axis.get_legend_handles_labels()[0]]
    labels = [t for axis in (left, right) for t in axis.get_legend_handles_labels()[1]]
    left.legend(
        handles,
        labels,
        loc="upper center",
        bbox_to_anchor=(0.5, -0.14),
        ncol=4,
        fontsize=8,
        frameon=False,
    )
    left.set_title(title or f"k = {int(cutoffs.k[0])} of {distance.size} experiences")
    figure.tight_layout()
    return figure


def plot_dissimilarity(
    memory: ExperienceMemory,
    query: np.ndarray,
    path: str | os.PathLike,
    selector: ExperienceSelector | None = None,
    names: Sequence[str] | None = None,
    title: str = "",
) -> Cutoffs:
    """Draw the graph of the failure ``query`` against ``memory`` into ``path`` (PNG)."""
    import matplotlib.pyplot as plt

    selector = selector if selector is not None else ExperienceSelector()
    _, experience = memory.nearest(query, memory.n_)
    cutoffs = selector.cutoffs(experience)
    figure = dissimilarity_graph(experience, cutoffs, names, title)
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return cutoffs


@entry_point("python -m rs_behavior_recovery.non_symbolic.plot")
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(
        prog="python -m rs_behavior_recovery.non_symbolic.plot",
        description="The dissimilarity graph of figure 5.2.",
    )
    parser.add_argument("experience", help=".npz with features, actions, rewards")
    which = parser.add_mutually_exclusive_group(required=True)
    which.add_argument(
        "--query", type=non_negative_int, help="index of the stored experience to draw"
    )
    which.add_argument("--features", help=".npy with the failure's feature vector")
    parser.add_argument("--out", default="dissimilarity.png", help="PNG to write")
    parser.add_argument("--config", default=None, help="non_symbolic.yaml (window, ...)")
    args = parser.parse_args(argv)

    try:
        opened = np.load(args.experience)
    except (OSError, ValueError) as error:
        raise InputError(f"{args.experience}: not an .npz of experiences ({error})") from None
    with opened as data:
        missing = [name for name in ("features", "actions", "rewards") if name not in data]
        if missing:
            raise InputError(f"{args.experience}: no array '{missing[0]}' in the file")
        features, actions, rewards = data["features"], data["actions"], data["rewards"]
    if args.query is not None and args.query >= len(features):
        raise InputError(f"--query: {args.query} is not below the {len(features)} experiences")
    if args.query is not None:
        query = features[args.query]
        keep = np.arange(len(actions)) != args.query
        features, actions, rewards = features[keep], actions[keep], rewards[keep]
    else:
        query = np.load(args.features)
    memory = ExperienceMemory.from_arrays(features, actions, rewards, len(SOLUTIONS))
    selector = load_non_symbolic_config(args.config).selector()
    cutoffs = plot_dissimilarity(memory, query, args.out, selector)
    print(
        f"{args.out}: k = {int(cutoffs.k[0])} (dissimilarity cut-off "
        f"{int(cutoffs.dissimilarity[0])}, score cut-off {int(cutoffs.score[0])}) "
        f"of {memory.n_} experiences"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
