"""Compiled link sums (numba); twin of ``vmpin/formulations/link_sums.py`` (the numpy route,
``LinkKinematics`` on ``VMPIN_NO_NUMBA=1``), tested against it and against the per-link
reference route.

With ``J_i`` the world Jacobian masked to link ``i``'s support, ``nu_i`` its world twist,
``oI_i = X_i^T I_i X_i`` (``X_i = Ad(oM_i^-1)``, ``I_i`` the link inertia in its joint frame,
an input: any symmetric 6x6) and ``B_i`` of ``kind``:

    M     = sum_i J_i^T oI_i J_i                                  (eq. 6)
    sums  = sum_i J_i^T [oI_i | -B_i] [dJ_i; J_i]                 (eq. 7 and its kin)

``BODY``: ``B = oI (nu x) + W(oI nu)`` (eq. 7, 13), ``NEWTON_EULER``: ``oI (nu x) + (oI (nu x))^T``,
``MDOT_HALF``: ``oI (nu x)`` (``Mdot = A + A^T``). With a velocity change ``T = blockdiag(Tb, I)``
(``T`` holds ``Tb`` and ``d/dt Tb``) the same sums use ``J' = J T``, ``dJ' = dJ T + J Tdot``: that
is ``T^T M T`` and ``T^T (C T + M Tdot)``. Like CRBA, a sum over links is a sum over each
column's subtree: only ``72`` floats per link and ``nv x nv`` appear.

Entry points take the packed ``ints``/``buf`` of ``layout.py``; ``*_fk`` run the compiled
forward kinematics first (``kinematics.py``), ``*_given`` take Pinocchio's placements and
Jacobians (every joint type). They return 0, or the status of the forward kinematics.
"""

from __future__ import annotations

import numpy as np

from . import ENABLED, njit
from . import layout as L
from .layout import BODY, MDOT_HALF, NEWTON_EULER  # noqa: F401 - the kinds, re-exported

if ENABLED:
    from .kinematics import forward_kinematics

    _OPTIONS = dict(cache=True, nogil=True, error_model="numpy")

    @njit(inline="always", **_OPTIONS)
    def world_inertias(lc, ls):  # pragma: no cover - compiled
        """``oI_k = X^T I_k X``, ``X = Ad(oM_k^-1) = blockdiag(R, R)^T Tr`` with ``Tr = [[I, -p^], [0, I]]``:
        ``Y = blockdiag(R, R) I blockdiag(R, R)^T``, then ``oI = Tr^T Y Tr``."""
        R, Z, Y = np.empty((3, 3)), np.empty((6, 6)), np.empty((6, 6))
        M, I0, O = L.OM, L.INERTIA, L.OI
        for k in range(ls.shape[0]):
            for r in range(3):
                for c in range(3):
                    R[r, c] = ls[k, M + 3 * c + r]
            for r in range(6):                        # Z = I blockdiag(R, R)^T
                for bc in range(0, 6, 3):
                    i0, i1, i2 = lc[k, I0 + 6 * r + bc], lc[k, I0 + 6 * r + bc + 1], lc[k, I0 + 6 * r + bc + 2]
                    for c in range(3):
                        Z[r, bc + c] = i0 * R[c, 0] + i1 * R[c, 1] + i2 * R[c, 2]
            for br in range(0, 6, 3):                 # Y = blockdiag(R, R) Z
                for r in range(3):
                    for c in range(6):
                        Y[br + r, c] = R[r, 0] * Z[br, c] + R[r, 1] * Z[br + 1, c] + R[r, 2] * Z[br + 2, c]
            px, py, pz = ls[k, M + 9], ls[k, M + 10], ls[k, M + 11]
            for c in range(6):                        # Tr^T Y: bottom rows += p x (top rows)
                Y[3, c] += py * Y[2, c] - pz * Y[1, c]
                Y[4, c] += pz * Y[0, c] - px * Y[2, c]
                Y[5, c] += px * Y[1, c] - py * Y[0, c]
            for r in range(6):                        # (Tr^T Y) Tr: right columns += (left columns) (-p^)
                a0, a1, a2 = Y[r, 0], Y[r, 1], Y[r, 2]
                Y[r, 3] += a2 * py - a1 * pz
                Y[r, 4] += a0 * pz - a2 * px
                Y[r, 5] += a1 * px - a0 * py
            for r in range(6):                        # exactly symmetric (the inputs are symmetric)
                ls[k, O + 7 * r] = Y[r, r]
                for c in range(r + 1, 6):
                    x = 0.5 * (Y[r, c] + Y[c, r])
                    ls[k, O + 6 * r + c] = x
                    ls[k, O + 6 * c + r] = x

    @njit(inline="always", **_OPTIONS)
    def _changed_columns(cs, T, with_rates):  # pragma: no cover - compiled
        """``J' = J T`` and (``with_rates``) ``[dJ T + J Tdot; J T]`` (``T = blockdiag(T[0], I)``)."""
        J, D, JLc, JRc = L.JAC, L.DJAC, L.JL, L.JR
        for b in range(cs.shape[0]):
            for r in range(6):
                cs[b, JLc + r] = cs[b, J + r]
                if with_rates:
                    cs[b, JRc + r] = cs[b, D + r]
                    cs[b, JRc + 6 + r] = cs[b, J + r]
        if T.shape[0] == 0:
            return
        for c in range(6):
            for r in range(6):
                sj = 0.0
                sd = 0.0
                for k in range(6):
                    sj += cs[k, J + r] * T[0, k, c]
                    if with_rates:
                        sd += cs[k, D + r] * T[0, k, c] + cs[k, J + r] * T[1, k, c]
                cs[c, JLc + r] = sj
                if with_rates:
                    cs[c, JRc + 6 + r] = sj
                    cs[c, JRc + r] = sd

    @njit(inline="always", **_OPTIONS)
    def _add_armature(cc, T, rates, out):  # pragma: no cover - compiled
        """``+ T^T diag(a) T`` (``rates`` False) or ``+ T^T diag(a) Tdot`` (True; zero without ``T``)."""
        A = L.ARMATURE
        if T.shape[0] == 0:
            if not rates:
                for b in range(cc.shape[0]):
                    out[b, b] += cc[b, A]
            return
        if not rates:
            for b in range(6, cc.shape[0]):
                out[b, b] += cc[b, A]
        right = 1 if rates else 0
        for r in range(6):
            for c in range(6):
                acc = 0.0
                for k in range(6):
                    acc += T[0, k, r] * cc[k, A] * T[right, k, c]
                out[r, c] += acc

    @njit(inline="always", **_OPTIONS)
    def inertia_sum(li, owner, sup, cc, ls, cs, T, out):  # pragma: no cover - compiled
        """``M' = sum J'^T oI J' + T^T diag(armature) T`` from ``oM``, ``J``, ``oI`` in the state."""
        n, nv = ls.shape[0], cs.shape[0]
        O, C, JLc = L.OI, L.COMPOSITE, L.JL
        _changed_columns(cs, T, False)
        for k in range(n):
            for e in range(36):
                ls[k, C + e] = ls[k, O + e]
        for k in range(n - 1, 0, -1):                # subtree sums, children after parents
            p = li[k, L.PARENT]
            if p >= 0:
                for e in range(36):
                    ls[p, C + e] += ls[k, C + e]
        f = np.empty(6)
        out[:, :] = 0.0                               # entries of two branches stay zero
        for b in range(nv):
            lk = owner[b]
            for r in range(6):
                acc = 0.0
                for c in range(6):
                    acc += ls[lk, C + 6 * r + c] * cs[b, JLc + c]
                f[r] = acc
            for s in range(li[lk, L.SUP_START], li[lk, L.SUP_END]):
                a = sup[s]
                if a > b and owner[a] == lk:
                    continue                          # each pair of own columns once: exact symmetry
                acc = 0.0
                for r in range(6):
                    acc += cs[a, JLc + r] * f[r]
                out[a, b] = acc
                out[b, a] = acc
        _add_armature(cc, T, False, out)

    @njit(inline="always", **_OPTIONS)
    def _twists(v, li, ls, cs, dj_given):  # pragma: no cover - compiled
        """World twists ``nu_k`` (parent before child) and, unless Pinocchio's is given,
        ``dJ_b = nu_owner(b) x J_b``. False when ``v`` has a non-finite entry."""
        for b in range(v.shape[0]):
            if not np.isfinite(v[b]):
                return False
        U, J, D = L.NU, L.JAC, L.DJAC
        for k in range(ls.shape[0]):
            p = li[k, L.PARENT]
            for r in range(6):
                ls[k, U + r] = ls[p, U + r] if p >= 0 else 0.0
            start, end = li[k, L.IDX_V], li[k, L.IDX_V] + li[k, L.NV_J]
            for b in range(start, end):
                for r in range(6):
                    ls[k, U + r] += cs[b, J + r] * v[b]
            if dj_given:
                continue
            vx, vy, vz, wx, wy, wz = ls[k, U], ls[k, U + 1], ls[k, U + 2], ls[k, U + 3], ls[k, U + 4], ls[k, U + 5]
            for b in range(start, end):               # (nu x) m = [w x m_l + v x m_a; w x m_a]
                lx, ly, lz, ax, ay, az = cs[b, J], cs[b, J + 1], cs[b, J + 2], cs[b, J + 3], cs[b, J + 4], cs[b, J + 5]
                cs[b, D] = wy * lz - wz * ly + vy * az - vz * ay
                cs[b, D + 1] = wz * lx - wx * lz + vz * ax - vx * az
                cs[b, D + 2] = wx * ly - wy * lx + vx * ay - vy * ax
                cs[b, D + 3] = wy * az - wz * ay
                cs[b, D + 4] = wz * ax - wx * az
                cs[b, D + 5] = wx * ay - wy * ax
        return True

    @njit(inline="always", **_OPTIONS)
    def velocity_sum(v, li, owner, sup, cc, ls, cs, dj_given, kind, T, out):  # pragma: no cover - compiled
        """The sums of ``kind`` (module docstring) at ``v`` (Pinocchio's velocity) from ``oM``,
        ``J``, ``oI`` in the state; False when ``v`` has a non-finite entry."""
        if not _twists(v, li, ls, cs, dj_given):
            return False
        n, nv = ls.shape[0], cs.shape[0]
        O, U, C, JLc, JRc = L.OI, L.NU, L.COMPOSITE, L.JL, L.JR
        _changed_columns(cs, T, True)
        Tx, h = np.empty((6, 6)), np.empty(6)
        for i in range(n):
            vx, vy, vz, wx, wy, wz = ls[i, U], ls[i, U + 1], ls[i, U + 2], ls[i, U + 3], ls[i, U + 4], ls[i, U + 5]
            for r in range(6):
                a0, a1, a2 = ls[i, O + 6 * r], ls[i, O + 6 * r + 1], ls[i, O + 6 * r + 2]
                a3, a4, a5 = ls[i, O + 6 * r + 3], ls[i, O + 6 * r + 4], ls[i, O + 6 * r + 5]
                h[r] = a0 * vx + a1 * vy + a2 * vz + a3 * wx + a4 * wy + a5 * wz
                # Tx = oI (nu x), (nu x) = [[w^, v^], [0, w^]]
                Tx[r, 0] = a1 * wz - a2 * wy
                Tx[r, 1] = a2 * wx - a0 * wz
                Tx[r, 2] = a0 * wy - a1 * wx
                Tx[r, 3] = a1 * vz - a2 * vy + a4 * wz - a5 * wy
                Tx[r, 4] = a2 * vx - a0 * vz + a5 * wx - a3 * wz
                Tx[r, 5] = a0 * vy - a1 * vx + a3 * wy - a4 * wx
            for r in range(6):                        # E = [oI | -B], 6 rows of 12
                for c in range(6):
                    ls[i, C + 12 * r + c] = ls[i, O + 6 * r + c]
                    if kind == NEWTON_EULER:
                        ls[i, C + 12 * r + 6 + c] = -(Tx[r, c] + Tx[c, r])
                    else:
                        ls[i, C + 12 * r + 6 + c] = -Tx[r, c]
            if kind == BODY:                          # - W(h), W(h) = [[0, p^], [p^, l^]]
                px, py, pz, lx, ly, lz = h[0], h[1], h[2], h[3], h[4], h[5]
                E = C + 6                             # column 0 of -B in row 0
                ls[i, E + 4] += pz
                ls[i, E + 5] -= py
                ls[i, E + 12 + 3] -= pz
                ls[i, E + 12 + 5] += px
                ls[i, E + 24 + 3] += py
                ls[i, E + 24 + 4] -= px
                ls[i, E + 36 + 1] += pz
                ls[i, E + 36 + 2] -= py
                ls[i, E + 48] -= pz
                ls[i, E + 48 + 2] += px
                ls[i, E + 60] += py
                ls[i, E + 60 + 1] -= px
                ls[i, E + 36 + 4] += lz
                ls[i, E + 36 + 5] -= ly
                ls[i, E + 48 + 3] -= lz
                ls[i, E + 48 + 5] += lx
                ls[i, E + 60 + 3] += ly
                ls[i, E + 60 + 4] -= lx
        for i in range(n - 1, 0, -1):                # subtree sums, children after parents
            p = li[i, L.PARENT]
            if p >= 0:
                for e in range(72):
                    ls[p, C + e] += ls[i, C + e]
        f, g = np.empty(6), np.empty(12)
        out[:, :] = 0.0                               # entries of two branches stay zero
        for b in range(nv):
            lk = owner[b]
            for r in range(6):
                acc = 0.0
                for k in range(12):
                    acc += ls[lk, C + 12 * r + k] * cs[b, JRc + k]
                f[r] = acc
            for k in range(12):
                acc = 0.0
                for r in range(6):
                    acc += ls[lk, C + 12 * r + k] * cs[b, JLc + r]
                g[k] = acc
            for s in range(li[lk, L.SUP_START], li[lk, L.SUP_END]):
                a = sup[s]
                acc = 0.0
                for r in range(6):
                    acc += cs[a, JLc + r] * f[r]
                out[a, b] = acc                      # b's link is the deeper one
                if owner[a] != lk:
                    acc = 0.0
                    for k in range(12):
                        acc += g[k] * cs[a, JRc + k]
                    out[b, a] = acc                  # row b is the deeper one
        if T.shape[0] != 0:
            _add_armature(cc, T, True, out)
        return True

    @njit(inline="always", **_OPTIONS)
    def _ensure_kinematics(q, ints, buf, lc, ls):  # pragma: no cover - compiled
        """Forward kinematics and world inertias at ``q``, unless ``buf`` holds them for this
        very ``q`` (``buf[KEY]`` is 1 and the raw q after it is equal, entry by entry)."""
        nq = ints[L.NQ]
        key = buf[ints[L.KEY]:ints[L.KEY] + 1 + nq]
        if key[0] == 1.0:
            same = True
            for i in range(nq):
                if key[1 + i] != q[i]:
                    same = False
                    break
            if same:
                return 0
        key[0] = 0.0
        status = forward_kinematics(q, ints, buf)
        if status == 0:
            world_inertias(lc, ls)
            for i in range(nq):
                key[1 + i] = q[i]
            key[0] = 1.0
        return status

    @njit(**_OPTIONS)
    def kinematics_fk(q, ints, buf):  # pragma: no cover - compiled
        """``oM``, ``J``, ``oI`` at ``q`` into ``buf``; the status of ``forward_kinematics``."""
        li, owner, sup, lc, cc, ls, cs = L.tables(ints, buf)
        return _ensure_kinematics(q, ints, buf, lc, ls)

    @njit(**_OPTIONS)
    def inertia_fk(q, ints, buf, T, out):  # pragma: no cover - compiled
        """``M'`` at ``q`` (compiled kinematics); 0, or the status of ``forward_kinematics``."""
        li, owner, sup, lc, cc, ls, cs = L.tables(ints, buf)
        status = _ensure_kinematics(q, ints, buf, lc, ls)
        if status == 0:
            inertia_sum(li, owner, sup, cc, ls, cs, T, out)
        return status

    @njit(**_OPTIONS)
    def sums_fk(q, v, ints, buf, kind, T, out):  # pragma: no cover - compiled
        """The sums of ``kind`` at ``(q, v)`` (compiled kinematics); 0, the status of
        ``forward_kinematics``, or 3 when ``v`` has a non-finite entry."""
        li, owner, sup, lc, cc, ls, cs = L.tables(ints, buf)
        status = _ensure_kinematics(q, ints, buf, lc, ls)
        if status == 0 and not velocity_sum(v, li, owner, sup, cc, ls, cs, False, kind, T, out):
            return 3
        return status

    @njit(inline="always", **_OPTIONS)
    def _load_given(oM_pin, J_pin, dJ_pin, buf, key, lc, ls, cs):  # pragma: no cover - compiled
        """Pinocchio's ``oM`` (njoints x 12 view of ``data.oMi``: link k is row k + 1), ``data.J``
        and (when the model needs it, else an empty array) ``data.dJ`` into the state tables,
        then the world inertias. Marks the compiled kinematics' key stale."""
        buf[key] = 0.0
        for k in range(ls.shape[0]):
            for c in range(12):
                ls[k, L.OM + c] = oM_pin[k + 1, c]
        for b in range(cs.shape[0]):
            for r in range(6):
                cs[b, L.JAC + r] = J_pin[r, b]
                if dJ_pin.shape[0] == 6:
                    cs[b, L.DJAC + r] = dJ_pin[r, b]
        world_inertias(lc, ls)

    @njit(**_OPTIONS)
    def inertia_given(oM_pin, J_pin, ints, buf, T, out):  # pragma: no cover - compiled
        """``M'`` from Pinocchio's kinematics."""
        li, owner, sup, lc, cc, ls, cs = L.tables(ints, buf)
        _load_given(oM_pin, J_pin, J_pin[:0], buf, ints[L.KEY], lc, ls, cs)
        inertia_sum(li, owner, sup, cc, ls, cs, T, out)
        return 0

    @njit(**_OPTIONS)
    def sums_given(oM_pin, J_pin, dJ_pin, v, ints, buf, kind, T, out):  # pragma: no cover - compiled
        """The sums of ``kind`` from Pinocchio's kinematics; 3 when ``v`` has a non-finite entry."""
        li, owner, sup, lc, cc, ls, cs = L.tables(ints, buf)
        _load_given(oM_pin, J_pin, dJ_pin, buf, ints[L.KEY], lc, ls, cs)
        return 0 if velocity_sum(v, li, owner, sup, cc, ls, cs, ints[L.DJ_GIVEN] == 1, kind, T, out) else 3
