"""rs_behavior_recovery."""
