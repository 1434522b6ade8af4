"""The regressor in one compiled call (numba): the twin of :func:`.link_regressor.numpy_regressor`.

The numpy route calls Pinocchio for each joint's LOCAL ``P_j`` and ``Pdot_j`` and builds each
block with a few numpy calls: ~50 calls of 1-3 us each at nv 12. Here one Pinocchio pass
(``computeJointJacobiansTimeVariation``: the WORLD Jacobian ``J`` and its rate ``dJ``, and the
placements, all read in place through the link-sum engine's ``PinocchioBinding``) and one kernel
do it all, with the same formulas:

    P_j = Ad(oMj^-1) J S_j,    Pdot_j = Ad(oMj^-1) dJ S_j - nu_j x P_j     (S_j: j's support columns)

(``d/dt Ad(oMj) = Ad(oMj) (nu_j x)``), so ``alpha_j = P_j a_r + Pdot_j v_r = P_j a_r + Ad(oMj^-1)
dJ S_j v_r - nu_j x nu_r,j``; then each body's ``P_j^T`` times its rigid block (``I x`` in the ten
parameters), its added-mass block (``A x`` in the 21), its buoyancy block, and each damped link's
columns, as ``link_regressor.py`` and ``fluid_regressor.py`` write them. Tested against the numpy
route (``tests/test_regressor_wet.py``).
"""

from __future__ import annotations

from dataclasses import dataclass
from weakref import WeakKeyDictionary

import numpy as np
import pinocchio as pin

from ..kernels import ENABLED, njit
from ..linksums.pinocchio_binding import PinocchioBinding
from .fluid_parameters import UPPER

FORMS = {"body": 0, "newton-euler": 1, "pinocchio": 2}
_ROWS = np.array([i for i, _ in UPPER], dtype=np.int64)
_COLS = np.array([k for _, k in UPPER], dtype=np.int64)


@dataclass(frozen=True)
class Tables:
    """What the kernel needs of a model and its fluid layout, built once per environment."""

    mask: np.ndarray          #: (n, nv) 1.0 where the column is in the joint's support
    armature: np.ndarray      #: velocity indices with a rotor inertia
    added: np.ndarray         #: (n,) first column of each body's added mass, -1 for none
    buoyant: np.ndarray       #: (n,) first column of each body's buoyancy, -1 for none
    damp_joint: np.ndarray    #: (b,) 0-based body of each damped link
    damp_X: np.ndarray        #: (b, 6, 6) joint-to-link twist map (the identity when none)
    entry_body: np.ndarray    #: per damping entry: its damped link, row i, column k, speed index l, kind
    entry_row: np.ndarray
    entry_col: np.ndarray
    entry_l: np.ndarray
    entry_kind: np.ndarray    #: 0 linear, 1 |nu_l|, 2 nu_l
    damp_start: int
    columns: int
    binding: PinocchioBinding | None = None   #: the robot's Data read in place (``linksums/pinocchio_binding.py``)


_TABLES: WeakKeyDictionary = WeakKeyDictionary()


def cached_tables(environment) -> Tables | None:
    """The tables of ``environment`` when :func:`tables` has built them."""
    return _TABLES.get(environment)


def tables(environment, fluid, rigid: int, armature: list[int]) -> Tables:
    """The kernel's tables of ``environment`` (cached per environment: it is rebuilt when the model
    or the fluid changes)."""
    found = _TABLES.get(environment)
    if found is not None:
        return found
    model = environment.model
    n = model.njoints - 1
    mask = np.zeros((n, model.nv))
    for j in range(1, model.njoints):
        for s in model.supports[j]:
            if s > 0:
                joint = model.joints[s]
                mask[j - 1, joint.idx_v:joint.idx_v + joint.nv] = 1.0
    added, buoyant = -np.ones(n, dtype=np.int64), -np.ones(n, dtype=np.int64)
    joints, Xs, body, row, col, speed, kind = [], [], [], [], [], [], []
    damp_start, columns = rigid, rigid
    if fluid is not None:
        for c, j in enumerate(fluid.added_joints):
            added[j - 1] = fluid.added_start + 21 * c
        for c, j in enumerate(fluid.buoyant_joints):
            buoyant[j - 1] = fluid.buoyancy_start + 4 * c
        for b, (damped, entries) in enumerate(zip(fluid.damped, fluid.damping)):
            joints.append(damped.joint - 1)
            Xs.append(np.eye(6) if damped.X is None else damped.X)
            for code, index in ((0, entries.linear), (1, entries.quadratic), (2, entries.signed)):
                for ix in index:
                    body.append(b), row.append(ix[0]), col.append(ix[1])
                    speed.append(ix[2] if code else 0), kind.append(code)
        damp_start, columns = fluid.damping_start, rigid + fluid.count
    ints = (lambda x: np.array(x, dtype=np.int64))
    out = Tables(mask, ints(armature), added, buoyant, ints(joints),
                 np.array(Xs, dtype=float).reshape(-1, 6, 6), ints(body), ints(row), ints(col), ints(speed),
                 ints(kind), damp_start, columns, PinocchioBinding(model, environment.data))
    _TABLES[environment] = out
    return out


#: ``(T_b, d/dt T_b)`` of no velocity change
_NO_CHANGE = np.zeros((2, 6, 6))


def regressor(model: pin.Model, data: pin.Data, t: Tables, q, v, v_r, a_r, w, form: str,
              change: np.ndarray | None = None) -> np.ndarray:
    """``Y`` in Pinocchio's coordinates (as ``link_regressor.numpy_regressor``), in one kernel. With
    ``change = (T_b, d/dt T_b)`` (2 x 6 x 6), ``q``, ``v`` are Pinocchio's and ``v_r``, ``a_r``, ``w``
    the formulation's: ``T^T Y(q, v, T v_r, T a_r + Tdot v_r)`` with the damping at ``T w``."""
    binding = t.binding if t.binding is not None and t.binding.data is data else PinocchioBinding(model, data)
    binding.update(q, v)                  # computeJointJacobiansTimeVariation; placements read in place
    return _kernel(binding.J, binding.dJ, binding.placements(), t.mask, v, v_r, a_r, v if w is None else w,
                   _NO_CHANGE if change is None else change, change is not None,
                   model.gravity.linear, FORMS[form], 10 * (model.njoints - 1), t.armature, t.added, t.buoyant, t.damp_joint, t.damp_X, t.entry_body, t.entry_row,
                   t.entry_col, t.entry_l, t.entry_kind, t.damp_start, t.columns)


if ENABLED:
    @njit(cache=True, nogil=True)
    def _cross(a, b, out):
        out[0] = a[1] * b[2] - a[2] * b[1]
        out[1] = a[2] * b[0] - a[0] * b[2]
        out[2] = a[0] * b[1] - a[1] * b[0]

    @njit(cache=True, nogil=True)
    def _motion_cross(x, y, out):
        """``x x y`` of twists ``[v; w]``: ``[w_x x v_y + v_x x w_y; w_x x w_y]``."""
        t = np.empty(3)
        _cross(x[3:], y[:3], out[:3])
        _cross(x[:3], y[3:], t)
        out[:3] += t
        _cross(x[3:], y[3:], out[3:])

    @njit(cache=True, nogil=True)
    def _inertia_block(x, out):
        """``I x`` in the ten parameters (m, m c, I about the origin: xx xy yy xz yz zz), 6 x 10."""
        a0, a1, a2, w0, w1, w2 = x[0], x[1], x[2], x[3], x[4], x[5]
        out[:] = 0.0
        out[0, 0], out[1, 0], out[2, 0] = a0, a1, a2
        # f = m a + w x (m c); n = (m c) x a + I w
        out[0, 2], out[0, 3] = -w2, w1
        out[1, 1], out[1, 3] = w2, -w0
        out[2, 1], out[2, 2] = -w1, w0
        out[3, 2], out[3, 3] = a2, -a1
        out[4, 1], out[4, 3] = -a2, a0
        out[5, 1], out[5, 2] = a1, -a0
        out[3, 4], out[3, 5], out[3, 7] = w0, w1, w2
        out[4, 5], out[4, 6], out[4, 8] = w0, w1, w2
        out[5, 7], out[5, 8], out[5, 9] = w0, w1, w2

    @njit(cache=True, nogil=True)
    def _symmetric_block(x, out):
        """``A x`` in the 21 entries ``A_ik, i <= k`` (6 x 21)."""
        out[:] = 0.0
        for c in range(21):
            i, k = _ROWS[c], _COLS[c]
            out[i, c] += x[k]
            if i != k:
                out[k, c] += x[i]

    @njit(cache=True, nogil=True)
    def _skew_into(X, r0, c0, a):
        """``X[r0:r0+3, c0:c0+3] = [a]x``."""
        X[r0, c0 + 1], X[r0, c0 + 2] = -a[2], a[1]
        X[r0 + 1, c0], X[r0 + 1, c0 + 2] = a[2], -a[0]
        X[r0 + 2, c0], X[r0 + 2, c0 + 1] = -a[1], a[0]
        X[r0, c0] = X[r0 + 1, c0 + 1] = X[r0 + 2, c0 + 2] = 0.0

    @njit(cache=True, nogil=True)
    def _force_cross_matrix(y, X):
        """``y x*`` (6 x 6) of a twist ``y = [v; w]`` on a force ``[f; n]``: ``[[w x, 0], [v x, w x]]``."""
        for r in range(3):
            for c in range(3):
                X[r, 3 + c] = 0.0
        _skew_into(X, 0, 0, y[3:])
        _skew_into(X, 3, 0, y[:3])
        _skew_into(X, 3, 3, y[3:])

    @njit(cache=True, nogil=True)
    def _accumulate(Y, P, block, width, start, X, other, scale, total):
        """``Y[:, start:start + width] += P^T (block + scale X other)`` (``X`` a 6 x 6 force cross,
        ``other`` a block of the same kind; ``scale`` 0 for none)."""
        nv = P.shape[1]
        for c in range(width):
            for r in range(6):
                value = block[r, c]
                if scale != 0.0:
                    acc = 0.0
                    for m in range(6):
                        acc += X[r, m] * other[m, c]
                    value += scale * acc
                total[r, c] = value
        for k in range(nv):
            for r in range(6):
                pk = P[r, k]
                if pk != 0.0:
                    for c in range(width):
                        Y[k, start + c] += pk * total[r, c]

    @njit(cache=True, nogil=True)
    def _kernel(J, dJ, rows, mask, v, v_r, a_r, w, change, changed, g, form, rigid_bodies, armature, added, buoyant,
                damp_joint, damp_X, entry_body, entry_row, entry_col, entry_l, entry_kind, damp_start, columns):
        n, nv = rows.shape[0] - 1, J.shape[1]
        nu, nu_r, alpha, acc, t6, tmp6 = np.empty(6), np.empty(6), np.empty(6), np.empty(6), np.empty(6), np.empty(6)
        if changed:                                  # the vehicle's six velocities: T v_r, T a_r + Tdot v_r, T w
            v_r, a_r, w = v_r.copy(), a_r.copy(), w.copy()
            for r in range(6):
                x, y, z = 0.0, 0.0, 0.0
                for m in range(6):
                    x += change[0, r, m] * v_r[m]
                    y += change[0, r, m] * a_r[m] + change[1, r, m] * v_r[m]
                    z += change[0, r, m] * w[m]
                tmp6[r], acc[r], t6[r] = x, y, z
            for r in range(6):
                v_r[r], a_r[r], w[r] = tmp6[r], acc[r], t6[r]
        Y = np.zeros((nv, columns))
        Ps = np.zeros((n, 6, nv))
        rigid, fluid = np.empty((6, 10)), np.empty((6, 21))
        rigid_other, fluid_other, total = np.empty((6, 10)), np.empty((6, 21)), np.empty((6, 21))
        X, buoy = np.empty((6, 6)), np.zeros((6, 4))
        lin, tmp, pj, Rj = np.empty(3), np.empty(3), np.empty(3), np.empty((3, 3))
        for j in range(n):
            P = Ps[j]
            for a in range(3):                          # the rotation is stored column-major
                for b in range(3):
                    Rj[a, b] = rows[j + 1, a + 3 * b]
                pj[a] = rows[j + 1, 9 + a]
            alpha[:] = 0.0
            for c in range(nv):
                if mask[j, c] == 0.0:
                    continue
                for which in range(2):
                    col = J[:, c] if which == 0 else dJ[:, c]
                    _cross(pj, col[3:], tmp)
                    for r in range(3):
                        lin[r] = col[r] - tmp[r]
                    for r in range(3):
                        s_lin, s_ang = 0.0, 0.0
                        for m in range(3):
                            s_lin += Rj[m, r] * lin[m]
                            s_ang += Rj[m, r] * col[3 + m]
                        if which == 0:
                            P[r, c], P[3 + r, c] = s_lin, s_ang
                        else:                          # Ad(oMj^-1) dJ v_r
                            alpha[r] += s_lin * v_r[c]
                            alpha[3 + r] += s_ang * v_r[c]
            for r in range(6):
                a, b, d = 0.0, 0.0, 0.0
                for c in range(nv):
                    a += P[r, c] * v[c]
                    b += P[r, c] * v_r[c]
                    d += P[r, c] * a_r[c]
                nu[r], nu_r[r] = a, b
                alpha[r] += d
            _motion_cross(nu, nu_r, t6)
            for r in range(6):
                alpha[r] -= t6[r]
            for r in range(3):                       # gravity: the acceleration -R^T g
                s = 0.0
                for m in range(3):
                    s += Rj[m, r] * g[m]
                acc[r], acc[3 + r] = alpha[r] - s, alpha[3 + r]
            _inertia_block(acc, rigid)
            start = 10 * j
            if form == 0:                            # nu_r x* I nu
                _force_cross_matrix(nu_r, X)
                _inertia_block(nu, rigid_other)
                _accumulate(Y, P, rigid, 10, start, X, rigid_other, 1.0, total)
            elif form == 1:                          # nu x* I nu_r
                _force_cross_matrix(nu, X)
                _inertia_block(nu_r, rigid_other)
                _accumulate(Y, P, rigid, 10, start, X, rigid_other, 1.0, total)
            else:                                    # 1/2 (nu x* I nu_r + I (nu x nu_r) + nu_r x* I nu)
                _force_cross_matrix(nu, X)
                _inertia_block(nu_r, rigid_other)
                _accumulate(Y, P, rigid, 10, start, X, rigid_other, 0.5, total)
                _inertia_block(t6, rigid)
                for r in range(6):
                    for c in range(10):
                        rigid[r, c] *= 0.5
                _force_cross_matrix(nu_r, X)
                _inertia_block(nu, rigid_other)
                _accumulate(Y, P, rigid, 10, start, X, rigid_other, 0.5, total)
            if added[j] >= 0:                        # added mass: the skew C_A unless newton-euler
                _symmetric_block(alpha, fluid)
                if form == 1:
                    _force_cross_matrix(nu, X)
                    _symmetric_block(nu_r, fluid_other)
                else:
                    _force_cross_matrix(nu_r, X)
                    _symmetric_block(nu, fluid_other)
                _accumulate(Y, P, fluid, 21, added[j], X, fluid_other, 1.0, total)
            if buoyant[j] >= 0:                      # [R^T g; 0] and [0; e_k x R^T g]
                for r in range(3):
                    s = 0.0
                    for m in range(3):
                        s += Rj[m, r] * g[m]
                    tmp[r] = s
                buoy[0, 0], buoy[1, 0], buoy[2, 0] = tmp[0], tmp[1], tmp[2]
                buoy[3, 2], buoy[3, 3] = tmp[2], -tmp[1]
                buoy[4, 1], buoy[4, 3] = -tmp[2], tmp[0]
                buoy[5, 1], buoy[5, 2] = tmp[1], -tmp[0]
                _accumulate(Y, P, buoy, 4, buoyant[j], X, buoy, 0.0, total)
        for c in range(armature.size):
            Y[armature[c], rigid_bodies + c] = a_r[armature[c]]
        nb = damp_joint.size
        if nb:
            Pb = np.zeros((nb, 6, nv))
            nub, xb = np.zeros((nb, 6)), np.zeros((nb, 6))
            for b in range(nb):
                P = Ps[damp_joint[b]]
                for r in range(6):
                    for c in range(nv):
                        s = 0.0
                        for m in range(6):
                            s += damp_X[b, r, m] * P[m, c]
                        Pb[b, r, c] = s
                    s_w, s_x = 0.0, 0.0
                    for c in range(nv):
                        s_w += Pb[b, r, c] * w[c]
                        s_x += Pb[b, r, c] * v_r[c]
                    nub[b, r], xb[b, r] = s_w, s_x
            for e in range(entry_body.size):
                b = entry_body[e]
                coefficient = xb[b, entry_col[e]]
                if entry_kind[e] == 1:
                    coefficient *= abs(nub[b, entry_l[e]])
                elif entry_kind[e] == 2:
                    coefficient *= nub[b, entry_l[e]]
                for c in range(nv):
                    Y[c, damp_start + e] = Pb[b, entry_row[e], c] * coefficient
        if changed:                                  # T^T Y: only the vehicle's six rows
            head = np.empty(6)
            for c in range(columns):
                for r in range(6):
                    x = 0.0
                    for m in range(6):
                        x += change[0, m, r] * Y[m, c]
                    head[r] = x
                for r in range(6):
                    Y[r, c] = head[r]
        return Y
