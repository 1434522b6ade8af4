"""Compiled world and composite inertias of the links (numba); twin of
``vmpin/linksums/numpy_twin.py``'s ``world_inertias`` (tests compare the routes), used by the
link kernels once per configuration (``entry_points.py``).

``oI_k = blockdiag(R_k, R_k) I_k blockdiag(R_k, R_k)^T``: the link inertia ``I_k`` (an input, any
symmetric 6x6 in the joint frame) in the world's axes, about link k's own joint origin ``p_k``
(not about one point shared by all links: see ``compiled_sums.py`` on precision); ``Ic_k`` is the
composite of link k's subtree about ``p_k``, built as CRBA builds it: ``Ic_k = oI_k + sum over
children c of X_c^T Ic_c X_c`` (:func:`shift_add`, ``X_c`` the shift by ``p_c - p_k``, a
difference of two nearby points). A link whose inertia is the model's rigid body
(``layout.RIGID``) takes the rigid form, a third of the flops; any other (added mass, a user's
6x6) the general one.
"""

from __future__ import annotations

from ..kernels import ENABLED, njit
from . import layout as L

if ENABLED:
    _OPTIONS = dict(cache=True, nogil=True, error_model="numpy")

    @njit(inline="always", **_OPTIONS)
    def _general_world_inertia(k, lc, ls, sc):  # pragma: no cover - compiled
        """``oI_k = blockdiag(R, R) I_k blockdiag(R, R)^T`` (``Z = I blockdiag(R, R)^T`` in the scratch,
        ``oI`` in place): about the joint's origin, in the world's axes. Any symmetric 6x6 ``I_k``."""
        M, I0, O, B = L.OM, L.INERTIA, L.OI, L.BLOCK
        r00, r10, r20 = ls[k, M], ls[k, M + 1], ls[k, M + 2]          # R column-major
        r01, r11, r21 = ls[k, M + 3], ls[k, M + 4], ls[k, M + 5]
        r02, r12, r22 = ls[k, M + 6], ls[k, M + 7], ls[k, M + 8]
        for r in range(6):                        # Z = I blockdiag(R, R)^T, row r
            for bc in range(0, 6, 3):
                i0, i1, i2 = lc[k, I0 + 6 * r + bc], lc[k, I0 + 6 * r + bc + 1], lc[k, I0 + 6 * r + bc + 2]
                sc[B + 6 * r + bc] = i0 * r00 + i1 * r01 + i2 * r02
                sc[B + 6 * r + bc + 1] = i0 * r10 + i1 * r11 + i2 * r12
                sc[B + 6 * r + bc + 2] = i0 * r20 + i1 * r21 + i2 * r22
        for br in range(0, 6, 3):                 # Y = blockdiag(R, R) Z
            for c in range(6):
                z0, z1, z2 = sc[B + 6 * br + c], sc[B + 6 * br + 6 + c], sc[B + 6 * br + 12 + c]
                ls[k, O + 6 * br + c] = r00 * z0 + r01 * z1 + r02 * z2
                ls[k, O + 6 * br + 6 + c] = r10 * z0 + r11 * z1 + r12 * z2
                ls[k, O + 6 * br + 12 + c] = r20 * z0 + r21 * z1 + r22 * z2
        for r in range(6):                        # exactly symmetric (the inputs are symmetric)
            for c in range(r + 1, 6):
                x = 0.5 * (ls[k, O + 6 * r + c] + ls[k, O + 6 * c + r])
                ls[k, O + 6 * r + c] = x
                ls[k, O + 6 * c + r] = x

    @njit(inline="always", **_OPTIONS)
    def _rigid_world_inertia(k, lc, ls):  # pragma: no cover - compiled
        """The same ``oI_k`` for a rigid body (mass ``m``, centre of mass ``c``, rotational inertia
        ``I_c`` about it): ``c' = R c`` (the centre of mass from the joint's origin), ``I_c' = R I_c R^T``,
        ``oI = [[m I, -m c'^], [m c'^, I_c' - m c'^ c'^]]`` (Pinocchio's ``Inertia.matrix()`` form), a
        third of the flops."""
        M, O, G = L.OM, L.OI, L.ICOM
        m = lc[k, L.MASS]
        c0, c1, c2 = lc[k, L.COM], lc[k, L.COM + 1], lc[k, L.COM + 2]
        w0 = ls[k, M] * c0 + ls[k, M + 3] * c1 + ls[k, M + 6] * c2        # c' = R c
        w1 = ls[k, M + 1] * c0 + ls[k, M + 4] * c1 + ls[k, M + 7] * c2
        w2 = ls[k, M + 2] * c0 + ls[k, M + 5] * c1 + ls[k, M + 8] * c2
        for r in range(3):                        # Z = R I_c (row r), then I_c' = Z R^T
            R0, R1, R2 = ls[k, M + r], ls[k, M + 3 + r], ls[k, M + 6 + r]
            z0 = R0 * lc[k, G] + R1 * lc[k, G + 3] + R2 * lc[k, G + 6]
            z1 = R0 * lc[k, G + 1] + R1 * lc[k, G + 4] + R2 * lc[k, G + 7]
            z2 = R0 * lc[k, G + 2] + R1 * lc[k, G + 5] + R2 * lc[k, G + 8]
            for col in range(r, 3):
                x = z0 * ls[k, M + col] + z1 * ls[k, M + 3 + col] + z2 * ls[k, M + 6 + col]
                ls[k, O + 6 * (3 + r) + 3 + col] = x
                ls[k, O + 6 * (3 + col) + 3 + r] = x
        cx, cy, cz = m * w0, m * w1, m * w2             # m c'
        for r in range(3):
            for col in range(3):
                ls[k, O + 6 * r + col] = m if r == col else 0.0
        # -m c'^ (top right) and m c'^ (bottom left)
        ls[k, O + 4], ls[k, O + 5], ls[k, O + 9] = cz, -cy, -cz
        ls[k, O + 11], ls[k, O + 15], ls[k, O + 16] = cx, cy, -cx
        ls[k, O + 3], ls[k, O + 10], ls[k, O + 17] = 0.0, 0.0, 0.0
        ls[k, O + 18], ls[k, O + 19], ls[k, O + 20] = 0.0, -cz, cy
        ls[k, O + 24], ls[k, O + 25], ls[k, O + 26] = cz, 0.0, -cx
        ls[k, O + 30], ls[k, O + 31], ls[k, O + 32] = -cy, cx, 0.0
        # - m c'^ c'^ = m (|c'|^2 I - c' c'^T)
        d = w0 * cx + w1 * cy + w2 * cz
        ls[k, O + 21] += d - w0 * cx
        ls[k, O + 28] += d - w1 * cy
        ls[k, O + 35] += d - w2 * cz
        for r, col, x in ((0, 1, w0 * cy), (0, 2, w0 * cz), (1, 2, w1 * cz)):
            ls[k, O + 6 * (3 + r) + 3 + col] -= x
            ls[k, O + 6 * (3 + col) + 3 + r] -= x

    @njit(inline="always", **_OPTIONS)
    def world_inertias(li, lc, ls, sc):  # pragma: no cover - compiled
        """``oI_k`` of every link from its placement: the rigid form when the link inertia is the
        model's rigid body, else the general 6x6 one (both tested against each other)."""
        for k in range(ls.shape[0]):
            if li[k, L.RIGID] == 1:
                _rigid_world_inertia(k, lc, ls)
            else:
                _general_world_inertia(k, lc, ls, sc)

    @njit(inline="always", **_OPTIONS)
    def shift_add(ls, src, dst, o, sc):  # pragma: no cover - compiled
        """``ls[dst, o:o+36] += X^T A X`` for ``A = ls[src, o:o+36]`` (a 6x6 that maps a twist at
        ``p_src`` to a wrench there: an inertia, or the coupling ``B`` of ``compiled_sums.py``), ``X =
        [[I, -hat(d)], [0, I]]`` the twist at ``p_src`` of a twist at ``p_dst``, ``d = p_src - p_dst``:
        ``A`` about ``p_dst``. Right columns ``+= d x`` left ones row by row, then bottom rows ``+= d x``
        top ones column by column (``sc[BLOCK:BLOCK+36]`` holds the copy)."""
        M, B = L.OM, L.BLOCK
        dx, dy, dz = ls[src, M + 9] - ls[dst, M + 9], ls[src, M + 10] - ls[dst, M + 10], \
            ls[src, M + 11] - ls[dst, M + 11]
        for e in range(36):
            sc[B + e] = ls[src, o + e]
        for r in range(6):                        # A X: right columns of row r += d x (its left columns)
            a0, a1, a2 = sc[B + 6 * r], sc[B + 6 * r + 1], sc[B + 6 * r + 2]
            sc[B + 6 * r + 3] += dy * a2 - dz * a1
            sc[B + 6 * r + 4] += dz * a0 - dx * a2
            sc[B + 6 * r + 5] += dx * a1 - dy * a0
        for c in range(6):                        # X^T (A X): bottom rows of column c += d x (its top rows)
            t0, t1, t2 = sc[B + c], sc[B + 6 + c], sc[B + 12 + c]
            sc[B + 18 + c] += dy * t2 - dz * t1
            sc[B + 24 + c] += dz * t0 - dx * t2
            sc[B + 30 + c] += dx * t1 - dy * t0
        for e in range(36):
            ls[dst, o + e] += sc[B + e]

    @njit(inline="always", **_OPTIONS)
    def composite_inertias(li, ls, sc):  # pragma: no cover - compiled
        """``Ic_k`` = the subtree of link k about ``p_k`` (children after parents, each shifted by
        :func:`shift_add` to its parent's joint origin)."""
        O, C = L.OI, L.IC
        n = ls.shape[0]
        for k in range(n):
            for e in range(36):
                ls[k, C + e] = ls[k, O + e]
        for k in range(n - 1, 0, -1):
            p = li[k, L.PARENT]
            if p >= 0:
                shift_add(ls, k, p, C, sc)
