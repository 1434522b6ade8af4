"""The control laws' torques in one compiled call (numba): the twin of the Python path of
``slotine_li.py``, ``adaptive_slotine_li.py`` and ``pd_gravity.py`` for a dry robot on the body,
newton-euler or pinocchio formulation (Pinocchio's ``(q, v)``, ``T = I``).

At robot size the Python path is numpy and Pinocchio calls of 2-3 us each (the desired motion,
``pin.difference``, two ``pin.dDifference``, M and C, the products): ~50 times ``pin.rnea``. Here
one kernel does, on the link-sum engine's tables (``linksums/layout.py``: joint types, placements
``jM``, axes, motion subspaces, link inertias, armature; ``compiled_kinematics.joint_transform``
for each joint's ``X_J(q)``):

1. the screw motion (``desired.py``), ``q_d = pin.integrate(q_c, xi(t))`` joint by joint as
   Pinocchio's Lie groups do it (free-flyer ``M_c exp6(xi)``, spherical ``R_c exp3(w)``, the
   quaternion on ``q_c``'s side and first-order normalized; a circle's ``(c, s)`` rotated; vector
   spaces added), ``v_d``, ``a_d``;
2. the error ``e = pin.difference(q, q_d)`` and ``e_dot = dDifference_0 v + dDifference_1 v_d``:
   per free-flyer ``e = log6(M^-1 M_d)`` (Pinocchio's quaternion ``log6``) and
   ``e_dot = Jlog6(D) (v_d - Ad(D^-1) v)``, ``D = M^-1 M_d`` (Pinocchio's ``Jlog6``,
   ``spatial/log.hxx``); per spherical joint the same with ``log3``, ``Jlog3``; a circle
   ``atan2(c s_d - s c_d, c c_d + s s_d)``; vector spaces ``q_d - q``, ``v_d - v``;
3. ``v_r = v_d + Lambda e``, ``a_r = a_d + Lambda e_dot``, ``s = v - v_r``;
4. the passivity feedforward ``M a_r + C(q, v) v_r + g`` as one O(n) recursion, with no M or C:
   the link sums of ``identification/link_regressor.py``,

       body:          sum_i P_i^T (I_i alpha_i + nu_r,i x* I_i nu_i)
       newton-euler:  sum_i P_i^T (I_i alpha_i + nu_i x* I_i nu_r,i)
       pinocchio:     sum_i P_i^T (I_i alpha_i + 1/2 (nu_i x* I_i nu_r,i + I_i (nu_i x nu_r,i) + nu_r,i x* I_i nu_i))

   (``alpha_i = P_i a_r + Pdot_i v_r``, gravity as the world's acceleration ``-g``), computed as
   Newton-Euler does: outwards ``nu_i = X_i nu_p + S_i v_i``, ``nu_r,i`` likewise and
   ``alpha_i = X_i alpha_p + S_i a_r,i - (S_i v_i) x (X_i nu_r,p)`` (``d/dt X_i = -(S_i v_i) x X_i``,
   ``X_i`` the parent-to-link motion map: ``Pdot_i v_r = X_i Pdot_p v_r - (S_i v_i) x X_i P_p v_r``),
   then inwards ``f_p += X_i^T f_i`` and ``tau_i = S_i^T f_i`` (+ the armature's ``a_r,i``).
   The adaptive law's ``Y theta_hat`` is the same recursion with the link inertias that
   ``theta_hat`` encodes (ten per body, Pinocchio's ``toDynamicParameters`` order; Y is linear in
   theta, which need not be physically consistent) and its rotor inertias.

PD plus gravity is ``Kp e - Kd v + g(q)``, ``g`` the recursion at rest.

A kernel returns an empty array where the Python path must answer (a state of the wrong length,
non-finite, or with a unit group off by more than the state check's tolerance): that path then
says what is wrong. Where the route does not apply (:func:`law_tables` returns None: another
formulation, a joint type other than free-flyer, revolute, continuous, prismatic, spherical,
translation, a mimic reduction, inertias other than the model's) the controllers keep the
Python path, and in water (added mass, damping, buoyancy, current) too, at every call where the
robot has hydrodynamics. Tested against the Python path and against ``rnea``
(``tests/test_control_compiled.py``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .. import kernels
from ..joints import FREE_FLYER, PRISMATIC, REVOLUTE, REVOLUTE_UNBOUNDED, SPHERICAL, TRANSLATION
from ..kernels import ENABLED, njit
from ..linksums import layout as L

#: The joint types the kernel integrates and differences (the others keep the Python path).
KNOWN_JOINTS = (FREE_FLYER, REVOLUTE, REVOLUTE_UNBOUNDED, PRISMATIC, SPHERICAL, TRANSLATION)
#: ``ci[FORM]`` codes: the factorization of C in the feedforward
BODY, NEWTON_EULER, PINOCCHIO = 0, 1, 2
#: ``ci`` header: the form, whether the inertias come from theta, how many rotor inertias theta has;
#: then their velocity indices
FORM, FROM_THETA, N_ARMATURE, HEADER = 0, 1, 2, 3
#: Pinocchio's ``TaylorSeriesExpansion<double>::precision<2>()`` and ``<3>()``: eps^(1/3), eps^(1/4)
_EPS = float(np.finfo(float).eps)
PRECISION_2, PRECISION_3 = _EPS ** (1.0 / 3.0), _EPS ** (1.0 / 4.0)

if ENABLED:                  # numba's disk cache of this folder: stamped with the sources it inlines
    from ..linksums import COMPILED_SOURCES, KERNEL_SOURCES

    _here = Path(__file__).resolve().parent
    _linksums, _kernels = Path(L.__file__).resolve().parent, Path(kernels.__file__).resolve().parent
    kernels._invalidate_stale_cache(_here, [_here / "compiled_law.py"] + [_linksums / n for n in COMPILED_SOURCES]
                                    + [_kernels / n for n in KERNEL_SOURCES])


@dataclass(frozen=True)
class LawTables:
    """What a controller's kernel call needs beside the state: the formulation's link-sum tables
    (``ints``, ``buf``), the law's ints ``ci`` and the model's gravity (a view of
    ``model.gravity.linear``: it follows every later edit of the model's gravity)."""

    ints: np.ndarray
    buf: np.ndarray
    ci: np.ndarray
    gravity: np.ndarray
    model: Any              #: keeps the model, whose memory ``gravity`` views, alive
    q_shape: tuple          #: ``(nq,)``


def law_tables(formulation: Any, robot: Any, theta_size: int | None = None) -> LawTables | None:
    """The kernel's tables for ``formulation`` of ``robot``, or None where the compiled route does not
    apply (module docstring). ``theta_size``: the adaptive law's parameter count (the rigid bodies'
    ten each and the rotor inertias: anything else, a fluid's, keeps the Python path)."""
    if not ENABLED:
        return None
    from ..formulations.body import BodyFormulation
    from ..formulations.newton_euler import NewtonEulerFormulation
    from ..formulations.pinocchio_native import PinocchioFormulation
    from ..identification.parameters import armature_joints
    from ..linksums.model_tables import rigid_inertias

    form = {BodyFormulation: BODY, NewtonEulerFormulation: NEWTON_EULER,
            PinocchioFormulation: PINOCCHIO}.get(type(formulation))
    if form is None or getattr(formulation, "robot", None) is not robot:
        return None
    model = robot.model
    kin = formulation.kinematics
    ints, buf = kin._ints, kin._buf
    codes = L.link_ints(ints)[:, L.JTYPE]
    if formulation.model is not model or not all(int(c) in KNOWN_JOINTS for c in codes):
        return None
    if not np.array_equal(np.asarray(kin.inertias), rigid_inertias(model)) or \
            not np.array_equal(kin.tables.armature, np.asarray(model.armature, dtype=float)):
        return None
    arm = armature_joints(model)
    if theta_size is not None and theta_size != 10 * (model.njoints - 1) + len(arm):
        return None
    gravity = model.gravity.linear
    if gravity.dtype != np.float64 or gravity.shape != (3,) or gravity.flags.owndata:
        return None                                    # not a view of the model: read it per call instead
    ci = np.array([form, int(theta_size is not None), len(arm)] + list(arm), dtype=np.int64)
    return LawTables(ints, buf, ci, gravity, model, (model.nq,))


if ENABLED:
    from ..kernels.states import normalize_units
    from ..linksums.compiled_kinematics import joint_transform

    _OPTIONS = dict(cache=True, nogil=True, error_model="numpy")
    _RJ, _PJ = L.JOINT_ROTATION, L.JOINT_TRANSLATION

    @njit(inline="always", **_OPTIONS)
    def _cross(a0, a1, a2, b0, b1, b2):  # pragma: no cover - compiled
        return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0

    @njit(inline="always", **_OPTIONS)
    def _motion_cross(W, x, xo, y, yo, out, oo):  # pragma: no cover - compiled
        """``W[out, oo:oo+6] = x x y`` of twists ``[v; w]`` at ``W[x, xo:]``, ``W[y, yo:]``:
        ``[w_x x v_y + v_x x w_y; w_x x w_y]`` (rows and offsets into one array: no views in the loops)."""
        a = _cross(W[x, xo + 3], W[x, xo + 4], W[x, xo + 5], W[y, yo], W[y, yo + 1], W[y, yo + 2])
        b = _cross(W[x, xo], W[x, xo + 1], W[x, xo + 2], W[y, yo + 3], W[y, yo + 4], W[y, yo + 5])
        c = _cross(W[x, xo + 3], W[x, xo + 4], W[x, xo + 5], W[y, yo + 3], W[y, yo + 4], W[y, yo + 5])
        W[out, oo], W[out, oo + 1], W[out, oo + 2] = a[0] + b[0], a[1] + b[1], a[2] + b[2]
        W[out, oo + 3], W[out, oo + 4], W[out, oo + 5] = c[0], c[1], c[2]

    @njit(inline="always", **_OPTIONS)
    def _force_cross_add(W, m, mo, f, fo, scale, out, oo):  # pragma: no cover - compiled
        """``W[out, oo:oo+6] += scale (m x* f)``, ``m = [v; w]`` at ``W[m, mo:]``, ``f = [f; n]`` at
        ``W[f, fo:]``: ``[w x f; v x f + w x n]``."""
        a = _cross(W[m, mo + 3], W[m, mo + 4], W[m, mo + 5], W[f, fo], W[f, fo + 1], W[f, fo + 2])
        b = _cross(W[m, mo], W[m, mo + 1], W[m, mo + 2], W[f, fo], W[f, fo + 1], W[f, fo + 2])
        c = _cross(W[m, mo + 3], W[m, mo + 4], W[m, mo + 5], W[f, fo + 3], W[f, fo + 4], W[f, fo + 5])
        W[out, oo] += scale * a[0]
        W[out, oo + 1] += scale * a[1]
        W[out, oo + 2] += scale * a[2]
        W[out, oo + 3] += scale * (b[0] + c[0])
        W[out, oo + 4] += scale * (b[1] + c[1])
        W[out, oo + 5] += scale * (b[2] + c[2])

    @njit(inline="always", **_OPTIONS)
    def _inertia_times(I, k, o, W, x, xo, out, oo):  # pragma: no cover - compiled
        """``W[out, oo:oo+6] = I_k W[x, xo:xo+6]`` (``I[k, o:o + 36]`` a 6x6 row-major)."""
        for r in range(6):
            s = 0.0
            for c in range(6):
                s += I[k, o + 6 * r + c] * W[x, xo + c]
            W[out, oo + r] = s

    @njit(**_OPTIONS)
    def _quaternion_product(a, b, out):  # pragma: no cover - compiled
        """``out = a b`` (``x y z w``, Eigen's order)."""
        ax, ay, az, aw = a[0], a[1], a[2], a[3]
        bx, by, bz, bw = b[0], b[1], b[2], b[3]
        out[0] = aw * bx + ax * bw + ay * bz - az * by
        out[1] = aw * by - ax * bz + ay * bw + az * bx
        out[2] = aw * bz + ax * by - ay * bx + az * bw
        out[3] = aw * bw - ax * bx - ay * by - az * bz

    @njit(**_OPTIONS)
    def _rotate(quat, x, out):  # pragma: no cover - compiled
        """``out = R(quat) x`` (unit quaternion ``x y z w``)."""
        qx, qy, qz, qw = quat[0], quat[1], quat[2], quat[3]
        t = _cross(qx, qy, qz, x[0], x[1], x[2])
        t0, t1, t2 = 2.0 * t[0], 2.0 * t[1], 2.0 * t[2]
        u = _cross(qx, qy, qz, t0, t1, t2)
        out[0] = x[0] + qw * t0 + u[0]
        out[1] = x[1] + qw * t1 + u[1]
        out[2] = x[2] + qw * t2 + u[2]

    @njit(**_OPTIONS)
    def _rotation(quat, R):  # pragma: no cover - compiled
        """``R`` (3x3) of a unit quaternion ``x y z w``."""
        x, y, z, w = quat[0], quat[1], quat[2], quat[3]
        R[0, 0], R[0, 1], R[0, 2] = 1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w)
        R[1, 0], R[1, 1], R[1, 2] = 2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w)
        R[2, 0], R[2, 1], R[2, 2] = 2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y)

    @njit(**_OPTIONS)
    def _exp3(w, quat):  # pragma: no cover - compiled
        """The unit quaternion of the rotation vector ``w``: ``(sin(t/2) w/t, cos(t/2))``."""
        t2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2]
        t = np.sqrt(t2)
        if t < PRECISION_3:
            s, c = 0.5 - t2 / 48.0, 1.0 - t2 / 8.0
        else:
            s, c = np.sin(0.5 * t) / t, np.cos(0.5 * t)
        quat[0], quat[1], quat[2], quat[3] = s * w[0], s * w[1], s * w[2], c

    @njit(**_OPTIONS)
    def _exp6_translation(u, w, out):  # pragma: no cover - compiled
        """The translation of ``exp6([u; w])``: ``V(w) u``, ``V = I + (1 - cos t)/t^2 [w] + (t - sin t)/t^3 [w]^2``."""
        t2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2]
        t = np.sqrt(t2)
        if t < PRECISION_3:
            a, b = 0.5 - t2 / 24.0, 1.0 / 6.0 - t2 / 120.0
        else:
            a, b = (1.0 - np.cos(t)) / t2, (t - np.sin(t)) / (t2 * t)
        c1 = _cross(w[0], w[1], w[2], u[0], u[1], u[2])
        c2 = _cross(w[0], w[1], w[2], c1[0], c1[1], c1[2])
        for r in range(3):
            out[r] = u[r] + a * c1[r] + b * c2[r]

    @njit(**_OPTIONS)
    def _integrate_rotation(q, i, w, out, scratch):  # pragma: no cover - compiled
        """``out[i:i+4] = q[i:i+4] exp3(w)``, on ``q``'s side of the sphere and first-order normalized
        (Pinocchio's SO(3) and SE(3) ``integrate``; ``scratch`` 8 floats)."""
        e, r = scratch[:4], scratch[4:8]
        _exp3(w, e)
        _quaternion_product(q[i:i + 4], e, r)
        dot = r[0] * q[i] + r[1] * q[i + 1] + r[2] * q[i + 2] + r[3] * q[i + 3]
        sign = -1.0 if dot < 0.0 else 1.0
        n2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]
        scale = sign * (3.0 - n2) / 2.0
        for k in range(4):
            out[i + k] = scale * r[k]

    @njit(**_OPTIONS)
    def _log3(quat, w):  # pragma: no cover - compiled
        """``w = log3(quat)`` (Pinocchio's ``quaternion::log3``), returns the angle ``t`` in [0, pi]."""
        sign = 1.0 if quat[3] >= 0.0 else -1.0
        qx, qy, qz, qw = sign * quat[0], sign * quat[1], sign * quat[2], sign * quat[3]
        n2 = qx * qx + qy * qy + qz * qz
        n = np.sqrt(n2)
        t = 2.0 * np.arctan2(n, qw)
        if n < PRECISION_3:                       # t / n = (2 / w) (1 - (n / w)^2 / 3 + ...)
            f = 2.0 / qw * (1.0 - n2 / (3.0 * qw * qw))
        else:
            f = t / n
        w[0], w[1], w[2] = f * qx, f * qy, f * qz
        return t

    @njit(inline="always", **_OPTIONS)
    def _add_half_skew(A, x):  # pragma: no cover - compiled
        """``A += [x / 2]`` (Pinocchio's ``addSkew(0.5 x, A)``)."""
        A[0, 1] -= 0.5 * x[2]
        A[0, 2] += 0.5 * x[1]
        A[1, 0] += 0.5 * x[2]
        A[1, 2] -= 0.5 * x[0]
        A[2, 0] -= 0.5 * x[1]
        A[2, 1] += 0.5 * x[0]

    @njit(**_OPTIONS)
    def _jlog3(t, w, A):  # pragma: no cover - compiled
        """Pinocchio's ``Jlog3(t, w)``: ``alpha w w^T + d I + [w / 2]``."""
        if t < PRECISION_3:
            alpha, d = 1.0 / 12.0 + t * t / 720.0, 0.5 * (2.0 - t * t / 6.0)
        else:
            st, ct = np.sin(t), np.cos(t)
            st_1mct = st / (1.0 - ct)
            alpha, d = 1.0 / (t * t) - st_1mct / (2.0 * t), 0.5 * t * st_1mct
        for r in range(3):
            for c in range(3):
                A[r, c] = alpha * w[r] * w[c]
            A[r, r] += d
        _add_half_skew(A, w)

    @njit(**_OPTIONS)
    def _jlog6_upper(t, w, p, A, B, C):  # pragma: no cover - compiled
        """The upper-right block ``B`` of Pinocchio's ``Jlog6`` (``Jlog6 = [[A, B], [0, A]]``, ``A = Jlog3``)
        of ``(R, p)`` with ``log3(R) = w`` of angle ``t`` (``C`` 3x3 scratch)."""
        t2 = t * t
        if t < PRECISION_3:
            beta, bdot = 1.0 / 12.0 + t2 / 720.0, 1.0 / 360.0
        else:
            tinv = 1.0 / t
            t2inv = tinv * tinv
            st, ct = np.sin(t), np.cos(t)
            inv_2_2ct = 1.0 / (2.0 * (1.0 - ct))
            beta = t2inv - st * tinv * inv_2_2ct
            bdot = -2.0 * t2inv * t2inv + (1.0 + st * tinv) * t2inv * inv_2_2ct
        wTp = w[0] * p[0] + w[1] * p[1] + w[2] * p[2]
        for r in range(3):
            v3 = bdot * wTp * w[r] - (t2 * bdot + 2.0 * beta) * p[r]
            for c in range(3):
                C[r, c] = v3 * w[c] + beta * w[r] * p[c]
            C[r, r] += wTp * beta
        _add_half_skew(C, p)
        for r in range(3):
            for c in range(3):
                B[r, c] = C[r, 0] * A[0, c] + C[r, 1] * A[1, c] + C[r, 2] * A[2, c]

    @njit(**_OPTIONS)
    def screw_state(t, screw, li, nq, nv, q_d, v_d, a_d):  # pragma: no cover - compiled
        """``(q_d, v_d, a_d)`` of ``desired.ScrewMotion`` at ``t`` from its packed parameters ``screw``
        (``ScrewMotion.packed``: q_c, xi_b (nb), omega, then the joints' amplitudes, rates, phases (nv - nb
        each)); False when the sizes do not fit ``nq``, ``nv``."""
        twice = nq + 1 + 3 * nv - screw.shape[0]             # len = nq + nb + 1 + 3 (nv - nb)
        nb = twice // 2
        if twice < 0 or twice % 2 or nb > nv:
            return False
        nj = nv - nb
        q_c = screw[:nq]
        xi_b = screw[nq:nq + nb]
        w = screw[nq + nb]
        o = nq + nb + 1
        amp, wj, ph = screw[o:o + nj], screw[o + nj:o + 2 * nj], screw[o + 2 * nj:o + 3 * nj]
        work = np.empty(nv + 11)
        xi, tmp, scratch = work[:nv], work[nv:nv + 3], work[nv + 3:]
        sw, cw = np.sin(w * t), np.cos(w * t)
        for r in range(nb):
            xi[r], v_d[r], a_d[r] = sw * xi_b[r], w * cw * xi_b[r], -w * w * sw * xi_b[r]
        for j in range(nj):
            s, c = np.sin(wj[j] * t + ph[j]), np.cos(wj[j] * t + ph[j])
            xi[nb + j], v_d[nb + j], a_d[nb + j] = amp[j] * s, amp[j] * wj[j] * c, -amp[j] * wj[j] * wj[j] * s
        for k in range(li.shape[0]):                  # q_d = pin.integrate(q_c, xi), joint by joint
            code, iq, iv = li[k, L.JTYPE], li[k, L.IDX_Q], li[k, L.IDX_V]
            if code == FREE_FLYER:
                _exp6_translation(xi[iv:iv + 3], xi[iv + 3:iv + 6], tmp)
                _rotate(q_c[iq + 3:iq + 7], tmp, q_d[iq:iq + 3])
                for r in range(3):
                    q_d[iq + r] += q_c[iq + r]
                _integrate_rotation(q_c, iq + 3, xi[iv + 3:iv + 6], q_d, scratch)
            elif code == SPHERICAL:
                _integrate_rotation(q_c, iq, xi[iv:iv + 3], q_d, scratch)
            elif code == REVOLUTE_UNBOUNDED:
                ca, sa = q_c[iq], q_c[iq + 1]
                co, so = np.cos(xi[iv]), np.sin(xi[iv])
                c, s = co * ca - so * sa, so * ca + co * sa
                scale = (3.0 - (c * c + s * s)) / 2.0
                q_d[iq], q_d[iq + 1] = scale * c, scale * s
            else:                                     # revolute, prismatic, translation: a vector space
                for r in range(li[k, L.NV_J]):
                    q_d[iq + r] = q_c[iq + r] + xi[iv + r]
        return True

    @njit(**_OPTIONS)
    def error(li, q, v, q_d, v_d, e, e_dot, rate):  # pragma: no cover - compiled
        """``e = pin.difference(q, q_d)`` and, when ``rate``, ``e_dot = dDifference_0 v + dDifference_1 v_d``,
        joint by joint (module docstring)."""
        work = np.empty((4, 3, 3))
        A, B, R, C = work[0], work[1], work[2], work[3]
        small = np.empty(23)
        conj, dq, dp, w, x, y = small[:4], small[4:8], small[8:11], small[11:14], small[14:17], small[17:]
        for k in range(li.shape[0]):
            code, iq, iv = li[k, L.JTYPE], li[k, L.IDX_Q], li[k, L.IDX_V]
            if code == FREE_FLYER or code == SPHERICAL:
                r0 = iq + 3 if code == FREE_FLYER else iq
                conj[0], conj[1], conj[2], conj[3] = -q[r0], -q[r0 + 1], -q[r0 + 2], q[r0 + 3]
                _quaternion_product(conj, q_d[r0:r0 + 4], dq)       # D = M^-1 M_d
                t = _log3(dq, w)
                ia = iv + 3 if code == FREE_FLYER else iv             # the angular part's velocity index
                if code == FREE_FLYER:
                    for r in range(3):
                        x[r] = q_d[iq + r] - q[iq + r]
                    _rotate(conj, x, dp)                              # p_D = R^T (p_d - p)
                    # Pinocchio's log6(quat, p): p - 1/2 w x p + beta w x (w x p)
                    t2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2]
                    if t <= PRECISION_3:
                        beta = (1.0 / 3.0 - t2 / 4.0 / 45.0) / 4.0
                    else:
                        sign = 1.0 if dq[3] >= 0.0 else -1.0
                        ct_2 = sign * dq[3]
                        st_2 = np.sqrt(dq[0] * dq[0] + dq[1] * dq[1] + dq[2] * dq[2] + _EPS * _EPS)
                        beta = 1.0 / t2 - ct_2 / st_2 * 0.5 / t
                    c1 = _cross(w[0], w[1], w[2], dp[0], dp[1], dp[2])
                    c2 = _cross(w[0], w[1], w[2], c1[0], c1[1], c1[2])
                    for r in range(3):
                        e[iv + r] = dp[r] - 0.5 * c1[r] + beta * c2[r]
                for r in range(3):
                    e[ia + r] = w[r]
                if not rate:
                    continue
                _rotation(dq, R)
                _jlog3(t, w, A)
                # y = v_d - Ad(D^-1) v: angular v_d,w - R^T w; linear v_d,v - R^T v + p_1 x (R^T w),
                # p_1 = R^T p_D (Pinocchio's dDifference ARG0 block)
                for r in range(3):
                    y[3 + r] = v_d[ia + r] - (R[0, r] * v[ia] + R[1, r] * v[ia + 1] + R[2, r] * v[ia + 2])
                if code == SPHERICAL:
                    for r in range(3):
                        e_dot[iv + r] = A[r, 0] * y[3] + A[r, 1] * y[4] + A[r, 2] * y[5]
                    continue
                for r in range(3):
                    x[r] = R[0, r] * dp[0] + R[1, r] * dp[1] + R[2, r] * dp[2]      # p_1
                c = _cross(x[0], x[1], x[2], v_d[ia] - y[3], v_d[ia + 1] - y[4], v_d[ia + 2] - y[5])
                for r in range(3):
                    y[r] = v_d[iv + r] - (R[0, r] * v[iv] + R[1, r] * v[iv + 1] + R[2, r] * v[iv + 2]) + c[r]
                _jlog6_upper(t, w, dp, A, B, C)
                for r in range(3):
                    e_dot[iv + r] = (A[r, 0] * y[0] + A[r, 1] * y[1] + A[r, 2] * y[2]
                                     + B[r, 0] * y[3] + B[r, 1] * y[4] + B[r, 2] * y[5])
                    e_dot[ia + r] = A[r, 0] * y[3] + A[r, 1] * y[4] + A[r, 2] * y[5]
            elif code == REVOLUTE_UNBOUNDED:
                c0, s0, c1_, s1 = q[iq], q[iq + 1], q_d[iq], q_d[iq + 1]
                e[iv] = np.arctan2(c0 * s1 - s0 * c1_, c0 * c1_ + s0 * s1)
                if rate:
                    e_dot[iv] = v_d[iv] - v[iv]
            else:
                for r in range(li[k, L.NV_J]):
                    e[iv + r] = q_d[iq + r] - q[iq + r]
                    if rate:
                        e_dot[iv + r] = v_d[iv + r] - v[iv + r]

    @njit(**_OPTIONS)
    def theta_inertias(theta, n):  # pragma: no cover - compiled
        """(n, 36): the link inertias of ``theta``'s ten per body ``m, m c, I_xx I_xy I_yy I_xz I_yz I_zz``
        (about the joint frame): ``[[m 1, -[m c]], [[m c], I]]``, each a 6x6 row-major."""
        I = np.zeros((n, 36))
        for k in range(n):
            th = theta[10 * k:10 * k + 10]
            m, hx, hy, hz = th[0], th[1], th[2], th[3]
            I[k, 0] = I[k, 7] = I[k, 14] = m
            # -[h] (rows 0-2, columns 3-5) and [h] (rows 3-5, columns 0-2)
            I[k, 4], I[k, 5], I[k, 9], I[k, 11], I[k, 15], I[k, 16] = hz, -hy, -hz, hx, hy, -hx
            I[k, 19], I[k, 20], I[k, 24], I[k, 26], I[k, 30], I[k, 31] = -hz, hy, hz, -hx, -hy, hx
            I[k, 21], I[k, 22], I[k, 23] = th[4], th[5], th[7]
            I[k, 27], I[k, 28], I[k, 29] = th[5], th[6], th[8]
            I[k, 33], I[k, 34], I[k, 35] = th[7], th[8], th[9]
        return I

    #: columns of the feedforward's work rows: the parent-to-link placement X (A row-major, a), nu, nu_r,
    #: alpha, f; its last row holds the world's (nu = nu_r = 0, alpha = [-g; 0]) and, in the free
    #: columns, three 6-vectors of scratch (T0, T1 in X's place, T2 in f's)
    _X, _NU, _NUR, _ALPHA, _F, _T0, _T1, _T2 = 0, 12, 18, 24, 30, 0, 6, 30

    @njit(**_OPTIONS)
    def feedforward(tb, ci, theta, qn, v, v_r, a_r, g, tau):  # pragma: no cover - compiled
        """``tau = M a_r + C(q, v) v_r + g`` of the factorization ``ci[FORM]`` as one recursion (module
        docstring), at the normalized configuration ``qn``; ``g`` the world's gravity (3,)."""
        li, lc, cc, sc = tb.li, tb.lc, tb.cc, tb.sc
        n, nv = li.shape[0], v.shape[0]
        form = ci[FORM]
        if ci[FROM_THETA] == 0:                          # the tables' link inertias, read in place
            I, o = lc, L.INERTIA
        else:
            I, o = theta_inertias(theta, n), 0
        W = np.zeros((n + 1, 36))
        w = n                                           # the world's row, and the scratch
        W[w, _ALPHA], W[w, _ALPHA + 1], W[w, _ALPHA + 2] = -g[0], -g[1], -g[2]
        P, AX = L.PLACEMENT, L.AXIS
        for k in range(n):
            code, iq, iv, nj, par = li[k, L.JTYPE], li[k, L.IDX_Q], li[k, L.IDX_V], li[k, L.NV_J], li[k, L.PARENT]
            p = w if par < 0 else par                   # a root's parent: the world, at rest, accelerating at -g
            joint_transform(code, qn, iq, lc[k, AX], lc[k, AX + 1], lc[k, AX + 2], sc)
            for r in range(3):                          # (A, a) = jM X_J, jM's rotation column-major
                j0, j1, j2 = lc[k, P + r], lc[k, P + 3 + r], lc[k, P + 6 + r]
                W[k, _X + 9 + r] = lc[k, P + 9 + r] + j0 * sc[_PJ] + j1 * sc[_PJ + 1] + j2 * sc[_PJ + 2]
                for c in range(3):
                    W[k, _X + 3 * r + c] = j0 * sc[_RJ + c] + j1 * sc[_RJ + 3 + c] + j2 * sc[_RJ + 6 + c]
            ax, ay, az = W[k, _X + 9], W[k, _X + 10], W[k, _X + 11]
            for m in (_NU, _NUR, _ALPHA):               # X^-1 m: [A^T (v - a x w); A^T w]
                c3 = _cross(ax, ay, az, W[p, m + 3], W[p, m + 4], W[p, m + 5])
                l0, l1, l2 = W[p, m] - c3[0], W[p, m + 1] - c3[1], W[p, m + 2] - c3[2]
                for r in range(3):
                    A0, A1, A2 = W[k, _X + r], W[k, _X + 3 + r], W[k, _X + 6 + r]
                    W[k, m + r] = A0 * l0 + A1 * l1 + A2 * l2
                    W[k, m + 3 + r] = A0 * W[p, m + 3] + A1 * W[p, m + 4] + A2 * W[p, m + 5]
            for r in range(6):                          # X nu_r,p (T1); S v_k (T0), S v_r,k, S a_r,k added
                W[w, _T1 + r] = W[k, _NUR + r]
                sv, sr, sa = 0.0, 0.0, 0.0
                for b in range(iv, iv + nj):
                    sv += cc[b, L.S_LOCAL + r] * v[b]
                    sr += cc[b, L.S_LOCAL + r] * v_r[b]
                    sa += cc[b, L.S_LOCAL + r] * a_r[b]
                W[w, _T0 + r] = sv
                W[k, _NU + r] += sv
                W[k, _NUR + r] += sr
                W[k, _ALPHA + r] += sa
            _motion_cross(W, w, _T0, w, _T1, w, _T2)   # - (S v_k) x (X nu_r,p)
            for r in range(6):
                W[k, _ALPHA + r] -= W[w, _T2 + r]
            _inertia_times(I, k, o, W, k, _ALPHA, k, _F)
            if form == BODY:                            # nu_r x* I nu
                _inertia_times(I, k, o, W, k, _NU, w, _T0)
                _force_cross_add(W, k, _NUR, w, _T0, 1.0, k, _F)
            elif form == NEWTON_EULER:                  # nu x* I nu_r
                _inertia_times(I, k, o, W, k, _NUR, w, _T0)
                _force_cross_add(W, k, _NU, w, _T0, 1.0, k, _F)
            else:                                       # 1/2 (nu x* I nu_r + I (nu x nu_r) + nu_r x* I nu)
                _inertia_times(I, k, o, W, k, _NUR, w, _T0)
                _force_cross_add(W, k, _NU, w, _T0, 0.5, k, _F)
                _inertia_times(I, k, o, W, k, _NU, w, _T0)
                _force_cross_add(W, k, _NUR, w, _T0, 0.5, k, _F)
                _motion_cross(W, k, _NU, k, _NUR, w, _T2)
                _inertia_times(I, k, o, W, w, _T2, w, _T0)
                for r in range(6):
                    W[k, _F + r] += 0.5 * W[w, _T0 + r]
        for k in range(n - 1, -1, -1):                  # inwards: tau = S^T f, f_p += X^T f
            iv, nj, par = li[k, L.IDX_V], li[k, L.NV_J], li[k, L.PARENT]
            for b in range(iv, iv + nj):
                s = 0.0
                for r in range(6):
                    s += cc[b, L.S_LOCAL + r] * W[k, _F + r]
                tau[b] = s
            if par >= 0:
                f0, f1, f2, n0, n1, n2 = W[k, _F], W[k, _F + 1], W[k, _F + 2], W[k, _F + 3], W[k, _F + 4], W[k, _F + 5]
                for r in range(3):                      # [A f; A n + a x (A f)]
                    W[w, _T0 + r] = W[k, _X + 3 * r] * f0 + W[k, _X + 3 * r + 1] * f1 + W[k, _X + 3 * r + 2] * f2
                    W[w, _T0 + 3 + r] = W[k, _X + 3 * r] * n0 + W[k, _X + 3 * r + 1] * n1 + W[k, _X + 3 * r + 2] * n2
                c3 = _cross(W[k, _X + 9], W[k, _X + 10], W[k, _X + 11], W[w, _T0], W[w, _T0 + 1], W[w, _T0 + 2])
                for r in range(3):
                    W[par, _F + r] += W[w, _T0 + r]
                    W[par, _F + 3 + r] += W[w, _T0 + 3 + r] + c3[r]
        if ci[FROM_THETA] == 0:                          # rotor inertias: armature_b a_r,b
            for b in range(nv):
                tau[b] += cc[b, L.ARMATURE] * a_r[b]
        else:
            start = 10 * n
            for c in range(ci[N_ARMATURE]):
                b = ci[HEADER + c]
                tau[b] += theta[start + c] * a_r[b]

    @njit(**_OPTIONS)
    def _normalized(q, v, ints, buf):  # pragma: no cover - compiled
        """``q`` with its unit groups renormalized (``vmpin.state``), or an empty array when ``q`` or ``v``
        has the wrong length, a non-finite entry or a unit group off by more than the tolerance."""
        nq, nv = ints[L.NQ], ints[L.NV]
        if q.shape[0] != nq or v.shape[0] != nv:
            return np.empty(0)
        for i in range(nv):
            if not np.isfinite(v[i]):
                return np.empty(0)
        qn = np.empty(nq)
        gp = ints[ints[L.GROUP_PTR]:ints[L.GROUP_PTR] + ints[L.NGROUPS] + 1]
        gi = ints[ints[L.GROUP_IDX]:ints[L.GROUP_IDX] + gp[-1]]
        if normalize_units(q, qn, gp, gi, buf[L.TOLERANCE], buf[L.ROUND_OFF]) != -1:
            return np.empty(0)
        return qn

    @njit(**_OPTIONS)
    def slotine_li(t, q, v, ints, buf, ci, screw, Lambda, K, g, theta):  # pragma: no cover - compiled
        """Slotine-Li's ``tau = M a_r + C(q, v) v_r + g - K s`` tracking the packed screw motion (or,
        ``ci[FROM_THETA]``, the adaptive law's ``Y theta - K s``); an empty array: the Python path."""
        qn = _normalized(q, v, ints, buf)
        if qn.shape[0] == 0:
            return qn
        tb = L.tables(ints, buf)
        nq, nv = qn.shape[0], v.shape[0]
        work = np.empty(nq + 6 * nv)
        q_d, v_d, a_d, e, e_dot = work[:nq], work[nq:nq + nv], work[nq + nv:nq + 2 * nv], \
            work[nq + 2 * nv:nq + 3 * nv], work[nq + 3 * nv:nq + 4 * nv]
        v_r, a_r = work[nq + 4 * nv:nq + 5 * nv], work[nq + 5 * nv:]
        if not screw_state(t, screw, tb.li, nq, nv, q_d, v_d, a_d):
            return np.empty(0)
        error(tb.li, qn, v, q_d, v_d, e, e_dot, True)
        for r in range(nv):
            x, y = v_d[r], a_d[r]
            for c in range(nv):
                x += Lambda[r, c] * e[c]
                y += Lambda[r, c] * e_dot[c]
            v_r[r] = x
            a_r[r] = y
        tau = np.empty(nv)
        feedforward(tb, ci, theta, qn, v, v_r, a_r, g, tau)
        for r in range(nv):
            x = 0.0
            for c in range(nv):
                x += K[r, c] * (v[c] - v_r[c])
            tau[r] -= x
        return tau

    @njit(**_OPTIONS)
    def pd_gravity(q, v, ints, buf, ci, q_d, Kp, Kd, g):  # pragma: no cover - compiled
        """PD plus gravity's ``tau = Kp e - Kd v + g(q)``; an empty array: the Python path."""
        qn = _normalized(q, v, ints, buf)
        if qn.shape[0] == 0:
            return qn
        tb = L.tables(ints, buf)
        nv = v.shape[0]
        e = np.empty(nv)
        error(tb.li, qn, v, q_d, v, e, e, False)
        tau = np.zeros(nv)
        if g[0] != 0.0 or g[1] != 0.0 or g[2] != 0.0:
            zero = np.zeros(nv)
            feedforward(tb, ci, zero, qn, zero, zero, zero, g, tau)
        for r in range(nv):
            x = 0.0
            for c in range(nv):
                x += Kp[r, c] * e[c] - Kd[r, c] * v[c]
            tau[r] += x
        return tau
