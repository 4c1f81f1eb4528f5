"""rs_util."""
