"""Objects on real depth: the object stage scored on public labelled Kinect recordings.

The data is the modified Object Segmentation Database (mOSD, Richtsfeld et al., relabelled
by S. Alexandrov), organised 640 x 480 clouds with a label per point: 0 no depth, 1-9 the
supporting table, 20-29 the parts of the first object, 30-39 of the second, and so on; a
part is a geometrically connected piece of an object, which a model-free segmentation can
find (its README). 45 ``learn`` frames tune the settings, 66 ``test`` frames are reported.
It lives in PCL's data repository; fetch it once, outside the workspace (212 MB)::

    git clone --depth 1 --filter=blob:none --sparse https://github.com/PointCloudLibrary/data
    cd data && git sparse-checkout set segmentation/mOSD    # gives segmentation/mOSD/{learn,test}

Then::

    rosrun rs_exp real_depth_perception --data data/segmentation/mOSD [--split test]
    .venv/bin/python -m rs_exp.perception.real_depth --data ... --tune   # search on learn

Each ground-truth object part of at least ``--min-part-pixels`` pixels is scored against
the frame's perceived objects (a surface's ``object``; each surface alone under region
growing), on the grid the stride keeps: *found* when one object overlaps it with IoU >= 0.5;
else *under-segmented* when one object holds half of it or more (it is merged with the
table or with other objects); else *over-segmented* when objects hold half of it in pieces;
else *missed*. Time is what `segment` (cloud, normals, object stage, features) costs the
calling thread, the core's only one: its CPU time, median over the split, which a loaded
machine does not inflate as it does the wall clock (also reported).
"""

from __future__ import annotations

import dataclasses
import itertools
import os
import re
import time
from collections.abc import Iterable, Sequence
from pathlib import Path

import numpy as np

from rs_exp.results_io import update_metrics
from rs_symbol_grounding.config import PerceptionConfig, load_config
from rs_symbol_grounding.perception import Surface, segment
from rs_symbol_grounding.recordings import (
    LabelledFrame,
    UnorganisedCloudError,
    load_labelled_frame,
)
from rs_util.cli import ArgumentParser, entry_point, positive_int
from rs_util.files import package_path

PROFILE = ("rs_symbol_grounding", "config", "kinect.yaml")
"""The camera profile evaluated by default: a Kinect's (`rs_util.files.package_path`)."""
SPLITS = ("learn", "test")
TABLE_LABELS = range(1, 10)
FIRST_OBJECT_LABEL = 20
IOU_FOUND = 0.5


@dataclasses.dataclass
class Score:
    """Counts over ground-truth object parts, and the time of each frame."""

    parts: int = 0
    found: int = 0
    under_table: int = 0
    under_objects: int = 0
    over: int = 0
    missed: int = 0
    ms: list[float] = dataclasses.field(default_factory=list)
    """CPU milliseconds of each frame on the thread that perceived it: one core's work,
    whatever else the machine runs (the wall clock, `wall_ms`, waits for the core too)."""
    wall_ms: list[float] = dataclasses.field(default_factory=list)

    @property
    def recall(self) -> float:
        return self.found / max(1, self.parts)

    @property
    def under(self) -> float:
        return (self.under_table + self.under_objects) / max(1, self.parts)

    @property
    def over_share(self) -> float:
        return self.over / max(1, self.parts)

    @property
    def median_ms(self) -> float:
        return float(np.median(self.ms)) if self.ms else float("nan")

    def add(self, other: Score) -> None:
        for field in ("parts", "found", "under_table", "under_objects", "over", "missed"):
            setattr(self, field, getattr(self, field) + getattr(other, field))
        self.ms += other.ms
        self.wall_ms += other.wall_ms


def frame_paths(data: str | os.PathLike, split: str) -> list[Path]:
    """The split's PCD files in their numbered order (learn0, learn1, ..., learn10, ...)."""
    folder = Path(data) / split
    paths = sorted(folder.glob(f"{split}*.pcd"), key=lambda p: int(re.sub(r"\D", "", p.stem)))
    if not paths:
        raise ValueError(
            f"{folder}: no {split}*.pcd files (the mOSD folder of PCL's data repository; "
            "see `python -m rs_exp.perception.real_depth --help`)"
        )
    return paths


def load_split(
    data: str | os.PathLike, split: str, count: int | None = None
) -> tuple[list[LabelledFrame], list[str]]:
    """The split's organised frames (the first ``count``), and the names of those that are
    not organised (mOSD's test43, test56 and test58 are stored unorganised: no camera's
    image, so not a frame perception can take)."""
    frames, skipped = [], []
    for path in frame_paths(data, split)[:count]:
        try:
            frames.append(load_labelled_frame(path))
        except UnorganisedCloudError:
            skipped.append(path.stem)
    return frames, skipped


def perceived_objects(surfaces: Sequence[Surface], shape: tuple[int, ...]) -> np.ndarray:
    """An H x W map: 0 for no object, k + 1 for the k-th perceived object (a surface's
    ``object``; each surface its own object when it has none)."""
    image = np.zeros(shape[0] * shape[1], dtype=np.int64)
    ids: dict[int, int] = {}
    for index, surface in enumerate(surfaces):
        key = surface.object if surface.object >= 0 else -1 - index
        image[surface.pixels] = ids.setdefault(key, len(ids) + 1)
    return image.reshape(shape)


def score_frame(
    objects: np.ndarray, labels: np.ndarray, stride: int, min_part_pixels: int
) -> Score:
    """The counts of one frame, on the grid of every stride-th row and column."""
    objects = objects[::stride, ::stride].ravel()
    truth = labels[::stride, ::stride].ravel().astype(np.int64)
    truth[(truth > 0) & (truth < FIRST_OBJECT_LABEL)] = 1  # the table's pieces are one
    n_objects, n_truth = int(objects.max()) + 1, int(truth.max()) + 1
    overlap = np.bincount(objects * n_truth + truth, minlength=n_objects * n_truth)
    overlap = overlap.reshape(n_objects, n_truth)
    object_size = overlap.sum(axis=1)
    part_size = overlap.sum(axis=0)
    score = Score()
    least = max(1, min_part_pixels // (stride * stride))
    for label in range(FIRST_OBJECT_LABEL, n_truth):
        if part_size[label] < least:
            continue
        score.parts += 1
        inside = overlap[1:, label]  # by each perceived object (0 is none)
        iou = inside / (object_size[1:] + part_size[label] - inside)
        best = int(np.argmax(inside)) + 1 if inside.size else 0
        if inside.size and iou.max() >= IOU_FOUND:
            score.found += 1
        elif best and inside[best - 1] * 2 >= part_size[label]:
            others = overlap[best].copy()
            others[[0, label]] = 0
            if others[1] >= others[FIRST_OBJECT_LABEL:].sum():
                score.under_table += 1
            else:
                score.under_objects += 1
        elif inside.sum() * 2 >= part_size[label]:
            score.over += 1
        else:
            score.missed += 1
    return score


def evaluate(
    frames: Iterable[LabelledFrame], config: PerceptionConfig, min_part_pixels: int = 500
) -> Score:
    """Perceive every frame with ``config`` and score it."""
    total = Score()
    for frame in frames:
        start, cpu = time.perf_counter(), time.thread_time()
        surfaces = segment(frame.depth, frame.rgb, frame.intrinsics, config)
        cpu_ms = (time.thread_time() - cpu) * 1e3
        wall_ms = (time.perf_counter() - start) * 1e3
        objects = perceived_objects(surfaces, frame.depth.shape)
        score = score_frame(objects, frame.labels, config.filter.stride, min_part_pixels)
        score.ms.append(cpu_ms)
        score.wall_ms.append(wall_ms)
        total.add(score)
    return total


TUNING_GRID: dict[str, tuple[object, ...]] = {
    "objects.concave_deg": (2.0, 3.0, 5.0),
    "objects.cluster_distance": (0.01, 0.012),
    "objects.support_margin": (0.005, 0.01),
    "objects.surface_concave_deg": (10.0, 180.0),
}
"""The settings `tune` searches, on the learn split alone."""


def tune(frames: Sequence[LabelledFrame], base: PerceptionConfig, min_part_pixels: int) -> dict:
    """The grid point with the highest recall among those at most 5 % under-segmented
    (else the least under-segmented), and its score."""
    best: tuple[tuple[bool, float], dict, Score] | None = None
    for values in itertools.product(*TUNING_GRID.values()):
        overrides = dict(zip(TUNING_GRID, values, strict=True))
        config = load_config(overrides=overrides | _as_overrides(base, TUNING_GRID))
        score = evaluate(frames, config, min_part_pixels)
        key = (score.under <= 0.05, score.recall if score.under <= 0.05 else -score.under)
        print(f"  {overrides}: {_line(score)}")
        if best is None or key > best[0]:
            best = (key, overrides, score)
    assert best is not None
    return {"overrides": best[1], "score": best[2]}


def _as_overrides(config: PerceptionConfig, skip: Iterable[str]) -> dict[str, object]:
    """``config`` as dotted overrides, without the keys in ``skip``."""
    flat: dict[str, object] = {}
    for section in ("filter", "segmentation", "features", "objects", "templates"):
        for name, value in dataclasses.asdict(getattr(config, section)).items():
            key = f"{section}.{name}"
            if key not in skip:
                flat[key] = value.value if hasattr(value, "value") else value
    return flat


def _line(score: Score) -> str:
    return (
        f"parts {score.parts}, recall {score.recall:.3f}, under {score.under:.3f} "
        f"(table {score.under_table}, objects {score.under_objects}), over "
        f"{score.over_share:.3f}, missed {score.missed}, median {score.median_ms:.1f} CPU ms "
        f"({np.median(score.wall_ms):.1f} wall)"
    )


def metrics(score: Score, split: str) -> list[tuple[str, object, str]]:
    """The ``perception.real_*`` rows of metrics.csv."""
    return [
        ("perception.real_recall", round(score.recall, 4), f"mOSD {split}, IoU >= 0.5"),
        ("perception.real_under_segmentation", round(score.under, 4), "share of objects"),
        ("perception.real_over_segmentation", round(score.over_share, 4), "share of objects"),
        ("perception.real_ms_per_frame", round(score.median_ms, 2), "CPU ms, median, 640 x 480"),
        ("perception.real_wall_ms_per_frame", round(float(np.median(score.wall_ms)), 2), "ms"),
        ("perception.real_objects", score.parts, f"mOSD {split} object parts"),
    ]


def measure(
    data: str | os.PathLike,
    split: str = "test",
    config: str | os.PathLike | None = None,
    min_part_pixels: int = 500,
) -> list[tuple[str, object, str]]:
    """The `metrics` of the camera profile ``config`` on ``split``, its line printed."""
    frames, skipped = load_split(data, split)
    path = Path(config) if config is not None else package_path(*PROFILE)
    score = evaluate(frames, load_config(path), min_part_pixels)
    print(f"{split} ({_frames(frames, skipped)}, {path.name}): {_line(score)}", flush=True)
    return metrics(score, split) + [("perception.real_frames", len(frames), f"mOSD {split}")]


def _frames(frames: list[LabelledFrame], skipped: list[str]) -> str:
    text = f"{len(frames)} frames"
    return text + (f"; not organised, left out: {', '.join(skipped)}" if skipped else "")


@entry_point("real_depth_perception")
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="real_depth_perception", description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, required=True, help="the mOSD folder")
    parser.add_argument("--split", choices=SPLITS, default="test")
    parser.add_argument("--config", type=Path, default=None, help="camera profile (kinect.yaml)")
    parser.add_argument("--min-part-pixels", type=positive_int, default=500)
    parser.add_argument("--frames", type=positive_int, default=None, help="the first N only")
    parser.add_argument("--tune", action="store_true", help="search TUNING_GRID on learn")
    parser.add_argument("--results", type=Path, default=None, help="write metrics.csv here")
    args = parser.parse_args(argv)
    profile = args.config or package_path(*PROFILE)
    config = load_config(profile)
    split = "learn" if args.tune else args.split
    frames, skipped = load_split(args.data, split, args.frames)
    if args.tune:
        found = tune(frames, config, args.min_part_pixels)
        print(f"best on learn: {found['overrides']}: {_line(found['score'])}")
        return 0
    score = evaluate(frames, config, args.min_part_pixels)
    print(f"{split} ({_frames(frames, skipped)}, {profile.name}): {_line(score)}")
    if args.results is not None:
        rows = metrics(score, split) + [("perception.real_frames", len(frames), f"mOSD {split}")]
        update_metrics(args.results / "metrics.csv", rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
