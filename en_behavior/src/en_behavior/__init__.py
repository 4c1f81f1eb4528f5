"""en_behavior."""
