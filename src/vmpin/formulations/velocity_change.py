"""Formulations obtained from the paper's by a change of base velocity.

For ``v_body = T(q) v`` with ``T = blockdiag(T_b(q), I)`` (only the vehicle's six
velocities change):

    M' = T^T M T,    C' = T^T (C T + M Tdot),    Mdot' = Tdot^T M T + T^T Mdot T + T^T M Tdot

``Mdot' - 2C' = T^T (Mdot - 2C) T + (Tdot^T M T - T^T M Tdot)`` stays skew, but
``M'`` is bounded only if ``T`` is (``docs/conventions.md``). ``M``, ``C``, ``Mdot`` are the
paper's W-form ones (:class:`~vmpin.formulations.body.BodyFormulation`), and each primed
matrix is the same link sum with ``J' = J T`` (``entry_points.py``): no congruence of nv x nv matrices
is formed. Subclasses give ``T_b`` and ``d/dt T_b`` (numpy, the readable route); with numba,
their compiled twins (``vmpin/kernels/velocity_change.py``, ``kernels/euler_zyx.py``) run inside
the link kernel, so M or C of these formulations is one compiled call too (without a fluid's
added mass: then ``body.py`` adds its terms on the numpy route).
"""

from __future__ import annotations

import numpy as np

from ..kernels.residuals import add_transpose
from ..linksums.layout import MDOT_HALF
from ..kernels.velocity_change import CHANGES
from .base import Formulation
from .body import BodyFormulation

class VelocityChange(Formulation):
    """Base of ``mixed``, ``inertial`` and ``euler-zyx``: the body formulation seen through ``T``."""

    requires_free_flyer = True          # T changes the vehicle's six velocities

    def __init__(self, robot) -> None:
        super().__init__(robot)
        self.body = BodyFormulation(robot)
        #: code of the compiled twin of T_b, d/dt T_b (vmpin.kernels.velocity_change.CHANGES), or None
        self.change_code = CHANGES.get(self.name) if self.body.kinematics.route == "compiled" else None
        #: the body's own link sums while the robot is dry (the common case: read without a call), and
        #: their shortest paths (``linksums/routes.py``: the compiled route's, as ``change_code`` is)
        self._dry_sums = self.body.kinematics if self.change_code is not None else None
        #: (``None`` when the kernels have no twin of ``T_b``); the sums' kind read once
        self._dry_inertia = self._dry_coriolis = None
        if self._dry_sums is not None:
            self._dry_inertia, self._dry_coriolis = self._dry_sums.fast.inertia, self._dry_sums.fast.sums
        self._kind = self.body.link_kind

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

    def base_transform_stack(self, qs: np.ndarray) -> np.ndarray:
        """:meth:`base_transform` (n, 6, 6) at each (checked) configuration of ``qs`` (n, nq); the
        subclasses give it in numpy for the whole stack (tests compare both)."""
        return np.array([self.base_transform(q) for q in qs]).reshape(len(qs), 6, 6)

    def base_transform_dot_stack(self, qs: np.ndarray, vs: np.ndarray) -> np.ndarray:
        """:meth:`base_transform_dot` (n, 6, 6) at each (checked) state."""
        return np.array([self.base_transform_dot(q, v) for q, v in zip(qs, vs)]).reshape(len(qs), 6, 6)

    def pinocchio_configuration_stack(self, qs: np.ndarray) -> np.ndarray:
        """:meth:`pinocchio_configuration` (n, nq_pin) of each (checked) configuration."""
        return np.asarray(qs, dtype=float)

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

    def current_acceleration(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Zero: ``v_c = [v_current; 0]`` does not depend on the configuration."""
        self.check_q(q)
        return np.zeros(self.nv)

    def to_pinocchio(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        q = self.check_q(q)
        v_pin = self.check_v(v).copy()
        v_pin[:6] = self.base_transform(q) @ v_pin[:6]
        return self.pinocchio_configuration(q), v_pin

    # --- dynamics ---------------------------------------------------------------------
    # Each is one compiled call from this formulation's own (q, v) when the link kernels have a
    # twin of T_b (``change_code``; a fluid's added mass is in the body's link sums); else, or
    # when that call refuses the state, the numpy route (whose checks say what is wrong, in this
    # formulation's terms) with the same link sums.
    def _compiled(self):
        """The body's link sums (a fluid's added mass in them: ``body.link_sums``) when the kernels
        have a twin of ``T_b``, else None."""
        if getattr(self.robot, "in_fluid", True) is False:
            return self._dry_sums
        return None if self.change_code is None else self.body.link_sums()

    def inertia(self, q: np.ndarray) -> np.ndarray:
        """``T^T M T``, as the body formulation's link sum with ``J' = J T``."""
        if getattr(self.robot, "in_fluid", True) is False:
            if self._dry_inertia is not None:
                M = self._dry_inertia(q, self.change_code)
                if M is not None:
                    return M
        else:
            sums = self._compiled()
            M = None if sums is None else sums.changed_inertia(q, self.change_code)
            if M is not None:
                return M
        q_pin, _, T = self._velocity_state(q, None)
        return self.body.inertia_in(q_pin, T)

    def inertia_stack(self, qs) -> np.ndarray:
        """:meth:`inertia` at each configuration of ``qs``, one compiled call when it can."""
        sums = self._compiled()
        if sums is not None:
            Ms = sums.inertia_batch(qs, self.change_code)
            if Ms is not None:
                return Ms
        return super().inertia_stack(qs)

    def inertia_difference_stack(self, qa, qb, denominators) -> np.ndarray:
        """:meth:`inertia_stack` at ``qa`` less at ``qb``, over ``denominators``, one compiled call when it can."""
        sums = self._compiled()
        if sums is not None:
            out = sums.inertia_difference_batch(qa, qb, denominators, self.change_code)
            if out is not None:
                return out
        return super().inertia_difference_stack(qa, qb, denominators)

    def coriolis_stack(self, qs, vs) -> np.ndarray:
        """:meth:`coriolis` at each state, one compiled call when it can."""
        sums = self._compiled()
        if sums is not None:
            Cs = sums.sums_batch(qs, vs, self._kind, self.change_code)
            if Cs is not None:
                return Cs
        return super().coriolis_stack(qs, vs)

    def inertia_dot_stack(self, qs, vs) -> np.ndarray:
        """:meth:`inertia_dot` at each state, one compiled call when it can."""
        sums = self._compiled()
        if sums is not None:
            A = sums.sums_batch(qs, vs, MDOT_HALF, self.change_code)
            if A is not None:
                return add_transpose(A)
        return super().inertia_dot_stack(qs, vs)

    def inertia_from_links(self, q: np.ndarray) -> np.ndarray:
        q = self.check_q(q)
        return congruence(self.body.inertia_from_links(self.pinocchio_configuration(q)), self.base_transform(q))

    def coriolis(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``T^T (C T + M Tdot)``, as the body formulation's link sums with ``J' = J T`` (body.py)."""
        if getattr(self.robot, "in_fluid", True) is False:      # as in inertia
            if self._dry_coriolis is not None:
                C = self._dry_coriolis(q, v, self._kind, self.change_code)
                if C is not None:
                    return C
        else:
            sums = self._compiled()
            C = None if sums is None else sums.changed_sums(q, v, self.body.link_kind, self.change_code)
            if C is not None:
                return C
        return self.body.coriolis_in(*self._velocity_state(q, v))

    def inertia_and_coriolis(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`inertia` and :meth:`coriolis` in one compiled call when they can be."""
        sums = self._compiled()
        if sums is not None:
            out = sums.changed_dynamics(q, v, self.body.link_kind, self.change_code)
            if out is not None:
                return out
        return self.inertia(q), self.coriolis(q, v)

    def inertia_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``d/dt (T^T M T)``, from the body formulation's link sums with ``J' = J T``."""
        sums = self._compiled()
        if sums is not None:
            A = sums.changed_sums(q, v, MDOT_HALF, self.change_code)
            if A is not None:
                return A + A.T
        return self.body.inertia_dot_in(*self._velocity_state(q, v))

    def _prepare(self, q: object) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Checked ``q`` (once: ``check_q``), Pinocchio's q and ``T_b``. Nothing is remembered
        here: the one cache of checked states is the state space's (``StateSpace.check_q``)."""
        qc = self.check_q(q)                            # a copy: never the caller's array
        return qc, self.pinocchio_configuration(qc), self.base_transform(qc)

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
