"""Finite-element models built from stiffkit mechanisms (independent checks)."""
