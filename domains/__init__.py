"""PDDL and PPDDL domain files read by homekb.planning (data, not code)."""
