"""Mixed representation (iDynTree's and adam's default).

Coordinates: Pinocchio's ``q``; velocity ``v = [pdot (base origin, world frame);
omega (world frame); qdot]``. ``nu_b^b = blockdiag(R^T, R^T) v[:6]``: ``T`` is
orthogonal, so ``M' = T^T M T`` has the singular values of the paper's M and
Property 1 holds; Property 2 holds for ``C' = T^T (C T + M Tdot)``.
"""

from __future__ import annotations

import numpy as np

from ..spatial import hat, quaternion_rotations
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

    def base_transform_stack(self, qs: np.ndarray) -> np.ndarray:
        Rt = quaternion_rotations(qs[:, 3:7]).transpose(0, 2, 1)
        Tb = np.zeros((len(qs), 6, 6))
        Tb[:, :3, :3] = Tb[:, 3:, 3:] = Rt
        return Tb

    def base_transform_dot_stack(self, qs: np.ndarray, vs: np.ndarray) -> np.ndarray:
        Rt = quaternion_rotations(qs[:, 3:7]).transpose(0, 2, 1)
        Rt_dot = -hat(np.einsum("nij,nj->ni", Rt, vs[:, 3:6])) @ Rt
        Td = np.zeros((len(qs), 6, 6))
        Td[:, :3, :3] = Td[:, 3:, 3:] = Rt_dot
        return Td

    def from_pinocchio(self, q, v):
        q = self.space.check_q(q)
        if v is None:
            return q, None
        v = self.space.check_v(v).copy()
        R = base_rotation(q)
        v[:3], v[3:6] = R @ v[:3], R @ v[3:6]
        return q, v
