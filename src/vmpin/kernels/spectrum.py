"""Compiled extreme eigenvalues of a stack of symmetric matrices (numba); twin of
``numpy.linalg.eigvalsh`` as ``vmpin/search/spectrum.py`` uses it (tests compare the two).

Exact route, per matrix: Householder reduction to a tridiagonal ``T`` (Golub and Van Loan,
Algorithm 8.3.1, ``4/3 n^3`` flops, backward stable: ``T`` is similar to ``M + E`` with
``|E| ~ n eps |M|``), then the eigenvalues needed: the extreme ones by Laguerre's iteration
from a point outside the spectrum (0 for a definite M, whose sign one Sturm count gives, else
the Gershgorin interval's ends), and for an indefinite M the two around 0 by bisection on
Sturm counts (LAPACK's ``dstebz``) finished by Newton steps; ``sigma_min = min |lambda|``,
``sigma_max = max(|lambda_1|, |lambda_n|)``. Absolute accuracy a few
``eps ||M||``, as LAPACK's. Like ``eigvalsh``, only the lower triangle is read.

Certified route (the boundedness check needs only the smallest ``sigma_min`` and the largest
``sigma_max`` over the stack, and where they are): with the best exact values so far ``d1``,
``d2`` (positive definite samples), a sample is ruled out as the argmin when a Cholesky
factorization of ``M - s I`` succeeds with ``s = d1 + delta``, because then ``lambda_min(M) >=
s - gamma_{n+1} tr(M - s I) >= d1`` (Higham, Accuracy and Stability, Thm 10.3 with
``| |R^T| |R| |_2 <= tr(R^T R)``; ``delta = 2 (n + 2) u tr(M - d1 I)`` covers it and the
rounding of the shift); as the argmax when its Gershgorin bound is ``<= d2`` or a Cholesky of
``s I - M`` with ``s = d2 - delta`` succeeds. Such a row holds the bounds (``d1 <= `` its
``sigma_min``, its ``sigma_max <= d2``), every other row its exact values. Any non-finite
entry gives NaN (a failure, never a skipped sample).
"""

from __future__ import annotations

import numpy as np

from . import ENABLED, njit

_UNIT_ROUNDOFF = 2.0 ** -53

if ENABLED:
    _OPTIONS = dict(cache=True, nogil=True, error_model="numpy")

    @njit(**_OPTIONS)
    def _tridiagonalize(A, d, e, v, p):  # pragma: no cover - compiled
        """Householder reduction of the symmetric ``A`` (its lower triangle, overwritten) to the
        tridiagonal with diagonal ``d`` and off-diagonal ``e`` (LAPACK's dsytd2, unblocked)."""
        n = A.shape[0]
        for k in range(n - 2):
            x0 = A[k + 1, k]
            norm2 = 0.0
            for i in range(k + 1, n):
                norm2 += A[i, k] * A[i, k]
            if norm2 == 0.0:
                e[k] = 0.0
                continue
            alpha = -np.sqrt(norm2) if x0 > 0.0 else np.sqrt(norm2)    # alpha = -sign(x0) |x|
            v[k + 1] = x0 - alpha
            for i in range(k + 2, n):
                v[i] = A[i, k]
            tau = 1.0 / (norm2 - alpha * x0)                          # 2 / v^T v
            for i in range(k + 1, n):                                 # p = A22 v (lower triangle)
                p[i] = 0.0
            for i in range(k + 1, n):
                acc = A[i, i] * v[i]
                vi = v[i]
                for j in range(k + 1, i):
                    acc += A[i, j] * v[j]
                    p[j] += A[i, j] * vi
                p[i] += acc
            K = 0.0
            for i in range(k + 1, n):
                p[i] *= tau
                K += p[i] * v[i]
            K *= 0.5 * tau
            for i in range(k + 1, n):                                 # w = p - K v
                p[i] -= K * v[i]
            for i in range(k + 1, n):                                 # A22 -= v w^T + w v^T (lower)
                for j in range(k + 1, i + 1):
                    A[i, j] -= v[i] * p[j] + p[i] * v[j]
            e[k] = alpha
        for i in range(n):
            d[i] = A[i, i]
        if n >= 2:
            e[n - 2] = A[n - 1, n - 2]

    @njit(inline="always", **_OPTIONS)
    def _sturm(d, e2, x, pivmin):  # pragma: no cover - compiled
        """``(count, S)``: the number of eigenvalues ``<= x`` of the tridiagonal and ``S =
        d/dx log |det(T - x I)| = sum_i t_i' / t_i`` over the pivots ``t_i`` of ``T - x I``."""
        t = d[0] - x
        if abs(t) < pivmin:
            t = -pivmin
        dt = -1.0
        count = 1 if t <= 0.0 else 0
        r = 1.0 / t
        S = dt * r
        for i in range(1, d.shape[0]):
            dt = -1.0 + e2[i - 1] * dt * r * r
            t = d[i] - x - e2[i - 1] * r
            if abs(t) < pivmin:
                t = -pivmin
            if t <= 0.0:
                count += 1
            r = 1.0 / t
            S += dt * r
        return count, S

    @njit(**_OPTIONS)
    def _eigenvalue(d, e2, k, lo, hi, count_lo, count_hi, pivmin):  # pragma: no cover - compiled
        """The ``k``-th (0-based, ascending) eigenvalue of the tridiagonal in ``(lo, hi]``, where
        ``count_lo <= k < count_hi`` eigenvalues are ``<= lo``, ``<= hi``: bisection on Sturm counts
        (LAPACK's dstebz) until it is the only one in the bracket, then Newton steps on
        ``det(T - x I)`` kept inside the bracket (which every step's count narrows; a step that
        would leave it is a bisection step), to full precision."""
        x = 0.5 * (lo + hi)
        for _ in range(300):
            count, S = _sturm(d, e2, x, pivmin)
            if count > k:
                hi, count_hi = x, count
            else:
                lo, count_lo = x, count
            tol = 2.0 * _UNIT_ROUNDOFF * max(abs(lo), abs(hi)) + pivmin
            if hi - lo <= tol:
                break
            step = 0.5 * (lo + hi)
            if count_hi - count_lo == 1 and S != 0.0 and np.isfinite(S):
                newton = x - 1.0 / S
                if lo < newton < hi:
                    if abs(newton - x) <= tol:
                        return newton
                    step = newton
            if step == x:
                break
            x = step
        return 0.5 * (lo + hi)

    @njit(**_OPTIONS)
    def _outer_eigenvalue(d, e2, x, pivmin):  # pragma: no cover - compiled
        """The eigenvalue of the tridiagonal nearest to ``x``, a point outside its spectrum
        (below all eigenvalues or above all): Laguerre's iteration on ``det(x I - T)``, which for
        a polynomial with real roots moves monotonically from there to the nearest root and
        converges cubically to a simple one (a handful of passes of the pivot recurrence
        ``t_i = d_i - x - e_i^2 / t_{i-1}``, with its first two derivatives in ``x``)."""
        n = d.shape[0]
        for _ in range(100):
            t, dt, ddt = d[0] - x, -1.0, 0.0
            if t == 0.0:
                return x
            G, dG = dt / t, -(dt * dt) / (t * t)
            for i in range(1, n):
                r = 1.0 / t
                ddt, dt = e2[i - 1] * (ddt * t - 2.0 * dt * dt) * r * r * r, -1.0 + e2[i - 1] * dt * r * r
                t = d[i] - x - e2[i - 1] * r
                if abs(t) < pivmin:
                    t = -pivmin
                G += dt / t
                dG += (ddt * t - dt * dt) / (t * t)
            H = -dG                                   # sum 1 / (x - lambda_i)^2
            disc = max((n - 1) * (n * H - G * G), 0.0)
            root = np.sqrt(disc)
            denominator = G + root if G >= 0.0 else G - root
            if denominator == 0.0 or not np.isfinite(denominator):
                return x
            step = n / denominator
            x -= step
            if abs(step) <= 2.0 * _UNIT_ROUNDOFF * abs(x) + pivmin:
                return x
        return x

    @njit(**_OPTIONS)
    def _tridiagonal_of(M, A, d, e, e2, v, p):  # pragma: no cover - compiled
        """The tridiagonal (``d``, ``e``, ``e2 = e^2``) of the symmetric ``M`` (its lower triangle, as
        eigvalsh reads it, copied into ``A``) and its Gershgorin interval widened by the rounding:
        ``(finite, lo, hi, span, pivmin)``; ``finite`` False (nothing computed) when M is not."""
        n = M.shape[0]
        for i in range(n):
            for j in range(n):
                if not np.isfinite(M[i, j]):
                    return False, 0.0, 0.0, 0.0, 0.0
                A[i, j] = M[i, j] if i >= j else M[j, i]
        _tridiagonalize(A, d, e, v, p)
        lo, hi, emax = d[0], d[0], 0.0
        for i in range(n):                                        # Gershgorin interval of T
            r = (abs(e[i - 1]) if i > 0 else 0.0) + (abs(e[i]) if i < n - 1 else 0.0)
            lo = min(lo, d[i] - r)
            hi = max(hi, d[i] + r)
        for i in range(n - 1):
            e2[i] = e[i] * e[i]
            emax = max(emax, e2[i])
        pivmin = 1e-300 * max(1.0, emax)
        span = hi - lo
        return True, lo - 2.0 * _UNIT_ROUNDOFF * span - pivmin, hi + 2.0 * _UNIT_ROUNDOFF * span + pivmin, span, pivmin

    @njit(**_OPTIONS)
    def _exact(M, A, d, e, e2, v, p, out, row):  # pragma: no cover - compiled
        """``out[row] = (sigma_min, sigma_max)`` of the symmetric ``M``; NaN when not finite. Returns the
        number of eigenvalues ``<= 0`` of the tridiagonal (-1 when M is not finite)."""
        n = M.shape[0]
        finite, lo, hi, span, pivmin = _tridiagonal_of(M, A, d, e, e2, v, p)
        if not finite:
            out[row, 0] = out[row, 1] = np.nan
            return -1
        negative = _sturm(d, e2, 0.0, pivmin)[0]      # eigenvalues <= 0
        if negative == 0:                             # positive definite: 0 is below the spectrum
            first = _outer_eigenvalue(d, e2, 0.0, pivmin)
            last = _outer_eigenvalue(d, e2, hi, pivmin)
            nearest = first
        elif negative == n:                           # negative (semi)definite: 0 is above it
            first = _outer_eigenvalue(d, e2, lo, pivmin)
            last = _outer_eigenvalue(d, e2, 0.0, pivmin) if n > 1 else first
            nearest = abs(last)
        else:                                         # indefinite: the eigenvalues on both sides of 0
            first = _outer_eigenvalue(d, e2, lo, pivmin)
            last = _outer_eigenvalue(d, e2, hi, pivmin)
            below = _eigenvalue(d, e2, negative - 1, lo, 0.0, 0, negative, pivmin)
            above = _eigenvalue(d, e2, negative, 0.0, hi, negative, n, pivmin)
            nearest = min(abs(below), abs(above))
        out[row, 0] = nearest
        out[row, 1] = max(abs(first), abs(last))
        return negative

    @njit(**_OPTIONS)
    def extreme_pair(M, largest, x, want_vector):  # pragma: no cover - compiled
        """The smallest (or ``largest``) eigenvalue of the symmetric ``M``, signed, as :func:`_exact`
        finds it (Householder tridiagonal, Laguerre from the Gershgorin end); with ``want_vector`` a
        unit eigenvector in ``x`` by inverse iteration on ``M`` itself: three solves with the Cholesky
        factor of ``+-(M - sigma I)``, ``sigma`` just outside the spectrum (1e-10 of its width; retried
        further out when round-off makes the factorization fail). NaN when M is not finite or no
        factorization succeeds (the caller then takes LAPACK's route)."""
        n = M.shape[0]
        A = np.empty((n, n))
        d, e, e2, v, p = np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n)
        finite, lo, hi, span, pivmin = _tridiagonal_of(M, A, d, e, e2, v, p)
        if not finite:
            return np.nan
        lam = _outer_eigenvalue(d, e2, hi if largest else lo, pivmin)
        if not want_vector:
            return lam
        sign = -1.0 if largest else 1.0
        width = max(span, abs(lam), 1e-300)
        shift = 1e-10 * width
        for _ in range(8):
            sigma = lam + shift if largest else lam - shift
            if _cholesky_succeeds(M, sign, sigma, A):
                for i in range(n):
                    x[i] = 1.0 + 0.5 * np.sin(1.0 + 1.618 * i)     # a fixed start, in no eigenspace's complement
                for _ in range(3):
                    for i in range(n):                               # A A^T y = x: forward, then back
                        acc = x[i]
                        for k in range(i):
                            acc -= A[i, k] * x[k]
                        x[i] = acc / A[i, i]
                    for i in range(n - 1, -1, -1):
                        acc = x[i]
                        for k in range(i + 1, n):
                            acc -= A[k, i] * x[k]
                        x[i] = acc / A[i, i]
                    norm = 0.0
                    for i in range(n):
                        norm += x[i] * x[i]
                    norm = np.sqrt(norm)
                    if not (norm > 0.0 and np.isfinite(norm)):
                        return np.nan
                    for i in range(n):
                        x[i] /= norm
                return lam
            shift *= 100.0
        return np.nan

    @njit(fastmath={"reassoc", "contract"}, **_OPTIONS)
    def _cholesky_succeeds(M, sign, s, A):  # pragma: no cover - compiled
        """Whether the Cholesky factorization of ``sign (M - s I)`` completes (its factor in the lower
        triangle of ``A``; ``A`` may be ``M``). The inner products are free to be reordered and fused
        (``fastmath`` ``reassoc`` and ``contract`` only: NaN, inf and comparisons keep their IEEE
        meaning), so they vectorize (about twice as fast at nv 38). The certified route's test stays
        a certificate: Higham's Thm 10.3 bounds Cholesky's backward error through the inner
        products' ``gamma_k``, which holds for any order of summation and with fused multiply-adds,
        so the module docstring's ``delta`` covers it unchanged."""
        n = M.shape[0]
        for j in range(n):
            acc = sign * (M[j, j] - s)
            for k in range(j):
                acc -= A[j, k] * A[j, k]
            if not acc > 0.0:
                return False
            r = np.sqrt(acc)
            A[j, j] = r
            for i in range(j + 1, n):
                acc = sign * M[i, j]
                for k in range(j):
                    acc -= A[i, k] * A[j, k]
                A[i, j] = acc / r
        return True

    @njit(**_OPTIONS)
    def stack_extremes(Ms, certified, out):  # pragma: no cover - compiled
        """``out[k] = (sigma_min, sigma_max)`` of each ``Ms[k]``: exact, or (``certified``) exact at
        the extremes of the stack and certified bounds elsewhere (module docstring). Returns
        the number of exact evaluations."""
        return stack_extremes_keeping(Ms, 1 if certified else 0, True, out)

    @njit(inline="always", **_OPTIONS)
    def _insert(best, count, x, ascending):  # pragma: no cover - compiled
        """Insert ``x`` into the sorted ``best[:count]`` (ascending or descending), keeping at most
        ``len(best)`` entries; the new count."""
        size = best.shape[0]
        i = min(count, size - 1)
        if count < size:
            count += 1
        while i > 0 and ((x < best[i - 1]) if ascending else (x > best[i - 1])):
            best[i] = best[i - 1]
            i -= 1
        best[i] = x
        return count

    @njit(**_OPTIONS)
    def stack_extremes_keeping(Ms, keep, high, out):  # pragma: no cover - compiled
        """:func:`stack_extremes` with the ``keep`` smallest ``sigma_min`` and the ``keep`` largest
        ``sigma_max`` of the stack exact (``keep`` 0: every row exact; 1: the certified route): a row
        is ruled out (bounds, not values) when it can be neither among the ``keep`` smallest
        ``sigma_min`` nor among the ``keep`` largest ``sigma_max`` seen so far, with the ``keep``-th of
        them as ``d1``, ``d2`` of the certificates (module docstring). A ruled-out row holds those
        (``d1 <=`` its ``sigma_min``, its ``sigma_max <= d2``), and they never undercut the exact rows'
        ranks: every row whose value is among the ``keep`` best of the stack is exact, and a ruled-out
        row's bound equals an exact row's value only when that row came before it. With a third
        column, ``out[k, 2]`` is 1.0 where ``Ms[k]`` is shown positive definite (a ruled-out row: the
        Cholesky factorization at ``d1 > 0``; an exact row: no eigenvalue ``<= 0`` by the Sturm count of
        its tridiagonal), else 0.0. ``high`` False: only ``sigma_min`` is wanted, a row is ruled out by
        its ``sigma_min`` alone and holds NaN as ``sigma_max`` (exact rows hold it). Returns the number
        of exact evaluations."""
        count, n = Ms.shape[0], Ms.shape[1]
        A = np.empty((n, n))
        d, e, e2, v, p = np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n)
        size = max(keep, 1)
        lows, highs = np.empty(size), np.empty(size)
        flags = out.shape[1] > 2
        n_low, n_high = 0, 0
        exact = 0
        d1, d2 = np.inf, 0.0
        for k in range(count):
            M = Ms[k]
            if keep > 0 and 0.0 < d1 < np.inf:
                trace = 0.0
                gersh = -np.inf
                for i in range(n):
                    trace += M[i, i]
                    row = 0.0
                    for j in range(n):
                        row += abs(M[i, j] if i >= j else M[j, i])
                    gersh = max(gersh, row)                    # >= M_ii + sum_j!=i |M_ij| (M_ii > 0)
                delta = 2.0 * (n + 2) * _UNIT_ROUNDOFF * abs(trace - n * d1)
                if np.isfinite(trace) and _cholesky_succeeds(M, 1.0, d1 + delta, A):
                    out[k, 0] = d1                             # lambda_min(M) >= d1 > 0
                    if flags:
                        out[k, 2] = 1.0
                    if not high:
                        out[k, 1] = np.nan
                        continue
                    if gersh * (1.0 + 2.0 * (n + 2) * _UNIT_ROUNDOFF) <= d2:
                        out[k, 1] = d2
                        continue
                    delta = 2.0 * (n + 2) * _UNIT_ROUNDOFF * abs(n * d2 - trace)
                    if _cholesky_succeeds(M, -1.0, d2 - delta, A):
                        out[k, 1] = d2                         # lambda_max(M) <= d2
                        continue
            negative = _exact(M, A, d, e, e2, v, p, out, k)
            if flags:
                out[k, 2] = 1.0 if negative == 0 else 0.0
            exact += 1
            if out[k, 0] > 0.0 and out[k, 0] < d1:            # NaN compares False: never a reference
                n_low = _insert(lows, n_low, out[k, 0], True)
                if n_low == size:
                    d1 = lows[size - 1]
            if out[k, 1] > d2:
                n_high = _insert(highs, n_high, out[k, 1], False)
                if n_high == size:
                    d2 = highs[size - 1]
        return exact

    @njit(**_OPTIONS)
    def scaled_minima(Ms, floors, out):  # pragma: no cover - compiled
        """The smallest eigenvalue of each Jacobi-scaled ``D^-1/2 M D^-1/2`` of a finite stack, without
        forming the scaled stack: ``out[k, 0]`` that eigenvalue (exact at the stack's smallest, the
        smallest so far as a certified lower bound elsewhere: the route of
        ``stack_extremes_keeping(S, 1, False, ...)`` on the scaled stack, row by row),
        ``out[k, 1]`` 1.0 where the scaled matrix is shown positive definite, ``out[k, 2]`` 1.0 where a
        diagonal entry is at or below its floor (no inertia: ``out[k, 0]`` is 0 and the row takes no
        part). The scaled entries are ``(M_ij s_i) s_j``, ``s_i = 1 / sqrt(M_ii)``, rounded as
        ``structure.jacobi_scaled`` rounds them (the same numbers as that route's)."""
        count, n = Ms.shape[0], Ms.shape[1]
        S, A = np.empty((n, n)), np.empty((n, n))
        s = np.empty(n)
        d, e, e2, v, p = np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n)
        row = np.empty((1, 2))
        d1 = np.inf
        for k in range(count):
            M = Ms[k]
            zero = False
            for i in range(n):
                if not M[i, i] > floors[i]:
                    zero = True
                    break
                s[i] = 1.0 / np.sqrt(M[i, i])
            out[k, 2] = 1.0 if zero else 0.0
            if zero:
                out[k, 0], out[k, 1] = 0.0, 1.0
                continue
            for i in range(n):
                for j in range(n):
                    S[i, j] = (M[i, j] * s[i]) * s[j]
            if 0.0 < d1 < np.inf:
                trace = 0.0
                for i in range(n):
                    trace += S[i, i]
                delta = 2.0 * (n + 2) * _UNIT_ROUNDOFF * abs(trace - n * d1)
                if np.isfinite(trace) and _cholesky_succeeds(S, 1.0, d1 + delta, A):
                    out[k, 0], out[k, 1] = d1, 1.0            # lambda_min(S) >= d1 > 0
                    continue
            negative = _exact(S, A, d, e, e2, v, p, row, 0)
            out[k, 0] = row[0, 0]
            out[k, 1] = 1.0 if negative == 0 else 0.0
            if out[k, 0] > 0.0 and out[k, 0] < d1:            # NaN compares False: never a reference
                d1 = out[k, 0]
