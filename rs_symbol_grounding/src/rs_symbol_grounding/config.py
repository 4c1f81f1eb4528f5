"""The typed settings of symbol perception, one schema with dotted keys (STYLE, KISS-ICP).

The defaults of the PCL stages live in the core (``config.hpp``) and are read from it here,
so C++ and Python cannot disagree; the template defaults live in this file. A YAML file
(``config/perception.yaml`` lists every key with its reason) names only what it changes;
`rs_util.config` reads it, as every other component's settings. Each section refuses a value
out of its range and settings that contradict each other (``min_depth > max_depth``,
``neighbours: 0``) when it is made, so no inconsistent configuration reaches the core.
"""

from __future__ import annotations

import dataclasses
import enum
import os
from collections.abc import Mapping
from typing import Any

from rs_util.config import ConfigError, merge

from . import _core

__all__ = [
    "ConfigError",
    "NeighbourSearch",
    "FeatureConfig",
    "ObjectConfig",
    "FilterConfig",
    "PerceptionConfig",
    "SegmentationConfig",
    "SurfaceStage",
    "TemplateConfig",
    "load_config",
    "to_core",
]

_FILTER = _core._FilterConfig()
_SEGMENTATION = _core._SegmentationConfig()
_FEATURES = _core._FeatureConfig()
_OBJECTS = _core._ObjectConfig()


_SECTIONS = {
    "FilterConfig": "filter",
    "SegmentationConfig": "segmentation",
    "FeatureConfig": "features",
    "ObjectConfig": "objects",
    "TemplateConfig": "templates",
}


MAX_ITERATIONS = 100_000
"""The most MLESAC iterations of a model fit (the core refuses more as well)."""


def _at_least(section: object, name: str, least: float) -> None:
    value = getattr(section, name)
    if not value >= least:
        key = f"{_SECTIONS[type(section).__name__]}.{name}"
        raise ValueError(f"'{key}' must be at least {least}, got {value}")


def _above(section: object, name: str, bound: float) -> None:
    value = getattr(section, name)
    if not value > bound:
        key = f"{_SECTIONS[type(section).__name__]}.{name}"
        raise ValueError(f"'{key}' must be greater than {bound}, got {value}")


@dataclasses.dataclass(frozen=True)
class FilterConfig:
    """The cheap pre-filter before region growing: organised stride and depth limits."""

    stride: int = _FILTER.stride
    min_depth: float = _FILTER.min_depth
    max_depth: float = _FILTER.max_depth
    max_forward: float = _FILTER.max_forward
    """Points farther ahead than this in the reference frame are dropped (metres)."""
    camera_height: float = _FILTER.camera_height
    """The nominal mounting (the reference frame without a camera pose): height."""
    camera_pitch_deg: float = _FILTER.camera_pitch_deg
    """The nominal mounting: downward pitch."""
    floor_tolerance: float = _FILTER.floor_tolerance
    """Floor removal: points this close above the reference frame's floor; 0 keeps it."""

    def __post_init__(self) -> None:
        _at_least(self, "stride", 1)
        _at_least(self, "min_depth", 0.0)
        _above(self, "max_forward", 0.0)
        if not self.max_depth > self.min_depth:
            raise ValueError(
                f"'filter.max_depth' ({self.max_depth}) must be greater than "
                f"'filter.min_depth' ({self.min_depth})"
            )


class NeighbourSearch(enum.Enum):
    """How region growing finds the k nearest neighbours (the core's ``NeighbourSearch``)."""

    WINDOW = "window"
    """The k nearest in 3D among the ``window`` x ``window`` grid cells around a point."""
    ORGANISED = "organised"
    """PCL's OrganizedNeighbor: the exact k nearest, found in the organised cloud's image."""
    KD_TREE = "kd_tree"
    """PCL's KdTree (FLANN): the same neighbours as ``ORGANISED``."""


@dataclasses.dataclass(frozen=True)
class SegmentationConfig:
    """Integral-image normals and region growing (thesis 7.4.1)."""

    search: NeighbourSearch = NeighbourSearch[_SEGMENTATION.search.name]
    window: int = _SEGMENTATION.window
    smoothness_threshold_deg: float = _SEGMENTATION.smoothness_threshold_deg
    curvature_threshold: float = _SEGMENTATION.curvature_threshold
    neighbours: int = _SEGMENTATION.neighbours
    min_cluster_pixels: int = _SEGMENTATION.min_cluster_pixels
    max_cluster_pixels: int = _SEGMENTATION.max_cluster_pixels
    normal_max_depth_change: float = _SEGMENTATION.normal_max_depth_change
    normal_smoothing: float = _SEGMENTATION.normal_smoothing

    def __post_init__(self) -> None:
        _at_least(self, "neighbours", 1)
        _at_least(self, "window", 3)
        if self.window % 2 == 0:
            raise ValueError(f"'segmentation.window' must be odd, got {self.window}")
        _at_least(self, "min_cluster_pixels", 1)
        _above(self, "smoothness_threshold_deg", 0.0)
        _above(self, "curvature_threshold", 0.0)
        _above(self, "normal_max_depth_change", 0.0)
        _above(self, "normal_smoothing", 0.0)
        if self.max_cluster_pixels < self.min_cluster_pixels:
            raise ValueError(
                f"'segmentation.max_cluster_pixels' ({self.max_cluster_pixels}) must be at "
                f"least 'segmentation.min_cluster_pixels' ({self.min_cluster_pixels})"
            )


@dataclasses.dataclass(frozen=True)
class FeatureConfig:
    """MLESAC model fits of the 28 features (thesis 7.4.2 item 2)."""

    plane_threshold: float = _FEATURES.plane_threshold
    cylinder_threshold: float = _FEATURES.cylinder_threshold
    sphere_threshold: float = _FEATURES.sphere_threshold
    line_threshold: float = _FEATURES.line_threshold
    max_iterations: int = _FEATURES.max_iterations
    max_model_points: int = _FEATURES.max_model_points
    min_radius: float = _FEATURES.min_radius
    max_radius: float = _FEATURES.max_radius

    def __post_init__(self) -> None:
        for name in ("plane_threshold", "cylinder_threshold", "sphere_threshold"):
            _above(self, name, 0.0)
        _above(self, "line_threshold", 0.0)
        _at_least(self, "max_iterations", 1)
        if self.max_iterations > MAX_ITERATIONS:
            raise ValueError(
                f"'features.max_iterations' must be at most {MAX_ITERATIONS}, "
                f"got {self.max_iterations}"
            )
        _at_least(self, "max_model_points", 3)
        _above(self, "min_radius", 0.0)
        if self.max_radius < self.min_radius:
            raise ValueError(
                f"'features.max_radius' ({self.max_radius}) must be at least "
                f"'features.min_radius' ({self.min_radius})"
            )


class SurfaceStage(enum.Enum):
    """Which stage turns the filtered cloud into surfaces (the core's ``SurfaceStage``)."""

    REGIONS = "regions"
    """Region growing over the whole cloud (7.4.1): the simulator's pipeline, the default."""
    OBJECTS = "objects"
    """Real depth: supporting planes removed, objects clustered on the organised cloud, the
    smooth surfaces inside each object kept (``object_stage.hpp``)."""


@dataclasses.dataclass(frozen=True)
class ObjectConfig:
    """The object stage for real depth; pixel counts at full resolution (``config.hpp``)."""

    stage: SurfaceStage = SurfaceStage[_OBJECTS.stage.name]
    support_min_pixels: int = _OBJECTS.support_min_pixels
    """A plane of at least this many pixels is a support (a floor, a table)."""
    support_angular_deg: float = _OBJECTS.support_angular_deg
    support_distance: float = _OBJECTS.support_distance
    support_max_curvature: float = _OBJECTS.support_max_curvature
    support_margin: float = _OBJECTS.support_margin
    """Metres: points this close to a support's plane belong to it (0: only its inliers)."""
    cluster_distance: float = _OBJECTS.cluster_distance
    """Metres between neighbouring points of one object at 1 m depth, growing with z^2."""
    concave_deg: float = _OBJECTS.concave_deg
    """Neighbours whose normals meet in a concave crease of more than this are parted
    (LCCP's convexity test: two stacked boxes); 180 never parts them."""
    colour_chroma: float = _OBJECTS.colour_chroma
    """Neighbours both brighter than ``colour_min_intensity`` whose chromaticities (r, g of
    R / (R + G + B), ...) differ by more than this are parted: objects touching along a flat
    contact; 0 compares no colour."""
    colour_min_intensity: float = _OBJECTS.colour_min_intensity
    """0-255: the chromaticity of a darker cell is noise, and is not compared."""
    surface_concave_deg: float = _OBJECTS.surface_concave_deg
    """Adjacent surfaces of one object whose mean normals differ by more than this and
    meet concavely (LCCP's test on surfaces) become objects apart; 180 never parts them."""
    surface_chroma: float = _OBJECTS.surface_chroma
    """Adjacent surfaces whose mean chromaticities differ by more than this become objects
    apart; 0 compares no colour."""
    min_object_pixels: int = _OBJECTS.min_object_pixels
    object_surfaces: bool = _OBJECTS.object_surfaces
    """Each object's smooth surfaces (region growing inside it), else the object whole."""

    def __post_init__(self) -> None:
        _at_least(self, "support_min_pixels", 3)
        _above(self, "support_angular_deg", 0.0)
        _above(self, "support_distance", 0.0)
        _above(self, "support_max_curvature", 0.0)
        _at_least(self, "support_margin", 0.0)
        _above(self, "cluster_distance", 0.0)
        _above(self, "concave_deg", 0.0)
        if self.concave_deg > 180.0:
            raise ValueError(f"'objects.concave_deg' must be at most 180, got {self.concave_deg}")
        _at_least(self, "colour_chroma", 0.0)
        if not 0.0 <= self.colour_min_intensity <= 255.0:
            raise ValueError(
                "'objects.colour_min_intensity' must be from 0 to 255, "
                f"got {self.colour_min_intensity}"
            )
        _above(self, "surface_concave_deg", 0.0)
        if self.surface_concave_deg > 180.0:
            raise ValueError(
                f"'objects.surface_concave_deg' must be at most 180, got {self.surface_concave_deg}"
            )
        _at_least(self, "surface_chroma", 0.0)
        _at_least(self, "min_object_pixels", 1)


@dataclasses.dataclass(frozen=True)
class TemplateConfig:
    """Template creation and classification (thesis 7.5, 7.6)."""

    bandwidth: float = 0.2
    """KDE bandwidth of eq. 7.1, on features scaled to [0, 1] by their training range."""
    match_sigma: float = 2.5
    """A surface farther than this many standard deviations from every prototype is
    background (7.6)."""
    presence_sigma: float = 2.0
    """A concept is present with at least mean - presence_sigma * std matches (7.6)."""
    neighbours: int = 3
    """k of the property kNN (7.6.1)."""
    instance_radius: float = 0.6
    """Matched surfaces of one concept type whose centroids are closer than this (metres)
    are one instance."""
    max_instances: int = 1
    """Instances of one concept type a frame may hold, those with the most surfaces (0: no
    limit): SPEC 3 puts at most one concept of a type in a scene."""
    vote_radius: float = 0.2
    """A matched surface takes the class most matched surfaces within this (metres, on the
    ground plane) have: the parts of one concept stand together (0: off)."""
    random_state: int = 0

    def __post_init__(self) -> None:
        _above(self, "bandwidth", 0.0)
        _above(self, "match_sigma", 0.0)
        _at_least(self, "presence_sigma", 0.0)
        _at_least(self, "neighbours", 1)
        _at_least(self, "instance_radius", 0.0)
        _at_least(self, "max_instances", 0)
        _at_least(self, "vote_radius", 0.0)


@dataclasses.dataclass(frozen=True)
class PerceptionConfig:
    """Every setting of symbol perception."""

    filter: FilterConfig = FilterConfig()
    segmentation: SegmentationConfig = SegmentationConfig()
    features: FeatureConfig = FeatureConfig()
    templates: TemplateConfig = TemplateConfig()
    objects: ObjectConfig = ObjectConfig()

    def plain(self) -> PerceptionConfig:
        """The same settings without the pre-filter: PCL's region growing on the full cloud,
        its neighbours from a kd-tree."""
        return dataclasses.replace(
            self,
            segmentation=dataclasses.replace(self.segmentation, search=NeighbourSearch.KD_TREE),
            filter=dataclasses.replace(
                self.filter,
                stride=1,
                min_depth=0.0,
                max_depth=float("inf"),
                max_forward=float("inf"),
                floor_tolerance=0.0,
            ),
        )


def load_config(
    path: str | os.PathLike | None = None, overrides: Mapping[str, Any] | None = None
) -> PerceptionConfig:
    """The defaults, changed by a YAML file and then by ``{"filter.stride": 1}``-style
    overrides (`rs_util.config.merge`). Unknown keys and wrongly typed values raise
    `ConfigError` naming the key."""
    config = merge(PerceptionConfig(), path)
    return merge(config, overrides or {}, where="overrides")


def to_core(config: PerceptionConfig) -> _core._PerceptionConfig:
    """The core's config struct of the PCL stages."""
    core = _core._PerceptionConfig()
    for section in ("filter", "segmentation", "features", "objects"):
        target = getattr(core, section)
        for name, value in dataclasses.asdict(getattr(config, section)).items():
            if isinstance(value, NeighbourSearch):
                value = _core._NeighbourSearch.__members__[value.name]
            if isinstance(value, SurfaceStage):
                value = _core._SurfaceStage.__members__[value.name]
            setattr(target, name, value)
        setattr(core, section, target)  # pybind11 returns copies of nested structs
    return core
