"""Compiled base transforms of the velocity changes (numba); twins of
``vmpin/formulations/mixed.py``, ``inertial.py`` (``base_transform``, ``base_transform_dot``;
euler-zyx's are in ``euler_zyx.py``), inlined into the link kernels of ``entry_points.py``, which
take a :data:`CHANGES` code: the link sums of ``mixed``, ``inertial`` and ``euler-zyx`` are
then one compiled call from the formulation's own ``(q, v)`` (tests compare every kernel here
with its numpy twin to round-off).

Each ``*_state(q, v, q_pin, T, v_body, with_rates)`` writes ``T[0] = T_b(q)`` and, when
``with_rates``, ``T[1] = d/dt T_b`` along ``v`` and ``v_body = blockdiag(T_b, I) v``; it
returns False when an entry it reads is not finite. ``q`` is Pinocchio's (``q_pin`` is
``q``); its quaternion is renormalized as ``vmpin.state`` does (within the tolerance, the
link kernel refusing it beyond).
"""

from __future__ import annotations

import numpy as np

from . import ENABLED, njit

#: Velocity-change codes of the link kernels: none, ``T`` given in ``buf`` (layout ``CHANGE``),
#: or computed from the formulation's own ``(q, v)``.
NONE, GIVEN, MIXED, INERTIAL, EULER_ZYX = range(5)
CHANGES = {"mixed": MIXED, "inertial": INERTIAL, "euler-zyx": EULER_ZYX}

#: as ``vmpin.state.ROUND_OFF`` (norms within this of 1 are left as they are)
_ROUND_OFF = 4.0 * np.finfo(float).eps

if ENABLED:
    @njit(inline="always", cache=True, nogil=True)
    def base_rotation(q, R):  # pragma: no cover - compiled
        """World-from-base rotation of a free-flyer ``q`` (quaternion ``x y z w`` at ``q[3:7]``);
        False when an entry of ``q[:7]`` is not finite."""
        for i in range(7):
            if not np.isfinite(q[i]):
                return False
        x, y, z, w = q[3], q[4], q[5], q[6]
        norm = np.sqrt(x * x + y * y + z * z + w * w)
        if abs(norm - 1.0) > _ROUND_OFF:
            x, y, z, w = x / norm, y / norm, z / norm, w / norm
        tx, ty, tz = 2.0 * x, 2.0 * y, 2.0 * z
        R[0, 0], R[0, 1], R[0, 2] = 1.0 - (ty * y + tz * z), tx * y - tz * w, tx * z + ty * w
        R[1, 0], R[1, 1], R[1, 2] = tx * y + tz * w, 1.0 - (tx * x + tz * z), ty * z - tx * w
        R[2, 0], R[2, 1], R[2, 2] = tx * z - ty * w, ty * z + tx * w, 1.0 - (tx * x + ty * y)
        return True

    @njit(inline="always", cache=True, nogil=True)
    def _start(q, T, R):  # pragma: no cover - compiled
        """``R`` of the base and ``T`` zeroed; False when ``q[:7]`` has a non-finite entry."""
        if not base_rotation(q, R):
            return False
        for m in range(T.shape[0]):
            for r in range(6):
                for c in range(6):
                    T[m, r, c] = 0.0
        return True

    @njit(inline="always", cache=True, nogil=True)
    def _body_velocity(v, Tb, v_body):  # pragma: no cover - compiled
        for i in range(v.shape[0]):
            if not np.isfinite(v[i]):
                return False
            v_body[i] = v[i]
        for r in range(6):
            acc = 0.0
            for k in range(6):
                acc += Tb[r, k] * v[k]
            v_body[r] = acc
        return True

    @njit(cache=True, nogil=True)
    def mixed_state(q, v, q_pin, T, v_body, with_rates):  # pragma: no cover - compiled
        """mixed.py: ``T_b = blockdiag(R^T, R^T)``, ``d/dt T_b = blockdiag(-hat(omega_b) R^T, same)``
        with ``omega_b = R^T omega``."""
        R = np.empty((3, 3))
        if not _start(q, T, R):
            return False
        Tb = T[0]
        for r in range(3):
            for c in range(3):
                Tb[r, c] = R[c, r]
                Tb[3 + r, 3 + c] = R[c, r]
        if not with_rates:
            return True
        if not _body_velocity(v, Tb, v_body):
            return False
        wx, wy, wz = v_body[3], v_body[4], v_body[5]
        Td = T[1]
        for c in range(3):                       # -hat(omega_b) R^T, column by column
            a0, a1, a2 = Tb[0, c], Tb[1, c], Tb[2, c]
            d0, d1, d2 = -(wy * a2 - wz * a1), -(wz * a0 - wx * a2), -(wx * a1 - wy * a0)
            Td[0, c], Td[1, c], Td[2, c] = d0, d1, d2
            Td[3, 3 + c], Td[4, 3 + c], Td[5, 3 + c] = d0, d1, d2
        return True

    @njit(cache=True, nogil=True)
    def inertial_state(q, v, q_pin, T, v_body, with_rates):  # pragma: no cover - compiled
        """inertial.py: ``T_b = Ad(g^-1) = [[R^T, -R^T hat(p)], [0, R^T]]``,
        ``d/dt T_b = -(nu_b x) T_b`` with ``nu_b = T_b v[:6]``."""
        R = np.empty((3, 3))
        if not _start(q, T, R):
            return False
        px, py, pz = q[0], q[1], q[2]
        Tb = T[0]
        for r in range(3):
            a0, a1, a2 = R[0, r], R[1, r], R[2, r]          # row r of R^T
            Tb[r, 0], Tb[r, 1], Tb[r, 2] = a0, a1, a2
            Tb[3 + r, 3], Tb[3 + r, 4], Tb[3 + r, 5] = a0, a1, a2
            # row r of -R^T hat(p) is -(a^T hat(p)), a = row r of R^T
            Tb[r, 3] = -(a1 * pz - a2 * py)
            Tb[r, 4] = -(a2 * px - a0 * pz)
            Tb[r, 5] = -(a0 * py - a1 * px)
        if not with_rates:
            return True
        if not _body_velocity(v, Tb, v_body):
            return False
        vx, vy, vz, wx, wy, wz = v_body[0], v_body[1], v_body[2], v_body[3], v_body[4], v_body[5]
        Td = T[1]
        for c in range(6):                       # -(nu x) column c of Tb, (nu x) m = [w x m_l + v x m_a; w x m_a]
            lx, ly, lz, ax, ay, az = Tb[0, c], Tb[1, c], Tb[2, c], Tb[3, c], Tb[4, c], Tb[5, c]
            Td[0, c] = -(wy * lz - wz * ly + vy * az - vz * ay)
            Td[1, c] = -(wz * lx - wx * lz + vz * ax - vx * az)
            Td[2, c] = -(wx * ly - wy * lx + vx * ay - vy * ax)
            Td[3, c] = -(wy * az - wz * ay)
            Td[4, c] = -(wz * ax - wx * az)
            Td[5, c] = -(wx * ay - wy * ax)
        return True
