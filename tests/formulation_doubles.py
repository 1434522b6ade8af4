"""A formulation object for the tests of the damped paths of the forward dynamics and the
controllers on robots without hydrodynamics: a built-in formulation (its M, C and its own
``restoring``, the model's gravity) plus a constant positive-definite ``damping`` D, so ``D v``
is the force on the left. The energy is computed here from Pinocchio's
``computePotentialEnergy`` (not from vmpin's potential)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin


class Damped:
    """``formulation``'s M, C and restoring (gravity) plus a constant damping ``D``."""

    def __init__(self, r, D: np.ndarray, formulation: str = "body") -> None:
        self.inner = r.formulation(formulation)
        self.name = f"{formulation}+damping"
        self.model = r.model                               # the model's gravity, as vmpin.simulate reads it
        self.data = r.model.createData()
        self.D = D

    def __getattr__(self, name):
        return getattr(self.inner, name)

    def damping(self, q, v):
        return self.D

    def energy(self, q, v):
        return energy(self.inner, self.model, self.data, q, v)


def energy(f, model: pin.Model, data: pin.Data, q, v) -> float:
    """``1/2 v^T M v + U``, ``U`` Pinocchio's potential energy of the weights (``f`` in Pinocchio's q)."""
    return 0.5 * v @ f.inertia(q) @ v + pin.computePotentialEnergy(model, data, q)


def damping_matrix(r, q0) -> np.ndarray:
    """``D = 1.5 diag(M(q0))`` (each velocity alone would decay at 1.5 1/s: a 3 N m s joint
    damper on a 1e-3 kg m^2 wrist would be a stiff 3000 1/s), with a surge-pitch coupling, SPD."""
    d = 1.5 * np.diag(r.formulation("body").inertia(q0))
    D = np.diag(d)
    D[0, 4] = D[4, 0] = 0.3 * np.sqrt(d[0] * d[4])
    assert np.linalg.eigvalsh(D)[0] > 0
    return D
