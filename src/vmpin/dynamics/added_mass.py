"""The fluid's added mass in the paper's per-link form (eq. 6, 7 corrected, 13, with I_i -> A_i).

``M`` and ``C`` are linear in the link inertias, so a link's added mass ``A_i`` (symmetric,
positive semidefinite, in the frame of Pinocchio joint i) adds

    M_A    = sum_i P_i^T A_i P_i                                   eq. (6)
    C_A    = sum_i P_i^T (A_i Pdot_i - W(A_i P_i v) P_i)           eq. (7) corrected, (13)
    Mdot_A = X + X^T,  X = sum_i P_i^T A_i Pdot_i

to the rigid body's. These are Kirchhoff's equations of a body in an ideal fluid,
``f = A a + nu x* A nu`` (``-W(h) nu = nu x* h``); for one body ``C_A = -W(A nu)`` is Fossen's
``m2c(A, nu)`` (his eq. 6.43). ``Mdot_A - 2 C_A = 2 sum P^T W P + sum (Pdot^T A P - P^T A Pdot)`` is
skew because ``W`` is and ``A = A^T``: Property 2 holds for the sum, and ``M_A`` adds a positive
semidefinite term to M, so Property 1's bounds only move up. The Newton-Euler factorization
``sum_i P_i^T (A_i Pdot_i + (P_i v) x* A_i P_i)`` (:data:`NEWTON_EULER`) has the same ``C v`` and is
not skew: the counter-example formulation keeps it.

The functions take the per-link state (``P``, ``Pdot``, ``twist = P v``) of the links that
have added mass and their ``A`` stacked on axis 0; the velocity is whichever ``C`` is evaluated
at (with a current, the relative one: ``environment.py``).
"""

from __future__ import annotations

import numpy as np

from ..spatial import force_cross, momentum_skew

#: ``C_A`` with the paper's skew W-form (Property 2 holds).
SKEW = "skew"
#: ``C_A`` with the Newton-Euler factorization (same ``C v``; Property 2 fails).
NEWTON_EULER = "newton-euler"
FACTORIZATIONS = (SKEW, NEWTON_EULER)


def _flat(X: np.ndarray) -> np.ndarray:
    """(k, 6, nv) -> (6k, nv): a sum over links of ``P_i^T Y_i`` is one product of these."""
    return X.reshape(-1, X.shape[-1])


def inertia(A: np.ndarray, P: np.ndarray) -> np.ndarray:
    """``M_A = sum_i P_i^T A_i P_i`` (nv x nv, symmetric)."""
    M = _flat(P).T @ _flat(A @ P)
    return 0.5 * (M + M.T)


def coriolis(A: np.ndarray, P: np.ndarray, Pdot: np.ndarray, twist: np.ndarray, kind: str = SKEW) -> np.ndarray:
    """``C_A`` (nv x nv) in the factorization ``kind`` (:data:`SKEW` or :data:`NEWTON_EULER`)."""
    if kind == SKEW:
        h = np.einsum("kab,kb->ka", A, twist)
        G = A @ Pdot - momentum_skew(h) @ P
    elif kind == NEWTON_EULER:
        G = A @ Pdot + force_cross(twist) @ (A @ P)
    else:
        raise ValueError(f"unknown factorization {kind!r}; known: {FACTORIZATIONS}")
    return _flat(P).T @ _flat(G)


def inertia_dot(A: np.ndarray, P: np.ndarray, Pdot: np.ndarray) -> np.ndarray:
    """``d/dt M_A = X + X^T`` with ``X = sum_i P_i^T A_i Pdot_i``."""
    X = _flat(P).T @ _flat(A @ Pdot)
    return X + X.T

