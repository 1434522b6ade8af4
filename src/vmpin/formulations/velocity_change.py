"""Formulations obtained from the paper's by a change of base velocity.

For ``v_body = T(q) v`` with ``T = blockdiag(T_b(q), I)`` (only the vehicle's six
velocities change):

    M' = T^T M T,    C' = T^T (C T + M Tdot),    Mdot' = Tdot^T M T + T^T Mdot T + T^T M Tdot

``Mdot' - 2C' = T^T (Mdot - 2C) T + (Tdot^T M T - T^T M Tdot)`` stays skew, but
``M'`` is bounded only if ``T`` is (``docs/conventions.md``). ``M``, ``C``, ``Mdot`` are the
paper's W-form ones (:class:`~vmpin.formulations.body.BodyFormulation`); the block
structure keeps the congruence to a few 6 x 6 products. Subclasses give ``T_b``
and ``d/dt T_b``.
"""

from __future__ import annotations

import numpy as np

from ..kernels import velocity_change as kernels
from .base import Formulation
from .body import BodyFormulation


class VelocityChange(Formulation):
    """Base of ``mixed``, ``inertial`` and ``euler-zyx``: the body formulation seen through ``T``."""

    requires_free_flyer = True          # T changes the vehicle's six velocities

    def __init__(self, robot) -> None:
        super().__init__(robot)
        self.body = BodyFormulation(robot)
        self._prepared_key: bytes | None = None
        self._prepared: tuple[np.ndarray, np.ndarray, np.ndarray] = ()  # type: ignore[assignment]

    # --- what a subclass defines ------------------------------------------------------
    def base_transform(self, q: np.ndarray) -> np.ndarray:
        """``T_b(q)`` (6 x 6) with ``nu_b^b = T_b(q) v[:6]``; ``q`` already checked."""
        raise NotImplementedError

    def base_transform_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``d/dt T_b`` along ``v`` (6 x 6); ``q``, ``v`` already checked."""
        raise NotImplementedError

    def pinocchio_configuration(self, q: np.ndarray) -> np.ndarray:
        """Pinocchio's q of this formulation's (checked) q."""
        return q

    # --- maps -------------------------------------------------------------------------
    def velocity_transform(self, q: np.ndarray) -> np.ndarray:
        T = np.eye(self.nv)
        T[:6, :6] = self.base_transform(self.check_q(q))
        return T

    def velocity_transform_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        Td = np.zeros((self.nv, self.nv))
        Td[:6, :6] = self.base_transform_dot(self.check_q(q), self.check_v(v))
        return Td

    def current_velocity(self, q: np.ndarray) -> np.ndarray:
        """``[v_current; 0; ...]``: for mixed, inertial and euler-zyx ``T_b [v; 0] = [R^T v; 0]``
        (their linear rows start with ``R^T``, and ``Ad(g^-1) [v; 0] = [R^T v; 0]``)."""
        self.check_q(q)
        out = np.zeros(self.nv)
        out[:3] = self.robot.environment.current
        return out

    def to_pinocchio(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        q = self.check_q(q)
        v_pin = self.check_v(v).copy()
        v_pin[:6] = self.base_transform(q) @ v_pin[:6]
        return self.pinocchio_configuration(q), v_pin

    # --- dynamics ---------------------------------------------------------------------
    def inertia(self, q: np.ndarray) -> np.ndarray:
        _, q_pin, Tb = self._prepare(q)
        M = self.body.inertia_unchecked(q_pin)          # a fresh array: transformed in place
        if kernels.ENABLED:
            return kernels.congruence_symmetric(M, Tb)
        M[:, :6] = M[:, :6] @ Tb
        M[:6, :] = Tb.T @ M[:6, :]
        return symmetric(M)

    def inertia_from_links(self, q: np.ndarray) -> np.ndarray:
        q = self.check_q(q)
        return congruence(self.body.inertia_from_links(self.pinocchio_configuration(q)), self.base_transform(q))

    def coriolis(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``T^T (C T + M Tdot)``, as the body formulation's link sums with ``J' = J T`` (body.py)."""
        q_pin, v_body, Tb, Tb_dot = self._velocity_state(q, v)
        return self.body.coriolis_in(q_pin, v_body, Tb, Tb_dot)

    def inertia_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``d/dt (T^T M T)``, from the body formulation's link sums with ``J' = J T``."""
        q_pin, v_body, Tb, Tb_dot = self._velocity_state(q, v)
        return self.body.inertia_dot_in(q_pin, v_body, Tb, Tb_dot)

    def _prepare(self, q: object) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Checked ``q``, Pinocchio's q and ``T_b``; the last one is reused while the bytes of
        ``q`` are the same (inertia, coriolis and inertia_dot at one state check it once)."""
        key = q.tobytes() if type(q) is np.ndarray and q.dtype == np.float64 and q.shape == (self.nq,) else None
        if key is not None and key == self._prepared_key:
            return self._prepared
        qc, q_pin = self._checked(q)                    # qc is a copy: never the caller's array
        prepared = (qc, q_pin, self._base_transform(qc))
        self._prepared_key, self._prepared = key, prepared
        return prepared

    def _checked(self, q: object) -> tuple[np.ndarray, np.ndarray]:
        """A checked copy of ``q`` and Pinocchio's q of it (euler-zyx computes the second while checking)."""
        q = self.check_q(q)
        return q, self.pinocchio_configuration(q)

    def _body_state(self, q: object, v: object):
        """Checked ``q``, ``v``, the base block ``T_b``, Pinocchio's q and the body velocity."""
        q, q_pin, Tb = self._prepare(q)
        v = self.check_v(v)
        if kernels.ENABLED:
            return q, v, Tb, q_pin, kernels.body_velocity(Tb, v)
        v_body = v.copy()
        v_body[:6] = Tb @ v[:6]
        return q, v, Tb, q_pin, v_body

    def _velocity_state(self, q: object, v: object) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Pinocchio's q, the body velocity, ``T_b`` and ``d/dt T_b`` of a state."""
        q, v, Tb, q_pin, v_body = self._body_state(q, v)
        return q_pin, v_body, Tb, self._base_transform_dot(q, v)

    # Hot-path hooks: subclasses may compute the same T_b, d/dt T_b faster (euler_zyx.py).
    def _base_transform(self, q: np.ndarray) -> np.ndarray:
        return self.base_transform(q)

    def _base_transform_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.base_transform_dot(q, v)


def symmetric(A: np.ndarray) -> np.ndarray:
    """``(A + A^T) / 2``: removes the round-off asymmetry of a congruence."""
    return 0.5 * (A + A.T)


def congruence(A: np.ndarray, Tb: np.ndarray) -> np.ndarray:
    """``T^T A T`` for ``T = blockdiag(Tb, I)``."""
    return left_multiply_transpose(right_multiply(A, Tb), Tb)


def right_multiply(A: np.ndarray, Tb: np.ndarray) -> np.ndarray:
    """``A T`` for ``T = blockdiag(Tb, I)``, as a new array."""
    out = np.array(A, dtype=float)
    out[:, :6] = A[:, :6] @ Tb
    return out


def left_multiply_transpose(A: np.ndarray, Tb: np.ndarray) -> np.ndarray:
    """``T^T A`` for ``T = blockdiag(Tb, I)``, overwriting ``A``'s base rows."""
    A[:6, :] = Tb.T @ A[:6, :]
    return A
