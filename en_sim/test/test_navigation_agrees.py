"""en_nav's move_base and rita_sim's behaviours see a blocked way and drive alike."""

from en_nav import NavConfig
from en_sim.live.config import LiveConfig


def test_the_navigation_s_blocked_rule_has_the_live_demo_s_numbers():
    blocked, detection = NavConfig().blocked, LiveConfig().detection
    assert blocked.stop_distance == detection.stop_distance
    assert blocked.corridor_half_width == detection.corridor_half_width
    assert blocked.patience == detection.patience


def test_the_navigation_drives_at_the_live_demo_s_speeds_and_period():
    nav, live = NavConfig(), LiveConfig().drive
    assert (nav.drive.cruise_speed, nav.drive.turn_speed) == (live.cruise_speed, live.turn_speed)
    assert 1.0 / nav.rate == live.control_period


def test_the_navigation_s_stall_rule_has_the_live_demo_s_numbers():
    progress, detection = NavConfig().progress, LiveConfig().detection
    assert (progress.stall_time, progress.stall_progress) == (
        detection.stall_time,
        detection.stall_progress,
    )
