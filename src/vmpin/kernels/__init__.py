"""Optional compiled kernels (numba) for the hot paths, one file per concept, each the
twin of the numpy code it replaces:

- ``states.py``: ``normalize_units``, ``all_finite`` (twin: ``vmpin/state.py``);
- ``link_sums.py``: ``link_sums`` and its index packing (twin: ``vmpin/formulations/links.py``);
- ``velocity_change.py``: ``congruence_symmetric``, ``body_velocity``
  (twin: ``vmpin/formulations/velocity_change.py``);
- ``euler_zyx.py``: ``euler_zyx_*`` (twin: ``vmpin/formulations/euler_zyx.py``).

At robot size numpy's per-call overhead (1-3 us a call on the reference machine)
dominates: the numpy route of ``LinkKinematics`` takes ~35 numpy calls per C.
With numba installed (``pip install numba``) the same sums are one compiled call;
without it, or with ``VMPIN_NO_NUMBA=1``, vmpin uses the numpy route. Both routes
compute the same formulas and are tested against each other and against the
per-link reference (``tests/test_bench.py``). Kernels are cached on disk by numba
(``cache=True``): the first process compiles them once (a few seconds).

This file only holds the switch: :data:`ENABLED` (numba imported and not turned off),
and each kernel file defines its kernels only when it is set.
"""

from __future__ import annotations

import os

try:
    if os.environ.get("VMPIN_NO_NUMBA"):
        raise ImportError("VMPIN_NO_NUMBA is set")
    from numba import njit
except ImportError:          # numpy route only
    njit = None

ENABLED = njit is not None


def numba_installed() -> bool:
    """Whether numba could be imported (even when ``VMPIN_NO_NUMBA`` turns it off)."""
    import importlib.util

    return importlib.util.find_spec("numba") is not None


def backend() -> str:
    """``"numba"`` or ``"numpy"``: which route the formulations take."""
    return "numba" if ENABLED else "numpy"
