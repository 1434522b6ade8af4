"""Thresholds of the checks, in one place with their reasons.

They are deliberately far beyond any real robot: they catch typos and
overflow, not unusual designs.
"""

from __future__ import annotations

from vmpin.structure import SINGULAR_TOL

#: Files larger than this are refused before they are read (20 MiB; the
#: largest example-robot-data URDF, pr2, is 130 kB).
MAX_FILE_BYTES = 20 * 1024 * 1024

#: Largest accepted magnitude per kind of number (SI units).
LIMITS: dict[str, float] = {
    "length": 1e6,    # m: origins, geometry sizes (1000 km)
    "angle": 1e6,     # rad: rpy (float resolution there is still 1e-10 rad)
    "mass": 1e9,      # kg: a loaded supertanker is ~5e8 kg
    "inertia": 1e15,  # kg m^2: 1e9 kg at 1 km
    "scale": 1e6,     # mesh scale factors
}

#: Inertia tolerances: an eigenvalue may be as negative as
#: ``-(REL_TOL * largest + ABS_TOL)`` and the triangle inequality may fail by
#: as much before the inertia is called non-physical (ABS_TOL: 1 mg at 1 mm).
INERTIA_REL_TOL = 1e-6
INERTIA_ABS_TOL = 1e-12

#: Singularity threshold of :func:`~vmpin.models.validate.check_model`: the one of the checker
#: (``vmpin.structure.SINGULAR_TOL``, also in ``checks/tolerances.py``), applied to the
#: Jacobi-scaled M and to each joint's Jacobi-scaled diagonal block, so that neither the
#: units nor a light link next to a heavy vehicle makes M "singular".
SINGULAR_REL_TOL = SINGULAR_TOL
