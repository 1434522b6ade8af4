"""A formulation object with what the hydrodynamics issue adds to the protocol, for the tests of
the forward dynamics and the controllers: ``restoring(q)`` (Pinocchio's generalized gravity,
on the left-hand side) and ``damping(q, v)`` (a constant positive-definite D, so ``D v`` is
the force on the left), over any built-in formulation in Pinocchio's coordinates."""

from __future__ import annotations

import numpy as np
import pinocchio as pin


class GravityAndDamping:
    """``formulation``'s M and C plus ``restoring`` (gravity) and ``damping`` (constant D)."""

    def __init__(self, r, D: np.ndarray | None, gravity: bool = True, formulation: str = "body") -> None:
        self.inner = r.formulation(formulation)
        self.name = f"{formulation}+restoring+damping"
        self.model = r.model                               # gravity 9.81 m/s^2 along -z
        self.data = r.model.createData()
        self.D = D
        if not gravity:
            self.restoring = None
        if D is None:
            self.damping = None

    def __getattr__(self, name):
        return getattr(self.inner, name)

    def restoring(self, q):
        return pin.computeGeneralizedGravity(self.model, self.data, q).copy()

    def damping(self, q, v):
        return self.D

    def energy(self, q, v):
        return 0.5 * v @ self.inner.inertia(q) @ v + pin.computePotentialEnergy(self.model, self.data, q)


def damping_matrix(r, q0) -> np.ndarray:
    """``D = 1.5 diag(M(q0))`` (each velocity alone would decay at 1.5 1/s: a 3 N m s joint
    damper on a 1e-3 kg m^2 wrist would be a stiff 3000 1/s), with a surge-pitch coupling, SPD."""
    d = 1.5 * np.diag(r.formulation("body").inertia(q0))
    D = np.diag(d)
    D[0, 4] = D[4, 0] = 0.3 * np.sqrt(d[0] * d[4])
    assert np.linalg.eigvalsh(D)[0] > 0
    return D
