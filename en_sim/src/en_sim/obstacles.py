"""The obstacles of thesis 3.6: a box, a ball and a person, in one of four colours.

Their behaviour comes from physics where physics can give it: the ball is light and rolls
away when pushed, the box is heavy and grips the floor so that RITA's wheels cannot move
it. A person is not a passive body: their feet hold them in place (a fixed constraint with
a force limit) and, when asked, they walk aside (`Person.step_aside`, a scripted motion of
that constraint, so they still push away what stands in their way).
"""

from __future__ import annotations

import math
from pathlib import Path

import pybullet as pb

from .bodies import paint, place_on_floor, planar_pose, quat_from_yaw
from .config import ColoursConfig, ObjectsConfig
from .types import ObjectType, Pose2D, SceneObject


def model_path(data_dir: Path, kind: ObjectType) -> Path:
    """The URDF of an object type."""
    return data_dir / "objects" / f"{kind.value}.urdf"


class Obstacle:
    """A spawned box or ball; `spec` is what the scene asked for."""

    def __init__(self, client: int, body: int, spec: SceneObject) -> None:
        self.client = client
        self.body = body
        self.spec = spec

    @property
    def name(self) -> str:
        return self.spec.name

    def pose(self) -> Pose2D:
        """Where it is now (its URDF origin, on the floor under its centre)."""
        return planar_pose(self.client, self.body)

    def update(self, dt: float) -> None:
        """Advance any scripted behaviour by `dt` seconds (none for passive objects)."""


class Person(Obstacle):
    """A person who stands still until asked to step aside."""

    def __init__(self, client: int, body: int, spec: SceneObject, config: ObjectsConfig):
        super().__init__(client, body, spec)
        self.config = config
        self._height = pb.getDynamicsInfo(body, -1, physicsClientId=client)[3][2]
        self._orientation = quat_from_yaw(spec.pose.yaw)
        self._anchor = (spec.pose.x, spec.pose.y)
        self._goal = self._anchor
        self.constraint = pb.createConstraint(
            body,
            -1,
            -1,
            -1,
            pb.JOINT_FIXED,
            (0, 0, 0),
            (0, 0, 0),
            (spec.pose.x, spec.pose.y, self._height),
            childFrameOrientation=self._orientation,
            physicsClientId=client,
        )
        pb.changeConstraint(
            self.constraint, maxForce=config.person_max_force, physicsClientId=client
        )

    def step_aside(self, direction: tuple[float, float]) -> None:
        """Start walking `step_aside_distance` along `direction` (a world-frame xy vector)."""
        norm = math.hypot(*direction)
        if norm == 0.0:
            raise ValueError("step_aside needs a direction")
        reach = self.config.step_aside_distance / norm
        x, y = self._anchor
        self._goal = (x + direction[0] * reach, y + direction[1] * reach)

    @property
    def stepping(self) -> bool:
        """Whether the person is still on the way to where they were asked to go."""
        return math.dist(self._anchor, self._goal) > 1e-6

    def update(self, dt: float) -> None:
        if not self.stepping:
            return
        gap = math.dist(self._anchor, self._goal)
        move = min(gap, self.config.step_aside_speed * dt) / gap
        (ax, ay), (gx, gy) = self._anchor, self._goal
        self._anchor = (ax + (gx - ax) * move, ay + (gy - ay) * move)
        pb.changeConstraint(
            self.constraint,
            jointChildPivot=(*self._anchor, self._height),
            jointChildFrameOrientation=self._orientation,
            maxForce=self.config.person_max_force,
            physicsClientId=self.client,
        )


def spawn_obstacle(
    client: int,
    spec: SceneObject,
    objects: ObjectsConfig,
    colours: ColoursConfig,
    data_dir: Path,
) -> Obstacle:
    """Load `spec`'s model, paint it, give it its physical properties, set it on the floor."""
    body = pb.loadURDF(str(model_path(data_dir, spec.type)), physicsClientId=client)
    paint(client, body, getattr(colours, spec.colour.value))
    if spec.type is ObjectType.BOX:
        pb.changeDynamics(
            body,
            -1,
            mass=objects.box_mass,
            lateralFriction=objects.box_friction,
            physicsClientId=client,
        )
    elif spec.type is ObjectType.BALL:
        pb.changeDynamics(
            body,
            -1,
            mass=objects.ball_mass,
            lateralFriction=objects.ball_friction,
            rollingFriction=objects.ball_rolling_friction,
            spinningFriction=0.001,
            restitution=objects.ball_restitution,
            physicsClientId=client,
        )
    else:
        pb.changeDynamics(body, -1, mass=objects.person_mass, physicsClientId=client)
    place_on_floor(client, body, spec.pose)
    if spec.type is ObjectType.PERSON:
        return Person(client, body, spec, objects)
    return Obstacle(client, body, spec)
