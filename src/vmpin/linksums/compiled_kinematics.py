"""Compiled forward kinematics (numba) for the common joints; the reference is Pinocchio's
own (``pin.forwardKinematics``, ``pin.computeJointJacobians``: ``tests/test_kinematics.py``
compares placements and world Jacobians to round-off), which also stays the route for every
other joint type (``vmpin/linksums/engine.py`` picks it when :func:`joint_code` is -1).

For link ``k`` with parent ``p``: ``oM_k = oM_p * jM_k * X_J(q_k)`` (``jM_k`` Pinocchio's
``jointPlacements``), and each of its velocity columns ``b`` is ``J_b = Ad(oM_k) S_b`` with
the joint's motion subspace ``S`` in the joint frame (constant for every joint here, so the
time derivative is ``dJ_b = nu_k x J_b``, ``nu_k`` the world twist of link k). The kernels keep
``J_b`` at the joint's own origin (``blockdiag(R_k, R_k) S_b``) and ``nu_k`` there too: the
link sums (``compiled_sums.py``) never form a lever arm from a far point.

Joint transforms ``X_J`` (Pinocchio's conventions, quaternions ``x y z w``):

- free-flyer ``(p, quat)``: ``(R(quat), p)``, ``S = I_6``;
- revolute about a unit axis ``a`` (RX, RY, RZ, unaligned): ``R = I + s hat(a) + (1 - c) hat(a)^2``
  with ``(c, s) = (cos q, sin q)``; unbounded (RUBX/Y/Z, unaligned: ``q = (c, s)``) the same;
  ``S = [0; a]``;
- prismatic (PX, PY, PZ, unaligned): ``p = a q``, ``S = [a; 0]``;
- spherical ``(quat)``: ``R(quat)``, ``S = [0; I_3]``;
- planar ``(x, y, c, s)``: ``R = Rz(c, s)``, ``p = (x, y, 0)``, ``S = [e_vx, e_vy, e_wz]``;
- translation ``(x, y, z)``: ``p = q``, ``S = [I_3; 0]``.

Placements are stored as Pinocchio's ``SE3`` is in memory: the rotation column-major
(9 floats), then the translation (3).
"""

from __future__ import annotations

import numpy as np

from ..kernels import ENABLED, njit
from . import layout as L

from ..joints import FREE_FLYER, PLANAR, PRISMATIC, REVOLUTE, REVOLUTE_UNBOUNDED, SPHERICAL, TRANSLATION, kind_of


def origin_link(parents, codes) -> int:
    """The link whose position the link kernels take as origin (``layout.ORIGIN``): link 0 (the
    vehicle), followed down through a single translation joint as long as there is one (a fixed
    base's root slides): any point gives the same M and C, one on the robot the least round-off."""
    if not len(codes) or codes[0] not in (FREE_FLYER, PRISMATIC, TRANSLATION, PLANAR):
        return 0
    k = 0
    while True:
        kids = [c for c in range(len(codes)) if parents[c] == k and codes[c] in (PRISMATIC, TRANSLATION)]
        if len(kids) != 1:
            return k
        k = kids[0]


def joint_code(joint, motion=None) -> tuple[int, np.ndarray]:
    """``(code, axis)`` of a ``pin.JointModel``; code -1 for a type this kernel does not know
    (composite, mimic, spherical ZYX, helical, universal, ...): Pinocchio computes those.
    The axis of an unaligned joint is its model's ``axis`` or, where the bindings do not
    expose it (unbounded unaligned), read from ``motion()``: the joint's motion subspace
    (``data.joints[i].S`` after a Pinocchio pass)."""
    kind = kind_of(joint)
    code, axis = kind.code, kind.axis
    if code < 0:
        return code, np.zeros(3)
    if code in (REVOLUTE, REVOLUTE_UNBOUNDED, PRISMATIC) and axis is None:
        axis = getattr(joint.extract(), "axis", None)
        if axis is None:
            if motion is None:
                raise ValueError(f"{joint.shortname()}: give its motion subspace to read the axis")
            S = np.asarray(motion(), dtype=float).reshape(6)
            axis = S[3:] if code == REVOLUTE_UNBOUNDED else S[:3]
    return code, np.zeros(3) if axis is None else np.array(axis, dtype=float)


def motion_subspace(code: int, axis: np.ndarray) -> np.ndarray:
    """``S`` (6, nv_j) of a joint in its own frame (twists ``[linear; angular]``)."""
    e = np.eye(6)
    if code == FREE_FLYER:
        return e
    if code in (REVOLUTE, REVOLUTE_UNBOUNDED):
        return np.concatenate([np.zeros(3), axis])[:, None]
    if code == PRISMATIC:
        return np.concatenate([axis, np.zeros(3)])[:, None]
    if code == SPHERICAL:
        return e[:, 3:]
    if code == PLANAR:
        return e[:, [0, 1, 5]]
    if code == TRANSLATION:
        return e[:, :3]
    raise ValueError(f"no motion subspace for joint code {code}")


if ENABLED:
    from ..kernels.states import normalize_units

    _OPTIONS = dict(cache=True, nogil=True, error_model="numpy")
    # scratch slots (layout.py): X_J = (RJ, pJ), then jM * X_J = (A, a), rotations row-major
    _RJ, _PJ, _A, _AP = L.JOINT_ROTATION, L.JOINT_TRANSLATION, L.PLACED_ROTATION, L.PLACED_TRANSLATION
    _FRAME = L.ORIGIN_PLACEMENT                   # the origin link's world placement (12 floats)

    @njit(inline="always", **_OPTIONS)
    def _quaternion_rotation(x, y, z, w, R, o):  # pragma: no cover - compiled
        """``R[o:o+9]`` (row-major) of a unit quaternion ``x y z w`` (Eigen's ``toRotationMatrix``)."""
        tx, ty, tz = 2.0 * x, 2.0 * y, 2.0 * z
        twx, twy, twz = tx * w, ty * w, tz * w
        txx, txy, txz = tx * x, ty * x, tz * x
        tyy, tyz, tzz = ty * y, tz * y, tz * z
        R[o], R[o + 1], R[o + 2] = 1.0 - (tyy + tzz), txy - twz, txz + twy
        R[o + 3], R[o + 4], R[o + 5] = txy + twz, 1.0 - (txx + tzz), tyz - twx
        R[o + 6], R[o + 7], R[o + 8] = txz - twy, tyz + twx, 1.0 - (txx + tyy)

    @njit(inline="always", **_OPTIONS)
    def _axis_rotation(x, y, z, c, s, R, o):  # pragma: no cover - compiled
        """``R[o:o+9] = I + s hat(a) + (1 - c) hat(a)^2`` (Rodrigues, row-major), unit axis ``a = (x, y, z)``."""
        t = 1.0 - c
        R[o], R[o + 1], R[o + 2] = 1.0 - t * (y * y + z * z), t * x * y - s * z, t * x * z + s * y
        R[o + 3], R[o + 4], R[o + 5] = t * x * y + s * z, 1.0 - t * (x * x + z * z), t * y * z - s * x
        R[o + 6], R[o + 7], R[o + 8] = t * x * z - s * y, t * y * z + s * x, 1.0 - t * (x * x + y * y)

    @njit(inline="always", **_OPTIONS)
    def joint_transform(code, q, i, ax, ay, az, sc):  # pragma: no cover - compiled
        """``X_J = (R, p)`` of one joint whose (normalized) configuration starts at ``q[i]``, into
        ``sc[_RJ:_RJ+9]`` (row-major) and ``sc[_PJ:_PJ+3]``; ``(ax, ay, az)`` its axis."""
        for e in range(12):
            sc[_RJ + e] = 0.0
        sc[_RJ] = sc[_RJ + 4] = sc[_RJ + 8] = 1.0
        if code == FREE_FLYER:
            sc[_PJ], sc[_PJ + 1], sc[_PJ + 2] = q[i], q[i + 1], q[i + 2]
            _quaternion_rotation(q[i + 3], q[i + 4], q[i + 5], q[i + 6], sc, _RJ)
        elif code == REVOLUTE:
            _axis_rotation(ax, ay, az, np.cos(q[i]), np.sin(q[i]), sc, _RJ)
        elif code == REVOLUTE_UNBOUNDED:
            _axis_rotation(ax, ay, az, q[i], q[i + 1], sc, _RJ)
        elif code == PRISMATIC:
            sc[_PJ], sc[_PJ + 1], sc[_PJ + 2] = ax * q[i], ay * q[i], az * q[i]
        elif code == SPHERICAL:
            _quaternion_rotation(q[i], q[i + 1], q[i + 2], q[i + 3], sc, _RJ)
        elif code == PLANAR:
            c, s = q[i + 2], q[i + 3]
            sc[_RJ], sc[_RJ + 1], sc[_RJ + 3], sc[_RJ + 4] = c, -s, s, c
            sc[_PJ], sc[_PJ + 1] = q[i], q[i + 1]
        elif code == TRANSLATION:
            sc[_PJ], sc[_PJ + 1], sc[_PJ + 2] = q[i], q[i + 1], q[i + 2]

    @njit(inline="always", **_OPTIONS)
    def _place(k, qn, li, lc, ls, sc, ox, oy, oz):  # pragma: no cover - compiled
        """``oM_k = oM_parent * jM_k * X_J(q_k)`` into ``ls[k]``; a root link's translation less ``o``."""
        P, M, X = L.PLACEMENT, L.OM, L.AXIS
        joint_transform(li[k, L.JTYPE], qn, li[k, L.IDX_Q], lc[k, X], lc[k, X + 1], lc[k, X + 2], sc)
        for r in range(3):                        # (A, a) = jM_k * X_J, jM_k's rotation column-major
            j0, j1, j2 = lc[k, P + r], lc[k, P + 3 + r], lc[k, P + 6 + r]
            sc[_AP + r] = lc[k, P + 9 + r] + j0 * sc[_PJ] + j1 * sc[_PJ + 1] + j2 * sc[_PJ + 2]
            for c in range(3):
                sc[_A + 3 * r + c] = j0 * sc[_RJ + c] + j1 * sc[_RJ + 3 + c] + j2 * sc[_RJ + 6 + c]
        par = li[k, L.PARENT]
        if par < 0:
            ls[k, M + 9], ls[k, M + 10], ls[k, M + 11] = sc[_AP] - ox, sc[_AP + 1] - oy, sc[_AP + 2] - oz
        for r in range(3):                        # oM_k = oM_parent * (A, a)
            if par < 0:
                for c in range(3):
                    ls[k, M + 3 * c + r] = sc[_A + 3 * r + c]
            else:
                R0, R1, R2 = ls[par, M + r], ls[par, M + 3 + r], ls[par, M + 6 + r]
                ls[k, M + 9 + r] = ls[par, M + 9 + r] + R0 * sc[_AP] + R1 * sc[_AP + 1] + R2 * sc[_AP + 2]
                for c in range(3):
                    ls[k, M + 3 * c + r] = R0 * sc[_A + c] + R1 * sc[_A + 3 + c] + R2 * sc[_A + 6 + c]

    @njit(inline="always", **_OPTIONS)
    def to_frame(ls, k, sc, f, identity):  # pragma: no cover - compiled
        """``oM_k`` (world) made ``oF^-1 oM_k`` for the frame ``oF`` at ``sc[f:f+12]`` (the SE3 layout):
        ``R_F^T R_k``, ``R_F^T (p_k - p_F)``; the identity when ``identity`` (the frame's own link)."""
        M = L.OM
        dx, dy, dz = ls[k, M + 9] - sc[f + 9], ls[k, M + 10] - sc[f + 10], ls[k, M + 11] - sc[f + 11]
        for c in range(4):                        # columns of R_k, then p_k - p_F: each one R_F^T times it
            x, y, z = (ls[k, M + 3 * c], ls[k, M + 3 * c + 1], ls[k, M + 3 * c + 2]) if c < 3 else (dx, dy, dz)
            for r in range(3):
                ls[k, M + 3 * c + r] = sc[f + 3 * r] * x + sc[f + 3 * r + 1] * y + sc[f + 3 * r + 2] * z
        if identity:
            for e in range(12):
                ls[k, M + e] = 1.0 if e == 0 or e == 4 or e == 8 else 0.0

    @njit(inline="always", **_OPTIONS)
    def normalized_q(q, ints, buf):  # pragma: no cover - compiled
        """``q`` with its unit groups renormalized into ``buf[QN]`` (as ``vmpin.state`` does): 0; 1 when
        ``q`` has a non-finite entry or the wrong length, 2 when a unit group (quaternion, (cos, sin)
        pair) is off by more than the tolerance (the caller's check then says which)."""
        nq = ints[L.NQ]
        if q.shape[0] != nq:
            return 1
        qn = buf[ints[L.QN]:ints[L.QN] + nq]
        gp = ints[ints[L.GROUP_PTR]:ints[L.GROUP_PTR] + ints[L.NGROUPS] + 1]
        gi = ints[ints[L.GROUP_IDX]:ints[L.GROUP_IDX] + gp[-1]]
        status = normalize_units(q, qn, gp, gi, buf[L.TOLERANCE], buf[L.ROUND_OFF])
        if status != -1:
            return 1 if status == -2 else 2
        return 0

    @njit(inline="always", **_OPTIONS)
    def forward_kinematics(q, ints, buf, t):  # pragma: no cover - compiled
        """Placements ``oM`` and Jacobian ``J`` at ``q`` into the state tables (layout.py), in the
        frame of the origin link (``layout.ORIGIN``: the vehicle, or the last of a fixed base's root
        slides) at this instant: a fixed frame like the world's, so M, C and Mdot are the same, and
        one in which the robot's own geometry is computed as it is written (a link 5000 m along
        the vehicle's y axis is at (0, 5000, 0), not at a rotated point whose rounding enters
        ``m |d|^2``-sized sums), whatever the vehicle's pose (the boundedness check evaluates M
        1000 m away). Each column ``J_b`` at its own joint's origin ``p_k``:
        ``blockdiag(R_k, R_k) S_b``, as the link sums take it (``compiled_sums.py``).

        Returns 0 when done, 1 when ``q`` has a non-finite entry or the wrong length, 2 when a
        unit group (quaternion, (cos, sin) pair) is off by more than the tolerance (the caller's
        check then says which); the normalized ``q`` is left at ``buf[QN]``."""
        status = normalized_q(q, ints, buf)
        if status != 0:
            return status
        li, lc, cc, ls, cs, sc = t.li, t.lc, t.cc, t.ls, t.cs, t.sc
        qn = buf[ints[L.QN]:ints[L.QN] + ints[L.NQ]]
        M, S, J = L.OM, L.S_LOCAL, L.JAC
        origin = ints[L.ORIGIN]
        for k in range(origin + 1):                   # first the origin link's world placement
            _place(k, qn, li, lc, ls, sc, 0.0, 0.0, 0.0)
        for e in range(12):
            sc[_FRAME + e] = ls[origin, M + e]
        for k in range(origin + 1):                   # those links in the origin link's frame
            to_frame(ls, k, sc, _FRAME, k == origin)
        for k in range(origin + 1, ls.shape[0]):      # the others from their parents (a root: from the world)
            _place(k, qn, li, lc, ls, sc, 0.0, 0.0, 0.0)
            if li[k, L.PARENT] < 0:
                to_frame(ls, k, sc, _FRAME, False)
        for k in range(ls.shape[0]):
            for b in range(li[k, L.IDX_V], li[k, L.IDX_V] + li[k, L.NV_J]):   # J_b = blockdiag(R_k, R_k) S_b
                for r in range(3):
                    R0, R1, R2 = ls[k, M + r], ls[k, M + 3 + r], ls[k, M + 6 + r]
                    cs[b, J + r] = R0 * cc[b, S] + R1 * cc[b, S + 1] + R2 * cc[b, S + 2]
                    cs[b, J + 3 + r] = R0 * cc[b, S + 3] + R1 * cc[b, S + 4] + R2 * cc[b, S + 5]
        return 0
