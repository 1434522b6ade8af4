"""The Euler-angle model of Schjolberg and Fossen (paper Sec. 3.1).

Coordinates ``q = [x, y, z, roll, pitch, yaw, joints as in Pinocchio]`` and
velocity ``v = [xdot, ydot, zdot, roll rate, pitch rate, yaw rate, qdot]`` with
``R = Rz(yaw) Ry(pitch) Rx(roll)`` (``pin.rpy.rpyToMatrix``). The body velocity is
``nu_b^b = blockdiag(R^T, T_Theta^-1) v[:6]`` where

    T_Theta^-1 = [[1, 0, -s_th], [0, c_ph, s_ph c_th], [0, -s_ph, c_ph c_th]]

is defined everywhere (Pinocchio's ``pin.rpy.computeRpyJacobian(rpy, pin.LOCAL)``, the
same angle order); ``M' = T^T M T`` therefore stays exact at pitch = +-pi/2,
where it is singular (``T_Theta``, eq. 5, and ``J``, eq. 4, are undefined there):
Property 1 fails. Property 2 holds for ``C' = T^T (C T + M Tdot)``. Only
:meth:`T_theta`, :meth:`J` and :meth:`from_pinocchio` (which need ``T_Theta``) raise
:class:`~vmpin.errors.SingularConfiguration`, naming the pitch.

C is not taken from Pinocchio's Composite(Translation, SphericalZYX) joint, whose
Coriolis matrix is wrong (Pinocchio issue #2053, ``docs/conventions.md``); its ``crba`` is a fine
independent check of M (tests).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..errors import SingularConfiguration
from ..kernels import euler_zyx as kernels
from ..spatial import hat
from ..state import ROUND_OFF, UNIT_TOLERANCE, as_vector, base_placement, rpy_quaternion
from .base import Expected
from .velocity_change import VelocityChange

_NO_RATES = np.zeros(6)
#: |cos(pitch)| below which T_Theta (eq. 5) is refused.
SINGULAR_COS = 1e-9


class EulerZYXFormulation(VelocityChange):
    name = "euler-zyx"
    section = "3.1"
    summary = "position and ZYX Euler angles, their time derivatives"
    expected = Expected(consistent=True, bounded=False, skew=True)

    @property
    def nq(self) -> int:
        return self.model.nq - 1

    def check_q(self, q: object) -> np.ndarray:
        return self._checked(q)[0]

    def _checked(self, q: object) -> tuple[np.ndarray, np.ndarray]:
        """A copy of the checked ``q`` and its Pinocchio q (one compiled call with numba)."""
        if kernels.ENABLED and type(q) is np.ndarray and q.dtype == np.float64 and q.shape == (self.nq,):
            q_copy, q_pin = np.empty(self.nq), np.empty(self.nq + 1)
            if kernels.euler_zyx_configuration(q, q_copy, q_pin):
                self.space.check_q(q_pin, "Pinocchio q of this euler-zyx q")
                return q_copy, q_pin
        q = as_vector(q, self.nq, "q")
        q_pin = self.pinocchio_configuration(q)
        self.space.check_q(q_pin, "Pinocchio q of this euler-zyx q")
        return q.copy(), q_pin

    def pinocchio_configuration(self, q: np.ndarray) -> np.ndarray:
        return np.concatenate([q[:3], rpy_quaternion(q[3], q[4], q[5]), q[6:]])

    # --- the paper's kinematics (eq. 4, 5) ------------------------------------------------
    def T_theta(self, q: np.ndarray) -> np.ndarray:
        """eq. (5): body angular velocity -> Euler-angle rates; undefined at pitch = +-pi/2.

        Fossen's ``T_Theta`` for ``Theta = (roll, pitch, yaw)`` is Pinocchio's
        ``computeRpyJacobianInverse(rpy, LOCAL)`` (same angle order, ``R = Rz Ry Rx``)."""
        q = self.check_q(q)
        pitch = q[4]
        ct = np.cos(pitch)
        if abs(ct) < SINGULAR_COS:
            raise SingularConfiguration(
                f"T_Theta (eq. 5) is undefined at pitch = {pitch:.17g} rad (cos(pitch) = {ct:.3g}, "
                "pitch = +-pi/2): the Euler-angle kinematics are singular there")
        return pin.rpy.computeRpyJacobianInverse(q[3:6], pin.LOCAL)

    def J(self, q: np.ndarray) -> np.ndarray:
        """eq. (4): ``blockdiag(R, T_Theta, I)``, body velocity -> ``d/dt [p, Theta, q_joints]``."""
        q = self.check_q(q)
        out = np.eye(self.nv)
        out[:3, :3] = pin.rpy.rpyToMatrix(q[3], q[4], q[5])
        out[3:6, 3:6] = self.T_theta(q)
        return out

    def integrate(self, q: np.ndarray, v: np.ndarray, dt: float) -> np.ndarray:
        """Position and Euler angles move with their rates; the joints on their manifold."""
        q, v = self.check_q(q), self.check_v(v)
        step = np.zeros(self.nv)
        step[6:] = dt * v[6:]
        joints = pin.integrate(self.model, self.pinocchio_configuration(q), step)[7:]
        return np.concatenate([q[:6] + dt * v[:6], joints])

    def singular_configurations(self, q: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """``q`` moved onto the singular set pitch = +-pi/2 (where M is singular, Sec. 3.4)."""
        q = self.check_q(q)
        out = []
        for label, pitch in (("pitch = +pi/2", np.pi / 2), ("pitch = -pi/2", -np.pi / 2)):
            qs = q.copy()
            qs[4] = pitch
            out.append((label, qs))
        return out

    # --- velocity change ------------------------------------------------------------------
    # T_Theta^-1 (Euler-angle rates -> body angular velocity, defined everywhere) is Pinocchio's
    # computeRpyJacobian(rpy, LOCAL), its time derivative computeRpyJacobianTimeDerivative; the
    # hot path computes the same in one compiled call (kernels/euler_zyx.py).
    def base_transform(self, q: np.ndarray) -> np.ndarray:
        Tb = np.zeros((6, 6))
        Tb[:3, :3] = pin.rpy.rpyToMatrix(q[3], q[4], q[5]).T
        Tb[3:, 3:] = pin.rpy.computeRpyJacobian(q[3:6], pin.LOCAL)
        return Tb

    def base_transform_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        Rt = pin.rpy.rpyToMatrix(q[3], q[4], q[5]).T
        omega_b = pin.rpy.computeRpyJacobian(q[3:6], pin.LOCAL) @ v[3:6]
        Td = np.zeros((6, 6))
        Td[:3, :3] = -hat(omega_b) @ Rt
        Td[3:, 3:] = pin.rpy.computeRpyJacobianTimeDerivative(q[3:6], v[3:6], pin.LOCAL)
        return Td

    def _prepare(self, q: object) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """As ``VelocityChange._prepare``, with numba in one compiled call plus the joint check."""
        if not (kernels.ENABLED and type(q) is np.ndarray and q.dtype == np.float64 and q.shape == (self.nq,)):
            return super()._prepare(q)
        key = q.tobytes()
        if key == self._prepared_key:
            return self._prepared
        q_copy, q_pin, Tb = np.empty(self.nq), np.empty(self.nq + 1), np.empty((6, 6))
        space = self.space
        if not kernels.euler_zyx_checked(q, q_copy, q_pin, Tb, space._group_ptr, space._group_idx, space._scratch,
                                          UNIT_TOLERANCE, ROUND_OFF):
            return super()._prepare(q)                  # says what is wrong
        self._prepared_key, self._prepared = key, (q_copy, q_pin, Tb)
        return self._prepared

    def _velocity_state(self, q: object, v: object):
        q, q_pin, Tb = self._prepare(q)
        if kernels.ENABLED and type(v) is np.ndarray and v.dtype == np.float64 and v.shape == (self.nv,):
            v_body, Tb_dot = np.empty(self.nv), np.empty((6, 6))
            if kernels.euler_zyx_velocity(q, v, Tb, v_body, Tb_dot):
                return q_pin, v_body, Tb, Tb_dot
        return super()._velocity_state(q, v)

    def _base_transform(self, q: np.ndarray) -> np.ndarray:
        if not kernels.ENABLED:
            return self.base_transform(q)
        Tb = np.empty((6, 6))
        kernels.euler_zyx_base(float(q[3]), float(q[4]), float(q[5]), _NO_RATES, False, Tb, Tb)
        return Tb

    def _base_transform_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        if not kernels.ENABLED:
            return self.base_transform_dot(q, v)
        Tb, Td = np.empty((6, 6)), np.empty((6, 6))
        kernels.euler_zyx_base(float(q[3]), float(q[4]), float(q[5]), v, True, Tb, Td)
        return Td

    def from_pinocchio(self, q, v):
        q_pin = self.space.check_q(q)
        R = base_placement(q_pin).rotation
        q_out = np.concatenate([q_pin[:3], pin.rpy.matrixToRpy(R), q_pin[7:]])
        if v is None:
            return q_out, None
        v = self.space.check_v(v).copy()
        v[:3] = R @ v[:3]
        v[3:6] = self.T_theta(q_out) @ v[3:6]
        return q_out, v
