"""The geometry of the behaviours: the doorway corridor, path following, the routes."""

import math

import numpy as np
import pytest

from en_sim import Entrance, LaserScan, Layout, Pose2D
from en_sim.config import ArenaConfig, LayoutConfig
from en_sim.live.motion import PathFollower, corridor_distance
from en_sim.live.routes import detour_path, enter_path


def scan_with(points):
    """A 361-beam scan over +-90 degrees with returns at `points` (x, y), else +inf."""
    angles = np.linspace(-math.pi / 2, math.pi / 2, 361)
    ranges = np.full(angles.size, np.inf, dtype=np.float32)
    for x, y in points:
        beam = int(np.argmin(np.abs(angles - math.atan2(y, x))))
        ranges[beam] = math.hypot(x, y)
    return LaserScan(angles[0], angles[-1], angles[1] - angles[0], 0.02, 5.6, ranges, "laser", 0.0)


def test_only_returns_inside_the_corridor_count():
    scan = scan_with([(0.6, 0.5), (1.2, 0.1), (0.3, -0.9)])
    assert corridor_distance(scan, 0.32) == pytest.approx(1.2, abs=0.02)
    assert corridor_distance(scan_with([]), 0.32) == math.inf


def test_the_follower_reaches_the_goal_of_a_path_with_a_corner():
    follower = PathFollower([(0.0, 0.0), (2.0, 0.0), (2.0, 2.0)], 0.6, 1.2, 0.8)
    pose, dt = Pose2D(0.0, 0.1, 0.3), 0.05
    for _ in range(2000):
        v, omega = follower.command(pose)
        if follower.done:
            break
        yaw = pose.yaw + omega * dt
        pose = Pose2D(pose.x + v * math.cos(yaw) * dt, pose.y + v * math.sin(yaw) * dt, yaw)
    assert follower.done and math.dist((pose.x, pose.y), (2.0, 2.0)) < 0.1
    assert follower.progress == pytest.approx(4.0, abs=0.15)


def test_routes_end_inside_the_room_and_pass_outside_its_corners():
    layout = Layout(ArenaConfig(), LayoutConfig())
    stand = layout.stand_pose(Entrance.WEST)
    path = enter_path(layout, Entrance.WEST, Pose2D(stand.x - 1, stand.y + 0.8), 1.0)
    assert path[-1] == pytest.approx((-2.1, 0.0))
    detour = detour_path(layout, Entrance.WEST, Entrance.EAST, stand, 1.5, 1.0)
    assert detour[-1] == pytest.approx((2.1, 0.0))
    inner = 3.1  # half the room and a wall
    for (x0, y0), (x1, y1) in zip(detour[:-2], detour[1:-1], strict=True):
        for t in np.linspace(0, 1, 50):
            x, y = x0 + t * (x1 - x0), y0 + t * (y1 - y0)
            assert max(abs(x), abs(y)) > inner + 0.5, "the detour keeps clear of the walls"
    with pytest.raises(ValueError):
        detour_path(layout, Entrance.SOUTH, Entrance.SOUTH, stand, 1.5, 1.0)
