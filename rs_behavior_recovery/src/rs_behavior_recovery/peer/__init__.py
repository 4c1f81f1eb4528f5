"""Peers: off-the-shelf learners through the same plug-in point, the yardsticks a user
would pick instead of the thesis's recoverers (``peer/vw``: Vowpal Wabbit's contextual
bandit)."""
