"""Pinocchio's own M and C: ``pin.crba`` and ``pin.computeCoriolisMatrix``.

Same coordinates as the paper's formulation. Pinocchio's C is the average of
the W-form and the Newton-Euler factorization in world coordinates
(``docs/conventions.md``), and ``Mdot - 2C`` is skew for joints with a constant
motion subspace (every URDF joint). For Composite / SphericalZYX joints it is
wrong (Pinocchio issue #2053; an MJCF body with several joints loads as a
Composite): ``vmpin.check`` catches that as an inconsistent C.
With a fluid, the
added mass's skew ``C_A`` (``dynamics/added_mass.py``) is added to Pinocchio's C, and
``crba``'s M gets ``M_A`` (``body.py``): both properties hold for the sums.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from .base import Expected, Formulation
from .body import BodyFormulation


class PinocchioFormulation(BodyFormulation):
    """The raw Pinocchio calls, behind the formulation protocol."""

    name = "pinocchio"
    section = "Pinocchio"
    summary = "pin.crba and pin.computeCoriolisMatrix"
    expected = Expected(consistent=True, bounded=True, skew=True)
    shares_inertia_with = "body"     # pin.crba: the same M

    def inertia(self, q: np.ndarray) -> np.ndarray:
        return self.inertia_unchecked(self.check_q(q))

    def coriolis(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.coriolis_unchecked(self.check_q(q), self.check_v(v))

    def inertia_stack(self, qs) -> np.ndarray:
        """pin.crba at each configuration, the stack checked once (written into one array)."""
        out = np.empty((len(qs), self.nv, self.nv))
        model, data, env = self.model, self.data, self._fluid()      # the environment once, not per state
        for k, q in enumerate(self.space.check_q_stack(qs)):
            out[k] = pin.crba(model, data, q)
            if env is not None:
                out[k] += env.added_inertia_at(q)
        return out

    #: the skew check's central differences of M from pin.crba, this formulation's own M (not the link
    #: sums :class:`BodyFormulation` forms them with)
    inertia_difference_stack = Formulation.inertia_difference_stack

    def coriolis_stack(self, qs, vs) -> np.ndarray:
        """pin.computeCoriolisMatrix at each state, the stack checked once (written into one array)."""
        V = np.asarray(vs, dtype=float)
        if V.shape != (len(qs), self.nv) or not np.isfinite(V).all():
            return Formulation.coriolis_stack(self, qs, vs)          # one at a time: says what is wrong
        out = np.empty((len(qs), self.nv, self.nv))
        model, data, env = self.model, self.data, self._fluid()
        for k, (q, v) in enumerate(zip(self.space.check_q_stack(qs), V)):
            out[k] = pin.computeCoriolisMatrix(model, data, q, v)
            if env is not None:
                out[k] += env.added_coriolis_at(q, v)
        return out

    def inertia_unchecked(self, q: np.ndarray) -> np.ndarray:
        M = pin.crba(self.model, self.data, q)
        env = self._fluid()
        if env is not None:
            M += env.added_inertia_at(q)
        return M

    def coriolis_unchecked(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        C = pin.computeCoriolisMatrix(self.model, self.data, q, v).copy()
        env = self._fluid()
        return C if env is None else C + env.added_coriolis_at(q, v)
