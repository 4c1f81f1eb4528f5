# The types of the pybind11 module _core (src/bindings.cpp), which carries none of its own:
# the core's structs (config.hpp) with their fields, and the functions perception.py calls.
# tools/typecheck.sh checks this file against the built module (mypy's stubtest).
from typing import ClassVar

import numpy as np

_FEATURE_COUNT: int

class _FrameTooSmallError(ValueError): ...

class _Intrinsics:
    fx: float
    fy: float
    cx: float
    cy: float
    def __init__(self) -> None: ...

class _FilterConfig:
    stride: int
    min_depth: float
    max_depth: float
    max_forward: float
    camera_height: float
    camera_pitch_deg: float
    floor_tolerance: float
    def __init__(self) -> None: ...

class _NeighbourSearch:
    WINDOW: ClassVar[_NeighbourSearch]
    ORGANISED: ClassVar[_NeighbourSearch]
    KD_TREE: ClassVar[_NeighbourSearch]
    __members__: ClassVar[dict[str, _NeighbourSearch]]
    def __init__(self, value: int) -> None: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class _SegmentationConfig:
    search: _NeighbourSearch
    window: int
    smoothness_threshold_deg: float
    curvature_threshold: float
    neighbours: int
    min_cluster_pixels: int
    max_cluster_pixels: int
    normal_max_depth_change: float
    normal_smoothing: float
    def __init__(self) -> None: ...

class _FeatureConfig:
    plane_threshold: float
    cylinder_threshold: float
    sphere_threshold: float
    line_threshold: float
    max_iterations: int
    max_model_points: int
    min_radius: float
    max_radius: float
    def __init__(self) -> None: ...

class _SurfaceStage:
    REGIONS: ClassVar[_SurfaceStage]
    OBJECTS: ClassVar[_SurfaceStage]
    __members__: ClassVar[dict[str, _SurfaceStage]]
    def __init__(self, value: int) -> None: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class _ObjectConfig:
    stage: _SurfaceStage
    support_min_pixels: int
    support_angular_deg: float
    support_distance: float
    support_max_curvature: float
    support_margin: float
    cluster_distance: float
    concave_deg: float
    colour_chroma: float
    colour_min_intensity: float
    surface_concave_deg: float
    surface_chroma: float
    min_object_pixels: int
    object_surfaces: bool
    def __init__(self) -> None: ...

class _PerceptionConfig:
    filter: _FilterConfig
    segmentation: _SegmentationConfig
    features: _FeatureConfig
    objects: _ObjectConfig
    def __init__(self) -> None: ...

def _set_pcl_messages(on: bool) -> None: ...
def _nominal_camera_pose(filter: _FilterConfig) -> np.ndarray: ...
def _perceive(
    depth: np.ndarray,
    rgb: np.ndarray,
    intrinsics: _Intrinsics,
    config: _PerceptionConfig,
    camera_pose: np.ndarray,
) -> tuple[np.ndarray, list[np.ndarray]]: ...
def _perceive_timed(
    depth: np.ndarray,
    rgb: np.ndarray,
    intrinsics: _Intrinsics,
    config: _PerceptionConfig,
    camera_pose: np.ndarray,
) -> tuple[np.ndarray, list[np.ndarray], dict[str, float]]: ...
def _perceive_objects(
    depth: np.ndarray,
    rgb: np.ndarray,
    intrinsics: _Intrinsics,
    config: _PerceptionConfig,
    camera_pose: np.ndarray,
) -> tuple[np.ndarray, list[np.ndarray], np.ndarray, dict[str, float]]: ...
def _load_labelled_pcd(path: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]: ...
