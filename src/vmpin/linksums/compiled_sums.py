"""Compiled link sums (numba); twin of ``vmpin/linksums/numpy_twin.py`` (the numpy route,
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

Every quantity is in the origin link's frame (``compiled_kinematics.py``) and about a link's own joint
origin ``p_k``: ``oI_k``, ``nu_k``, ``J_b``, ``dJ_b`` about ``p_owner``; the composites ``Ic_k`` and of
``-B`` about ``p_k`` (``compiled_inertias.shift_add``); entry ``(a, b)`` (b the deeper column) is
``J'_a . f_b`` with the wrench ``f_b`` carried up the tree from ``p_owner(b)`` to ``p_owner(a)``, one
shift per link passed. About one shared point the sums lost ``eps (d / r)^2`` for a link of size
``r`` at distance ``d`` (``vmpin/linksums/numpy_twin.py``); now ``eps d / r`` at most.

The functions here work on the tables of ``layout.py`` (made once per call by
``layout.tables``) and are inlined into the entry points of ``entry_points.py``. ``oI`` and its
composite (subtree) sum ``Ic`` depend on q only: ``compiled_inertias.py`` forms them once per
configuration, and ``inertia_sum`` leaves ``F_b = Ic J'_b`` per column, which ``velocity_sum``
reuses at the same state.
"""

from __future__ import annotations

import numpy as np

from ..kernels import ENABLED, njit
from . import layout as L
from .layout import BODY, MDOT_HALF, NEWTON_EULER  # noqa: F401 - the kinds, re-exported

if ENABLED:
    from .compiled_inertias import shift_add

    _OPTIONS = dict(cache=True, nogil=True, error_model="numpy")

    @njit(inline="always", **_OPTIONS)
    def _fkey(ints, buf):  # pragma: no cover - compiled
        """``buf[F_KEY]``: which velocity change the ``F`` column of the state was formed with."""
        return buf[ints[L.F_KEY]:ints[L.F_KEY] + L.F_KEY_SIZE]

    @njit(inline="always", **_OPTIONS)
    def _shift_wrench(sc, o, ls, src, dst):  # pragma: no cover - compiled
        """The wrench ``sc[o:o+6]`` about ``p_src`` made about ``p_dst``: moment ``+= (p_src - p_dst) x force``."""
        M = L.OM
        dx, dy, dz = ls[src, M + 9] - ls[dst, M + 9], ls[src, M + 10] - ls[dst, M + 10], \
            ls[src, M + 11] - ls[dst, M + 11]
        fx, fy, fz = sc[o], sc[o + 1], sc[o + 2]
        sc[o + 3] += dy * fz - dz * fy
        sc[o + 4] += dz * fx - dx * fz
        sc[o + 5] += dx * fy - dy * fx

    @njit(inline="always", **_OPTIONS)
    def _changed_columns(cs, T, with_rates, unit_base, blocks):  # pragma: no cover - compiled
        """``J' = J T`` and (``with_rates``) ``dJ' = dJ T + J Tdot`` of the six base columns
        (``T = blockdiag(T[0], I)``: the other columns are unchanged and read in place). With
        ``unit_base`` (``J`` of the base is the identity there) ``J' = T[0]``, ``dJ' = dJ T + Tdot``;
        with ``blocks`` too (``T[0]`` block-diagonal: :func:`_block_diagonal`) the products with its
        exact zeros are left out (they add nothing)."""
        J, D = L.JAC, L.DJAC
        for c in range(6):
            k0, k1 = (_rows(c), _rows(c) + 3) if blocks else (0, 6)
            for r in range(6):
                sj = 0.0
                sd = 0.0
                if unit_base:
                    sj = T[0, r, c]
                    if with_rates:
                        sd = T[1, r, c]
                        for k in range(k0, k1):
                            sd += cs[k, D + r] * T[0, k, c]
                else:
                    for k in range(6):
                        sj += cs[k, J + r] * T[0, k, c]
                        if with_rates:
                            sd += cs[k, D + r] * T[0, k, c] + cs[k, J + r] * T[1, k, c]
                cs[c, L.JL + r] = sj
                if with_rates:
                    cs[c, L.JR + r] = sd

    @njit(inline="always", **_OPTIONS)
    def _block_diagonal(T):  # pragma: no cover - compiled
        """Whether every ``T[m]`` is ``blockdiag(3x3, 3x3)`` (mixed, inertial and euler-zyx's are: a
        rotation and a rotation or ``T_Theta^-1``), tested entry by entry (exact zeros)."""
        for m in range(T.shape[0]):
            for r in range(3):
                for c in range(3, 6):
                    if T[m, r, c] != 0.0 or T[m, c, r] != 0.0:
                        return False
        return True

    @njit(inline="always", **_OPTIONS)
    def _rows(a):  # pragma: no cover - compiled
        """The three rows where a block-diagonal ``T``'s column ``a`` (< 6) can be non-zero."""
        return 0 if a < 3 else 3

    @njit(inline="always", **_OPTIONS)
    def _j(b, changed):  # pragma: no cover - compiled
        """Offsets of ``J'_b`` and ``dJ'_b`` in a column-state row."""
        return (L.JL, L.JR) if changed and b < 6 else (L.JAC, L.DJAC)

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
        if cc[0, A] == 0.0 and cc[1, A] == 0.0 and cc[2, A] == 0.0 and cc[3, A] == 0.0 and cc[4, A] == 0.0 \
                and cc[5, A] == 0.0:
            return                                    # no armature on the base columns (a free-flyer's): + 0
        right = 1 if rates else 0
        for r in range(6):
            for c in range(6):
                acc = 0.0
                for k in range(6):
                    acc += T[0, k, r] * cc[k, A] * T[right, k, c]
                out[r, c] += acc

    @njit(inline="always", **_OPTIONS)
    def _same_change(fkey, T):  # pragma: no cover - compiled
        """Whether ``F`` in the state was formed with this ``T`` (``buf[F_KEY]``, layout.py)."""
        if T.shape[0] == 0:
            return fkey[0] == 2.0
        if fkey[0] != 1.0:
            return False
        for r in range(6):
            for c in range(6):
                if fkey[1 + 6 * r + c] != T[0, r, c]:
                    return False
        return True

    @njit(inline="always", **_OPTIONS)
    def _wrench_row(ls, lk, cs, b, jb, r):  # pragma: no cover - compiled
        """Row ``r`` of ``F_b = Ic_lk J'_b`` (``J'_b`` at ``cs[b, jb:jb+6]``): :func:`inertia_sum` leaves
        it in the state, :func:`velocity_sum` forms it when that is stale (the same products in the
        same order: the same numbers)."""
        acc = 0.0
        for c in range(6):
            acc += ls[lk, L.IC + 6 * r + c] * cs[b, jb + c]
        return acc

    @njit(inline="always", **_OPTIONS)
    def inertia_sum(t, ints, buf, T, out):  # pragma: no cover - compiled
        """``M' = sum J'^T oI J' + T^T diag(armature) T`` from ``J`` and ``Ic`` in the state; leaves
        ``F_b = Ic J'_b`` (about ``p_owner(b)``) and marks it (``fkey``) for ``velocity_sum``. The
        wrench ``F_b`` is carried up the tree to each supporting column's joint (the scratch slot ``layout.WRENCH``).

        ``unit_base`` (``layout.UNIT_BASE``, no velocity change): the vehicle's columns are the unit
        twists at the origin, so ``J_a . f = f[a]`` and the vehicle's block of M is ``Ic_0``: the
        same numbers as the products (a product with an exact 0 or 1 adds nothing), fewer flops."""
        li, owner, sup, cc, ls, cs, sc = t.li, t.owner, t.sup, t.cc, t.ls, t.cs, t.sc
        fkey, branched, unit_base = _fkey(ints, buf), ints[L.BRANCHED] == 1, ints[L.UNIT_BASE] == 1
        C, Fc, W = L.IC, L.F, L.WRENCH
        changed = T.shape[0] != 0
        unit = unit_base and not changed
        blocks = unit_base and changed and _block_diagonal(T)   # J'_a = T_b[:, a]: three rows of it
        if changed:
            _changed_columns(cs, T, False, unit_base, blocks)
        if branched:
            out[:, :] = 0.0                           # entries of two branches stay zero
        for b in range(cs.shape[0]):
            lk = owner[b]
            if unit and b < 6:                        # F_b = Ic_0 e_b; M[a, b] = Ic_0[a, b]
                for r in range(6):
                    cs[b, Fc + r] = ls[0, C + 6 * r + b]
                for a in range(b + 1):
                    x = ls[0, C + 6 * a + b]
                    out[a, b] = x
                    out[b, a] = x
                continue
            if blocks and b < 6:                      # F_b = Ic_0 T_b[:, b]; M'[a, b] = T_b[:, a] . F_b
                rb = _rows(b)
                for r in range(6):
                    cs[b, Fc + r] = ls[0, C + 6 * r + rb] * cs[b, L.JL + rb] \
                        + ls[0, C + 6 * r + rb + 1] * cs[b, L.JL + rb + 1] \
                        + ls[0, C + 6 * r + rb + 2] * cs[b, L.JL + rb + 2]
                for a in range(b + 1):
                    ra = _rows(a)
                    x = cs[a, L.JL + ra] * cs[b, Fc + ra] + cs[a, L.JL + ra + 1] * cs[b, Fc + ra + 1] \
                        + cs[a, L.JL + ra + 2] * cs[b, Fc + ra + 2]
                    out[a, b] = x
                    out[b, a] = x
                continue
            jb, _ = _j(b, changed)
            for r in range(6):
                acc = _wrench_row(ls, lk, cs, b, jb, r)
                cs[b, Fc + r] = acc
                sc[W + r] = acc
            at = lk                                   # the link about whose joint sc[W:W+6] is
            for s in range(li[lk, L.SUP_END] - 1, li[lk, L.SUP_START] - 1, -1):   # up the tree
                a = sup[s]
                if a > b and owner[a] == lk:
                    continue                          # each pair of own columns once: exact symmetry
                if owner[a] != at:
                    _shift_wrench(sc, W, ls, at, owner[a])
                    at = owner[a]
                if unit and a < 6:
                    acc = sc[W + a]
                elif blocks and a < 6:
                    ra = _rows(a)
                    acc = cs[a, L.JL + ra] * sc[W + ra] + cs[a, L.JL + ra + 1] * sc[W + ra + 1] \
                        + cs[a, L.JL + ra + 2] * sc[W + ra + 2]
                else:
                    ja, _ = _j(a, changed)
                    acc = 0.0
                    for r in range(6):
                        acc += cs[a, ja + r] * sc[W + r]
                out[a, b] = acc
                out[b, a] = acc
        _add_armature(cc, T, False, out)
        if T.shape[0] == 0:
            fkey[0] = 2.0
        else:
            for r in range(6):
                for c in range(6):
                    fkey[1 + 6 * r + c] = T[0, r, c]
            fkey[0] = 1.0

    @njit(inline="always", **_OPTIONS)
    def _twists(v, li, ls, cs, dj_given):  # pragma: no cover - compiled
        """World twists ``nu_k`` at each link's joint origin ``p_k`` (parent before child) and, unless
        Pinocchio's is given, ``dJ_b = nu_owner(b) x J_b`` (both at ``p_owner(b)``). False when ``v`` has
        a non-finite entry or the wrong length."""
        if v.shape[0] != cs.shape[0]:
            return False
        for b in range(v.shape[0]):
            if not np.isfinite(v[b]):
                return False
        U, J, D, M = L.NU, L.JAC, L.DJAC, L.OM
        for k in range(ls.shape[0]):
            p = li[k, L.PARENT]
            for r in range(6):
                ls[k, U + r] = ls[p, U + r] if p >= 0 else 0.0
            if p >= 0:                                # the parent's twist at p_k: linear += omega x (p_k - p_parent)
                dx, dy, dz = ls[k, M + 9] - ls[p, M + 9], ls[k, M + 10] - ls[p, M + 10], ls[k, M + 11] - ls[p, M + 11]
                wx, wy, wz = ls[p, U + 3], ls[p, U + 4], ls[p, U + 5]
                ls[k, U] += wy * dz - wz * dy
                ls[k, U + 1] += wz * dx - wx * dz
                ls[k, U + 2] += wx * dy - wy * dx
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
    def _three_rows(ls, i, o, vx, vy, vz, wx, wy, wz):  # pragma: no cover - compiled
        """Three rows of ``oI_i`` (from ``ls[i, o]``, rows of 6) times ``nu_i``."""
        return (_row(ls, i, o, vx, vy, vz, wx, wy, wz), _row(ls, i, o + 6, vx, vy, vz, wx, wy, wz),
                _row(ls, i, o + 12, vx, vy, vz, wx, wy, wz))

    @njit(inline="always", **_OPTIONS)
    def _row(ls, i, e, vx, vy, vz, wx, wy, wz):  # pragma: no cover - compiled
        return ls[i, e] * vx + ls[i, e + 1] * vy + ls[i, e + 2] * vz + ls[i, e + 3] * wx + ls[i, e + 4] * wy \
            + ls[i, e + 5] * wz

    @njit(inline="always", **_OPTIONS)
    def _subtract_hat(ls, i, o, x, y, z):  # pragma: no cover - compiled
        """``-= hat(x, y, z)`` on the 3x3 block of a 6x6 (rows of 6) that starts at ``ls[i, o]``."""
        ls[i, o + 1] += z
        ls[i, o + 2] -= y
        ls[i, o + 6] -= z
        ls[i, o + 8] += x
        ls[i, o + 12] += y
        ls[i, o + 13] -= x

    @njit(inline="always", **_OPTIONS)
    def _couplings(li, ls, kind, sc):  # pragma: no cover - compiled
        """``-B_k`` of ``kind`` (about ``p_k``) into the ``BC`` slot of every link, then their subtree
        sums about each link's ``p_k`` (``B`` maps a twist to a wrench: it is shifted as an inertia is)."""
        O, U, C = L.OI, L.NU, L.BC
        n = ls.shape[0]
        for i in range(n):
            vx, vy, vz, wx, wy, wz = ls[i, U], ls[i, U + 1], ls[i, U + 2], ls[i, U + 3], ls[i, U + 4], ls[i, U + 5]
            for r in range(6):                        # -oI (nu x), (nu x) = [[w^, v^], [0, w^]]
                a0, a1, a2 = ls[i, O + 6 * r], ls[i, O + 6 * r + 1], ls[i, O + 6 * r + 2]
                a3, a4, a5 = ls[i, O + 6 * r + 3], ls[i, O + 6 * r + 4], ls[i, O + 6 * r + 5]
                ls[i, C + 6 * r] = a2 * wy - a1 * wz
                ls[i, C + 6 * r + 1] = a0 * wz - a2 * wx
                ls[i, C + 6 * r + 2] = a1 * wx - a0 * wy
                ls[i, C + 6 * r + 3] = a2 * vy - a1 * vz + a5 * wy - a4 * wz
                ls[i, C + 6 * r + 4] = a0 * vz - a2 * vx + a3 * wz - a5 * wx
                ls[i, C + 6 * r + 5] = a1 * vx - a0 * vy + a4 * wx - a3 * wy
            if kind == NEWTON_EULER:                  # -(X + X^T)
                for r in range(6):
                    for c in range(r, 6):
                        x = ls[i, C + 6 * r + c] + ls[i, C + 6 * c + r]
                        ls[i, C + 6 * r + c] = x
                        ls[i, C + 6 * c + r] = x
            elif kind == BODY:                        # - W(h), h = oI nu, W(h) = [[0, p^], [p^, l^]]
                px, py, pz = _three_rows(ls, i, O, vx, vy, vz, wx, wy, wz)
                lx, ly, lz = _three_rows(ls, i, O + 18, vx, vy, vz, wx, wy, wz)
                _subtract_hat(ls, i, C + 3, px, py, pz)
                _subtract_hat(ls, i, C + 18, px, py, pz)
                _subtract_hat(ls, i, C + 21, lx, ly, lz)
        for i in range(n - 1, 0, -1):                # subtree sums, children after parents
            p = li[i, L.PARENT]
            if p >= 0:
                shift_add(ls, i, p, C, sc)

    @njit(inline="always", **_OPTIONS)
    def velocity_sum(v, t, ints, buf, kind, T, out):  # pragma: no cover - compiled
        """The sums of ``kind`` (module docstring) at ``v`` (Pinocchio's velocity) from ``J``, ``oI``
        and ``Ic`` in the state; False when ``v`` has a non-finite entry or the wrong length.
        ``unit_base`` as in :func:`inertia_sum`: ``J_a = e_a`` for the vehicle's columns."""
        li, owner, sup, cc, ls, cs, sc = t.li, t.owner, t.sup, t.cc, t.ls, t.cs, t.sc
        fkey, branched, unit_base = _fkey(ints, buf), ints[L.BRANCHED] == 1, ints[L.UNIT_BASE] == 1
        if not _twists(v, li, ls, cs, ints[L.DJ_GIVEN] == 1):
            return False
        IC, BC, Fc = L.IC, L.BC, L.F
        reuse = _same_change(fkey, T)                 # F_b = Ic J'_b from inertia_sum at this state
        changed = T.shape[0] != 0
        unit = unit_base and not changed
        blocks = unit_base and changed and _block_diagonal(T)   # as in inertia_sum
        if changed:
            _changed_columns(cs, T, True, unit_base, blocks)
        _couplings(li, ls, kind, sc)
        F, G = L.WRENCH, L.WRENCH_PAIR               # sc[F:F+6] = f, sc[G:G+12] = g: wrenches, carried up the tree
        if branched:
            out[:, :] = 0.0                           # entries of two branches stay zero
        for b in range(cs.shape[0]):
            lk = owner[b]
            jb, db = _j(b, changed)
            if unit and b < 6:                        # J_b = e_b: f = Ic_0 dJ_b - Bc_0 e_b, g = [Ic_0 e_b; -Bc_0^T e_b]
                for r in range(6):
                    acc = ls[0, BC + 6 * r + b]
                    for c in range(6):
                        acc += ls[0, IC + 6 * r + c] * cs[b, db + c]
                    sc[F + r] = acc
                for a in range(6):                    # the vehicle's own columns: out[a, b] = f[a]
                    out[a, b] = sc[F + a]
                continue
            if blocks and b < 6:                      # f = Ic_0 dJ'_b - Bc_0 J'_b, J'_b in three rows
                rb = _rows(b)
                for r in range(6):
                    acc = ls[0, BC + 6 * r + rb] * cs[b, jb + rb] + ls[0, BC + 6 * r + rb + 1] * cs[b, jb + rb + 1] \
                        + ls[0, BC + 6 * r + rb + 2] * cs[b, jb + rb + 2]
                    for c in range(6):
                        acc += ls[0, IC + 6 * r + c] * cs[b, db + c]
                    sc[F + r] = acc
                for a in range(6):                    # the vehicle's own columns: out[a, b] = J'_a . f
                    ra = _rows(a)
                    out[a, b] = cs[a, L.JL + ra] * sc[F + ra] + cs[a, L.JL + ra + 1] * sc[F + ra + 1] \
                        + cs[a, L.JL + ra + 2] * sc[F + ra + 2]
                continue
            for r in range(6):                        # f = Ic dJ'_b - Bc J'_b;  g = [Ic J'_b; -Bc^T J'_b] at p_lk
                acc = 0.0
                gb = 0.0
                for c in range(6):
                    acc += ls[lk, IC + 6 * r + c] * cs[b, db + c] + ls[lk, BC + 6 * r + c] * cs[b, jb + c]
                    gb += ls[lk, BC + 6 * c + r] * cs[b, jb + c]
                sc[F + r] = acc
                sc[G + r] = cs[b, Fc + r] if reuse else _wrench_row(ls, lk, cs, b, jb, r)
                sc[G + 6 + r] = gb
            at = lk                                   # the link about whose joint f, g are
            for s in range(li[lk, L.SUP_END] - 1, li[lk, L.SUP_START] - 1, -1):   # up the tree
                a = sup[s]
                if owner[a] != at:
                    _shift_wrench(sc, F, ls, at, owner[a])
                    _shift_wrench(sc, G, ls, at, owner[a])
                    _shift_wrench(sc, G + 6, ls, at, owner[a])
                    at = owner[a]
                ja, da = _j(a, changed)
                if unit and a < 6:                    # J_a = e_a
                    out[a, b] = sc[F + a]
                    acc = sc[G + 6 + a]
                    for r in range(6):
                        acc += sc[G + r] * cs[a, da + r]
                    out[b, a] = acc
                    continue
                if blocks and a < 6:                  # J'_a = T_b[:, a]: three rows
                    ra = _rows(a)
                    acc = 0.0
                    acc2 = 0.0
                    for r in range(ra, ra + 3):
                        acc += cs[a, ja + r] * sc[F + r]
                        acc2 += sc[G + 6 + r] * cs[a, ja + r]
                    out[a, b] = acc
                    for r in range(6):
                        acc2 += sc[G + r] * cs[a, da + r]
                    out[b, a] = acc2
                    continue
                acc = 0.0
                for r in range(6):
                    acc += cs[a, ja + r] * sc[F + r]
                out[a, b] = acc                      # b's link is the deeper one
                if owner[a] != lk:
                    acc = 0.0
                    for r in range(6):
                        acc += sc[G + r] * cs[a, da + r] + sc[G + 6 + r] * cs[a, ja + r]
                    out[b, a] = acc                  # row b is the deeper one
        if T.shape[0] != 0:
            _add_armature(cc, T, True, out)
        return True
