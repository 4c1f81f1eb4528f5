"""The simulator facade: build a scene, step physics, drive RITA, read its sensors.

ROS-free: a node (`rita_sim`), the dataset generator and the tests all use this class.
Shaped like a py_trees behaviour: `__init__` only configures, `setup()` connects to
pybullet (headless, TinyRenderer), `close()` disconnects; it is also a context manager.

    with Simulator(seed=1) as sim:
        sim.build(Scene((SceneObject(Concept("ball", "red"), Pose2D(x, y)),), robot=pose))
        frame = sim.render()              # rgb, depth, labels, camera info, pose
        cloud = sim.point_cloud(frame)
        sim.drive(0.3, 0.0, duration=2.0)
"""

from __future__ import annotations

import math
from pathlib import Path

import pybullet as pb

from .arena import build_world
from .camera import RgbdCamera, RgbdFrame
from .cloud import PointCloud, frame_cloud
from .config import SimConfig
from .laser import LaserScan, LaserScanner
from .layout import Layout
from .obstacles import Obstacle, Person, spawn_obstacle
from .robot import Rita
from .types import Pose2D, Scene
from .views import save_png, side_view, top_view


class Simulator:
    """One pybullet world with the arena (or the empty place), RITA and the obstacles."""

    def __init__(self, config: SimConfig | None = None, seed: int = 0) -> None:
        self.config = config or SimConfig()
        self.seed = seed
        self.layout = Layout(self.config.arena, self.config.layout)
        self.client = -1
        self.robot = Rita(self.config.robot, self.config.data_path)
        self.cameras = {
            "top": RgbdCamera(self.config.camera, seed),
            "lower": RgbdCamera(self.config.lower_camera, seed + 1),
        }
        self.laser = LaserScanner(self.config.laser)
        self.scene: Scene | None = None
        self.obstacles: dict[str, Obstacle] = {}
        self.body_names: dict[int, str] = {}
        """What each pybullet body id (the labels of an `RgbdFrame`) is: an obstacle's name,
        "rita", "floor", "wall" or, in the empty place, "ground"."""
        self.time = 0.0

    # -- lifetime -----------------------------------------------------------------------
    def setup(self) -> Simulator:
        """Connect to a headless pybullet server (idempotent)."""
        if self.client < 0:
            self.client = pb.connect(pb.DIRECT)
        return self

    def close(self) -> None:
        if self.client >= 0:
            pb.disconnect(physicsClientId=self.client)
            self.client = -1

    def __enter__(self) -> Simulator:
        return self.setup()

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- world --------------------------------------------------------------------------
    def build(self, scene: Scene, seed: int | None = None) -> None:
        """Replace the world with `scene`: ground (and room), RITA and the obstacles.

        With `seed`, the sensors' noise restarts from it, so that a scene's frames do not
        depend on what was rendered before (one seed per dataset situation, for instance);
        without, the noise streams of the simulator's own seed continue.
        """
        self._require_connection()
        if seed is not None:
            for offset, camera in enumerate(self.cameras.values()):
                camera.reseed(seed + offset)
        physics = self.config.physics
        pb.resetSimulation(physicsClientId=self.client)
        pb.setGravity(0.0, 0.0, -physics.gravity, physicsClientId=self.client)
        pb.setPhysicsEngineParameter(
            fixedTimeStep=physics.timestep,
            numSolverIterations=physics.solver_iterations,
            deterministicOverlappingPairs=1,
            physicsClientId=self.client,
        )
        self.body_names = build_world(self.client, scene.mode, self.layout)
        self.body_names[self.robot.spawn(self.client, scene.robot)] = "rita"
        config = self.config
        self.obstacles = {
            spec.name: spawn_obstacle(
                self.client, spec, config.objects, config.colours, config.data_path
            )
            for spec in scene.objects
        }
        self.body_names.update({o.body: name for name, o in self.obstacles.items()})
        self.scene = scene
        self.time = 0.0

    def step(self, steps: int = 1) -> None:
        """Advance physics by `steps` fixed time steps."""
        self._require_scene()
        dt = self.config.physics.timestep
        for _ in range(steps):
            for obstacle in self.obstacles.values():
                obstacle.update(dt)
            pb.stepSimulation(physicsClientId=self.client)
            self.robot.update_odometry()
            self.time += dt

    def run(self, duration: float) -> None:
        """Advance physics by `duration` seconds."""
        self.step(max(1, round(duration / self.config.physics.timestep)))

    # -- robot --------------------------------------------------------------------------
    def drive(self, linear: float, angular: float, duration: float | None = None) -> None:
        """Command (v, omega) like a cmd_vel; with `duration`, run that long, then stop."""
        self._require_scene()
        self.robot.command(linear, angular)
        if duration is not None:
            self.run(duration)
            self.robot.command(0.0, 0.0)

    def stop(self) -> None:
        self.drive(0.0, 0.0)

    def set_lift(self, position: float) -> None:
        """Move the table top (m from its nominal 0.75 m height); physics moves it."""
        self._require_scene()
        self.robot.set_lift(position)

    def robot_pose(self) -> Pose2D:
        """Ground truth pose of base_link."""
        self._require_scene()
        return self.robot.pose()

    def odometry(self) -> Pose2D:
        """Pose dead-reckoned from the wheel encoders since `build`."""
        self._require_scene()
        return self.robot.odometry()

    def joint_states(self) -> dict[str, tuple[float, float]]:
        """(position, velocity) of the wheel and lift joints, for sensor_msgs/JointState."""
        self._require_scene()
        return self.robot.joint_states()

    def link_pose(self, link: str) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """World position and quaternion (x, y, z, w) of one of RITA's URDF links."""
        self._require_scene()
        return self.robot.link_pose(link)

    # -- obstacles ----------------------------------------------------------------------
    def object_poses(self) -> dict[str, Pose2D]:
        """Ground truth pose of every obstacle, by name."""
        return {name: obstacle.pose() for name, obstacle in self.obstacles.items()}

    def overlaps(self) -> list[tuple[str, str, float]]:
        """Pairs of bodies that interpenetrate now, with the depth in metres (> 0).

        Noisy poses can put two concepts into each other (thesis 3.8's +-0.25 m on every
        concept); physics would then push them apart on the first steps.
        """
        self._require_scene()
        pb.performCollisionDetection(physicsClientId=self.client)
        movable = {o.body: name for name, o in self.obstacles.items()}
        movable[self.robot.body] = "rita"
        found = []
        for index, (a, first) in enumerate(movable.items()):
            for b, second in list(movable.items())[index + 1 :]:
                points = pb.getClosestPoints(a, b, 0.0, physicsClientId=self.client)
                depth = -min((point[8] for point in points), default=0.0)
                if depth > 1e-4:
                    found.append((first, second, depth))
        return found

    def step_aside(self, name: str = "person") -> None:
        """Ask person `name` to leave the robot's path: they walk to the side of it they are
        already on (their own left as seen by the robot when dead ahead)."""
        person = self.obstacles.get(name)
        if not isinstance(person, Person):
            raise KeyError(f"no person named {name!r} in the scene")
        robot, here = self.robot.pose(), person.pose()
        heading = (math.cos(robot.yaw), math.sin(robot.yaw))
        offset = (here.x - robot.x, here.y - robot.y)
        side = 1.0 if heading[0] * offset[1] - heading[1] * offset[0] >= 0.0 else -1.0
        person.step_aside((-heading[1] * side, heading[0] * side))

    # -- sensors ------------------------------------------------------------------------
    def render(self, camera: str = "top") -> RgbdFrame:
        """A colour and depth snapshot of RITA's `camera` ("top" or "lower")."""
        self._require_scene()
        if camera not in self.cameras:
            raise KeyError(f"no camera {camera!r} (cameras: {', '.join(self.cameras)})")
        sensor = self.cameras[camera]
        position, orientation = self.robot.link_pose(sensor.config.link)
        return sensor.render(self.client, position, orientation, self.time)

    def point_cloud(self, frame: RgbdFrame | None = None) -> PointCloud:
        """The organised XYZRGB cloud of `frame` (a new top camera frame by default)."""
        return frame_cloud(frame if frame is not None else self.render())

    def laser_scan(self) -> LaserScan:
        self._require_scene()
        position, orientation = self.robot.link_pose(self.config.laser.link)
        return self.laser.scan(self.client, position, orientation, self.time)

    def save_frames(self, directory: str | Path, prefix: str = "frame") -> dict[str, Path]:
        """Figure 7.4's pictures as PNGs: the robot's colour view, a top and a side view."""
        self._require_scene()
        robot, ahead = self.robot.pose(), self.config.layout.stand_distance
        directory = Path(directory)
        return {
            "colour": save_png(directory / f"{prefix}_colour.png", self.render().rgb),
            "top": save_png(directory / f"{prefix}_top.png", top_view(self.client, robot, ahead)),
            "side": save_png(
                directory / f"{prefix}_side.png", side_view(self.client, robot, ahead)
            ),
        }

    # -- checks -------------------------------------------------------------------------
    def _require_connection(self) -> None:
        if self.client < 0:
            raise RuntimeError("Simulator.setup() has not been called")

    def _require_scene(self) -> None:
        self._require_connection()
        if self.scene is None:
            raise RuntimeError("Simulator.build(scene) has not been called")
