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
from ..kernels import states as compiled_states
from ..spatial import hat, quaternion_rotations, rotation_rpy, rpy_rotations
from ..state import UNIT_TOLERANCE, as_vector, base_placement, rpy_quaternion
from .base import Expected
from .velocity_change import VelocityChange

#: the compiled unit-norm check (``kernels/states.py``), None on the numpy route
_normalize = compiled_states.normalize_units if compiled_states.ENABLED else None

#: |cos(pitch)| below which T_Theta (eq. 5) is refused.
SINGULAR_COS = 1e-9


class EulerZYXFormulation(VelocityChange):
    name = "euler-zyx"
    section = "3.1"
    summary = "position and ZYX Euler angles, their time derivatives"
    expected = Expected(consistent=True, bounded=False, skew=True)

    #: the arm's unit groups at their places in this q, for the compiled check (:func:`_unit_check`)
    _arm_units: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None

    @property
    def nq(self) -> int:
        return self.model.nq - 1

    def check_q(self, q: object) -> np.ndarray:
        """A finite copy of ``q`` whose Pinocchio q passes Pinocchio's checks (the joints' unit norms).

        The quaternion made of finite ``(roll, pitch, yaw)`` is unit by construction, so only the
        arm's unit groups (Pinocchio's after the vehicle's seven coordinates, here after six) are
        measured; the Pinocchio q is formed only when one is off, to say which joint."""
        if self._arm_units is None:
            self._arm_units = _unit_check(self.space.units_after(7), 6, self.nq)
        ptr, idx, out = self._arm_units
        if _normalize is not None and type(q) is np.ndarray and q.dtype == np.float64 and q.shape == out.shape:
            if _normalize(q, out, ptr, idx, UNIT_TOLERANCE, UNIT_TOLERANCE) == -1:   # checks, never rescales
                return out.copy()
        q = as_vector(q, self.nq, "q")
        if len(ptr) > 1:
            self.space.check_q(self.pinocchio_configuration(q), "Pinocchio q of this euler-zyx q")
        return q.copy()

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

    def integrate_stack(self, qs: np.ndarray, vs: np.ndarray, dt: np.ndarray) -> np.ndarray:
        """:meth:`integrate` of each (valid) state: positions and angles linearly, and the joints too
        when each has one coordinate and one velocity (Pinocchio's ``q + v dt`` there), else on
        their manifold one ``pin.integrate`` each."""
        model = self.model
        out = np.array(qs, dtype=float)
        out[:, :6] += dt[:, None] * vs[:, :6]
        if all(model.joints[j].nq == 1 and model.joints[j].nv == 1 for j in range(2, model.njoints)):
            out[:, 6:] += dt[:, None] * vs[:, 6:]
            return out
        step = np.zeros(model.nv)
        for k, (q_pin, v, t) in enumerate(zip(self.pinocchio_configuration_stack(out), vs, dt)):
            step[6:] = t * v[6:]
            out[k, 6:] = pin.integrate(model, q_pin, step)[7:]
        return out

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
    # hot path computes the same in one compiled call (kernels/euler_zyx.py, inside the link kernel).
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

    def base_transform_stack(self, qs: np.ndarray) -> np.ndarray:
        """``blockdiag(R^T, T_Theta^-1)`` of each configuration (``T_Theta^-1`` as in the module docstring)."""
        Tb = np.zeros((len(qs), 6, 6))
        Tb[:, :3, :3] = rpy_rotations(qs[:, 3:6]).transpose(0, 2, 1)
        Tb[:, 3:, 3:] = _rate_map(qs[:, 3], qs[:, 4])
        return Tb

    def base_transform_dot_stack(self, qs: np.ndarray, vs: np.ndarray) -> np.ndarray:
        """``d/dt`` of :meth:`base_transform_stack` along each velocity."""
        Rt = rpy_rotations(qs[:, 3:6]).transpose(0, 2, 1)
        roll, pitch = qs[:, 3], qs[:, 4]
        omega_b = np.einsum("nij,nj->ni", _rate_map(roll, pitch), vs[:, 3:6])
        cr, sr, cp, sp = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch)
        dr, dp = vs[:, 3], vs[:, 4]
        zero = np.zeros(len(qs))
        dE = np.stack([np.stack([zero, zero, -cp * dp], -1),
                       np.stack([zero, -sr * dr, cr * cp * dr - sr * sp * dp], -1),
                       np.stack([zero, -cr * dr, -sr * cp * dr - cr * sp * dp], -1)], -2)
        Td = np.zeros((len(qs), 6, 6))
        Td[:, :3, :3] = -hat(omega_b) @ Rt
        Td[:, 3:, 3:] = dE
        return Td

    def configurations_from_pinocchio(self, qs_pin: np.ndarray) -> np.ndarray:
        """``[position, roll, pitch, yaw, joints]`` of valid Pinocchio configurations (``matrixToRpy``'s angles)."""
        qs_pin = np.asarray(qs_pin, dtype=float)
        return np.concatenate([qs_pin[:, :3], rotation_rpy(quaternion_rotations(qs_pin[:, 3:7])), qs_pin[:, 7:]],
                              axis=1)

    def pinocchio_configuration_stack(self, qs: np.ndarray) -> np.ndarray:
        """Pinocchio's q of each configuration: the quaternion of ``Rz Ry Rx`` from the half angles (the
        same rotation as :meth:`pinocchio_configuration`'s, whose sign may be the opposite one)."""
        r, p, y = (0.5 * qs[:, 3], 0.5 * qs[:, 4], 0.5 * qs[:, 5])
        cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
        quat = np.stack([sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
                         cr * cp * cy + sr * sp * sy], -1)
        return np.concatenate([qs[:, :3], quat, qs[:, 6:]], axis=1)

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


def _unit_check(groups: list[np.ndarray], offset: int, nq: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(group_ptr, group_idx, out)`` of ``kernels.states.normalize_units`` for the unit ``groups``
    (indices from ``offset``) of a q of ``nq`` entries, and the buffer it writes."""
    ptr = np.concatenate([[0], np.cumsum([len(g) for g in groups])]).astype(np.int64)
    idx = np.concatenate([g + offset for g in groups] + [np.zeros(0)]).astype(np.int64)
    return ptr, idx, np.empty(nq)


def _rate_map(roll: np.ndarray, pitch: np.ndarray) -> np.ndarray:
    """``T_Theta^-1`` (n, 3, 3): Euler-angle rates -> body angular velocity (``computeRpyJacobian``, LOCAL)."""
    cr, sr, cp, sp = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch)
    one, zero = np.ones_like(roll), np.zeros_like(roll)
    return np.stack([np.stack([one, zero, -sp], -1), np.stack([zero, cr, sr * cp], -1),
                     np.stack([zero, -sr, cr * cp], -1)], -2)
