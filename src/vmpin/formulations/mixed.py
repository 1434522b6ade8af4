"""Mixed representation (iDynTree's and adam's default).

Coordinates: Pinocchio's ``q``; velocity ``v = [pdot (base origin, world frame);
omega (world frame); qdot]``. ``nu_b^b = blockdiag(R^T, R^T) v[:6]``: ``T`` is
orthogonal, so ``M' = T^T M T`` has the singular values of the paper's M and
Property 1 holds; Property 2 holds for ``C' = T^T (C T + M Tdot)``.
"""

from __future__ import annotations

import numpy as np

from ..spatial import hat
from ..state import base_rotation
from .base import Expected
from .velocity_change import VelocityChange


class MixedFormulation(VelocityChange):
    name = "mixed"
    section = "iDynTree mixed"
    summary = "base velocity [pdot, omega] in the world frame"
    expected = Expected(consistent=True, bounded=True, skew=True)
    shares_inertia_with = "body"     # M' = T^T M T with T orthogonal: the same singular values

    def base_transform(self, q: np.ndarray) -> np.ndarray:
        Rt = base_rotation(q).T
        Tb = np.zeros((6, 6))
        Tb[:3, :3] = Rt
        Tb[3:, 3:] = Rt
        return Tb

    def base_transform_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        Rt = base_rotation(q).T
        Rt_dot = -hat(Rt @ v[3:6]) @ Rt        # d/dt R^T = -hat(omega_b) R^T
        Td = np.zeros((6, 6))
        Td[:3, :3] = Rt_dot
        Td[3:, 3:] = Rt_dot
        return Td

    def from_pinocchio(self, q, v):
        q = self.space.check_q(q)
        if v is None:
            return q, None
        v = self.space.check_v(v).copy()
        R = base_rotation(q)
        v[:3], v[3:6] = R @ v[:3], R @ v[3:6]
        return q, v
