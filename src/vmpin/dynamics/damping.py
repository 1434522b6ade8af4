"""Hydrodynamic damping ``D(v_r)`` of the whole robot: ``D(v_r) v_r`` is the force on the left.

Each damped link b sits on Pinocchio joint j at the fixed placement ``jMb`` (the identity for
the joint's own body; a link merged into it through a fixed joint has its own). Its twist
relative to the fluid, in its own frame, is ``nu_b = X_b P_j v_r`` with ``X_b = Ad(jMb^-1)``, and
its damping ``D_b(nu_b)`` (``LinkHydrodynamics.damping``) gives the generalized

    D(q, v_r) = sum_b (X_b P_j)^T D_b(X_b P_j v_r) (X_b P_j)

so ``v_r^T D v_r = sum_b nu_b^T D_b(nu_b) nu_b``: the power the fluid takes, link by link.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .parameters import LinkHydrodynamics


@dataclass(frozen=True)
class DampedBody:
    """A link with damping, on joint ``joint``; ``X`` maps the joint's twist to the link's (None: the identity)."""

    record: LinkHydrodynamics
    joint: int
    X: np.ndarray | None


def link_jacobians(bodies: list[DampedBody], jacobians: dict[int, np.ndarray]) -> list[np.ndarray]:
    """``X_b P_j`` (6 x nv) of each body, from the LOCAL joint Jacobians ``P_j``."""
    return [jacobians[b.joint] if b.X is None else b.X @ jacobians[b.joint] for b in bodies]


def damping_matrix(bodies: list[DampedBody], jacobians: list[np.ndarray], v_r: np.ndarray) -> np.ndarray:
    """``D(q, v_r)`` (nv x nv) from each body's Jacobian ``X_b P_j`` and the relative velocity."""
    D = np.zeros((v_r.size, v_r.size))
    for body, Pb in zip(bodies, jacobians):
        D += Pb.T @ body.record.damping(Pb @ v_r) @ Pb
    return D
