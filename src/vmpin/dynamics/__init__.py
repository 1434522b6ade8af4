"""Terms beside M and C: gravity, buoyancy and the fluid's added mass, damping and current.

- ``parameters.py``: the per-link records in vmpin's one convention (``Hydrodynamics``);
- ``readers/``: one file per hydrodynamic format (uuv_simulator, gz-sim, a dict), behind
  ``readers.read``, ``load``'s one hook (``readers/registry.py``);
- ``validation.py``: added mass symmetric PSD, damping dissipative (refuse or warn, with the state);
- the terms: ``added_mass.py``, ``damping.py``, ``restoring.py``, gathered per model by
  ``environment.py`` (what the formulations take); ``fluid_rnea.py``: RNEA with the fluid's wrenches.

The convention and each format's conversion: ``docs/hydrodynamics.md``.
"""

from __future__ import annotations

from .environment import Environment
from .parameters import FOSSEN_FLIP, Hydrodynamics, LinkHydrodynamics
from .fluid_rnea import Reference

__all__ = ["FOSSEN_FLIP", "Environment", "Hydrodynamics", "LinkHydrodynamics", "Reference"]
