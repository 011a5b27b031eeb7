"""The single-truck hardware mode (thesis §6): the fleet's agent code, N = 1, on real ports."""
