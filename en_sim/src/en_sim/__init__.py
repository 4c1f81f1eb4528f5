"""A ROS-free pybullet simulator of RITA in the three-entrance arena (thesis 3.5).

Public API: `Simulator` (the facade), the scene (`Scene`, `SceneObject`: a `Concept` at a
`Pose2D`; `ObjectType`, `Colour`, `Location`, `Distance`, `ArenaMode`, `Entrance`), the
geometry of figure 3.5 (`Layout`), sensor data (`RgbdFrame`, `CameraInfo`, `PointCloud`,
`LaserScan`), `scene_from_situation` for the planned dataset situations, and the
configuration (`SimConfig`, `load_config`). See docs/simulator.md.
"""

from typing import TYPE_CHECKING

from .config import DATA_DIR, SimConfig, load_config
from .layout import Entrance, Layout
from .types import (
    ArenaMode,
    Colour,
    Concept,
    Distance,
    Location,
    ObjectType,
    Pose2D,
    Scene,
    SceneObject,
)

# What needs pybullet is imported on first use, so that the geometry, the scene vocabulary
# and the configuration serve processes without it (test nodes on the system Python).
_LAZY = {
    "CameraInfo": ".camera",
    "RgbdFrame": ".camera",
    "metric_depth": ".camera",
    "POINT_XYZRGB": ".cloud",
    "PointCloud": ".cloud",
    "point_cloud": ".cloud",
    "LaserScan": ".laser",
    "Simulator": ".simulator",
    "scene_from_situation": ".situation_scene",
}
if TYPE_CHECKING:
    from .camera import CameraInfo, RgbdFrame, metric_depth
    from .cloud import POINT_XYZRGB, PointCloud, point_cloud
    from .laser import LaserScan
    from .simulator import Simulator
    from .situation_scene import scene_from_situation


def __getattr__(name: str) -> object:
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(_LAZY[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = [
    "DATA_DIR",
    "POINT_XYZRGB",
    "ArenaMode",
    "CameraInfo",
    "Colour",
    "Concept",
    "Distance",
    "Entrance",
    "LaserScan",
    "Layout",
    "Location",
    "ObjectType",
    "PointCloud",
    "Pose2D",
    "RgbdFrame",
    "Scene",
    "SceneObject",
    "SimConfig",
    "Simulator",
    "load_config",
    "metric_depth",
    "point_cloud",
    "scene_from_situation",
]
