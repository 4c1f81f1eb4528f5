"""rs_symbol_grounding."""
