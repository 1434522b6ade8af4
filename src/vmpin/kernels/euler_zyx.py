"""Compiled Euler-angle maps (numba); twin of ``vmpin/formulations/euler_zyx.py``
(``pinocchio_configuration``, ``base_transform``, ``base_transform_dot`` in one call), used
there on the hot path when :data:`vmpin.kernels.ENABLED`.

The numpy twin takes ``T_Theta^-1`` and its time derivative from Pinocchio
(``pin.rpy.computeRpyJacobian(rpy, pin.LOCAL)``, ``computeRpyJacobianTimeDerivative``); these
kernels write the same entries out by hand (equal to round-off, ``tests/test_bench.py``)
because the hot path computes ``T_b``, ``d/dt T_b``, the quaternion and the body velocity in
one compiled call (``euler_zyx_state``, inlined into the link kernels of ``vmpin/linksums/entry_points.py``, which
check the joints' unit norms next), and compiled code cannot call Pinocchio's Python bindings.
"""

from __future__ import annotations

import numpy as np

from . import ENABLED, njit

if ENABLED:
    @njit(inline="always", cache=True, nogil=True)
    def _angles(q):  # pragma: no cover - compiled
        """``sin, cos`` of roll, pitch, yaw (``q[3:6]``), computed once for the quaternion's sign and
        ``T_b`` (six of the trigonometric calls; the quaternion's half angles are the other six)."""
        return np.sin(q[3]), np.cos(q[3]), np.sin(q[4]), np.cos(q[4]), np.sin(q[5]), np.cos(q[5])

    @njit(inline="always", cache=True, nogil=True)
    def euler_zyx_base(angles, v, with_dot, Tb, Tb_dot):  # pragma: no cover - compiled
        """euler_zyx.py's ``T_b = blockdiag(R^T, T_Theta^-1)`` (R = Rz Ry Rx) and, when
        ``with_dot``, ``d/dt T_b = blockdiag(-hat(omega_b) R^T, d/dt T_Theta^-1)`` along ``v``
        (``angles``: :func:`_angles`)."""
        sf, cf, st, ct, sy, cy = angles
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

    @njit(inline="always", cache=True, nogil=True)
    def euler_zyx_configuration(q, angles, q_pin):  # pragma: no cover - compiled
        """euler_zyx.py's Pinocchio q: ``[x y z, quaternion (x y z w) of Rz Ry Rx, joints]``
        with the sign ``pin.Quaternion(R)`` gives it (``angles``: :func:`_angles`, of a finite ``q``)."""
        hr, hp, hy = 0.5 * q[3], 0.5 * q[4], 0.5 * q[5]
        sr, cr, sp, cp, sy, cy = np.sin(hr), np.cos(hr), np.sin(hp), np.cos(hp), np.sin(hy), np.cos(hy)
        q_pin[0], q_pin[1], q_pin[2] = q[0], q[1], q[2]
        q_pin[3] = sr * cp * cy - cr * sp * sy
        q_pin[4] = cr * sp * cy + sr * cp * sy
        q_pin[5] = cr * cp * sy - sr * sp * cy
        q_pin[6] = cr * cp * cy + sr * sp * sy
        # the sign Eigen's matrix-to-quaternion picks: w > 0 if trace > 0, else the component
        # of the largest diagonal entry of R > 0
        s_roll, c_roll, s_pitch, c_pitch, s_yaw, c_yaw = angles
        d0 = c_yaw * c_pitch
        d1 = s_yaw * s_pitch * s_roll + c_yaw * c_roll
        d2 = c_pitch * c_roll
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

    @njit(cache=True, nogil=True)
    def euler_zyx_state(q, v, q_pin, T, v_body, with_rates):  # pragma: no cover - compiled
        """euler_zyx.py's Pinocchio q (:func:`euler_zyx_configuration`), ``T[0] = T_b`` and, when
        ``with_rates``, ``T[1] = d/dt T_b`` along ``v`` and ``v_body = blockdiag(T_b, I) v``
        (:func:`euler_zyx_base`), in one call (the signature of ``kernels/velocity_change.py``,
        whose ``base_state`` picks it for ``EULER_ZYX``).
        False when an entry of ``q`` or ``v`` is not finite."""
        for i in range(q.shape[0]):
            if not np.isfinite(q[i]):
                return False
        angles = _angles(q)
        euler_zyx_configuration(q, angles, q_pin)
        if not with_rates:
            euler_zyx_base(angles, q[:6], False, T[0], T[0])
            return True
        for i in range(v.shape[0]):
            if not np.isfinite(v[i]):
                return False
        euler_zyx_base(angles, v, True, T[0], T[1])
        for i in range(v.shape[0]):
            v_body[i] = v[i]
        for r in range(6):
            acc = 0.0
            for k in range(6):
                acc += T[0, r, k] * v[k]
            v_body[r] = acc
        return True
