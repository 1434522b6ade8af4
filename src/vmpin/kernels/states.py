"""Compiled state checks (numba); twin of ``vmpin/state.py`` (``StateSpace.check_q`` and
``as_vector``'s finiteness test), used there when :data:`vmpin.kernels.ENABLED`."""

from __future__ import annotations

import numpy as np

from . import ENABLED, njit


if ENABLED:
    @njit(cache=True, nogil=True)
    def normalize_units(q, out, group_ptr, group_idx, tolerance, round_off):  # pragma: no cover - compiled
        """Copy ``q`` into ``out`` and renormalize its unit groups. Returns -1 when fine,
        -2 for a non-finite entry, else the first group whose norm is off by > tolerance."""
        for i in range(q.shape[0]):
            x = q[i]
            if not np.isfinite(x):
                return -2
            out[i] = x
        for g in range(group_ptr.shape[0] - 1):
            s = 0.0
            for k in range(group_ptr[g], group_ptr[g + 1]):
                s += out[group_idx[k]] * out[group_idx[k]]
            norm = np.sqrt(s)
            if abs(norm - 1.0) > tolerance:
                return g
            if abs(norm - 1.0) > round_off:
                for k in range(group_ptr[g], group_ptr[g + 1]):
                    out[group_idx[k]] /= norm
        return -1

    @njit(cache=True, nogil=True)
    def all_finite(x):  # pragma: no cover - compiled
        for i in range(x.shape[0]):
            if not np.isfinite(x[i]):
                return False
        return True
