"""RITA's navigation (thesis appendix B, en_nav): a move_base action server over cmd_vel.

The controller and the blocked rule are plain Python (`en_nav.navigation`, ROS-free); the
`move_base` node (`en_nav.move_base_node`) serves ``move_base_msgs/MoveBaseAction`` with
them over the robot's topics: odometry and the laser scan in, ``cmd_vel`` out.
"""

from en_nav.config import NavConfig, load_config
from en_nav.navigation import Navigation, Outcome, Pose, Step, corridor_distance

__all__ = [
    "NavConfig",
    "Navigation",
    "Outcome",
    "Pose",
    "Step",
    "corridor_distance",
    "load_config",
]
