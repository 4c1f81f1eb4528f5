"""Render one planned sample with the simulator: the ROS-free core of the generator.

The scene is built and rendered at once, without stepping physics, so that every pose is
exactly the planned one (docs/simulator.md, "What the dataset generator builds on"); the
noisy poses of two concepts may then intersect, which the ground truth records.

A sample is one "in which the robot looks at the entrance and sees any observable
concepts" (thesis 3.8; in 7.1 the annotated surfaces of a training sample): when the pose
noise turns a concept out of the camera's view or hides it behind another, `render_visible`
draws the noise again (`Visibility`) and the ground truth counts the redraws.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable
from typing import cast

import numpy as np
import pybullet as pb

from en_sim import ArenaMode, CameraInfo, Entrance, Simulator, load_config, scene_from_situation
from en_sim.config import SimConfig
from rs_exp.situations import THESIS_NOISE, PoseNoise, redraw_poses

from .plan import DEFAULT_VISIBILITY, ENTRANCES, Place, PlannedSample, Visibility
from .truth import ConceptTruth, GroundTruth, Pose3D, Quat, Vec3

RENDER_OVERRIDES = {"camera.shadows": False}
"""The dataset's changes to the simulator's defaults. Shadows double the render time and
only darken the floor outside the room a little (docs/dataset.md)."""


REDRAW_STREAM = 1
"""Mixed into a sample's noise seed for the generator of its redrawn poses."""


@dataclasses.dataclass(frozen=True)
class RenderedSample:
    """The top camera's snapshot of a sample and its ground truth."""

    planned: PlannedSample
    rgb: np.ndarray
    """H x W x 3 uint8."""
    depth: np.ndarray
    """H x W float32 metres, NaN without a return."""
    info: CameraInfo
    truth: GroundTruth


def dataset_config(overrides: dict | None = None) -> SimConfig:
    """The simulator settings of the dataset: the defaults with `RENDER_OVERRIDES`."""
    return load_config(overrides={**RENDER_OVERRIDES, **(overrides or {})})


def render_visible(
    sim: Simulator,
    planned: PlannedSample,
    noise: PoseNoise = THESIS_NOISE,
    visibility: Visibility = DEFAULT_VISIBILITY,
) -> RenderedSample:
    """`render_sample`, with the pose noise drawn again (from the sample's own seed, so the
    same in any worker) until every concept covers ``visibility.min_pixels``; ``noise`` is
    the plan's. The scene, the stamp and the sensor noise stay the sample's."""
    best = render_sample(sim, planned)
    rng = np.random.default_rng([planned.noise_seed, REDRAW_STREAM])
    for redraw in range(1, visibility.max_redraws + 1):
        if visibility.shows(best.truth):
            break
        situation = redraw_poses(planned.situation, rng, noise=noise)
        rendered = render_sample(sim, dataclasses.replace(planned, situation=situation), redraw)
        if visibility.least_shown(rendered.truth) > visibility.least_shown(best.truth):
            best = rendered
    return best


def render_sample(sim: Simulator, planned: PlannedSample, redraws: int = 0) -> RenderedSample:
    """Build the sample's scene (its own noise seed) and take the top camera's frame;
    ``redraws`` is what the ground truth records (`render_visible`)."""
    empty = planned.place is Place.EMPTY
    entrance = Entrance.WEST if empty else Entrance(ENTRANCES.index(planned.place))
    mode = ArenaMode.EMPTY if empty else ArenaMode.ARENA
    scene = scene_from_situation(planned.situation, sim.layout, entrance, mode)
    sim.build(scene, seed=planned.noise_seed)
    frame = sim.render("top")

    base = sim.link_pose("base_link")
    to_base = pb.invertTransform(*base)
    concepts = []
    for placed in scene.objects:  # each a concept of the situation at its world pose
        at = placed.pose
        world = ((at.x, at.y, 0.0), pb.getQuaternionFromEuler((0.0, 0.0, at.yaw)))
        pose = _pose(*pb.multiplyTransforms(*to_base, *world))
        pixels = int(np.count_nonzero(frame.labels == sim.obstacles[placed.name].body))
        concepts.append(ConceptTruth(placed.concept, pose, pixels))
    camera = _pose(*pb.multiplyTransforms(*to_base, frame.position, frame.orientation))
    overlap = max((depth for a, b, depth in sim.overlaps() if "rita" not in (a, b)), default=0.0)
    truth = GroundTruth(
        planned.kind.value,
        planned.index,
        planned.place.value,
        tuple(concepts),
        _pose(*base),
        camera,
        frame.info.frame_id,
        float(np.float32(overlap)),
        redraws,
    )  # overlap as the message has it
    return RenderedSample(planned, frame.rgb, frame.depth, frame.info, truth)


def _pose(position: Iterable[float], orientation: Iterable[float]) -> Pose3D:
    # pybullet's 3-vector and quaternion
    return Pose3D(
        cast(Vec3, tuple(float(v) for v in position)),
        cast(Quat, tuple(float(v) for v in orientation)),
    )
