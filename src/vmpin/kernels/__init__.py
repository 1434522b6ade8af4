"""Compiled kernels (numba) that are not link sums, one file per concept, each the twin of
numpy (or Pinocchio) code it is tested against, and the switch every compiled file reads:

- ``velocity_change.py``, ``euler_zyx.py``: ``T_b``, ``d/dt T_b`` of mixed, inertial and
  euler-zyx (twins: ``vmpin/formulations/mixed.py``, ``inertial.py``, ``euler_zyx.py``), inlined
  into the link-sum engine's entry points (``vmpin/linksums/``, which holds the link kernels);
- ``spectrum.py``: extreme eigenvalues of stacks of M (twin: ``numpy.linalg.eigvalsh``);
- ``states.py``: ``normalize_units``, ``all_finite`` (twin: ``vmpin/state.py``).

At robot size numpy's per-call overhead (1-3 us a call) dominates: the numpy route of a C
takes ~35 numpy calls, the compiled one a single call. numba is a dependency of vmpin;
``VMPIN_NO_NUMBA=1`` (or numba missing) runs the numpy route, which computes the same
formulas and is what the kernels are tested against (``tests/test_link_sums.py``,
``test_kinematics.py``, ``test_kernels.py``, ``test_spectrum.py``). Kernels are cached on
disk by numba (``cache=True``): the first process of an installation compiles them (tens of
seconds), later ones load them (``benchmarks/startup.py`` measures both; docs/performance.md).

This file holds the switch: :data:`ENABLED` (numba imported and not turned off), and
each kernel file defines its kernels only when it is set. It also keeps numba's disk cache
honest: numba keys a cached entry point on its own source file only, so editing a kernel
that an entry point calls from another file (``velocity_change.py`` under
``vmpin/linksums/entry_points.py``) would keep the old machine code running.
:func:`_invalidate_stale_cache` stamps a cache with a hash of the sources it depends on and
empties it when they change (``vmpin/linksums/__init__.py`` stamps its own with its compiled
files and this folder's).
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

try:
    if os.environ.get("VMPIN_NO_NUMBA"):
        raise ImportError("VMPIN_NO_NUMBA is set")
    from numba import njit
except ImportError:          # numpy route only
    njit = None

ENABLED = njit is not None
_STAMP = "vmpin-kernels.sha256"


def _invalidate_stale_cache(folder: Path = Path(__file__).resolve().parent, sources: list[Path] | None = None) -> bool:
    """Empty numba's cache in ``folder/__pycache__`` when any of ``sources`` (default: every
    ``folder/*.py``; a folder whose kernels inline others' names those too) changed since it was
    written (True if it was emptied). Best effort: an unwritable cache (an installed package;
    numba then caches elsewhere, and an upgrade rewrites every file) is left alone."""
    digest = hashlib.sha256()
    for source in sorted(folder.glob("*.py")) if sources is None else sorted(sources):
        digest.update(source.parent.name.encode() + b"/" + source.name.encode() + b"\0" + source.read_bytes())
    cache = folder / "__pycache__"
    stamp = cache / _STAMP
    try:
        if stamp.is_file() and stamp.read_text() == digest.hexdigest():
            return False
        emptied = False
        for entry in list(cache.glob("*.nbi")) + list(cache.glob("*.nbc")):
            entry.unlink()
            emptied = True
        cache.mkdir(exist_ok=True)
        stamp.write_text(digest.hexdigest())
        return emptied
    except OSError:
        return False


if ENABLED:
    _invalidate_stale_cache()


def numba_installed() -> bool:
    """Whether numba could be imported (even when ``VMPIN_NO_NUMBA`` turns it off)."""
    import importlib.util

    return importlib.util.find_spec("numba") is not None


def backend() -> str:
    """``"numba"`` or ``"numpy"``: which route the formulations take."""
    return "numba" if ENABLED else "numpy"
