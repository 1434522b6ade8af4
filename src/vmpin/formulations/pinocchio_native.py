"""Pinocchio's own M and C: ``pin.crba`` and ``pin.computeCoriolisMatrix``.

Same coordinates as the paper's formulation. Pinocchio's C is the average of
the Newton-Euler and the W-form factorizations (math.md), and ``Mdot - 2C`` is
skew for joints with a constant motion subspace (every joint vmpin loads from
URDF or MJCF). For Composite / SphericalZYX joints it is wrong (Pinocchio
issue #2053): ``vmpin.check`` catches that on a user formulation.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from .base import Expected
from .body import BodyFormulation


class PinocchioFormulation(BodyFormulation):
    """The raw Pinocchio calls, behind the formulation protocol."""

    name = "pinocchio"
    section = "Pinocchio"
    summary = "pin.crba and pin.computeCoriolisMatrix"
    expected = Expected(consistent=True, bounded=True, skew=True)
    shares_inertia_with = "body"     # pin.crba: the same M

    def coriolis_unchecked(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return pin.computeCoriolisMatrix(self.model, self.data, q, v).copy()
