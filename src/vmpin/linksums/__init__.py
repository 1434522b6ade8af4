"""The link-sum engine: M, C and Mdot as sums over links (eq. 6, 7, 13 of From et al. 2012),
for every formulation, on three routes that compute the same numbers.

Where to start: :class:`LinkKinematics` (``engine.py``) is the one object a formulation holds;
its methods are the entry points, one per quantity:

- ``inertia(q, T=None)``: ``M`` (eq. 6), or ``T^T M T`` for a velocity change;
- ``sums(q, v, kind, T=None)``: ``sum_i J_i^T (oI_i dJ_i - B_i J_i)`` of ``kind`` (``BODY``: the
  paper's C, eq. 7; ``NEWTON_EULER``: the Newton-Euler C; ``MDOT_HALF``: ``A`` with Mdot = A + A^T);
- ``inertia_and_sums(q, v, kind, T=None)``: both at one state in one call;
- ``inertia_batch(qs)``, ``sums_batch(qs, vs, kind)``: stacks of states;
- ``compute(q, v)``, ``compute_reference(q, v)``: the per-link ``P_i``, ``Pdot_i`` (eq. 19).

The route (``"compiled"``, ``"pinocchio"``, ``"numpy"``) is chosen in one place,
``routes.choose``; ``routes.py`` also builds each route's shortest path from a call to its kernel.

The files, in the order the data flows:

- ``model_tables.py``: what is derived once per model: the route, the tree, the origin of the
  sums' frame, and the packed tables;
- ``layout.py``: the packed tables ``ints``/``buf`` every route reads and writes (named slots,
  one layout for all routes; :func:`layout.views` gives their numpy views by name);
- ``pinocchio_binding.py``: Pinocchio's placements and Jacobians read in place (one object
  that holds the views of the robot's ``pin.Data`` and writes their addresses into the tables);
- ``compiled_kinematics.py``: forward kinematics of the common joints (numba);
- ``compiled_inertias.py``: world and composite link inertias (numba);
- ``compiled_sums.py``: the sums (numba), inlined into
- ``entry_points.py``: the compiled entry points, one per quantity;
- ``numpy_twin.py``: the same sums in numpy, readable, on the same tables: the oracle the
  compiled route is tested against (``tests/test_link_sums.py``) and what runs without numba
  (``VMPIN_NO_NUMBA=1``);
- ``engine.py``: :class:`LinkKinematics`, which ties them together.

Velocity changes (``T_b`` of the mixed, inertial and euler-zyx formulations) and the state
check's unit-group kernel are compiled in ``vmpin/kernels/`` (``velocity_change.py``,
``euler_zyx.py``, ``states.py``) and inlined here; numba's disk cache of this folder is
stamped with its compiled files and those of ``vmpin/kernels`` they inline
(:data:`COMPILED_SOURCES`, :data:`KERNEL_SOURCES`, ``vmpin.kernels._invalidate_stale_cache``).
"""

from __future__ import annotations

from pathlib import Path

from .. import kernels

#: the files numba compiles here, and those of ``vmpin/kernels`` they inline (the njit switch, the
#: velocity changes, the unit-group check): their cache is kept while these are unchanged; editing
#: the Python-only files (engine, routes, the twin) or another kernel (spectrum) keeps it
COMPILED_SOURCES = ("layout.py", "compiled_kinematics.py", "compiled_inertias.py", "compiled_sums.py",
                    "entry_points.py")
KERNEL_SOURCES = ("__init__.py", "velocity_change.py", "euler_zyx.py", "states.py")

if kernels.ENABLED:
    _here, _kernels = Path(__file__).resolve().parent, Path(kernels.__file__).resolve().parent
    kernels._invalidate_stale_cache(_here, [_here / name for name in COMPILED_SOURCES]
                                    + [_kernels / name for name in KERNEL_SOURCES])

from .engine import ROUTES, LinkKinematics, LinkState, rigid_inertias  # noqa: E402
from .layout import BODY, MDOT_HALF, NEWTON_EULER  # noqa: E402

__all__ = ["BODY", "MDOT_HALF", "NEWTON_EULER", "ROUTES", "LinkKinematics", "LinkState", "rigid_inertias"]
