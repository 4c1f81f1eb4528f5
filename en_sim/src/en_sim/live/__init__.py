"""The live demo: RITA in the pybullet arena, carrying out the brain's behaviours.

`ArenaWorld` (ROS-free) builds the failure situations of a scenario in `en_sim` and
executes `enter_room`, `push`, `ask` and `alternative_route` in the physics; the
`rita_sim` node (`rita_sim_node`) wraps it with ROS topics; `measure` runs the demo and
writes its figures. See docs/live_demo.md.
"""

from .config import LiveConfig, load_config
from .world import ArenaWorld, Episode, FailureNotice, Report, Said

__all__ = ["ArenaWorld", "Episode", "FailureNotice", "LiveConfig", "Report", "Said", "load_config"]
