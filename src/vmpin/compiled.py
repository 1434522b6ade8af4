"""Optional compiled kernels (numba): the hot paths of state checks and link sums.

At robot size numpy's per-call overhead (1-3 us a call on the reference machine)
dominates: the numpy route of ``LinkKinematics`` takes ~35 numpy calls per C.
With numba installed (``pip install numba``) the same sums are one compiled call;
without it, or with ``VMPIN_NO_NUMBA=1``, vmpin uses the numpy route. Both routes
compute the same formulas and are tested against each other and against the
per-link reference (``tests/test_bench.py``). Kernels are cached on disk by numba
(``cache=True``): the first process compiles them once (a few seconds).

``link_sums`` evaluates, for a formulation ``kind``,

    sum_i J_i'^T [oI_i | -B_i] [dJ_i'; J_i']     (links.py explains the world-frame form)

with ``J' = J T``, ``dJ' = dJ T + J Tdot`` for ``T = blockdiag(Tb, I)`` (no change when
``Tb`` is empty), B_i from ``kind``: ``BODY`` ``oI (nu x) + W(oI nu)`` (eq. 7, 13),
``NEWTON_EULER`` ``oI (nu x) + (oI (nu x))^T``, ``MDOT_HALF`` ``oI (nu x)``.
"""

from __future__ import annotations

import os

import numpy as np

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

    @njit(cache=True, nogil=True)
    def euler_zyx_base(roll, pitch, yaw, v, with_dot, Tb, Tb_dot):  # pragma: no cover - compiled
        """euler_zyx.py's ``T_b = blockdiag(R^T, T_Theta^-1)`` (R = Rz Ry Rx) and, when
        ``with_dot``, ``d/dt T_b = blockdiag(-hat(omega_b) R^T, d/dt T_Theta^-1)`` along ``v``."""
        sf, cf = np.sin(roll), np.cos(roll)
        st, ct = np.sin(pitch), np.cos(pitch)
        sy, cy = np.sin(yaw), np.cos(yaw)
        for r in range(6):
            for c in range(6):
                Tb[r, c] = 0.0
        # R^T, R = Rz(yaw) Ry(pitch) Rx(roll)
        Tb[0, 0] = cy * ct
        Tb[1, 0] = cy * st * sf - sy * cf
        Tb[2, 0] = cy * st * cf + sy * sf
        Tb[0, 1] = sy * ct
        Tb[1, 1] = sy * st * sf + cy * cf
        Tb[2, 1] = sy * st * cf - cy * sf
        Tb[0, 2] = -st
        Tb[1, 2] = ct * sf
        Tb[2, 2] = ct * cf
        Tb[3, 3] = 1.0
        Tb[3, 5] = -st
        Tb[4, 4] = cf
        Tb[4, 5] = sf * ct
        Tb[5, 4] = -sf
        Tb[5, 5] = cf * ct
        if not with_dot:
            return
        for r in range(6):
            for c in range(6):
                Tb_dot[r, c] = 0.0
        w0 = v[3] + Tb[3, 5] * v[5]              # omega_b = T_Theta^-1 rates
        w1 = Tb[4, 4] * v[4] + Tb[4, 5] * v[5]
        w2 = Tb[5, 4] * v[4] + Tb[5, 5] * v[5]
        for c in range(3):                       # -hat(omega_b) R^T
            a0, a1, a2 = Tb[0, c], Tb[1, c], Tb[2, c]
            Tb_dot[0, c] = -(-w2 * a1 + w1 * a2)
            Tb_dot[1, c] = -(w2 * a0 - w0 * a2)
            Tb_dot[2, c] = -(-w1 * a0 + w0 * a1)
        dr, dp = v[3], v[4]
        Tb_dot[3, 5] = -ct * dp
        Tb_dot[4, 4] = -sf * dr
        Tb_dot[4, 5] = cf * ct * dr - sf * st * dp
        Tb_dot[5, 4] = -cf * dr
        Tb_dot[5, 5] = -sf * ct * dr - cf * st * dp

    @njit(cache=True, nogil=True)
    def euler_zyx_configuration(q, q_copy, q_pin):  # pragma: no cover - compiled
        """euler_zyx.py's Pinocchio q: ``[x y z, quaternion (x y z w) of Rz Ry Rx, joints]``
        with the sign ``pin.Quaternion(R)`` gives it, and a copy of ``q``. False when an entry
        is not finite."""
        for i in range(q.shape[0]):
            if not np.isfinite(q[i]):
                return False
            q_copy[i] = q[i]
        hr, hp, hy = 0.5 * q[3], 0.5 * q[4], 0.5 * q[5]
        sr, cr, sp, cp, sy, cy = np.sin(hr), np.cos(hr), np.sin(hp), np.cos(hp), np.sin(hy), np.cos(hy)
        q_pin[0], q_pin[1], q_pin[2] = q[0], q[1], q[2]
        q_pin[3] = sr * cp * cy - cr * sp * sy
        q_pin[4] = cr * sp * cy + sr * cp * sy
        q_pin[5] = cr * cp * sy - sr * sp * cy
        q_pin[6] = cr * cp * cy + sr * sp * sy
        # the sign Eigen's matrix-to-quaternion picks: w > 0 if trace > 0, else the component
        # of the largest diagonal entry of R > 0
        d0 = np.cos(q[5]) * np.cos(q[4])
        d1 = np.sin(q[5]) * np.sin(q[4]) * np.sin(q[3]) + np.cos(q[5]) * np.cos(q[3])
        d2 = np.cos(q[4]) * np.cos(q[3])
        if d0 + d1 + d2 > 0:
            k = 6
        elif d0 >= d1 and d0 >= d2:
            k = 3
        elif d1 >= d2:
            k = 4
        else:
            k = 5
        if q_pin[k] < 0:
            for i in range(3, 7):
                q_pin[i] = -q_pin[i]
        for i in range(6, q.shape[0]):
            q_pin[i + 1] = q[i]
        return True

    @njit(cache=True, nogil=True)
    def euler_zyx_prepare(q, q_copy, q_pin, Tb):  # pragma: no cover - compiled
        """:func:`euler_zyx_configuration` and ``T_b`` (:func:`euler_zyx_base`) in one call."""
        if not euler_zyx_configuration(q, q_copy, q_pin):
            return False
        euler_zyx_base(q[3], q[4], q[5], q[:6], False, Tb, Tb)
        return True

    @njit(cache=True, nogil=True)
    def euler_zyx_velocity(q, v, Tb, v_body, Tb_dot):  # pragma: no cover - compiled
        """``v_body = T v`` and ``d/dt T_b`` along ``v`` for a checked euler-zyx ``q``, ``T_b`` of
        it; False when ``v`` has a non-finite entry."""
        for i in range(v.shape[0]):
            if not np.isfinite(v[i]):
                return False
            v_body[i] = v[i]
        for r in range(6):
            acc = 0.0
            for k in range(6):
                acc += Tb[r, k] * v[k]
            v_body[r] = acc
        scratch = np.empty((6, 6))
        euler_zyx_base(q[3], q[4], q[5], v, True, scratch, Tb_dot)
        return True

    @njit(cache=True, nogil=True)
    def euler_zyx_checked(q, q_copy, q_pin, Tb, group_ptr, group_idx, scratch, tolerance, round_off):  # pragma: no cover
        """:func:`euler_zyx_prepare` plus :func:`normalize_units` on the Pinocchio q (the joints'
        unit groups) in one call: True when ``q`` is a valid state."""
        if not euler_zyx_prepare(q, q_copy, q_pin, Tb):
            return False
        return normalize_units(q_pin, scratch, group_ptr, group_idx, tolerance, round_off) == -1
