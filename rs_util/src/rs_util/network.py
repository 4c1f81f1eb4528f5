"""A free TCP port on this machine, for a ROS master of one's own (benchmarks, crash
tests, the live demo's measurement): a user's master and other runs' go on beside it."""

from __future__ import annotations

import socket


def free_port(host: str = "127.0.0.1") -> int:
    """A port nothing listens on now (the OS's choice; another process may take it later)."""
    with socket.socket() as probe:
        probe.bind((host, 0))
        return probe.getsockname()[1]
