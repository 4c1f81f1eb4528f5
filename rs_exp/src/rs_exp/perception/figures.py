"""Pictures of symbol perception: segments on the depth image (thesis figure 7.4 (c)) and the
confusion matrices of an evaluation (7.7).

    python -m rs_exp.perception.figures --dataset data/dataset \\
        --templates data/perception/templates.npz \\
        --evaluation data/perception/evaluation.json --out results/perception

writes ``segments_NNNN.png`` for a few failure situations spread over the dataset (the
surfaces of region growing coloured by the concept they match, each perceived concept
labelled, the perceived sentence beneath with the true one) and ``confusion.png``.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402

from rs_exp.dataset import Dataset  # noqa: E402
from rs_exp.perception.samples import reference_camera_pose  # noqa: E402
from rs_symbol_grounding.config import load_config  # noqa: E402
from rs_symbol_grounding.perception import FEATURE_NAMES, IntrinsicsLike  # noqa: E402
from rs_symbol_grounding.pipeline import SymbolPerception  # noqa: E402
from rs_util.cli import ArgumentParser, entry_point, positive_int  # noqa: E402
from rs_util.concepts import sentence_of  # noqa: E402
from rs_util.input_files import load_json  # noqa: E402

CLASS_COLOURS: dict[str | None, tuple[float, float, float]] = {
    "ball": (0.95, 0.35, 0.10),
    "box": (0.20, 0.55, 0.95),
    "person": (0.20, 0.80, 0.30),
}
"""The colour of the surfaces of each concept type; a surface that matches a type but no
perceived concept of it is drawn paler, background surfaces grey (a class of None)."""
BACKGROUND = (0.55, 0.55, 0.55)


def draw_segments(
    perception: SymbolPerception,
    rgb: np.ndarray,
    depth: np.ndarray,
    intrinsics: IntrinsicsLike,
    camera_pose: np.ndarray | None = None,
    truth: str | None = None,
    title: str = "",
) -> plt.Figure:
    """Figure 7.4 (c) for one frame: colour image, and the segments on the depth image
    labelled with the concepts perceived, the sentences beneath."""
    surfaces = perception.surfaces(rgb, depth, intrinsics, camera_pose)
    features = np.array([s.features for s in surfaces]).reshape(-1, len(FEATURE_NAMES))
    classes = perception.templates.surface_classes(features) if surfaces else []
    detections = perception.templates.classify(features) if surfaces else []
    height, width = depth.shape
    grey = np.nan_to_num(depth, nan=np.nanmax(depth) if np.isfinite(depth).any() else 1.0)
    grey = 1.0 - 0.7 * (grey - grey.min()) / max(float(np.ptp(grey)), 1e-6)
    image = np.repeat(grey[:, :, None], 3, axis=2)
    in_detection = {i for d in detections for i in d.surfaces}
    for i, (surface, kind) in enumerate(zip(surfaces, classes, strict=True)):
        colour: np.ndarray = np.array(CLASS_COLOURS.get(kind, BACKGROUND))
        if kind is not None and i not in in_detection:
            colour = 0.5 * colour + 0.5
        rows, cols = np.divmod(surface.pixels, width)
        image[rows, cols] = 0.2 * image[rows, cols] + 0.8 * colour
    figure, (left, right) = plt.subplots(1, 2, figsize=(11, 4.6))
    left.imshow(rgb)
    left.set_title("colour image")
    right.imshow(image)
    right.set_title(f"{len(surfaces)} surfaces, {len(detections)} concepts")
    for detection in detections:
        pixels = np.concatenate([surfaces[i].pixels for i in detection.surfaces])
        rows, cols = np.divmod(pixels, width)
        c = detection.concept
        where = (float(np.median(cols)), float(np.percentile(rows, 25)))  # inside the concept
        right.annotate(
            f"{c.colour} {c.type}\n{c.distance}, {c.location}",
            where,
            ha="center",
            va="center",
            fontsize=8,
            bbox=dict(boxstyle="round", fc="white", alpha=0.8),
        )
    for axis in (left, right):
        axis.set_xticks([])
        axis.set_yticks([])
    perceived = sorted(d.concept for d in detections)
    lines = [f"perceived: {sentence_of(perceived)}"]
    if truth is not None:
        lines.append(f"truth: {truth}")
    figure.text(0.5, 0.02, "\n".join(lines), ha="center", va="bottom", fontsize=10)
    if title:
        figure.suptitle(title)
    figure.subplots_adjust(left=0.02, right=0.98, top=0.88, bottom=0.16, wspace=0.04)
    return figure


def draw_confusion(evaluation: dict[str, Any]) -> plt.Figure:
    """Per concept type its presence matrix, per property its value matrix (7.7), from
    `dataset_run`'s evaluation.json."""
    concepts = evaluation["concept_confusion"]
    properties = evaluation["property_confusion"]
    panels = len(concepts) + len(properties)
    figure, axes = plt.subplots(1, panels, figsize=(3.2 * panels, 3.6))
    for axis, (kind, data) in zip(axes, sorted(concepts.items()), strict=False):
        _matrix(
            axis,
            np.array(data["rows_truth_absent_present"]),
            ["absent", "present"],
            ["absent", "present"],
            kind,
        )
    for axis, (name, rows) in zip(axes[len(concepts) :], sorted(properties.items()), strict=True):
        values = sorted({r["truth"] for r in rows} | {r["predicted"] for r in rows})
        counts = np.zeros((len(values), len(values)), dtype=int)
        for r in rows:
            counts[values.index(r["truth"]), values.index(r["predicted"])] += r["count"]
        _matrix(axis, counts, values, values, name)
    figure.suptitle(
        f"exact match {evaluation['exact_match']:.3f} "
        f"({evaluation['exact']}/{evaluation['samples']}); rows: truth, "
        "columns: perceived"
    )
    figure.tight_layout()
    return figure


def _matrix(
    axis: Axes, counts: np.ndarray, rows: list[str], columns: list[str], title: str
) -> None:
    shares = counts / np.maximum(counts.sum(axis=1, keepdims=True), 1)
    axis.imshow(shares, cmap="Blues", vmin=0.0, vmax=1.0)
    for (i, j), n in np.ndenumerate(counts):
        axis.text(
            j,
            i,
            str(n),
            ha="center",
            va="center",
            fontsize=8,
            color="white" if shares[i, j] > 0.6 else "black",
        )
    axis.set_xticks(range(len(columns)), columns, rotation=45, ha="right", fontsize=8)
    axis.set_yticks(range(len(rows)), rows, fontsize=8)
    axis.set_title(title)


def example_positions(count: int, total: int) -> list[int]:
    """`count` failure positions spread evenly over the dataset's `total`."""
    return sorted({int(round(p)) for p in np.linspace(0, total - 1, count)})


@entry_point("perception_figures")
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="perception_figures", description=__doc__.splitlines()[0])
    parser.add_argument("--dataset", type=Path, default=Path("data/dataset"))
    parser.add_argument("--templates", type=Path, default=Path("data/perception/templates.npz"))
    parser.add_argument("--evaluation", type=Path, default=Path("data/perception/evaluation.json"))
    parser.add_argument(
        "--config",
        type=Path,
        default=None,
        help="the perception settings the templates were trained with",
    )
    parser.add_argument("--out", type=Path, default=Path("results/perception"))
    parser.add_argument("--examples", type=positive_int, default=6)
    args = parser.parse_args(argv)
    perception = SymbolPerception.load(args.templates, load_config(args.config))
    args.out.mkdir(parents=True, exist_ok=True)
    written = []
    with Dataset.open(args.dataset, verify=False) as dataset:
        failures = dataset.failures()
        for n in example_positions(args.examples, len(failures)):
            sample = dataset.sample(failures[n])
            truth = sample.ground_truth
            figure = draw_segments(
                perception,
                sample.rgb,
                sample.depth,
                sample.info,
                reference_camera_pose(truth),
                truth.sentence,
                f"failure situation {truth.index} ({truth.place} entrance)",
            )
            written.append(_save(figure, args.out / f"segments_{truth.index:04d}.png"))
    if args.evaluation.is_file():
        evaluation = load_json(args.evaluation)
        written.append(_save(draw_confusion(evaluation), args.out / "confusion.png"))
    print(f"perception figures: {len(written)} in {args.out}")
    return 0


def _save(figure: plt.Figure, path: Path) -> Path:
    partial = path.with_name(path.stem + ".partial.png")
    figure.savefig(partial, dpi=90)
    plt.close(figure)
    os.replace(partial, path)
    return path


if __name__ == "__main__":
    raise SystemExit(main())
