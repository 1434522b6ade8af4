"""Compiled row sums of the residual checks over stacks of matrices (numba); twin of the numpy
expressions in ``vmpin/checks/skew.py`` (``row_residuals``, the analytic Mdot's error),
``vmpin/checks/consistency.py`` (the stacked residual and its terms) and ``A + A^T`` of a stack
(:func:`vmpin.kernels.residuals.add_transpose`, the formulations' ``inertia_dot_stack``), which they replace when
:data:`vmpin.kernels.ENABLED` (``tests/test_state_stack.py`` compares both).

At nv 38 a stack of 320 matrices is 3.7 MB: numpy's expressions there (``Md - 2 C``, its
transpose added, ``|M|``, the three-operand ``einsum`` of the row norms) each allocate and fill
a new stack of that size, page faults included; these loops read each entry once and write only
the (n, nv) rows. The same products are summed over ``j`` in ascending order: the figures agree
with numpy's to round-off (numpy's ``einsum`` may sum in another order).
"""

from __future__ import annotations

import numpy as np

from . import ENABLED, njit

if ENABLED:
    _OPTIONS = dict(cache=True, nogil=True, error_model="numpy")

    @njit(**_OPTIONS)
    def skew_rows(M, C, Md, s, noise, residual, terms):  # pragma: no cover - compiled
        """Per state ``n`` and row ``k`` (``X~ = D^-1/2 X D^-1/2``, ``s = D^-1/2`` per state, ``|X~_k|
        = s_k sqrt(sum_j X_kj^2 s_j^2)``, ``K = (Md - 2 C) + (Md - 2 C)^T``): ``residual[n, k] =
        |K~_k|`` and ``terms[n, k] = |Md~_k| + 2 |C~_k| + 2 |C~^T_k| + noise[n] |M~_k|``.

        Every stack is read row by row: a first pass over the rows ``j`` of ``Md`` and ``C`` writes
        ``(Md - 2 C)^T`` into an nv x nv scratch (one state's: it stays in the core's cache) and sums
        the columns of C; the second forms the rows. The sums run over ``j`` in ascending order, as
        the column-reading loop this replaced did (the same numbers to the last bit); that loop, which
        read ``Md[:, k]`` and ``C[:, k]`` with a stride, took 2.4x as long at nv 38 in one measurement."""
        count, nv = M.shape[0], M.shape[1]
        At = np.empty((nv, nv))
        s2 = np.empty(nv)
        cc = np.empty(nv)
        for n in range(count):
            for j in range(nv):
                s2[j] = s[n, j] * s[n, j]
                cc[j] = 0.0
            for j in range(nv):                    # At[k, j] = (Md - 2 C)[j, k]; cc[k] += C[j, k]^2 s_j^2
                sj2 = s2[j]
                for k in range(nv):
                    c = C[n, j, k]
                    At[k, j] = Md[n, j, k] - 2.0 * c
                    cc[k] += c * c * sj2
            for k in range(nv):
                rk = 0.0
                rmd = 0.0
                rc = 0.0
                rm = 0.0
                for j in range(nv):
                    sj2 = s2[j]
                    md = Md[n, k, j]
                    c = C[n, k, j]
                    m = M[n, k, j]
                    x = (md - 2.0 * c) + At[k, j]
                    rk += x * x * sj2
                    rmd += md * md * sj2
                    rc += c * c * sj2
                    rm += m * m * sj2
                sk = s[n, k]
                residual[n, k] = sk * np.sqrt(rk)
                terms[n, k] = (sk * np.sqrt(rmd) + 2.0 * (sk * np.sqrt(rc)) + 2.0 * (sk * np.sqrt(cc[k]))
                               + noise[n] * (sk * np.sqrt(rm)))

    @njit(**_OPTIONS)
    def relative_differences(A, B, out):  # pragma: no cover - compiled
        """``out[n] = |A[n] - B[n]|_F / (|B[n]|_F + 1e-300)``."""
        count, rows, cols = A.shape[0], A.shape[1], A.shape[2]
        for n in range(count):
            d = 0.0
            b = 0.0
            for i in range(rows):
                for j in range(cols):
                    x = A[n, i, j] - B[n, i, j]
                    d += x * x
                    b += B[n, i, j] * B[n, i, j]
            out[n] = np.sqrt(d) / (np.sqrt(b) + 1e-300)

    @njit(**_OPTIONS)
    def consistency_rows(M, C, A, V, tau, residual, terms):  # pragma: no cover - compiled
        """Per state ``n`` and equation ``k``: ``residual = (M a)_k + (C v)_k - tau_k`` and ``terms =
        sum_j |M_kj a_j| + sum_j |C_kj v_j| + |tau_k|``."""
        count, nv = M.shape[0], M.shape[1]
        for n in range(count):
            for k in range(nv):
                ma = 0.0
                cv = 0.0
                tm = 0.0
                tc = 0.0
                for j in range(nv):
                    x = M[n, k, j] * A[n, j]
                    ma += x
                    tm += abs(M[n, k, j]) * abs(A[n, j])
                    y = C[n, k, j] * V[n, j]
                    cv += y
                    tc += abs(C[n, k, j]) * abs(V[n, j])
                residual[n, k] = (ma + cv) - tau[n, k]
                terms[n, k] = (tm + tc) + abs(tau[n, k])

    @njit(**_OPTIONS)
    def _add_transpose(A):  # pragma: no cover - compiled
        """``A[n] <- A[n] + A[n]^T`` in place (each pair ``A_ij + A_ji`` summed once, for both)."""
        for n in range(A.shape[0]):
            for i in range(A.shape[1]):
                A[n, i, i] = A[n, i, i] + A[n, i, i]
                for j in range(i + 1, A.shape[2]):
                    x = A[n, i, j] + A[n, j, i]
                    A[n, i, j] = x
                    A[n, j, i] = x


def add_transpose(A: np.ndarray) -> np.ndarray:
    """``A + A^T`` of each matrix of a stack (n, k, k), in place with numba (``A``'s own array, the
    same sums), else numpy's new array."""
    if ENABLED and A.ndim == 3 and A.flags.c_contiguous and A.flags.writeable and A.dtype == np.float64:
        _add_transpose(A)
        return A
    return A + A.transpose(0, 2, 1)
