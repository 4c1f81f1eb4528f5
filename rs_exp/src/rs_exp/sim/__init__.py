"""A ROS-free pybullet simulator of RITA in the three-entrance arena (thesis 3.5).

Public API: `Simulator` (the facade), the scene vocabulary (`Scene`, `SceneObject`,
`Pose2D`, `ObjectType`, `Colour`, `Location`, `Distance`, `ArenaMode`, `Entrance`), the
geometry of figure 3.5 (`Layout`), sensor data (`RgbdFrame`, `CameraInfo`, `PointCloud`,
`LaserScan`), `scene_from_situation` for the planned dataset situations, and the
configuration (`SimConfig`, `load_config`). See docs/simulator.md.
"""

from .camera import CameraInfo, RgbdFrame, metric_depth
from .cloud import POINT_XYZRGB, PointCloud, point_cloud
from .config import DATA_DIR, SimConfig, load_config
from .laser import LaserScan
from .layout import Entrance, Layout
from .simulator import Simulator
from .situation_scene import scene_from_situation
from .types import (
    ArenaMode,
    Colour,
    Distance,
    Location,
    ObjectType,
    Pose2D,
    Scene,
    SceneObject,
    UnknownNameError,
)

__all__ = [
    "DATA_DIR",
    "POINT_XYZRGB",
    "ArenaMode",
    "CameraInfo",
    "Colour",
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
    "UnknownNameError",
    "load_config",
    "metric_depth",
    "point_cloud",
    "scene_from_situation",
]
