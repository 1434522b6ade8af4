"""Formulations obtained from the paper's by a change of base velocity.

For ``v_body = T(q) v`` with ``T = blockdiag(T_b(q), I)`` (only the vehicle's six
velocities change):

    M' = T^T M T,    C' = T^T (C T + M Tdot),    Mdot' = Tdot^T M T + T^T Mdot T + T^T M Tdot

``Mdot' - 2C' = T^T (Mdot - 2C) T + (Tdot^T M T - T^T M Tdot)`` stays skew, but
``M'`` is bounded only if ``T`` is (math.md's table). ``M``, ``C``, ``Mdot`` are the
paper's W-form ones (:class:`~vmpin.formulations.body.BodyFormulation`); the block
structure keeps the congruence to a few 6 x 6 products. Subclasses give ``T_b``
and ``d/dt T_b``.
"""

from __future__ import annotations

import numpy as np

from .base import Formulation
from .body import BodyFormulation


class VelocityChange(Formulation):
    """Base of ``mixed``, ``inertial`` and ``euler-zyx``: the body formulation seen through ``T``."""

    def __init__(self, robot) -> None:
        super().__init__(robot)
        self.body = BodyFormulation(robot)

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

    def to_pinocchio(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        q = self.check_q(q)
        v_pin = self.check_v(v).copy()
        v_pin[:6] = self.base_transform(q) @ v_pin[:6]
        return self.pinocchio_configuration(q), v_pin

    # --- dynamics ---------------------------------------------------------------------
    def inertia(self, q: np.ndarray) -> np.ndarray:
        q = self.check_q(q)
        return symmetric(congruence(self.body.inertia_unchecked(self.pinocchio_configuration(q)),
                                    self.base_transform(q)))

    def inertia_from_links(self, q: np.ndarray) -> np.ndarray:
        q = self.check_q(q)
        return congruence(self.body.inertia_from_links(self.pinocchio_configuration(q)), self.base_transform(q))

    def coriolis(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        q, v, Tb, q_pin, v_body = self._body_state(q, v)
        A = right_multiply(self.body.coriolis_unchecked(q_pin, v_body), Tb)
        A[:, :6] += self.body.inertia_unchecked(q_pin)[:, :6] @ self.base_transform_dot(q, v)
        return left_multiply_transpose(A, Tb)

    def inertia_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        q, v, Tb, q_pin, v_body = self._body_state(q, v)
        Md = congruence(self.body.inertia_dot_unchecked(q_pin, v_body), Tb)
        # T^T M Tdot lives in the base columns only; add it and its transpose.
        B = left_multiply_transpose(self.body.inertia_unchecked(q_pin)[:, :6] @ self.base_transform_dot(q, v), Tb)
        Md[:, :6] += B
        Md[:6, :] += B.T
        return symmetric(Md)

    def _body_state(self, q: object, v: object):
        """Checked ``q``, ``v``, the base block ``T_b``, Pinocchio's q and the body velocity."""
        q = self.check_q(q)
        v = self.check_v(v)
        Tb = self.base_transform(q)
        v_body = v.copy()
        v_body[:6] = Tb @ v[:6]
        return q, v, Tb, self.pinocchio_configuration(q), v_body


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
