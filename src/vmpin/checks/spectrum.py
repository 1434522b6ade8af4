"""Extreme eigenvalues of M: the one place the checks compute them.

M is symmetric positive (semi)definite, so its singular values are its eigenvalues.
:func:`stack_extremes` is the single call through which every sampled stack of M
goes (a faster route replaces it here, and nowhere else); :func:`extremes` is one M.
Both also give the unit-invariant figure: the smallest eigenvalue of the Jacobi-scaled
``D^-1/2 M D^-1/2`` (``structure.scaled_min_eigenvalue``).
"""

from __future__ import annotations

import numpy as np

from ..structure import jacobi_scaled


def stack_extremes(Ms: np.ndarray, floors: np.ndarray | None = None) -> np.ndarray:
    """(n, 3): sigma_min, sigma_max and the Jacobi-scaled lambda_min of each M of the stack
    ``Ms`` (n, nv, nv); one batched ``eigvalsh`` per quantity. NaN or inf in an M gives NaN
    in its row (the callers treat that as a failure, never as a skipped sample)."""
    Ms = np.asarray(Ms, dtype=float)
    out = np.full((len(Ms), 3), np.nan)
    finite = np.isfinite(Ms).all(axis=(1, 2))
    if not finite.any():
        return out
    good = Ms[finite]
    sigma = np.abs(np.linalg.eigvalsh(good))
    scaled, zero = jacobi_scaled(good, floors)
    lam = np.linalg.eigvalsh(scaled)[:, 0] if good.shape[-1] else np.ones(len(good))
    out[finite] = np.stack([sigma.min(axis=1), sigma.max(axis=1), np.where(zero.any(axis=1), 0.0, lam)], axis=1)
    return out


def extremes(M: np.ndarray, floors: np.ndarray | None = None) -> tuple[float, float, float]:
    """(sigma_min, sigma_max, scaled lambda_min) of one M."""
    row = stack_extremes(np.asarray(M, dtype=float)[None], floors)[0]
    return float(row[0]), float(row[1]), float(row[2])


#: Inverse iteration's shift beyond the end of the spectrum, relative to its width: the other
#: eigenvectors' components shrink by at least this over their gap per step.
_SHIFT = 1e-10
_STEPS = 3
_START = np.random.default_rng(12345)


def _extreme_eigenpair(M: np.ndarray, largest: bool) -> tuple[float, np.ndarray]:
    """The extreme eigenvalue of symmetric M (``eigvalsh``) and a unit eigenvector by inverse
    iteration with a shift just outside the spectrum (three ``solve`` of ``M - sigma I``).

    Measured on 38 x 38 matrices with OpenBLAS on two busy cores: ``eigh`` (all eigenvectors)
    1.6 to 16 ms per call, ``eigvalsh`` plus three solves 0.1 to 0.2 ms. Where the extreme
    eigenvalue is (nearly) repeated the vector is one of its eigenspace, all a gradient of the
    extreme eigenvalue can use there."""
    M = np.asarray(M, dtype=float)
    w = np.linalg.eigvalsh(M)
    lam = float(w[-1] if largest else w[0])
    width = float(w[-1] - w[0]) or abs(lam) or 1.0
    sigma = lam + _SHIFT * width if largest else lam - _SHIFT * width
    A = M - sigma * np.eye(len(M))
    x = _START.standard_normal(len(M)) if len(M) else np.zeros(0)
    for _ in range(_STEPS):
        x = np.linalg.solve(A, x)
        x /= np.linalg.norm(x)
    return lam, x


def min_eigenpair(M: np.ndarray) -> tuple[float, np.ndarray]:
    """The smallest eigenvalue of M and its unit eigenvector (for gradients of sigma_min)."""
    return _extreme_eigenpair(M, largest=False)


def max_eigenpair(M: np.ndarray) -> tuple[float, np.ndarray]:
    """The largest eigenvalue of M and its unit eigenvector (for gradients of sigma_max)."""
    return _extreme_eigenpair(M, largest=True)


def sample_extremes(f, qs) -> np.ndarray:
    """(len(qs), 2): sigma_min, sigma_max of ``f``'s M at each configuration (through
    :func:`stack_extremes`; the benchmark's ``bounded`` quantity times this)."""
    return stack_extremes(np.array([f.inertia(q) for q in qs]))[:, :2]
