"""rs_exp."""
