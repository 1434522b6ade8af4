"""The compiled entry points of the link-sum engine (numba), one per quantity: :func:`inertia`
(M), :func:`sums` (C, Mdot of a kind), :func:`inertia_and_sums` (both at one state),
:func:`inertia_batch`, :func:`inertia_difference_batch`, :func:`sums_batch` (stacks of states), :func:`kinematics` (the state
alone, for the per-link objects). ``LinkKinematics`` (``engine.py``) calls them through the
paths of ``routes.py`` on both compiled routes; ``mode`` says where the kinematics come from:
``layout.COMPILED_KINEMATICS`` (the compiled route: ``compiled_kinematics.py`` in the call) or
the Pinocchio route's ``HELD``, ``PASSED``, ``PASSED_NORMALIZED`` (Pinocchio's placements, and its
Jacobians or, when every joint's motion subspace is constant, columns formed here from each
joint's ``S``; every joint type: :func:`_given_state`). Each makes the tables of ``layout.py``
once (``layout.Tables``) and runs the inlined sums of ``compiled_sums.py``; the numpy twin of
each is ``LinkKinematics._numpy_inertia`` / ``_numpy_sums`` (``numpy_twin.py``).

``change`` (``velocity_change.CHANGES``): ``NONE``; ``GIVEN`` (``T`` already in
``buf[CHANGE]``); or, on the compiled route, ``MIXED``, ``INERTIAL``, ``EULER_ZYX``: ``q``, ``v``
are that formulation's, and ``T``, the body velocity (and euler-zyx's Pinocchio q) are computed
here first (``velocity_change.py``, ``euler_zyx.py``). One call per M or C of any formulation:
numba's dispatch (~0.1 us an argument) and numpy's per-call costs are paid once.

Status codes: 0 done; 1 a non-finite entry or a wrong length of ``q``; 2 a unit group of ``q``
off by more than the tolerance; 3 a non-finite entry or a wrong length of ``v``. The caller
then runs the state check that says what is wrong. On the Pinocchio route the kernel also asks
for Pinocchio's pass (``PASS_NEEDED``, ``RENORMALIZE``, see :func:`_given_state`): the caller
runs the pass before the call on a new ``q``, and skips it when the tables may hold ``q`` already.
"""

from __future__ import annotations

import numpy as np

from ..kernels import ENABLED, njit
from . import layout as L

if ENABLED:
    from ..kernels.euler_zyx import euler_zyx_state
    from .compiled_kinematics import forward_kinematics, normalized_q, to_frame
    from .compiled_inertias import composite_inertias, world_inertias
    from .compiled_sums import inertia_sum, velocity_sum
    from ..kernels.velocity_change import EULER_ZYX, GIVEN, INERTIAL, MIXED, NONE, inertial_state, mixed_state
    from .layout import COMPILED_KINEMATICS, HELD, PASS_NEEDED, PASSED, RENORMALIZE

    _OPTIONS = dict(cache=True, nogil=True, error_model="numpy")

    @njit(inline="always", **_OPTIONS)
    def _changed_state(change, q, v, with_rates, ints, buf):  # pragma: no cover - compiled
        """``(ok, q_pin, v_body, T)`` for the link sums from a formulation's ``(q, v)``; ``T`` is
        empty (``NONE``) or ``buf[CHANGE]``'s, the others ``q``, ``v`` or ``buf[CHANGE]``'s."""
        nq, nv = ints[L.NQ], ints[L.NV]
        o = ints[L.CHANGE]
        T = L.change_view(buf, o)
        q_pin = buf[o + 72:o + 72 + nq]
        v_body = buf[o + 72 + nq:o + 72 + nq + nv]
        if change == NONE:
            return True, q, v, T[:0]
        if change == GIVEN:
            return True, q, v, T
        if q.shape[0] != (nq - 1 if change == EULER_ZYX else nq) or (with_rates and v.shape[0] != nv):
            return False, q, v, T
        if change == MIXED:
            return mixed_state(q, v, q, T, v_body, with_rates), q, v_body, T
        if change == INERTIAL:
            return inertial_state(q, v, q, T, v_body, with_rates), q, v_body, T
        return euler_zyx_state(q, v, q_pin, T, v_body, with_rates), q_pin, v_body, T

    @njit(inline="always", **_OPTIONS)
    def _given_change(change, ints, buf):  # pragma: no cover - compiled
        """``T`` of ``buf[CHANGE]`` (``GIVEN``) or an empty one (``NONE``)."""
        o = ints[L.CHANGE]
        T = L.change_view(buf, o)
        return T if change == GIVEN else T[:0]

    @njit(inline="always", **_OPTIONS)
    def _holds(key, q):  # pragma: no cover - compiled
        """Whether the state's key (``buf[KEY]``: 1, then the raw q) says it holds this very ``q``
        (compared entry by entry)."""
        if key[0] != 1.0 or q.shape[0] != key.shape[0] - 1:
            return False
        for i in range(q.shape[0]):
            if key[1 + i] != q[i]:
                return False
        return True

    @njit(inline="always", **_OPTIONS)
    def _ensure_kinematics(q, ints, buf, t):  # pragma: no cover - compiled
        """Forward kinematics, world and composite inertias at ``q`` into the tables ``t``, unless
        ``buf`` holds them for this very ``q`` (``buf[KEY]`` is 1 and the raw q after it is equal,
        entry by entry)."""
        nq = ints[L.NQ]
        key = buf[ints[L.KEY]:ints[L.KEY] + 1 + nq]
        if _holds(key, q):
            return 0
        key[0] = 0.0
        buf[ints[L.F_KEY]] = 0.0
        status = forward_kinematics(q, ints, buf, t)
        if status == 0:
            world_inertias(t.li, t.lc, t.ls, t.sc)
            composite_inertias(t.li, t.ls, t.sc)
            for i in range(nq):
                key[1 + i] = q[i]
            key[0] = 1.0
        return status

    @njit(inline="always", **_OPTIONS)
    def _to_joint(cs, b, o, oM_k, sc, F):  # pragma: no cover - compiled
        """A world twist column about the world's origin made the twist at the joint ``p`` (``oM_k[9:]``,
        world: ``linear -= p x angular``) in the axes of the frame at ``sc[F:F+12]`` (``R_F^T``)."""
        px, py, pz = oM_k[9], oM_k[10], oM_k[11]
        wx, wy, wz = cs[b, o + 3], cs[b, o + 4], cs[b, o + 5]
        lx = cs[b, o] - (py * wz - pz * wy)
        ly = cs[b, o + 1] - (pz * wx - px * wz)
        lz = cs[b, o + 2] - (px * wy - py * wx)
        for r in range(3):
            cs[b, o + r] = sc[F + 3 * r] * lx + sc[F + 3 * r + 1] * ly + sc[F + 3 * r + 2] * lz
            cs[b, o + 3 + r] = sc[F + 3 * r] * wx + sc[F + 3 * r + 1] * wy + sc[F + 3 * r + 2] * wz

    @njit(inline="always", **_OPTIONS)
    def _subspace_column(cs, b, ls, k, cc):  # pragma: no cover - compiled
        """Jacobian column ``b`` (about its joint's origin, in the origin link's axes) from the joint's
        constant motion subspace column ``S_b`` (``cc[b, S_LOCAL:]``, in the joint frame) and link k's
        rotation ``ls[k, OM:OM+9]`` (column-major, already in the origin link's frame): ``[R s_lin; R s_ang]``."""
        M, S = L.OM, L.S_LOCAL
        for h in range(0, 6, 3):
            x, y, z = cc[b, S + h], cc[b, S + h + 1], cc[b, S + h + 2]
            for r in range(3):
                cs[b, L.JAC + h + r] = ls[k, M + r] * x + ls[k, M + 3 + r] * y + ls[k, M + 6 + r] * z

    @njit(inline="always", **_OPTIONS)
    def _load_given(ints, buf, with_dJ, t):  # pragma: no cover - compiled
        """Pinocchio's ``oM`` (``data.oMi`` as (njoints, 12) rows: link k is row k + 1), ``data.J`` (or, with
        ``layout.J_FROM_SUBSPACES``, the columns formed from the placements and each joint's constant
        ``S``: :func:`_subspace_column`) and (``with_dJ``) ``data.dJ``, read at their addresses
        (``layout.OMI_ADDRESS``), into the state
        tables as the compiled kinematics leave them (in the origin link's frame, each column at its
        own joint's origin), then the world and composite inertias. The key (``buf[KEY]``) then says
        which q the state holds: the one :func:`_given_state` wrote there (this route never runs the
        compiled kinematics, whose key it is on the other route)."""
        li, owner, lc, cc, ls, cs, sc = t.li, t.owner, t.lc, t.cc, t.ls, t.cs, t.sc
        nv = ints[L.NV]
        oM_pin = L.address_view(ints[L.OMI_ADDRESS], ls.shape[0] + 1, 12)
        J_cols = L.address_view(ints[L.J_ADDRESS], nv, 6)          # column-major 6 x nv: column b is row b
        dJ_cols = L.address_view(ints[L.DJ_ADDRESS], nv, 6)
        buf[ints[L.F_KEY]] = 0.0
        o, F = ints[L.ORIGIN] + 1, L.PINOCCHIO_ORIGIN  # sc[F:F+12]: the origin link's world placement
        for e in range(12):
            sc[F + e] = oM_pin[o, e]
        for k in range(ls.shape[0]):                  # in the origin link's frame (compiled_kinematics.py)
            for e in range(12):
                ls[k, L.OM + e] = oM_pin[k + 1, e]
            to_frame(ls, k, sc, F, k == o - 1)
        unit_base, from_subspaces = ints[L.UNIT_BASE] == 1, ints[L.J_FROM_SUBSPACES] == 1
        for b in range(cs.shape[0]):
            k = owner[b] + 1                          # at its joint (lin -= p x ang, p in the world), then R_F^T
            if b < 6 and unit_base:                   # the vehicle's columns are e_b exactly (layout.UNIT_BASE)
                for r in range(6):
                    cs[b, L.JAC + r] = 1.0 if r == b else 0.0
            elif from_subspaces:                      # J_b = R S_b at the joint, R = R_F^T R_k (ls, just made)
                _subspace_column(cs, b, ls, k - 1, cc)
            else:
                for r in range(6):
                    cs[b, L.JAC + r] = J_cols[b, r]
                _to_joint(cs, b, L.JAC, oM_pin[k], sc, F)
            if with_dJ:
                for r in range(6):
                    cs[b, L.DJAC + r] = dJ_cols[b, r]
                _to_joint(cs, b, L.DJAC, oM_pin[k], sc, F)
        world_inertias(li, lc, ls, sc)
        composite_inertias(li, ls, sc)
        buf[ints[L.KEY]] = 1.0

    @njit(inline="always", **_OPTIONS)
    def _given_state(q, ints, buf, mode, with_dJ, t):  # pragma: no cover - compiled
        """The state check of the Pinocchio-kinematics route and its tables at ``q``: 0 when they hold
        ``q``'s kinematics (loaded from Pinocchio's pass here when ``mode`` says one was run on it),
        else a status. ``q`` is checked as the compiled kinematics check it (``normalized_q``: 1, 2);
        the pass may have run on ``q`` as given only when renormalizing leaves it as it is (every unit
        group within round-off of 1, left untouched: the same numbers as a pass on ``buf[QN]``).
        The key (``buf[KEY]``: 1, then the raw q) is set once the tables are loaded."""
        nq = ints[L.NQ]
        key = buf[ints[L.KEY]:ints[L.KEY] + 1 + nq]
        if mode == HELD:                              # a Pinocchio dJ depends on v: never held
            return 0 if not with_dJ and _holds(key, q) else PASS_NEEDED
        key[0] = 0.0
        status = normalized_q(q, ints, buf)
        if status != 0:
            return status
        if mode == PASSED:
            qn = buf[ints[L.QN]:ints[L.QN] + nq]
            for i in range(nq):
                if qn[i] != q[i]:
                    return RENORMALIZE
        for i in range(nq):
            key[1 + i] = q[i]
        _load_given(ints, buf, with_dJ, t)
        return 0

    @njit(inline="always", **_OPTIONS)
    def _state(q, v, with_rates, ints, buf, change, mode, with_dJ, t):  # pragma: no cover - compiled
        """``(status, v_body, T)``: the tables ``t`` at the state, from the compiled kinematics
        (``mode`` ``COMPILED_KINEMATICS``; any ``change``) or from Pinocchio's pass (``HELD``,
        ``PASSED``, ``PASSED_NORMALIZED``: :func:`_given_state`; ``change`` ``NONE`` or ``GIVEN``)."""
        if mode == COMPILED_KINEMATICS:
            ok, q_pin, v_body, T = _changed_state(change, q, v, with_rates, ints, buf)
            if not ok:
                return 1, v_body, T
            return _ensure_kinematics(q_pin, ints, buf, t), v_body, T
        return _given_state(q, ints, buf, mode, with_dJ, t), v, _given_change(change, ints, buf)

    #: The entry points, one per quantity, each compiled for these types only (float64 C-contiguous,
    #: writable; loaded from numba's cache): anything else raises numba's ``TypeError`` at once (no
    #: silent new compilation), and ``LinkKinematics`` then runs the state check that says what is
    #: wrong or makes the vector the kernel takes. That spares the Python-side type test (~0.15 us an
    #: array, measured) on every call. ``mode``: ``layout.COMPILED_KINEMATICS`` (the compiled route)
    #: or the Pinocchio route's ``HELD``, ``PASSED``, ``PASSED_NORMALIZED``.
    INERTIA_SIGNATURE = "int64(float64[::1], int64[::1], float64[::1], int64, int64, float64[:, ::1])"
    SUMS_SIGNATURE = ("int64(float64[::1], float64[::1], int64[::1], float64[::1], int64, int64, int64, "
                      "float64[:, ::1])")
    BOTH_SIGNATURE = ("int64(float64[::1], float64[::1], int64[::1], float64[::1], int64, int64, int64, "
                      "float64[:, ::1], float64[:, ::1])")

    @njit(**_OPTIONS)
    def kinematics(q, ints, buf):  # pragma: no cover - compiled
        """``oM``, ``J``, ``oI``, ``Ic`` at ``q`` into ``buf`` (the compiled kinematics); the status."""
        return _ensure_kinematics(q, ints, buf, L.tables(ints, buf))

    @njit(INERTIA_SIGNATURE, **_OPTIONS)
    def inertia(q, ints, buf, change, mode, out):  # pragma: no cover - compiled
        """``M'`` at ``q`` into ``out``; the status (module docstring)."""
        t = L.tables(ints, buf)
        status, _, T = _state(q, q[:0], False, ints, buf, change, mode, False, t)
        if status == 0:
            inertia_sum(t, ints, buf, T, out)
        return status

    @njit(SUMS_SIGNATURE, **_OPTIONS)
    def sums(q, v, ints, buf, kind, change, mode, out):  # pragma: no cover - compiled
        """The sums of ``kind`` at ``(q, v)`` into ``out``; the status, 3 when ``v`` is refused."""
        t = L.tables(ints, buf)
        status, v_body, T = _state(q, v, True, ints, buf, change, mode, ints[L.DJ_GIVEN] == 1, t)
        if status != 0:
            return status
        return 0 if velocity_sum(v_body, t, ints, buf, kind, T, out) else 3

    @njit(BOTH_SIGNATURE, **_OPTIONS)
    def inertia_and_sums(q, v, ints, buf, kind, change, mode, M, out):  # pragma: no cover - compiled
        """:func:`inertia` into ``M`` and :func:`sums` into ``out`` at one state, in one call (one
        dispatch, one state check and load; ``F = Ic J'`` of the first reused by the second)."""
        t = L.tables(ints, buf)
        status, v_body, T = _state(q, v, True, ints, buf, change, mode, ints[L.DJ_GIVEN] == 1, t)
        if status != 0:
            return status
        inertia_sum(t, ints, buf, T, M)
        return 0 if velocity_sum(v_body, t, ints, buf, kind, T, out) else 3

    @njit(**_OPTIONS)
    def inertia_batch(Q, ints, buf, change, out):  # pragma: no cover - compiled
        """``out[k] = M'`` at each row ``Q[k]`` (compiled kinematics); -1 when done, else the first
        row the state check refuses."""
        for k in range(Q.shape[0]):
            if inertia(Q[k], ints, buf, change, COMPILED_KINEMATICS, out[k]) != 0:
                return k
        return -1

    @njit(**_OPTIONS)
    def sums_batch(Q, V, ints, buf, kind, change, out):  # pragma: no cover - compiled
        """``out[k]`` = the sums of ``kind`` at each ``(Q[k], V[k])`` (compiled kinematics); -1 when
        done, else the first row refused."""
        for k in range(Q.shape[0]):
            if sums(Q[k], V[k], ints, buf, kind, change, COMPILED_KINEMATICS, out[k]) != 0:
                return k
        return -1

    @njit(**_OPTIONS)
    def inertia_difference_batch(QA, QB, ints, buf, change, denominators, out):  # pragma: no cover - compiled
        """``out[k] = (M'(QA[k]) - M'(QB[k])) / denominators[k]`` (a central difference of M): both M
        in scratch, one stack written, the numbers of two :func:`inertia_batch` calls subtracted and
        divided; -1 when done, else the first row refused."""
        n = out.shape[1]
        A, B = np.empty((n, n)), np.empty((n, n))
        for k in range(QA.shape[0]):
            if inertia(QA[k], ints, buf, change, COMPILED_KINEMATICS, A) != 0:
                return k
            if inertia(QB[k], ints, buf, change, COMPILED_KINEMATICS, B) != 0:
                return k
            d = denominators[k]
            for i in range(n):
                for j in range(n):
                    out[k, i, j] = (A[i, j] - B[i, j]) / d
        return -1
