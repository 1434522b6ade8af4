"""Compiled link sums (numba); twin of ``vmpin/formulations/links.py``
(``LinkKinematics.sums``, the numpy route), used there when :data:`vmpin.kernels.ENABLED`.

``link_sums`` evaluates, for a formulation ``kind``,

    sum_i J_i'^T [oI_i | -B_i] [dJ_i'; J_i']     (links.py explains the world-frame form)

with ``J' = J T``, ``dJ' = dJ T + J Tdot`` for ``T = blockdiag(Tb, I)`` (no change when
``Tb`` is empty), B_i from ``kind``: ``BODY`` ``oI (nu x) + W(oI nu)`` (eq. 7, 13),
``NEWTON_EULER`` ``oI (nu x) + (oI (nu x))^T``, ``MDOT_HALF`` ``oI (nu x)``.
"""

from __future__ import annotations

import numpy as np

from . import ENABLED, njit

BODY, NEWTON_EULER, MDOT_HALF = 0, 1, 2


def work_size(n: int, nv: int) -> int:
    """Floats of :func:`link_sums`'s scratch buffer."""
    return 18 * nv + 78 * n + 132


def pack_links(n: int, nv: int, first, parent, owner, own_start, own_end, sup_ptr, sup_idx) -> np.ndarray:
    """The index arrays of :func:`link_sums` in one int64 array: a 9-entry header
    ``(n, nv, offset of each array)`` then the arrays."""
    parts = [np.asarray(a, dtype=np.int64) for a in (first, parent, owner, own_start, own_end, sup_ptr, sup_idx)]
    offsets = np.cumsum([9] + [len(a) for a in parts[:-1]])
    return np.concatenate([np.array([n, nv], dtype=np.int64), offsets.astype(np.int64)] + parts)


if ENABLED:
    @njit(cache=True, nogil=True)
    def link_sums(Ja, dJa, v, ints, scale, kind, Tb, Tb_dot, work, out):  # pragma: no cover - compiled
        """See the module docstring. ``Ja``/``dJa``: probe-model ``data.J``/``data.dJ``; ``v``
        Pinocchio's (body) velocity; ``ints`` the model's index arrays packed by
        :func:`pack_links` (fewer arguments: numba's dispatch costs ~0.1 us each); ``work`` a
        scratch buffer of :func:`work_size` floats (no allocation per call)."""
        n, nv = ints[0], ints[1]
        first = ints[ints[2]:ints[2] + n]
        parent = ints[ints[3]:ints[3] + n]
        owner = ints[ints[4]:ints[4] + nv]
        own_start = ints[ints[5]:ints[5] + n]
        own_end = ints[ints[6]:ints[6] + n]
        sup_ptr = ints[ints[7]:ints[7] + n + 1]
        sup_idx = ints[ints[8]:]
        # J' and [dJ'; J']
        o = 0
        JL = work[o:o + 6 * nv].reshape((6, nv))
        o += 6 * nv
        JR = work[o:o + 12 * nv].reshape((12, nv))
        o += 12 * nv
        nu = work[o:o + 6 * n].reshape((n, 6))
        o += 6 * n
        E = work[o:o + 72 * n].reshape((n, 6, 12))
        o += 72 * n
        X = work[o:o + 36].reshape((6, 6))
        oI = work[o + 36:o + 72].reshape((6, 6))
        T = work[o + 72:o + 108].reshape((6, 6))
        h = work[o + 108:o + 114]
        f = work[o + 114:o + 120]
        g = work[o + 120:o + 132]
        for r in range(6):
            for b in range(nv):
                JL[r, b] = Ja[r, b]
                JR[r, b] = dJa[r, b]
                JR[6 + r, b] = Ja[r, b]
        if Tb.shape[0] == 6:
            for r in range(6):
                for c in range(6):
                    sj = 0.0
                    sd = 0.0
                    for k in range(6):
                        sj += Ja[r, k] * Tb[k, c]
                        sd += dJa[r, k] * Tb[k, c] + Ja[r, k] * Tb_dot[k, c]
                    JL[r, c] = sj
                    JR[6 + r, c] = sj
                    JR[r, c] = sd
        for i in range(n):              # nu: world twists, parent before child
            p = parent[i]
            for r in range(6):
                nu[i, r] = nu[p, r] if p >= 0 else 0.0
            for b in range(own_start[i], own_end[i]):
                vb = v[b]
                for r in range(6):
                    nu[i, r] += Ja[r, b] * vb
            # X = Ad(oM_c^-1) = [[E^T, F^T], [0, E^T]] from the probe block [F; E], rows scaled
            c0 = first[i]
            for r in range(3):
                for c in range(3):
                    e = Ja[3 + c, c0 + r]
                    X[r, c] = e * scale[i, r]
                    X[r, 3 + c] = Ja[c, c0 + r] * scale[i, r]
                    X[3 + r, 3 + c] = e * scale[i, 3 + r]
                    X[3 + r, c] = 0.0
            for r in range(6):                       # oI = Xs^T Xs
                for c in range(r, 6):
                    acc = 0.0
                    for k in range(6):
                        acc += X[k, r] * X[k, c]
                    oI[r, c] = acc
                    oI[c, r] = acc
            vx, vy, vz, wx, wy, wz = nu[i, 0], nu[i, 1], nu[i, 2], nu[i, 3], nu[i, 4], nu[i, 5]
            for r in range(6):
                acc = 0.0
                for k in range(6):
                    acc += oI[r, k] * nu[i, k]
                h[r] = acc
                # T = oI (nu x), (nu x) = [[w^, v^], [0, w^]]
                a0, a1, a2, a3, a4, a5 = oI[r, 0], oI[r, 1], oI[r, 2], oI[r, 3], oI[r, 4], oI[r, 5]
                T[r, 0] = a1 * wz - a2 * wy
                T[r, 1] = a2 * wx - a0 * wz
                T[r, 2] = a0 * wy - a1 * wx
                T[r, 3] = a1 * vz - a2 * vy + a4 * wz - a5 * wy
                T[r, 4] = a2 * vx - a0 * vz + a5 * wx - a3 * wz
                T[r, 5] = a0 * vy - a1 * vx + a3 * wy - a4 * wx
            for r in range(6):
                for c in range(6):
                    E[i, r, c] = oI[r, c]
                    if kind == 1:
                        E[i, r, 6 + c] = -(T[r, c] + T[c, r])
                    else:
                        E[i, r, 6 + c] = -T[r, c]
            if kind == 0:                            # - W(h), W(h) = [[0, p^], [p^, l^]]
                px, py, pz, lx, ly, lz = h[0], h[1], h[2], h[3], h[4], h[5]
                E[i, 0, 10] += pz
                E[i, 0, 11] -= py
                E[i, 1, 9] -= pz
                E[i, 1, 11] += px
                E[i, 2, 9] += py
                E[i, 2, 10] -= px
                E[i, 3, 7] += pz
                E[i, 3, 8] -= py
                E[i, 4, 6] -= pz
                E[i, 4, 8] += px
                E[i, 5, 6] += py
                E[i, 5, 7] -= px
                E[i, 3, 10] += lz
                E[i, 3, 11] -= ly
                E[i, 4, 9] -= lz
                E[i, 4, 11] += lx
                E[i, 5, 9] += ly
                E[i, 5, 10] -= lx
        for i in range(n - 1, 0, -1):                # subtree sums, children after parents
            p = parent[i]
            if p >= 0:
                for r in range(6):
                    for c in range(12):
                        E[p, r, c] += E[i, r, c]
        for a in range(nv):
            for b in range(nv):
                out[a, b] = 0.0
        for b in range(nv):
            lk = owner[b]
            for r in range(6):
                acc = 0.0
                for k in range(12):
                    acc += E[lk, r, k] * JR[k, b]
                f[r] = acc
            for k in range(12):
                acc = 0.0
                for r in range(6):
                    acc += E[lk, r, k] * JL[r, b]
                g[k] = acc
            for s in range(sup_ptr[lk], sup_ptr[lk + 1]):
                a = sup_idx[s]
                acc = 0.0
                for r in range(6):
                    acc += JL[r, a] * f[r]
                out[a, b] = acc                      # the deeper link is b's
                if owner[a] != lk:
                    acc = 0.0
                    for k in range(12):
                        acc += g[k] * JR[k, a]
                    out[b, a] = acc                  # the deeper link is b's, b the row
        return out
