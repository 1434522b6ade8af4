"""Extreme singular values of stacks of inertia matrices, for Property 1's sampling.

M is symmetric, so its singular values are the absolute values of its eigenvalues:
``sigma_min = min |lambda|``, ``sigma_max = max |lambda|``. :func:`stack_extremes` gives both
for every matrix of a stack: with numba a compiled tridiagonal reduction and bisection
(``vmpin/kernels/spectrum.py``), else ``numpy.linalg.eigvalsh`` (its twin and the reference
in the tests). ``exact=False`` keeps exact values only where they decide the search: the
rows of the smallest ``sigma_min`` and of the largest ``sigma_max`` are exact, and every other
row holds certified bounds that rule it out (a ``sigma_min`` bound below its own and at least
the minimum, a ``sigma_max`` bound above its own and at most the maximum), proved by a
Cholesky factorization of a shifted M or a Gershgorin bound, with the rounding of both
accounted for (the kernel's docstring). ``argmin`` and ``argmax`` of the columns, and the
values there, are the exact route's.

:func:`sample_extremes` evaluates M at sampled configurations (in one compiled call per
stack where the formulation has one: ``inertia_stack``) and returns those extremes: the cost
per configuration of the boundedness check (``vmpin bench``'s "bounded").
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .. import kernels


def extremes_numpy(Ms: np.ndarray) -> np.ndarray:
    """``(k, 2)`` sigma_min, sigma_max of each symmetric matrix of ``Ms`` (k, n, n) from
    ``numpy.linalg.eigvalsh`` (one batched call)."""
    sigma = np.abs(np.linalg.eigvalsh(Ms))
    return np.stack([sigma.min(axis=1), sigma.max(axis=1)], axis=1)


def stack_extremes(Ms: np.ndarray, *, exact: bool = True) -> np.ndarray:
    """``(k, 2)`` sigma_min, sigma_max of each symmetric matrix of ``Ms`` (k, n, n); with
    ``exact=False`` certified bounds in the rows that are not the extremes (module docstring).
    A matrix with a non-finite entry gives NaN in its row."""
    Ms = np.ascontiguousarray(Ms, dtype=float)
    if Ms.ndim != 3 or Ms.shape[1] != Ms.shape[2] or Ms.shape[1] == 0:
        raise ValueError(f"a stack of square matrices is (k, n, n), got shape {Ms.shape}")
    if not kernels.ENABLED:
        bad = ~np.isfinite(Ms).all(axis=(1, 2))
        out = np.full((len(Ms), 2), np.nan)
        if (~bad).any():
            out[~bad] = extremes_numpy(Ms[~bad])
        return out
    from ..kernels.spectrum import stack_extremes as compiled

    out = np.empty((len(Ms), 2))
    compiled(Ms, not exact, out)
    return out


def inertia_stack(f, qs: Sequence[np.ndarray]) -> np.ndarray:
    """``(k, nv, nv)`` M of formulation ``f`` at each configuration: ``f.inertia_stack`` where
    it has one (the built-in formulations: one compiled call), else one ``f.inertia`` each."""
    batched = getattr(f, "inertia_stack", None)
    if batched is not None:
        return batched(qs)
    return np.array([f.inertia(q) for q in qs])


def sample_extremes(f, qs: Sequence[np.ndarray], *, exact: bool = False) -> np.ndarray:
    """``(len(qs), 2)`` sigma_min, sigma_max of M at each configuration (see
    :func:`stack_extremes` for ``exact``)."""
    return stack_extremes(inertia_stack(f, qs), exact=exact)
