"""The coordinates the search of the shared M moves in: Pinocchio's, less the mimic joints'.

The M that body, pinocchio, newton-euler and mixed share is a function of Pinocchio's
configuration ``q`` (all of ``robot.model``'s coordinates, kept on the mimic constraints by
:meth:`SearchBox.constrained`). Without mimic joints the search moves in Pinocchio's tangent
coordinates. With them (``models/mimic.py``) the representative formulation's M is
``G^T M_pin(q) G`` on the independent coordinates: a step ``d`` moves ``q`` along ``G d``
(which keeps the linear constraints), and since the tangent map of ``q = expand(q_red)`` is
``G``, the gradient of an eigenvalue of ``G^T M_pin G`` with unit eigenvector ``u`` is

    d lambda / d q_red = G^T (w^T (dM_pin/dq) w),   w = G u.

``w^T (dM/dq_k) w`` of the rigid body is ``w^T d(M w)/dq_k``: one
``pin.computeRNEADerivatives`` with ``v = 0``, ``a = w`` and gravity off (the RNEA at rest is
``M a``), on the robot's own model (gravity switched off for that call and restored) and
``pin.Data``. The fluid's ``w^T M_A w = sum_i |P_i w|^2_{A_i}`` is not in Pinocchio's recursion:
its gradient is taken by central differences on the manifold. Joints whose motion subspace
varies with ``q`` (composite, SphericalZYX, Pinocchio's own mimic; Pinocchio #2053) get
central differences of the eigenvalue itself.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pinocchio as pin

from ..joints import kind_of
from ..structure import added_mass_of, diagonal_floors
from .sampling import SearchBox
from .spectrum import extreme_eigenvalue, max_eigenpair, min_eigenpair

FD_GRADIENT_STEP = 1e-6


class SearchSpace:
    """Pinocchio configurations, tangent vectors in the representative formulation's
    velocity coordinates (``rep``: body, or its mimic reduction), and M's eigenvalues there."""

    def __init__(self, rep: Any, robot: Any, box: SearchBox) -> None:
        self.rep, self.box = rep, box
        model = robot.model
        # the robot's own model and pin.Data (no copy: a second Data doubles the check's memory,
        # 861 MB at nv 240); gravity is switched off around each RNEA-derivative call (:meth:`gradient`)
        self.model, self.data = model, robot.data
        red = box.reduction
        self.G = None if red is None else red.G
        self.keep_v = np.arange(model.nv) if red is None else np.asarray(red.keep_v)
        self.nv = len(self.keep_v)
        self.lo, self.hi = box.lo[self.keep_v], box.hi[self.keep_v]
        self.limited, self.iq = box.limited[self.keep_v], box.iq[self.keep_v]
        # what :meth:`blocked` reads at every descent step, indexed once
        self._limited_v = np.flatnonzero(self.limited)
        self._limited_q = self.iq[self._limited_v]
        self._lo_limited, self._hi_limited = self.lo[self._limited_v] + 1e-12, self.hi[self._limited_v] - 1e-12
        env = robot.environment
        self.fluid = env if env.has_added_mass else None
        # Pinocchio's RNEA derivatives are wrong for joints whose motion subspace varies with q
        # (upstream #2053): the gradient then falls back to finite differences
        self.exact = all(kind_of(model.joints[j]).constant_subspace for j in range(1, model.njoints))
        floors = diagonal_floors(model, box.length, added_mass_of(robot))
        self.floors = floors if self.G is None else np.square(self.G).T @ floors
        self.evaluations = 0
        self._rest = np.zeros(self.model.nv)      # v = 0 of the gradient's RNEA derivatives

    # --- configurations ---------------------------------------------------------------
    def to_rep(self, q: np.ndarray) -> np.ndarray:
        """The representative formulation's ``q`` of a Pinocchio configuration."""
        red = self.box.reduction
        return q if red is None else red.reduce_q(q)

    def full(self, d: np.ndarray) -> np.ndarray:
        """A tangent vector in Pinocchio's coordinates: ``G d``."""
        return d if self.G is None else self.G @ d

    def integrate(self, q: np.ndarray, d: np.ndarray) -> np.ndarray:
        return self.box.constrained(pin.integrate(self.model, q, self.full(d)))

    def difference(self, q: np.ndarray, q2: np.ndarray) -> np.ndarray:
        return pin.difference(self.model, q, q2)[self.keep_v]

    def clip(self, q: np.ndarray) -> np.ndarray:
        """``q`` inside the joint limits (and on the mimic constraints)."""
        return self.box.clip(q)

    def blocked(self, q: np.ndarray, d: np.ndarray) -> np.ndarray:
        """Limited coordinates at a limit with ``d`` pointing out of the box."""
        out = np.zeros(self.nv, dtype=bool)
        x, dl = q[self._limited_q], d[self._limited_v]
        out[self._limited_v] = ((x <= self._lo_limited) & (dl < 0)) | ((x >= self._hi_limited) & (dl > 0))
        return out

    # --- M and its extreme eigenvalues ------------------------------------------------
    def inertia(self, q: np.ndarray) -> np.ndarray:
        return self.rep.inertia(self.to_rep(q))

    def inertia_stack(self, qs: list[np.ndarray]) -> np.ndarray:
        """(k, nv, nv) :meth:`inertia` at each configuration (one compiled call without mimic joints)."""
        if self.box.reduction is None:
            return self.rep.inertia_stack(np.array(qs))
        return np.array([self.inertia(q) for q in qs])

    def eigenpair(self, q: np.ndarray, sign: float) -> tuple[float, np.ndarray]:
        """The smallest (``sign`` +1) or largest (-1) eigenvalue at ``q`` and its eigenvector."""
        self.evaluations += 1
        return (min_eigenpair if sign > 0 else max_eigenpair)(self.inertia(q))

    def eigenvalue(self, q: np.ndarray, sign: float) -> float:
        """The extreme eigenvalue alone (a trial point of a line search)."""
        self.evaluations += 1
        return extreme_eigenvalue(self.inertia(q), largest=sign < 0)

    def gradient(self, q: np.ndarray, u: np.ndarray, sign: float, free: np.ndarray) -> np.ndarray:
        """``d lambda / d q`` (tangent coordinates, zero where not ``free``) of the eigenvalue
        whose unit eigenvector is ``u``."""
        if not self.exact:
            return self._differences(lambda x: self.eigenvalue(x, sign), q, np.flatnonzero(free).tolist())
        w = self.full(u)
        model = self.model
        gravity = model.gravity.copy()
        model.gravity.setZero()                   # the RNEA at rest with gravity off is M a
        try:
            pin.computeRNEADerivatives(model, self.data, q, self._rest, w)
        finally:
            model.gravity = gravity
        g = w @ self.data.dtau_dq
        g = g if self.G is None else self.G.T @ g
        if self.fluid is not None:
            g = g + self._differences(lambda x: float(w @ self.fluid.added_inertia_at(x) @ w), q,
                                      np.flatnonzero(free).tolist())
        return np.where(free, g, 0.0)

    def _differences(self, value, q: np.ndarray, coordinates: list[int]) -> np.ndarray:
        """Central differences of ``value`` along the tangent coordinates ``coordinates``."""
        g = np.zeros(self.nv)
        for k in coordinates:
            e = np.zeros(self.nv)
            e[k] = FD_GRADIENT_STEP
            g[k] = (value(self.integrate(q, e)) - value(self.integrate(q, -e))) / (2 * FD_GRADIENT_STEP)
        return g
