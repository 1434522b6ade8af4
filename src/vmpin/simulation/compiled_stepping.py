"""The compiled stepping loop (numba): :func:`rk4_steps` runs the commutator-free RK4 of
``integrators.py`` step after step in one call, over the link-sum kernel's ``M`` and ``C``
(``linksums/entry_points.inertia_and_sums``), for the runs whose every term but ``M v_dot + C v``
and gravity is known to be zero or constant (``compiled_run.py`` decides which: a dry robot, a
constant or no force, body-like or euler-zyx coordinates on the compiled route). Gravity is taken
from the kernel's own state: ``g(q) = -J'^T Ic [g_o; 0]`` from the wrench columns ``Ic J'`` its
inertia sum leaves (:func:`_weight`), ``U`` from the root's composite inertia (:func:`potential`).

It is the twin of the Python loop (``run.py``, ``forward.py``, ``integrators.py``,
``coordinates.py``), which stays the reference (``VMPIN_NO_NUMBA=1`` runs it, and the tests
compare both): the same stages, the same guarded solve on the Jacobi-scaled
``S = W^-1/2 M W^-1/2`` (Cholesky; refused when it fails or when its pivots' ratio squared, a
lower bound of ``cond(S)``, is above ``max_condition``), the same step-error estimate, the same
exponential steps per joint (Pinocchio's ``integrate``: ``exp6`` of the free-flyer's body twist,
the quaternion exponential of a spherical joint, the rotation of a unit-complex joint's ``(cos,
sin)``, the ``SE(2)`` exponential of a planar joint, sums for the others).

The exact guard per step (the Python loop's ``eigvalsh`` of ``S``) is replaced by an upper bound
of ``cond(S)`` from the Cholesky factor the solve has already made (:func:`condition_bound`):
``lambda_max(S) <= max_i sum_j |S_ij|`` (Gershgorin) and ``lambda_max(S^-1) <= tr(S^-1) =
||L^-1||_F^2``, so ``cond(S) <= n^2 cond(S)`` at worst and never below it. A bound above
``max_condition`` is not a verdict: the kernel stops with :data:`UNSURE` and the Python loop redoes
that step with the exact eigenvalues. Any other trouble (a refused state, a singular ``M``, a
non-finite force, a step above the tolerance) stops it too, with the state of the last accepted
step, and the Python loop redoes the step to say what went wrong: the kernel never decides a
failure, it only accepts the steps that the Python loop would accept.
"""

from __future__ import annotations

from pathlib import Path

from .. import kernels
from ..kernels import ENABLED, njit

#: Status of :func:`rk4_steps`: all steps done; or stopped at the last accepted step because the
#: next one needs the Python loop (a failure to report, or a condition bound above the limit).
DONE, STOPPED, UNSURE = 0, 1, 2

#: Files whose code numba compiles into this folder's cache (the loop inlines the link kernels, the
#: velocity changes and ``kernels/spectrum.py``'s Cholesky factorization: the cache is stamped with all).
_SOURCES = ("compiled_stepping.py",)

if ENABLED:
    import numpy as np

    from ..joints import FREE_FLYER, PLANAR, PRISMATIC, REVOLUTE, REVOLUTE_UNBOUNDED, SPHERICAL, TRANSLATION
    from ..linksums import COMPILED_SOURCES, KERNEL_SOURCES
    from ..kernels.spectrum import _cholesky_succeeds
    from ..linksums.entry_points import inertia_and_sums
    from ..linksums import layout as L
    from ..linksums.layout import CHANGE, COMPILED_KINEMATICS

    _here = Path(__file__).resolve().parent
    _links, _kernels = _here.parent / "linksums", Path(kernels.__file__).resolve().parent
    kernels._invalidate_stale_cache(_here, [_here / n for n in _SOURCES] + [_links / n for n in COMPILED_SOURCES]
                                    + [_kernels / n for n in (*KERNEL_SOURCES, "spectrum.py")])

    _OPTIONS = dict(cache=True, nogil=True, error_model="numpy")

    @njit(inline="always", **_OPTIONS)
    def _quaternion_step(q, i, wx, wy, wz, out):  # pragma: no cover - compiled
        """``out[i:i+4] = q[i:i+4] * exp(w)`` (quaternions ``x y z w``; ``w`` a body rotation vector), on
        the side of ``q`` (``out . q >= 0``, as Pinocchio chooses)."""
        theta2 = wx * wx + wy * wy + wz * wz
        theta = np.sqrt(theta2)
        if theta < 1e-4:
            s = 0.5 - theta2 / 48.0 + theta2 * theta2 / 3840.0
            c = 1.0 - theta2 / 8.0 + theta2 * theta2 / 384.0
        else:
            s = np.sin(0.5 * theta) / theta
            c = np.cos(0.5 * theta)
        ex, ey, ez, ew = s * wx, s * wy, s * wz, c
        x, y, z, w = q[i], q[i + 1], q[i + 2], q[i + 3]
        out[i] = w * ex + x * ew + y * ez - z * ey
        out[i + 1] = w * ey - x * ez + y * ew + z * ex
        out[i + 2] = w * ez + x * ey - y * ex + z * ew
        out[i + 3] = w * ew - x * ex - y * ey - z * ez
        if x * out[i] + y * out[i + 1] + z * out[i + 2] + w * out[i + 3] < 0.0:     # Pinocchio keeps q's hemisphere
            for r in range(4):
                out[i + r] = -out[i + r]

    @njit(inline="always", **_OPTIONS)
    def _free_flyer_step(q, i, d, j, h, out):  # pragma: no cover - compiled
        """``out[i:i+7]``: the free-flyer ``(p, quaternion)`` moved by ``exp6(h d[j:j+6])`` in its body frame."""
        vx, vy, vz = h * d[j], h * d[j + 1], h * d[j + 2]
        wx, wy, wz = h * d[j + 3], h * d[j + 4], h * d[j + 5]
        theta2 = wx * wx + wy * wy + wz * wz
        if theta2 < 1e-8:
            a = 0.5 - theta2 / 24.0 + theta2 * theta2 / 720.0
            b = 1.0 / 6.0 - theta2 / 120.0 + theta2 * theta2 / 5040.0
        else:
            theta = np.sqrt(theta2)
            a = (1.0 - np.cos(theta)) / theta2
            b = (theta - np.sin(theta)) / (theta2 * theta)
        cx, cy, cz = wy * vz - wz * vy, wz * vx - wx * vz, wx * vy - wy * vx          # w x v
        ccx, ccy, ccz = wy * cz - wz * cy, wz * cx - wx * cz, wx * cy - wy * cx      # w x (w x v)
        tx, ty, tz = vx + a * cx + b * ccx, vy + a * cy + b * ccy, vz + a * cz + b * ccz
        x, y, z, w = q[i + 3], q[i + 4], q[i + 5], q[i + 6]
        # p + R(quaternion) t
        out[i] = q[i] + (1 - 2 * (y * y + z * z)) * tx + 2 * (x * y - z * w) * ty + 2 * (x * z + y * w) * tz
        out[i + 1] = q[i + 1] + 2 * (x * y + z * w) * tx + (1 - 2 * (x * x + z * z)) * ty + 2 * (y * z - x * w) * tz
        out[i + 2] = q[i + 2] + 2 * (x * z - y * w) * tx + 2 * (y * z + x * w) * ty + (1 - 2 * (x * x + y * y)) * tz
        _quaternion_step(q, i + 3, wx, wy, wz, out)

    @njit(inline="always", **_OPTIONS)
    def _circle_step(q, i, angle, out):  # pragma: no cover - compiled
        """``out[i:i+2]``: the unit complex ``(cos, sin)`` turned by ``angle``."""
        c, s = np.cos(angle), np.sin(angle)
        out[i] = q[i] * c - q[i + 1] * s
        out[i + 1] = q[i + 1] * c + q[i] * s

    @njit(inline="always", **_OPTIONS)
    def _planar_step(q, i, d, j, h, out):  # pragma: no cover - compiled
        """``out[i:i+4]``: the planar joint's ``(x, y, cos, sin)`` moved by ``exp(h d[j:j+3])`` (SE(2), body frame)."""
        vx, vy, w = h * d[j], h * d[j + 1], h * d[j + 2]
        if abs(w) < 1e-4:
            sw = 1.0 - w * w / 6.0 + w * w * w * w / 120.0            # sin(w) / w
            cw = w / 2.0 - w * w * w / 24.0 + w * w * w * w * w / 720.0   # (1 - cos(w)) / w
        else:
            sw, cw = np.sin(w) / w, (1.0 - np.cos(w)) / w
        tx, ty = sw * vx - cw * vy, cw * vx + sw * vy
        c, s = q[i + 2], q[i + 3]
        out[i] = q[i] + c * tx - s * ty
        out[i + 1] = q[i + 1] + s * tx + c * ty
        _circle_step(q, i + 2, w, out)

    @njit(**_OPTIONS)
    def integrate(q, d, h, joints, euler, out):  # pragma: no cover - compiled
        """``out``: ``q`` moved for time ``h`` along the constant tangent ``d`` (``Coordinates.step``):
        Pinocchio's ``integrate`` joint by joint (``joints``: rows ``(code, idx_q, idx_v)`` of links
        1..n in Pinocchio's model); ``euler``: euler-zyx coordinates, whose six base numbers move with
        their rates and whose joints sit one place before Pinocchio's (no quaternion)."""
        shift = 1 if euler else 0
        for k in range(joints.shape[0]):
            code, iq, iv = joints[k, 0], joints[k, 1], joints[k, 2]
            if euler and k == 0:
                for r in range(6):
                    out[r] = q[r] + h * d[r]
                continue
            iq -= shift
            if code == FREE_FLYER:
                _free_flyer_step(q, iq, d, iv, h, out)
            elif code == REVOLUTE or code == PRISMATIC:
                out[iq] = q[iq] + h * d[iv]
            elif code == REVOLUTE_UNBOUNDED:
                _circle_step(q, iq, h * d[iv], out)
            elif code == SPHERICAL:
                _quaternion_step(q, iq, h * d[iv], h * d[iv + 1], h * d[iv + 2], out)
            elif code == TRANSLATION:
                for r in range(3):
                    out[iq + r] = q[iq + r] + h * d[iv + r]
            else:                                    # PLANAR
                _planar_step(q, iq, d, iv, h, out)

    @njit(**_OPTIONS)
    def normalize(q, joints, euler):  # pragma: no cover - compiled
        """``q``'s unit groups (quaternions, ``(cos, sin)`` pairs) back on the unit sphere, in place
        (``pin.normalize``)."""
        shift = 1 if euler else 0
        for k in range(joints.shape[0]):
            code, iq = joints[k, 0], joints[k, 1] - shift
            if euler and k == 0:
                continue
            start, size = -1, 0
            if code == FREE_FLYER:
                start, size = iq + 3, 4
            elif code == SPHERICAL:
                start, size = iq, 4
            elif code == REVOLUTE_UNBOUNDED:
                start, size = iq, 2
            elif code == PLANAR:
                start, size = iq + 2, 2
            if start >= 0:
                s = 0.0
                for r in range(size):
                    s += q[start + r] * q[start + r]
                norm = np.sqrt(s)
                for r in range(size):
                    q[start + r] /= norm

    @njit(**_OPTIONS)
    def guarded_solve(M, rhs, max_condition, S, w, out):  # pragma: no cover - compiled
        """``out = M^-1 rhs`` through the Cholesky factor of the Jacobi-scaled ``S`` (``S`` holds it in
        its lower triangle, ``w = diag(M)^-1/2``); False where ``ForwardDynamics.solve`` refuses (a
        non-finite ``M`` or ``rhs``, a non-positive diagonal, a failed factorization, a pivot ratio
        squared above ``max_condition``). The factorization is ``kernels/spectrum.py``'s, in place: it reads
        the lower triangle of row ``j`` before it writes it."""
        n = M.shape[0]
        for i in range(n):
            if not np.isfinite(rhs[i]):
                return False
            for j in range(n):
                if not np.isfinite(M[i, j]):
                    return False
            if not M[i, i] > 0.0:
                return False
            w[i] = 1.0 / np.sqrt(M[i, i])
        for i in range(n):
            for j in range(i + 1):
                x = M[i, j] * w[i] * w[j]
                S[i, j] = x
                S[j, i] = x
        if not _cholesky_succeeds(S, 1.0, 0.0, S):
            return False
        lo, hi = np.inf, 0.0
        for j in range(n):
            lo, hi = min(lo, S[j, j]), max(hi, S[j, j])
        if (hi / lo) ** 2 > max_condition:
            return False
        for i in range(n):                           # L y = w rhs
            acc = w[i] * rhs[i]
            for k in range(i):
                acc -= S[i, k] * out[k]
            out[i] = acc / S[i, i]
        for i in range(n - 1, -1, -1):               # L^T x = y
            acc = out[i]
            for k in range(i + 1, n):
                acc -= S[k, i] * out[k]
            out[i] = acc / S[i, i]
        for i in range(n):
            out[i] *= w[i]
        return True

    @njit(**_OPTIONS)
    def condition_bound(M, w, L, X):  # pragma: no cover - compiled
        """An upper bound of ``cond(S)``, ``S = W^-1/2 M W^-1/2``, from its Cholesky factor ``L``
        (lower triangle, as :func:`guarded_solve` leaves it; ``X``: scratch): Gershgorin's bound
        of ``lambda_max(S)`` times ``tr(S^-1) = ||L^-1||_F^2 >= lambda_max(S^-1)`` (module docstring)."""
        n = M.shape[0]
        gersh = 0.0
        for i in range(n):
            row = 0.0
            for j in range(n):
                row += abs(M[i, j]) * w[i] * w[j]
            gersh = max(gersh, row)
        trace = 0.0
        for c in range(n):                           # column c of L^-1, rows c..n-1
            for i in range(c, n):
                acc = 1.0 if i == c else 0.0
                for k in range(c, i):
                    acc -= L[i, k] * X[k]
                X[i] = acc / L[i, i]
                trace += X[i] * X[i]
        return gersh * trace

    @njit(inline="always", **_OPTIONS)
    def _weight(ints, buf, g, i):  # pragma: no cover - compiled
        """Row ``i`` of ``g(q)``, the generalized gravity on the left-hand side, at the state the link
        kernel has just computed: ``-J'_i^T Ic [g_o; 0] = -(Ic J'_i)[:3] . g_o`` with the wrench column
        ``F_i = Ic J'_i`` the inertia sum leaves (about its joint, in the origin link's frame) and
        ``g_o = R_o^T g`` (``R_o`` column-major in ``layout.ORIGIN_PLACEMENT``)."""
        t = L.tables(ints, buf)
        cs, sc, o = t.cs, t.sc, L.ORIGIN_PLACEMENT
        acc = 0.0
        for c in range(3):
            g_c = sc[o + 3 * c] * g[0] + sc[o + 3 * c + 1] * g[1] + sc[o + 3 * c + 2] * g[2]
            acc += cs[i, L.F + c] * g_c
        return -acc

    @njit(**_OPTIONS)
    def potential(ints, buf, g):  # pragma: no cover - compiled
        """``U = -g . sum_i m_i c_i`` (world) at the state the link kernel has just computed, from the
        root's composite inertia ``Ic_0`` (about link 0's joint, in the origin link's frame: its
        mass ``Ic_0[0, 0]`` and first moment ``m c``, from its block ``m [c]x``) and the origin
        link's world placement."""
        t = L.tables(ints, buf)
        ls, sc, o = t.ls, t.sc, L.ORIGIN_PLACEMENT
        I, P = L.IC, L.OM + 9
        m = ls[0, I]
        first = (ls[0, I + 6 * 5 + 1] + m * ls[0, P], ls[0, I + 6 * 3 + 2] + m * ls[0, P + 1],
                 ls[0, I + 6 * 4 + 0] + m * ls[0, P + 2])              # m (p_0 + c), origin frame
        U = 0.0
        for r in range(3):
            world = m * sc[o + 9 + r]
            for c in range(3):
                world += sc[o + 3 * c + r] * first[c]
            U -= g[r] * world
        return U

    @njit(inline="always", **_OPTIONS)
    def _stage(q, v, tau, g, heavy, ints, buf, kind, change, max_condition, M, C, S, w, rhs, a):  # pragma: no cover
        """``a = v_dot`` at ``(q, v)`` (``M``, ``C`` there; ``S`` holds the Cholesky factor), under the
        world gravity ``g`` when ``heavy``; False where the Python loop would stop (a refused state
        or a refused solve)."""
        if inertia_and_sums(q, v, ints, buf, kind, change, COMPILED_KINEMATICS, M, C) != 0:
            return False
        n = v.shape[0]
        for i in range(n):
            acc = tau[i]
            for j in range(n):
                acc -= C[i, j] * v[j]
            if heavy:
                acc -= _weight(ints, buf, g, i)
            rhs[i] = acc
        return guarded_solve(M, rhs, max_condition, S, w, a)

    @njit(inline="always", **_OPTIONS)
    def _scaled_norm(w, x):  # pragma: no cover - compiled
        s = 0.0
        for i in range(x.shape[0]):
            s += (w[i] * x[i]) ** 2
        return np.sqrt(s)

    @njit(**_OPTIONS)
    def rk4_steps(Q, V, A, Ms, KE, PE, ERR, QP, VP, first, last, tau, g, dt, tolerance, max_condition,
                  ints, buf, kind, change, joints, euler):  # pragma: no cover - compiled
        """Steps ``first .. last - 1`` of a run: row ``k`` of ``Q``, ``V`` (formulation coordinates),
        ``A`` (``v_dot``) and ``Ms`` (``M``) holds the state the step starts from; each accepted step
        writes row ``k + 1`` of them, of ``KE`` (``1/2 v^T M v``), ``PE`` (``U``, :func:`potential`),
        ``ERR`` (the step-error estimate) and, in euler-zyx coordinates, of ``QP``, ``VP`` (Pinocchio's
        state, from the kernel's velocity change). ``g``: the world gravity (3). Returns ``(status, k)``: :data:`DONE` with ``k = last``, or the row of the
        last accepted step and why the loop stopped there (:data:`STOPPED`, :data:`UNSURE`)."""
        nv = V.shape[1]
        nq = Q.shape[1]
        h = dt
        M, C, S = np.empty((nv, nv)), np.empty((nv, nv)), np.zeros((nv, nv))
        w, rhs, X = np.empty(nv), np.empty(nv), np.empty(nv)
        wM = np.empty(nv)
        q2, q3, q4, q1, qt = np.empty(nq), np.empty(nq), np.empty(nq), np.empty(nq), np.empty(nq)
        v2, v3, v4, v1 = np.empty(nv), np.empty(nv), np.empty(nv), np.empty(nv)
        a2, a3, a4, a1 = np.empty(nv), np.empty(nv), np.empty(nv), np.empty(nv)
        d, dv = np.empty(nv), np.empty(nv)
        heavy = g[0] != 0.0 or g[1] != 0.0 or g[2] != 0.0
        for k in range(first, last):
            q, v, a0 = Q[k], V[k], A[k]
            for i in range(nv):
                wM[i] = np.sqrt(Ms[k, i, i])
            integrate(q, v, 0.5 * h, joints, euler, q2)
            for i in range(nv):
                v2[i] = v[i] + 0.5 * h * a0[i]
            if not _stage(q2, v2, tau, g, heavy, ints, buf, kind, change, max_condition, M, C, S, w, rhs, a2):
                return STOPPED, k
            integrate(q, v2, 0.5 * h, joints, euler, q3)
            for i in range(nv):
                v3[i] = v[i] + 0.5 * h * a2[i]
            if not _stage(q3, v3, tau, g, heavy, ints, buf, kind, change, max_condition, M, C, S, w, rhs, a3):
                return STOPPED, k
            for i in range(nv):
                d[i] = v3[i] - 0.5 * v[i]
            integrate(q2, d, h, joints, euler, q4)
            for i in range(nv):
                v4[i] = v[i] + h * a3[i]
            if not _stage(q4, v4, tau, g, heavy, ints, buf, kind, change, max_condition, M, C, S, w, rhs, a4):
                return STOPPED, k
            for i in range(nv):
                d[i] = v[i] / 4 + v2[i] / 6 + v3[i] / 6 - v4[i] / 12
            integrate(q, d, h, joints, euler, qt)
            for i in range(nv):
                d[i] = -v[i] / 12 + v2[i] / 6 + v3[i] / 6 + v4[i] / 4
            integrate(qt, d, h, joints, euler, q1)
            normalize(q1, joints, euler)
            finite = True
            for i in range(nv):
                v1[i] = v[i] + (h / 6) * (a0[i] + 2 * a2[i] + 2 * a3[i] + a4[i])
                finite = finite and np.isfinite(v1[i])
            for i in range(nq):
                finite = finite and np.isfinite(q1[i])
            if not finite:
                return STOPPED, k
            if not _stage(q1, v1, tau, g, heavy, ints, buf, kind, change, max_condition, M, C, S, w, rhs, a1):
                return STOPPED, k
            for i in range(nv):
                d[i] = (h / 6) * (a1[i] - a4[i])
                dv[i] = h * a0[i]
            scale = max(_scaled_norm(wM, v), _scaled_norm(wM, v1), _scaled_norm(wM, dv))
            size = _scaled_norm(wM, d)
            error = size / scale if scale > 0 else (0.0 if size == 0 else np.inf)
            if not error <= tolerance:
                return STOPPED, k
            if not condition_bound(M, w, S, X) * (1.0 + 1e-6) <= max_condition:
                return UNSURE, k
            ke = 0.0
            for i in range(nv):
                row = 0.0
                for j in range(nv):
                    row += M[i, j] * v1[j]
                ke += v1[i] * row
            PE[k + 1] = potential(ints, buf, g) if heavy else 0.0
            Q[k + 1, :] = q1
            V[k + 1, :] = v1
            A[k + 1, :] = a1
            Ms[k + 1, :, :] = M
            KE[k + 1] = 0.5 * ke
            ERR[k + 1] = error
            if euler:                                # Pinocchio's q and v the kernel formed for (q1, v1)
                start = ints[CHANGE]
                npq = QP.shape[1]
                QP[k + 1, :] = buf[start + 72:start + 72 + npq]
                VP[k + 1, :] = buf[start + 72 + npq:start + 72 + npq + nv]
        return DONE, last
