"""Learned recovery in front of any action server (the ``recovery_layer`` node).

:mod:`.recoveries` reads the recoveries file, :mod:`.config` the node's parameters,
:mod:`.core` forwards a goal and recovers its failures with a recoverer (all ROS-free);
:mod:`.ros_actions` and :mod:`.node` are its actionlib side. See docs/recovery_layer.md.
"""
