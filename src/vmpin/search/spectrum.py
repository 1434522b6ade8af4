"""Extreme eigenvalues of M: the one place the checks compute them.

M is symmetric positive (semi)definite, so its singular values are the absolute values of
its eigenvalues. :func:`stack_extremes` is the single call through which every sampled stack
of M goes; :func:`extremes` is one M. Both also give the unit-invariant figure: the smallest
eigenvalue of the Jacobi-scaled ``D^-1/2 M D^-1/2`` (``structure.scaled_min_eigenvalue``).

Two routes for ``sigma_min`` and ``sigma_max`` of a stack:

- exact (``exact=True``, the default): every row (the compiled kernel, else LAPACK).
- certified (``exact=False``, with numba): ``kernels/spectrum.py`` reduces each M to
  tridiagonal form and finds the extremes by Laguerre's iteration and bisection; only the
  rows of the ``keep`` smallest ``sigma_min`` and the ``keep`` largest ``sigma_max`` are exact
  (``keep=1``: the extremes; the shared search ranks its samples to pick where its descents start,
  and asks for the ``SCOUTS`` best of each side: ranked with a stable sort, the same rows in the
  same order as the exact route's), every other row
  holds bounds that rule it out (a Cholesky factorization of a shifted M or a Gershgorin
  bound, their rounding accounted for: the kernel's docstring). argmin, argmax and the values
  there are the exact route's. A search that keeps only the extremes (``own_search``,
  :func:`sample_extremes`) uses it: 4-5 times faster than LAPACK from nv 12 to 60 (measured
  on this project's 2-core machine, ``docs/performance.md``). Without numba it is the exact
  route.

The Jacobi-scaled column is always LAPACK's signed eigenvalue: a user's M that is not
positive definite must show as a negative value there, not as its absolute value.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .. import kernels
from ..structure import jacobi_scaled


def _sigma_extremes(good: np.ndarray, exact: bool, keep: int = 1) -> np.ndarray:
    """(k, 2) sigma_min, sigma_max of a finite stack (module docstring for ``exact``, ``keep``): with
    numba the compiled kernel (exact: every row; certified: the ``keep`` extremes of each side of the
    stack), else LAPACK."""
    if kernels.ENABLED and good.shape[-1]:
        from ..kernels.spectrum import stack_extremes_keeping as compiled

        out = np.empty((len(good), 2))
        compiled(np.ascontiguousarray(good), 0 if exact else max(int(keep), 1), True, out)
        return out
    sigma = np.abs(np.linalg.eigvalsh(good))
    return np.stack([sigma.min(axis=1), sigma.max(axis=1)], axis=1)


def _scaled_minima(S: np.ndarray) -> np.ndarray:
    """The smallest eigenvalue of each Jacobi-scaled matrix of a finite stack, signed; exact at the
    stack's smallest. With numba the certified kernel, whose other rows hold that smallest value as a
    lower bound, when it shows every matrix positive definite (a Cholesky factorization, or the Sturm
    count of its tridiagonal: the smallest eigenvalue is then sigma_min); else (or without numba)
    LAPACK's eigenvalues."""
    if kernels.ENABLED and S.shape[-1] and len(S):
        from ..kernels.spectrum import stack_extremes_keeping as compiled

        out = np.empty((len(S), 3))             # the third column: shown positive definite
        compiled(np.ascontiguousarray(S, dtype=float), 1, False, out)      # its smallest eigenvalue alone
        if out[:, 2].all():
            return out[:, 0]
    return np.linalg.eigvalsh(S)[:, 0]


def stack_extremes(Ms: np.ndarray, floors: np.ndarray | None = None, *, exact: bool = True,
                   scaled: bool = True, keep: int = 1) -> np.ndarray:
    """(n, 3): sigma_min, sigma_max and the Jacobi-scaled lambda_min of each M of the stack
    ``Ms`` (n, nv, nv) (NaN in the third column with ``scaled=False``); ``exact=False``: see the
    module docstring, with the ``keep`` smallest sigma_min and the ``keep`` largest sigma_max exact
    (what a search that starts from the ``keep`` best samples ranks: ranked with a stable sort,
    they are those of the exact route, in the same order; ``kernels/spectrum.stack_extremes_keeping``).
    The third column is exact at its smallest entry (the only one the checks read); other rows may
    hold that smallest value as a bound of theirs (:func:`_scaled_minima`). NaN or inf in an M gives
    NaN in its row (the callers treat that as a failure, never as a skipped sample). With numba and
    a finite stack nothing is copied: the kernels read ``Ms`` itself and scale each M as they go
    (``kernels/spectrum.scaled_minima``)."""
    Ms = np.asarray(Ms, dtype=float)
    if Ms.ndim != 3 or Ms.shape[1] != Ms.shape[2] or Ms.shape[1] == 0:
        raise ValueError(f"a stack of square matrices is (k, n, n), got shape {Ms.shape}")
    out = np.full((len(Ms), 3), np.nan)
    finite = np.isfinite(Ms).all(axis=(1, 2))
    if not finite.any():
        return out
    every = bool(finite.all())
    good = np.ascontiguousarray(Ms) if every else Ms[finite]
    out[finite, :2] = _sigma_extremes(good, exact, keep)
    if scaled:
        out[finite, 2] = _scaled_column(good, floors)
    return out


def _scaled_column(good: np.ndarray, floors: np.ndarray | None) -> np.ndarray:
    """The third column of :func:`stack_extremes` for a finite stack: 0 where a DoF has no inertia,
    else the scaled smallest eigenvalue (:func:`_scaled_minima`'s numbers)."""
    if kernels.ENABLED:
        from ..kernels.spectrum import scaled_minima as compiled

        bounds = np.zeros(good.shape[-1]) if floors is None else np.ascontiguousarray(floors, dtype=float)
        flags = np.empty((len(good), 3))
        compiled(good, bounds, flags)
        if flags[:, 1].all():
            return flags[:, 0]
    S, zero = jacobi_scaled(good, floors)
    column = np.zeros(len(good))
    regular = ~zero.any(axis=1)
    if regular.any():
        column[regular] = _scaled_minima(S[regular])
    return column


def extremes(M: np.ndarray, floors: np.ndarray | None = None) -> tuple[float, float, float]:
    """(sigma_min, sigma_max, scaled lambda_min) of one M."""
    row = stack_extremes(np.asarray(M, dtype=float)[None], floors)[0]
    return float(row[0]), float(row[1]), float(row[2])


#: Inverse iteration's shift beyond the end of the spectrum, relative to its width: the other
#: eigenvectors' components shrink by at least this over their gap per step.
_SHIFT = 1e-10
_STEPS = 3
_START = np.random.default_rng(12345)


_NO_VECTOR = np.empty(0)


def _compiled_pair():
    """``kernels/spectrum.extreme_pair``, imported on first use (a descent step calls it twice: an
    import statement per call cost more than the kernel at nv 12)."""
    global _PAIR
    if _PAIR is None:
        from ..kernels.spectrum import extreme_pair

        _PAIR = extreme_pair
    return _PAIR


_PAIR = None


def _extreme_eigenpair(M: np.ndarray, largest: bool) -> tuple[float, np.ndarray]:
    """The extreme eigenvalue of symmetric M and a unit eigenvector by inverse iteration with a shift
    just outside the spectrum: with numba one compiled call (``kernels/spectrum.extreme_pair``: the
    value as the exact stack route finds it, three solves with a Cholesky factor), else
    ``eigvalsh`` and three ``solve`` of ``M - sigma I``.

    Measured on 38 x 38 matrices with OpenBLAS on two busy cores: ``eigh`` (all eigenvectors)
    1.6 to 16 ms per call, ``eigvalsh`` plus three solves 0.1 to 0.2 ms. Where the extreme
    eigenvalue is (nearly) repeated the vector is one of its eigenspace, all a gradient of the
    extreme eigenvalue can use there."""
    M = np.asarray(M, dtype=float)
    if kernels.ENABLED and len(M):
        x = np.empty(len(M))
        lam = _compiled_pair()(np.ascontiguousarray(M), largest, x, True)
        if np.isfinite(lam):
            return float(lam), x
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


def extreme_eigenvalue(M: np.ndarray, largest: bool) -> float:
    """The smallest (or ``largest``) eigenvalue of symmetric M, signed: one compiled call with numba
    (``kernels/spectrum.extreme_pair``), else LAPACK's ``eigvalsh``."""
    M = np.asarray(M, dtype=float)
    if kernels.ENABLED and len(M):
        lam = _compiled_pair()(np.ascontiguousarray(M), largest, _NO_VECTOR, False)
        if np.isfinite(lam):
            return float(lam)
    w = np.linalg.eigvalsh(M)
    return float(w[-1] if largest else w[0])


def min_eigenpair(M: np.ndarray) -> tuple[float, np.ndarray]:
    """The smallest eigenvalue of M and its unit eigenvector (for gradients of sigma_min)."""
    return _extreme_eigenpair(M, largest=False)


def max_eigenpair(M: np.ndarray) -> tuple[float, np.ndarray]:
    """The largest eigenvalue of M and its unit eigenvector (for gradients of sigma_max)."""
    return _extreme_eigenpair(M, largest=True)


def inertia_stack(f, qs: Sequence[np.ndarray]) -> np.ndarray:
    """``(k, nv, nv)`` M of formulation ``f`` at each configuration: ``f.inertia_stack`` where
    it has one (the built-in formulations: one compiled call), else one ``f.inertia`` each."""
    batched = getattr(f, "inertia_stack", None)
    if batched is not None:
        return batched(qs)
    return np.array([f.inertia(q) for q in qs])


def sample_extremes(f, qs: Sequence[np.ndarray], *, exact: bool = False) -> np.ndarray:
    """(len(qs), 2): sigma_min, sigma_max of ``f``'s M at each configuration, certified
    (exact at the extremes of the stack) unless ``exact``; the benchmark's ``bounded``
    quantity times this."""
    Ms = inertia_stack(f, qs)
    if exact or not kernels.ENABLED or Ms.ndim != 3 or Ms.shape[1] == 0:
        return stack_extremes(Ms, exact=exact, scaled=False)[:, :2]
    from ..kernels.spectrum import stack_extremes as compiled

    out = np.empty((len(Ms), 2))          # the kernel itself gives NaN rows for non-finite M
    compiled(np.ascontiguousarray(Ms, dtype=float), True, out)
    return out
