"""Training and failure samples of the dataset, for tests, tuning and the benchmark.

`dataset_samples` reads the recorded dataset (`rs_exp.dataset.Dataset`); `rendered_samples`
renders the same planned samples with the simulator when the dataset is not there, and
keeps them in a cache folder (one .npz per sample), so that a second run costs no
rendering. Both yield the ``(rgb, depth, intrinsics, ground_truth, camera_pose)`` samples
of `rs_symbol_grounding.pipeline`. The camera pose is the camera's optical frame in the
sample's reference frame, the frame its labels are positions in: for a failure the stand
frame of its entrance (`en_sim.Layout.stand_pose`), for a training sample the empty
place's origin. A robot knows that pose from its localisation (tf); here it comes from the
ground truth:

    camera_pose = inv(stand) . robot_pose . camera_pose_in_base_link

The simulator is imported only when a sample has to be rendered (it needs pybullet).
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Iterator
from pathlib import Path

import numpy as np

from rs_exp.dataset import Dataset, GroundTruth, Pose3D
from rs_exp.dataset.frames import entrance_pose
from rs_exp.dataset.plan import (
    DEFAULT_VISIBILITY,
    TRAINING_REPETITIONS,
    PlannedSample,
    failure_samples,
    spread,
    training_samples,
)
from rs_symbol_grounding.messages import homogeneous
from rs_symbol_grounding.perception import Intrinsics
from rs_symbol_grounding.pipeline import concepts_of
from rs_util.concepts import Concept

DEFAULT_CACHE = Path(os.environ.get("RS_SYMBOL_GROUNDING_CACHE", "/tmp/rs_symbol_grounding_cache"))

PerceptionSample = tuple[np.ndarray, np.ndarray, Intrinsics, list[Concept], np.ndarray]
"""(rgb, depth, intrinsics, concepts, camera pose): a sample of `rs_symbol_grounding.pipeline`."""


def training_plan(per_configuration: int | None = None) -> tuple[PlannedSample, ...]:
    """The dataset's 720 planned training samples, or the first `per_configuration` of each
    of the 72 configurations (type x colour x location x distance)."""
    plan = training_samples()
    if per_configuration is None:
        return plan
    return tuple(p for i, p in enumerate(plan) if i % TRAINING_REPETITIONS < per_configuration)


def failure_plan(limit: int | None = None) -> tuple[PlannedSample, ...]:
    """The 2340 planned failure situations, or `limit` of them spread evenly."""
    return spread(failure_samples(), limit)


def rendered_samples(
    plan: Iterable[PlannedSample], cache: Path | None = DEFAULT_CACHE
) -> Iterator[PerceptionSample]:
    """Render each planned sample as the dataset generator does (its settings and its
    visibility rule, `rs_exp.dataset.render.render_visible`), or read it from the cache."""
    sim = None
    try:
        for planned in plan:
            name = (
                f"{planned.kind.value}_{planned.index:04d}_"
                f"visible{DEFAULT_VISIBILITY.min_pixels}.npz"
            )
            path = None if cache is None else Path(cache) / name
            cached = _read(path) if path is not None and path.exists() else None
            if cached is not None:
                yield cached
                continue
            if sim is None:
                from en_sim import Simulator
                from rs_exp.dataset.render import dataset_config

                sim = Simulator(dataset_config(), seed=0).setup()
            from rs_exp.dataset.render import render_visible

            s = render_visible(sim, planned)
            sample = (
                s.rgb,
                s.depth,
                Intrinsics.from_camera_info(s.info),
                concepts_of(s.truth),
                reference_camera_pose(s.truth),
            )
            if path is not None:
                _write(path, sample)
            yield sample
    finally:
        if sim is not None:
            sim.close()


def dataset_samples(
    folder: str | os.PathLike, kind: str, limit: int | None = None, part: tuple[int, int] = (0, 1)
) -> Iterator[PerceptionSample]:
    """``kind`` ("failure" or "training") samples of a recorded dataset, `limit` of them
    spread evenly over it; ``part`` (i, n): only every n-th of those from the i-th on."""
    with Dataset.open(folder, verify=part == (0, 1)) as dataset:
        yield from samples_of(dataset, kind, limit, part)


def samples_of(
    dataset: Dataset, kind: str, limit: int | None = None, part: tuple[int, int] = (0, 1)
) -> Iterator[PerceptionSample]:
    """`dataset_samples` of a dataset that is already open (a process that reads many
    parts opens it once)."""
    positions = dataset.failures() if kind == "failure" else dataset.training()
    if limit is not None and limit < len(positions):
        picks = np.unique(np.round(np.linspace(0, len(positions) - 1, limit)).astype(int))
        positions = [positions[i] for i in picks]
    for position in positions[part[0] :: part[1]]:
        s = dataset.sample(position)
        yield (
            s.rgb,
            s.depth,
            Intrinsics.from_camera_info(s.info),
            concepts_of(s.ground_truth),
            reference_camera_pose(s.ground_truth),
        )


def reference_camera_pose(truth: GroundTruth) -> np.ndarray:
    """The 4 x 4 pose of a sample's optical frame in its reference frame (x forward, y left,
    z up, on the floor): the stand frame of the failure's entrance, or the empty place's
    origin for a training sample (``place`` "empty"; `rs_exp.dataset.frames.place_frame`)."""
    world_stand = pose_matrix(entrance_pose(truth.place))
    return (
        np.linalg.inv(world_stand) @ pose_matrix(truth.robot_pose) @ pose_matrix(truth.camera_pose)
    )


def pose_matrix(pose: Pose3D) -> np.ndarray:
    """The 4 x 4 homogeneous transform of a pose with ``position`` and a quaternion
    ``orientation`` (x, y, z, w)."""
    return homogeneous(pose.position, pose.orientation)


def _write(path: Path, sample: PerceptionSample) -> None:
    rgb, depth, k, truth, camera_pose = sample
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_suffix(".partial.npz")
    np.savez_compressed(
        partial,
        rgb=rgb,
        depth=depth,
        k=[k.fx, k.fy, k.cx, k.cy],
        truth=np.array(json.dumps([c.to_text() for c in truth])),
        camera_pose=camera_pose,
    )
    partial.replace(path)  # atomic: a cached file is always whole


def _read(path: Path) -> PerceptionSample | None:
    """A cached sample, or None for a file of an older layout (without the camera pose)."""
    with np.load(path, allow_pickle=False) as data:
        if "camera_pose" not in data:
            return None
        truth = [Concept.from_text(c) for c in json.loads(str(data["truth"]))]
        return (
            data["rgb"],
            data["depth"],
            Intrinsics(*map(float, data["k"])),
            truth,
            data["camera_pose"],
        )
