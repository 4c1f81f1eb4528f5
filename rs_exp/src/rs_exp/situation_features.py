"""The non-symbolic features of every recorded failure situation (thesis 5.1, SPEC 6).

``rosrun rs_exp situation_features`` reads each failure snapshot of the dataset (colour and
depth of the top camera) and writes its 450-value feature vector, in situation order, to
``data/features/situation_features.npy``: what the non-symbolic recoverer's experiments
compare. The features are computed by the recoverer's own ``snapshot_features``, the code
the robot runs on its live camera images. ``--variant facing`` does the same for the dataset
variant ``data/dataset_facing``, into ``situation_features_facing.npy``; ``--features
hue_depth`` computes the heading-invariant feature set instead, into
``situation_features_hue_depth.npy`` (``--features hue_depth_doorway``: into
``situation_features_hue_depth_doorway.npy``).
"""

from __future__ import annotations

import multiprocessing
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from tqdm import tqdm

from rs_exp import workspace
from rs_exp.dataset.errors import DatasetError
from rs_util.cli import ArgumentParser, entry_point, positive_int

if TYPE_CHECKING:
    from rs_exp.dataset import Dataset

GRID450 = "grid450"
HUE_DEPTH = "hue_depth"
HUE_DEPTH_DOORWAY = "hue_depth_doorway"
OBJECTS = "objects"
KINDS = (GRID450, HUE_DEPTH, HUE_DEPTH_DOORWAY, OBJECTS)
"""The feature sets (``rs_behavior_recovery.non_symbolic.features.FeatureSet``)."""
_dataset: Dataset | None = None
_kind = GRID450


def _open(folder: str, kind: str = GRID450) -> None:
    global _dataset, _kind
    from rs_exp.dataset import Dataset

    _dataset = Dataset.open(folder, verify=False)
    _kind = kind


def _features(position: int) -> tuple[int, np.ndarray]:
    from rs_behavior_recovery.non_symbolic.features import (
        FeatureConfig,
        FeatureSet,
        snapshot_features,
    )

    assert _dataset is not None, "the dataset is opened when the process starts"
    sample = _dataset.sample(position)
    features = snapshot_features(sample.rgb, sample.depth, FeatureConfig(FeatureSet(_kind)))
    return sample.entry.index, features


def build(
    dataset_dir: Path, jobs: int | None = None, progress: bool = True, kind: str = GRID450
) -> np.ndarray:
    """``(n_failures, n_features)`` float32: row ``i`` is the snapshot of situation ``i``."""
    from rs_exp.dataset import Dataset

    positions = Dataset.open(dataset_dir, verify=False).failures()
    rows: dict[int, np.ndarray] = {}
    jobs = jobs or multiprocessing.cpu_count()
    context = multiprocessing.get_context("spawn")
    with context.Pool(jobs, initializer=_open, initargs=(str(dataset_dir), kind)) as pool:
        results = pool.imap_unordered(_features, positions, chunksize=16)
        for index, vector in tqdm(
            results, total=len(positions), desc="features", unit="snapshot", disable=not progress
        ):
            rows[index] = vector
    if sorted(rows) != list(range(len(rows))):
        raise ValueError(f"{dataset_dir}: failure situations are not numbered 0..{len(rows) - 1}")
    return np.stack([rows[i] for i in range(len(rows))]).astype(np.float32)


def is_current(
    dataset_dir: Path | None = None,
    out: Path | None = None,
    variant: str | None = None,
    kind: str = GRID450,
) -> bool:
    """Is the feature file newer than the dataset's index? (Defaults: the workspace's
    dataset, or its ``variant``, and its feature file of the feature set ``kind``.)"""
    dataset_dir = dataset_dir or workspace.dataset_dir(variant)
    out = out or workspace.situation_features_path(variant, kind)
    index = dataset_dir / "index.json"
    return out.is_file() and index.is_file() and out.stat().st_mtime >= index.stat().st_mtime


def ensure(
    dataset_dir: Path | None = None,
    out: Path | None = None,
    jobs: int | None = None,
    progress: bool = True,
    variant: str | None = None,
    kind: str = GRID450,
) -> Path:
    """The feature file, built unless it is newer than the dataset's index."""
    dataset_dir = dataset_dir or workspace.dataset_dir(variant)
    out = out or workspace.situation_features_path(variant, kind)
    if is_current(dataset_dir, out):
        return out
    features = build(dataset_dir, jobs, progress, kind)
    out.parent.mkdir(parents=True, exist_ok=True)
    partial = out.with_name(out.name + ".partial.npy")
    np.save(partial, features)
    partial.replace(out)  # never a half-written feature file
    return out


@entry_point("situation_features", DatasetError)
def main(argv: Sequence[str] | None = None) -> int:
    parser = ArgumentParser(prog="situation_features", description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--dataset",
        type=Path,
        default=None,
        help="dataset folder (default: <workspace>/data/dataset)",
    )
    parser.add_argument(
        "--out",
        type=Path,
        default=None,
        help="feature file (default: <workspace>/data/features/situation_features.npy)",
    )
    parser.add_argument(
        "--variant",
        default=None,
        help="a dataset variant, e.g. facing: data/dataset_<variant> into "
        "situation_features_<variant>.npy (unless --dataset, --out)",
    )
    parser.add_argument(
        "--features",
        choices=KINDS,
        default=GRID450,
        help="feature set: grid450 (thesis 5.1), hue_depth (heading-invariant) or "
        "hue_depth_doorway (hue_depth and the same of what stands in front of the doorway)",
    )
    parser.add_argument(
        "--jobs", type=positive_int, default=None, help="worker processes (default: all cores)"
    )
    args = parser.parse_args(argv)
    start = time.perf_counter()
    path = ensure(args.dataset, args.out, args.jobs, variant=args.variant, kind=args.features)
    print(f"{path}: {np.load(path, mmap_mode='r').shape} in {time.perf_counter() - start:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
