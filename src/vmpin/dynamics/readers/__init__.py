"""Readers of hydrodynamic parameters: one file per format (placeholder, see registry.py)."""
