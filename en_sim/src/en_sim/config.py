"""Typed configuration of the simulator, with the defaults of `en_sim/config/simulator.yaml`.

The schema and its defaults live here; the YAML file lists the same values with their
reasons, and a test keeps the two equal. `load_config` merges a YAML file and/or a dict of
dotted keys (`{"camera.fx": 525.0}`) over the defaults and rejects unknown keys.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from rs_util.config import merge
from rs_util.files import package_path

DATA_DIR = package_path("en_description", "urdf")
"""RITA's URDF and the object models (en_description's ``urdf``), in the source, devel or
install space; `data_dir` in the configuration names another folder."""
DEFAULTS_FILE = package_path("en_sim", "config", "simulator.yaml")
"""The defaults of this schema with their reasons."""

RGB = tuple[float, float, float]
RGBA = tuple[float, float, float, float]


@dataclass(frozen=True)
class PhysicsConfig:
    timestep: float = 1.0 / 240.0
    gravity: float = 9.81
    solver_iterations: int = 50


@dataclass(frozen=True)
class RobotConfig:
    urdf: str = "rita.urdf"
    max_wheel_torque: float = 5.0
    lift_position: float = 0.0


@dataclass(frozen=True)
class CameraConfig:
    link: str = "top_camera_rgb_optical_frame"
    frame_id: str = "top_camera_rgb_optical_frame"
    width: int = 640
    height: int = 480
    fx: float = 570.3
    fy: float = 570.3
    cx: float = 319.5
    cy: float = 239.5
    near_clip: float = 0.05
    far_clip: float = 25.0
    min_depth: float = 0.5
    max_depth: float = 4.5
    depth_noise_k: float = 0.0015
    light_direction: tuple[float, float, float] = (0.4, -0.3, 1.0)
    shadows: bool = True


@dataclass(frozen=True)
class LaserConfig:
    link: str = "laser_link"
    frame_id: str = "laser_link"
    angle_min: float = -2.0944
    angle_max: float = 2.0944
    beams: int = 683
    range_min: float = 0.02
    range_max: float = 5.6


@dataclass(frozen=True)
class ArenaConfig:
    room_size: float = 6.0
    wall_thickness: float = 0.1
    wall_height: float = 2.5
    door_width: float = 1.0
    door_height: float = 2.0
    floor_size: float = 30.0
    floor_rgba: RGBA = (0.55, 0.55, 0.57, 1.0)
    room_floor_rgba: RGBA = (0.62, 0.58, 0.52, 1.0)
    wall_rgba: RGBA = (0.93, 0.92, 0.88, 1.0)
    lintel_rgba: RGBA = (0.45, 0.42, 0.40, 1.0)


@dataclass(frozen=True)
class LayoutConfig:
    stand_distance: float = 3.6
    nearby: float = 1.8
    distant: float = 3.0
    nearby_offset: float = 0.7
    distant_offset: float = 1.1


@dataclass(frozen=True)
class ObjectsConfig:
    box_mass: float = 80.0
    box_friction: float = 1.0
    ball_mass: float = 0.45
    ball_friction: float = 0.6
    ball_rolling_friction: float = 0.0005
    ball_restitution: float = 0.5
    person_mass: float = 70.0
    person_max_force: float = 3000.0
    step_aside_distance: float = 1.2
    step_aside_speed: float = 0.6


@dataclass(frozen=True)
class ColoursConfig:
    red: RGB = (0.85, 0.08, 0.08)
    green: RGB = (0.10, 0.70, 0.15)
    blue: RGB = (0.10, 0.20, 0.85)
    yellow: RGB = (0.95, 0.85, 0.10)


@dataclass(frozen=True)
class SimConfig:
    data_dir: str = ""
    """Folder of the URDFs and object models; empty for `DATA_DIR`."""
    physics: PhysicsConfig = field(default_factory=PhysicsConfig)
    robot: RobotConfig = field(default_factory=RobotConfig)
    camera: CameraConfig = field(default_factory=CameraConfig)
    lower_camera: CameraConfig = field(
        default_factory=lambda: CameraConfig(
            link="lower_camera_rgb_optical_frame", frame_id="lower_camera_rgb_optical_frame"
        )
    )
    laser: LaserConfig = field(default_factory=LaserConfig)
    arena: ArenaConfig = field(default_factory=ArenaConfig)
    layout: LayoutConfig = field(default_factory=LayoutConfig)
    objects: ObjectsConfig = field(default_factory=ObjectsConfig)
    colours: ColoursConfig = field(default_factory=ColoursConfig)

    @property
    def data_path(self) -> Path:
        """Where the URDFs and object models are."""
        return Path(self.data_dir) if self.data_dir else DATA_DIR


def load_config(
    path: str | Path | None = None, overrides: dict[str, Any] | None = None
) -> SimConfig:
    """The defaults, updated by the YAML file at `path`, then by dotted-key `overrides`;
    an unknown key or a value of the wrong type is a `ConfigError` (a ValueError) naming it."""
    return merge(merge(SimConfig(), path), overrides, where="overrides")
