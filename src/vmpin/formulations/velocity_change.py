"""Formulations obtained from the paper's by a change of base velocity.

For ``v_body = T(q) v`` with ``T = blockdiag(T_b(q), I)`` (only the vehicle's six
velocities change):

    M' = T^T M T,    C' = T^T (C T + M Tdot),    Mdot' = Tdot^T M T + T^T Mdot T + T^T M Tdot

``Mdot' - 2C' = T^T (Mdot - 2C) T + (Tdot^T M T - T^T M Tdot)`` stays skew, but
``M'`` is bounded only if ``T`` is (the table in docs/performance.md's neighbour, the README).
``M``, ``C``, ``Mdot`` are the paper's W-form ones
(:class:`~vmpin.formulations.body.BodyFormulation`), and each primed matrix is the same link
sum with ``J' = J T`` (``links.py``): no congruence of nv x nv matrices is formed.
Subclasses give ``T_b`` and ``d/dt T_b`` (numpy, the readable route); with numba, a
compiled twin (``vmpin/kernels/velocity_change.py``, ``kernels/euler_zyx.py``) computes
``T_b``, ``d/dt T_b``, the body velocity (and euler-zyx's Pinocchio q) in one call.
"""

from __future__ import annotations

import numpy as np

from .. import kernels
from ..errors import InvalidState
from .base import Formulation
from .body import BodyFormulation

_NO_VELOCITY = np.zeros(0)


class VelocityChange(Formulation):
    """Base of ``mixed``, ``inertial`` and ``euler-zyx``: the body formulation seen through ``T``."""

    requires_free_flyer = True          # T changes the vehicle's six velocities
    #: name of the compiled ``(q, v, q_pin, T, v_body, with_rates) -> ok`` in ``vmpin.kernels``
    #: (``"module.function"``), or None: the numpy route only
    state_kernel: str | None = None

    def __init__(self, robot) -> None:
        super().__init__(robot)
        self.body = BodyFormulation(robot)
        self._prepared_key: bytes | None = None
        self._prepared: tuple[np.ndarray, np.ndarray, np.ndarray] = ()  # type: ignore[assignment]
        self._kernel = None
        if kernels.ENABLED and self.state_kernel is not None:
            import importlib

            module, function = self.state_kernel.rsplit(".", 1)
            self._kernel = getattr(importlib.import_module(f"vmpin.kernels.{module}"), function)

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
        """``T^T M T``, as the body formulation's link sum with ``J' = J T``."""
        return self._through(lambda q_pin, _, T: self.body.inertia_in(q_pin, T), q, None)

    def inertia_from_links(self, q: np.ndarray) -> np.ndarray:
        q = self.check_q(q)
        return congruence(self.body.inertia_from_links(self.pinocchio_configuration(q)), self.base_transform(q))

    def coriolis(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``T^T (C T + M Tdot)``, as the body formulation's link sums with ``J' = J T`` (body.py)."""
        return self._through(self.body.coriolis_in, q, v)

    def inertia_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``d/dt (T^T M T)``, from the body formulation's link sums with ``J' = J T``."""
        return self._through(self.body.inertia_dot_in, q, v)

    def _through(self, body_sum, q: object, v: object) -> np.ndarray:
        """``body_sum(q_pin, v_body, T)``: the compiled state kernel's inputs when it has them,
        else (or when the link kernel refuses the state) the checked numpy route's, whose
        checks say what is wrong in this formulation's own terms."""
        fast = self._fast_state(q, v)
        if fast is not None:
            try:
                return body_sum(*fast)
            except InvalidState:
                pass
        return body_sum(*self._velocity_state(q, v))

    def _fast_state(self, q: object, v: object) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """``(q_pin, v_body, T)`` (``T = [T_b, d/dt T_b]``) from the compiled twin, or None (no
        numba, an input that is not a float vector of the right size, or a non-finite entry:
        the numpy route then checks it and says what is wrong). The unit norms of ``q_pin``
        are checked by the link kernel, in the same call as the sums."""
        if self._kernel is None or not _float_vector(q, self.nq) or (v is not None and not _float_vector(v, self.nv)):
            return None
        T = np.empty((2, 6, 6))
        q_pin = q if self.nq == self.model.nq else np.empty(self.model.nq)
        v_body = _NO_VELOCITY if v is None else np.empty(self.nv)
        if not self._kernel(q, _NO_VELOCITY if v is None else v, q_pin, T, v_body, v is not None):
            return None
        return q_pin, v_body, T

    def _prepare(self, q: object) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Checked ``q``, Pinocchio's q and ``T_b``; the last one is reused while the bytes of
        ``q`` are the same (inertia, coriolis and inertia_dot at one state check it once)."""
        key = q.tobytes() if type(q) is np.ndarray and q.dtype == np.float64 and q.shape == (self.nq,) else None
        if key is not None and key == self._prepared_key:
            return self._prepared
        qc = self.check_q(q)                            # a copy: never the caller's array
        prepared = (qc, self.pinocchio_configuration(qc), self.base_transform(qc))
        self._prepared_key, self._prepared = key, prepared
        return prepared

    def _velocity_state(self, q: object, v: object) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
        """Pinocchio's q, the body velocity and ``T = [T_b, d/dt T_b]`` of a state (numpy;
        ``v`` None: ``T = [T_b]`` and no velocity)."""
        q, q_pin, Tb = self._prepare(q)
        if v is None:
            return q_pin, None, Tb[None]
        v = self.check_v(v)
        v_body = v.copy()
        v_body[:6] = Tb @ v[:6]
        return q_pin, v_body, np.stack([Tb, self.base_transform_dot(q, v)])


def _float_vector(x: object, size: int) -> bool:
    return type(x) is np.ndarray and x.dtype == np.float64 and x.shape == (size,) and x.flags.c_contiguous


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
