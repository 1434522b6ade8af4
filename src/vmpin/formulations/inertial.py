"""Inertial representation: the base's spatial twist in the world frame.

Coordinates: Pinocchio's ``q``; ``v = [v_O; omega; qdot]`` with ``omega`` the base's
angular velocity in the world frame and ``v_O = pdot - omega x p`` the velocity of
the body point at the world origin. ``nu_b^b = Ad(g^-1) v[:6]``: ``T`` grows with the
base position ``|p|``, so ``sigma_max(M')`` grows like ``|p|^2`` and ``sigma_min``
shrinks: Property 1 fails. Property 2 holds (congruence, ``docs/conventions.md``). With a current the relative-velocity
form is not exact here: M depends on the vehicle's position (which the water's frame does not
share) and ``Tdot`` on its linear velocity (``exact_with_current``; tests measure the gap).
"""

from __future__ import annotations

import numpy as np

from ..spatial import hat, motion_cross, quaternion_rotations
from ..state import base_placement
from .base import Expected
from .velocity_change import VelocityChange


class InertialFormulation(VelocityChange):
    name = "inertial"
    section = "3.2 text"
    summary = "base spatial twist at the world origin"
    expected = Expected(consistent=True, bounded=False, skew=True)
    exact_with_current = False

    def base_transform(self, q: np.ndarray) -> np.ndarray:
        return base_placement(q).inverse().action          # Ad(g^-1)

    def base_transform_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        Tb = self.base_transform(q)
        return -motion_cross(Tb @ v[:6]) @ Tb             # d/dt Ad(g^-1) = -ad(nu_b) Ad(g^-1)

    def base_transform_stack(self, qs: np.ndarray) -> np.ndarray:
        """``Ad(g^-1) = [[R^T, -R^T hat(p)], [0, R^T]]`` of each configuration."""
        Rt = quaternion_rotations(qs[:, 3:7]).transpose(0, 2, 1)
        Tb = np.zeros((len(qs), 6, 6))
        Tb[:, :3, :3] = Tb[:, 3:, 3:] = Rt
        Tb[:, :3, 3:] = -Rt @ hat(qs[:, :3])
        return Tb

    def base_transform_dot_stack(self, qs: np.ndarray, vs: np.ndarray) -> np.ndarray:
        Tb = self.base_transform_stack(qs)
        return -motion_cross(np.einsum("nij,nj->ni", Tb, vs[:, :6])) @ Tb

    def from_pinocchio(self, q, v):
        q = self.space.check_q(q)
        if v is None:
            return q, None
        v = self.space.check_v(v).copy()
        v[:6] = base_placement(q).action @ v[:6]
        return q, v
