"""Compiled velocity-change products (numba); twin of ``vmpin/formulations/velocity_change.py``
(``M' = T^T M T`` and ``v_body = T v`` for ``T = blockdiag(Tb, I)``), used there when
:data:`vmpin.kernels.ENABLED`."""

from __future__ import annotations

import numpy as np

from . import ENABLED, njit


if ENABLED:
    @njit(cache=True, nogil=True)
    def congruence_symmetric(M, Tb):  # pragma: no cover - compiled
        """``M <- sym(T^T M T)`` in place for ``T = blockdiag(Tb, I)`` (velocity_change.py)."""
        nv = M.shape[0]
        tmp = np.empty((nv, 6))
        for r in range(nv):                      # M T: base columns
            for c in range(6):
                acc = 0.0
                for k in range(6):
                    acc += M[r, k] * Tb[k, c]
                tmp[r, c] = acc
        for r in range(nv):
            for c in range(6):
                M[r, c] = tmp[r, c]
        for c in range(nv):                      # T^T (M T): base rows
            for r in range(6):
                acc = 0.0
                for k in range(6):
                    acc += Tb[k, r] * M[k, c]
                tmp[c, r] = acc
        for c in range(nv):
            for r in range(6):
                M[r, c] = tmp[c, r]
        for r in range(nv):
            for c in range(r + 1, nv):
                s = 0.5 * (M[r, c] + M[c, r])
                M[r, c] = s
                M[c, r] = s
        return M

    @njit(cache=True, nogil=True)
    def body_velocity(Tb, v):  # pragma: no cover - compiled
        """``v_body = T v`` for ``T = blockdiag(Tb, I)``, a new array."""
        out = v.copy()
        for r in range(6):
            acc = 0.0
            for k in range(6):
                acc += Tb[r, k] * v[k]
            out[r] = acc
        return out
