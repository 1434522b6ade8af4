"""Rigorous bounds of the extreme eigenvalues of M over a box, from its second-order enclosure.

Input: a :class:`~vmpin.certification.taylor.Form`
``M(delta) in M0 + sum_k M_k delta_k + sum_kl H_kl delta_k delta_l + [-E, E]`` (``|delta_k| <= r_k``) of a
symmetric matrix, per box of a batch. Output (:class:`BoxBounds`), per box:

- ``lower_min <= lambda_min(M(q))`` and ``lambda_max(M(q)) <= upper_max`` for *every* q of the box;
- at one vertex of the box (an actual configuration), ``lambda_min <= point_min`` and
  ``lambda_max >= point_max``: what the certificate's ``d1_upper`` and ``d2_lower`` are made of.

The argument, step by step (no step trusts a floating-point eigenvalue):

0. **The quadratic part as an interval** (:func:`quadratic_spread`): ``sum_kl H_kl delta_k delta_l`` lies
   within ``T`` of ``sum_k H_kk r_k^2 / 2`` (``T = sum_k |H_kk| r_k^2 / 2 + sum_{k != l} |H_kl| r_k r_l``),
   so ``M(delta) in A(delta) + Y + [-E, E]`` with ``A(delta) = M0 + sum_k H_kk r_k^2 / 2 + sum_k M_k delta_k``
   and ``|Y| <= T``, ``Y`` ranging over a set that does not depend on ``delta``. ``T`` is the exact second
   derivative times ``r^2`` (the forms keep it; cancellations such as a vehicle's constant mass block
   included) and ``E`` is ``O(r^3)``; ``T + E`` is called ``E`` below.
0b. **The quadratic part in each vertex's eigenbasis** (:func:`basis_spread`). ``Y`` ranges over a fixed
   set, so at each vertex any enclosure of it may be used: besides ``|W|^T T |W|`` (``T`` carried
   through the absolute values of that vertex's eigenvectors ``W``), ``|W^T Y W|`` is bounded by
   ``sum_k |W^T H_kk W| r_k^2 / 2 + sum_{k<l} |W^T (H_kl + H_lk) W| r_k r_l``, which keeps the signs
   inside each projected curvature matrix (a light mode's projection of the vehicle rows' curvature
   largely cancels); the smaller of the two, entry by entry, is taken. Only ``E`` (the degree-three
   remainder and the round-off) stays elementwise.
1. **Vertices.** For every ``delta`` of the box, ``M(delta)`` lies in the set ``{X : |X - A(delta)| <= E}``.
   The smallest ``lambda_min`` over that set,
   ``phi(delta) = min_x (x^T A(delta) x - |x|^T E |x|)`` (unit ``x``, Rayleigh), is a minimum of affine
   functions of ``delta``: concave, so its minimum over the box is at one of the ``2^d`` vertices
   (and the largest ``lambda_max``, convex, has its maximum at one). Exact for the affine part: the
   only slack is ``E``, ``O(r^2)`` with the exact curvature as its leading term, so the bounds converge
   quadratically as the boxes shrink. The vertex matrices ``A_v`` are computed in floating point;
   their round-off (``gamma_{d+2} (|A_0| + sum_k |M_k| r_k)``) is added to ``E``.
2. **One vertex** (:func:`set_bounds`): ``W`` the eigenvectors LAPACK returns for ``A_v`` (any matrix;
   nothing is assumed of it), ``eta >= ||W^T W - I||_2`` (the Gram matrix's round-off bounded);
   Ostrowski's theorem (Horn & Johnson, *Matrix Analysis*, 2nd ed., Thm. 4.5.9) gives
   ``lambda_k(W^T X W) = theta_k lambda_k(X)``, ``theta_k in [1 - eta, 1 + eta]``. ``S = W^T X W`` is
   within ``R`` of ``diag(D)`` (``D`` the computed diagonal of ``W^T A_v W``; ``R`` its off-diagonal,
   the products' round-off and ``|W|^T E |W|``, made symmetric by ``max(R, R^T)``), and the comparison
   matrix ``diag(D) - R`` bounds ``lambda_min(S)`` from below to second order in the couplings
   (:func:`_comparison`): a heavy vehicle's large remainders barely move a light link's eigenvalue,
   where Weyl's ``- rho(E)`` would swamp it. Weyl's bound ``min D - rho(R)`` is taken too (the larger
   counts); ``lambda_min(S) <= S_ii`` (Rayleigh) gives the other side.

Floating point: the products' round-off by ``gamma_n`` (``taylor.gamma``), every computed bound
passed through ``taylor.up``/``taylor.down`` (``taylor``'s module docstring says why that suffices).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from .taylor import Form, U, down, gamma, up

#: Power iterations towards the Perron vector before Collatz-Wielandt's bound.
POWER_STEPS = 6
#: Boxes of more coordinates than this are not enumerated by vertex (2^d matrices per box).
MAX_VERTEX_DIMENSION = 10


@dataclass
class BoxBounds:
    """Per box of a batch (arrays of shape ``(B,)``; ``vertex``: ``(B, d)`` signs)."""

    lower_min: np.ndarray        #: <= lambda_min(M(q)) for every q of the box
    upper_max: np.ndarray        #: >= lambda_max(M(q)) for every q of the box
    point_min: np.ndarray        #: >= lambda_min(M(q)) at q = centre + point_min_vertex * r
    point_max: np.ndarray        #: <= lambda_max(M(q)) at q = centre + point_max_vertex * r
    point_min_vertex: np.ndarray
    point_max_vertex: np.ndarray


def perron_bound(R: np.ndarray) -> np.ndarray:
    """An upper bound of the spectral radius of each non-negative matrix of ``R`` ``(B, n, n)``: the
    smaller of Collatz-Wielandt's ``max_i (R x)_i / x_i`` (``x`` after a few power iterations,
    floored positive: any positive ``x`` gives an upper bound) and the Frobenius norm."""
    n = R.shape[-1]
    x = np.ones(R.shape[:-1])
    for _ in range(POWER_STEPS):
        x = np.einsum("bij,bj->bi", R, x)
        top = np.max(x, axis=-1, keepdims=True)
        x = np.where(top > 0, x / np.where(top > 0, top, 1.0), 1.0)
        x = np.maximum(x, 1e-6)
    Rx = up(np.einsum("bij,bj->bi", R, x) * (1 + gamma(n)))
    collatz = up(np.max(Rx / x, axis=-1))
    frobenius = up(np.sqrt(up(np.sum(R * R, axis=(-2, -1)) * (1 + gamma(n * n)))))
    return np.minimum(collatz, frobenius)


def set_bounds(A: np.ndarray, E: np.ndarray, W: np.ndarray | None = None,
               basis_spread: np.ndarray | None = None, need_min: np.ndarray | None = None,
               need_max: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(lower_min, upper_min, lower_max, upper_max)``: ``lower_min <= lambda_min(X) <= upper_min`` and
    ``lower_max <= lambda_max(X) <= upper_max`` for every symmetric ``X = A + Y + Z`` with ``|Z| <= E``
    and ``|W^T Y W| <= basis_spread`` elementwise (``A`` ``(N, n, n)`` symmetric floating-point matrices,
    exact as stored; ``E >= 0`` symmetric; ``W``: LAPACK's eigenvectors of ``A``, computed here when not
    given; ``basis_spread``: a symmetric bound in that basis, or None for ``Y = 0``).
    Steps 2 and 3 of the module docstring. ``need_min``/``need_max`` (boolean ``(N,)``, None: all):
    where False, ``lower_min`` is ``-inf`` (``upper_max`` ``+inf``), trivially valid, and its comparison
    matrix is not formed (the search no longer needs that side of those boxes)."""
    n = A.shape[-1]
    if W is None:
        _, W = np.linalg.eigh(A)
    Wt = np.swapaxes(W, -1, -2)
    absW, absWt = np.abs(W), np.abs(Wt)
    P = A @ W
    B = Wt @ P
    # S = W^T X W = B + (W^T A W - B) + W^T Y W + W^T Z W; |W^T A W - B| <= gamma_n |Wt| (|fl(A W)| + |A| |W|)
    err = up(gamma(n) * (absWt @ (np.abs(P) + np.abs(A) @ absW)))
    spread = up((absWt @ E @ absW) * (1 + gamma(2 * n)))
    if basis_spread is not None:
        spread = up(spread + basis_spread)
    D = np.diagonal(B, axis1=-2, axis2=-1).copy()
    idx = np.arange(n)
    off = np.abs(B)
    off[:, idx, idx] = 0.0
    R = up(off + err + spread)                    # |S - diag(D)| <= R, elementwise (diagonal included)
    R = _symmetric_bound(R)     # S - diag(D) is symmetric: max(R, R^T) bounds it too, and the comparison needs it so
    G = Wt @ W
    eta = perron_bound(up(np.abs(G - np.eye(n)) + gamma(n) * (absWt @ absW)))   # G_ii - 1 exact (Sterbenz)
    rho = perron_bound(R)
    Rii = R[:, idx, idx]
    size = np.max(np.abs(D), axis=-1) + rho
    lower_min = np.full(len(D), -np.inf)
    upper_max = np.full(len(D), np.inf)
    rows = np.arange(len(D)) if need_min is None else np.flatnonzero(need_min)
    if len(rows):
        lower_min[rows] = np.maximum(_comparison(D[rows], R[rows]),
                                     down(np.min(D[rows], axis=-1) - rho[rows], size[rows]))
    rows = np.arange(len(D)) if need_max is None else np.flatnonzero(need_max)
    if len(rows):
        upper_max[rows] = -np.maximum(_comparison(-D[rows], R[rows]),
                                      down(np.min(-D[rows], axis=-1) - rho[rows], size[rows]))
    upper_min = np.min(D + Rii, axis=-1)          # lambda_min(S) <= S_ii <= D_i + R_ii (Rayleigh)
    lower_max = np.max(D - Rii, axis=-1)
    upper_min = upper_min + up(4 * U * np.abs(upper_min))
    lower_max = down(lower_max, np.max(np.abs(D) + Rii, axis=-1))
    upper_max = upper_max + up(4 * U * np.abs(upper_max))
    wide = ~(eta < 0.5)                # LAPACK's vectors far from orthonormal, or not finite: no bound
    inf = np.inf
    return (np.where(wide, -inf, _divide(lower_min, eta, lower=True)),
            np.where(wide, inf, _divide(upper_min, eta, lower=False)),
            np.where(wide, -inf, _divide(lower_max, eta, lower=True)),
            np.where(wide, inf, _divide(upper_max, eta, lower=False)))


def _comparison(D: np.ndarray, R: np.ndarray) -> np.ndarray:
    """A lower bound of ``lambda_min(S)`` for every symmetric ``S`` with ``|S - diag(D)| <= R``.

    For a unit ``x``, ``x^T S x >= |x|^T C |x|`` with ``C = diag(D) - R`` (Ostrowski's comparison matrix,
    Horn & Johnson, *Topics in Matrix Analysis*, Sec. 2.5), so ``lambda_min(S) >= lambda_min(C)``; ``C``
    is a Z-matrix, so for any positive ``z``, ``lambda_min(C) >= min_i (C z)_i / z_i`` (Collatz-Wielandt
    for the non-negative ``sI - C``). ``z`` approximates C's lowest eigenvector (:func:`_lowest_vector`):
    nothing is assumed of it for the bound to hold, only for it to be tight. Near a simple lowest eigenvalue
    this is ``D_i - R_ii - sum_j R_ij^2 / (D_j - D_i) + ...``: the couplings count squared, so a heavy
    vehicle's large entries barely move a light link's eigenvalue (unlike Weyl's ``- rho(R)``)."""
    finite = np.all(np.isfinite(R), axis=(-2, -1)) & np.all(np.isfinite(D), axis=-1)
    n = D.shape[-1]
    Rs = np.where(finite[:, None, None], R, 0.0)
    Ds = np.where(finite[:, None], D, 0.0)

    def collatz(Dz: np.ndarray, Rz: np.ndarray, z: np.ndarray) -> np.ndarray:
        coupling = up(np.einsum("bij,bj->bi", Rz, z) * (1 + gamma(n)))     # (R z)_i, includes R_ii z_i
        ratio = up(coupling / z)
        return np.min(down(Dz - ratio, np.abs(Dz) + ratio), axis=-1)

    bound = collatz(Ds, Rs, _lowest_vector(Ds, Rs))
    # where the fixed point missed (its bound more than 1e-3 below min_i D_i - R_ii, which the exact
    # lambda_min(C) is within second order of), LAPACK's vector of C on those matrices only
    target = np.min(Ds - np.diagonal(Rs, axis1=-2, axis2=-1), axis=-1)
    poor = np.flatnonzero(bound < target - 1e-3 * np.abs(target))
    if len(poor):
        bound[poor] = np.maximum(bound[poor], collatz(Ds[poor], Rs[poor], _eigenvector(Ds[poor], Rs[poor])))
    return np.where(finite, bound, -np.inf)


def _eigenvector(D: np.ndarray, R: np.ndarray, steps: int = 2) -> np.ndarray:
    """A positive approximation of the lowest eigenvector of ``diag(D) - R`` from LAPACK (its absolute
    values: a Z-matrix's lowest eigenvector can be taken non-negative), refined by ``steps`` of the
    fixed point of :func:`_lowest_vector` on the entries much smaller than the largest (LAPACK gets
    those only to ``u`` absolutely, and their ratio ``(R z)_j / z_j`` needs them to a few digits).
    Where couplings chain through several modes (a heavy vehicle's) the fixed point from ``e_i``
    alone can diverge when this one holds (bluerov2_heavy_arm4 at radius 0.2: -0.38 against
    4.98e-5). Any positive vector gives a valid bound."""
    batch, n = D.shape
    C = np.zeros_like(R)
    idx = np.arange(n)
    C -= R
    C[:, idx, idx] += D
    w, V = np.linalg.eigh(C)
    z = np.abs(V[:, :, 0])
    top = np.max(z, axis=-1, keepdims=True)
    z = z / np.where(top > 0, top, 1.0)
    for _ in range(steps):
        Rz = np.einsum("bij,bj->bi", R, z)
        mu = w[:, :1]
        split = D - mu
        usable = (split > 2.0 * np.diagonal(R, axis1=-2, axis2=-1) + 1e-300) & (z < 1e-3)
        z = np.where(usable, Rz / np.where(usable, split, 1.0), z)
    return np.maximum(z, 1e-12)


def _lowest_vector(D: np.ndarray, R: np.ndarray, steps: int = 12) -> np.ndarray:
    """A positive approximation of the lowest eigenvector of ``diag(D) - R`` (``R >= 0``), nearly
    diagonal: from ``e_i`` (``i`` the smallest ``D_i``), a few fixed-point steps of
    ``z_j = (R z)_j / (D_j - mu)`` (``j != i``; ``mu`` the current Rayleigh quotient), which is the
    eigenvector equation; entries whose ``D_j - mu`` is not clearly positive (a cluster) get 1.
    Floored at ``1e-12``: any positive vector gives a valid bound (:func:`_comparison`). Twelve
    steps, not three: row j's ratio ``(R z)_j / z_j`` is ``D_j - mu`` only at the fixed point, and a
    heavy mode's ``D_j`` (a 21 kg vehicle direction on bluerov2_heavy_arm4) turns a 1e-5 relative
    miss into 2e-4, four times the light wrist's ``lambda_min``; with twelve the bound of a box of
    radius 0.02 rad there is within 0.2 % of the sampled minimum (it was -0.006 with three)."""
    batch, n = D.shape
    rows = np.arange(batch)
    i = np.argmin(D, axis=-1)
    z = np.zeros((batch, n))
    z[rows, i] = 1.0
    Rs = np.where(np.isfinite(R), R, 0.0)
    Ds = np.where(np.isfinite(D), D, 0.0)
    for _ in range(steps):
        Rz = np.einsum("bij,bj->bi", Rs, z)
        mu = Ds[rows, i] - Rz[rows, i] / z[rows, i]
        split = Ds - mu[:, None]
        usable = split > 2.0 * np.diagonal(Rs, axis1=-2, axis2=-1) + 1e-300
        z = np.where(usable, Rz / np.where(usable, split, 1.0), 1.0)
        z[rows, i] = 1.0
    return np.maximum(z, 1e-12)


def box_bounds(M: Form, need_min: np.ndarray | None = None, need_max: np.ndarray | None = None) -> BoxBounds:
    """:class:`BoxBounds` of the symmetric matrices enclosed by ``M`` over each box of its batch.

    ``phi(delta) = min { lambda_min(A(delta) + Y + Z) : Y in Q, |Z| <= E }`` (``Q`` the set the quadratic
    part minus its midpoint ranges over, a set that does not depend on ``delta``) is a minimum of
    ``x^T (A(delta) + Y + Z) x`` over unit ``x``, ``Y`` and ``Z``: of affine functions of ``delta``, so
    concave, and its minimum over the box is at a vertex, where :func:`set_bounds` bounds it from
    below; likewise the maximum of the convex ``max { lambda_max }``. At each vertex ``Y`` is bounded
    in the basis of that vertex's eigenvectors ``W`` (step 0b of the module docstring,
    :func:`basis_spread`): the set ``Q`` is fixed, only its enclosure is chosen per vertex, which is
    all the argument needs. The vertex bounds of the other sides hold at that vertex's configuration,
    which lies in the box. ``need_min``/``need_max`` (boolean ``(B,)``): the boxes whose ``lower_min``
    (``upper_max``) is wanted; the others get ``-inf`` (``+inf``), valid and not computed
    (:func:`set_bounds`)."""
    batch, d = M.r.shape
    n = M.shape[-1]
    if d > MAX_VERTEX_DIMENSION:
        raise ValueError(f"{d} box coordinates: vertex enumeration covers at most {MAX_VERTEX_DIMENSION}")
    signs = np.array(list(itertools.product((-1.0, 1.0), repeat=d)), dtype=float).reshape(2 ** d, d)   # (V, d)
    if not np.any(M.r):
        signs = signs[:1] * 0.0                                   # points: the one vertex is the centre
    V = len(signs)
    centre, spread, shift_rounding = quadratic_spread(M)
    steps = signs[None] * M.r[:, None, :]                         # (B, V, d), exact (sign changes)
    A = centre[:, None] + np.einsum("bvk,bkij->bvij", steps, M.g)
    A = 0.5 * (A + np.swapaxes(A, -1, -2))                        # exact M is symmetric; halving exact
    # |fl(A_v) - A(delta_v)| at every vertex; the larger of each pair (i, j), (j, i) bounds the average's
    rounding = _symmetric_bound(up(gamma(d + 2) * (np.abs(centre) + M.lin())))
    E = up(rounding + _symmetric_bound(up(M.e + shift_rounding)))
    E = np.broadcast_to(E[:, None], A.shape).reshape(-1, n, n)
    A = A.reshape(-1, n, n)
    _, W = np.linalg.eigh(A)
    # the quadratic part's spread in each vertex's eigenbasis: the elementwise T carried through |W|,
    # or the curvature projected on W, whichever is smaller entry by entry (both bound the same entries)
    absW = np.abs(W)
    T = np.broadcast_to(_symmetric_bound(spread)[:, None], (batch, V, n, n)).reshape(-1, n, n)
    carried = up((np.swapaxes(absW, -1, -2) @ T @ absW) * (1 + gamma(2 * n)))
    Y = np.minimum(carried, basis_spread(M, W.reshape(batch, V, n, n)).reshape(-1, n, n))
    per_vertex = (lambda m: None if m is None else np.repeat(np.asarray(m, dtype=bool), V))
    lo_min, hi_min, lo_max, hi_max = (x.reshape(batch, V) for x in set_bounds(A, E, W, Y, per_vertex(need_min),
                                                                              per_vertex(need_max)))
    i, j = np.argmin(hi_min, axis=1), np.argmax(lo_max, axis=1)
    rows = np.arange(batch)
    return BoxBounds(np.min(lo_min, axis=1), np.max(hi_max, axis=1), hi_min[rows, i], lo_max[rows, j],
                     signs[i], signs[j])


#: Elements (boxes x vertices x coordinate pairs x n x n) of one chunk of :func:`basis_spread`'s products.
CHUNK_ELEMENTS = 2 ** 22


def basis_spread(M: Form, W: np.ndarray) -> np.ndarray:
    """``(B, V, n, n)``: for each box and vertex, an elementwise bound of ``|W^T (Q(delta) - Q_0) W|``
    over the box, ``Q(delta) = sum_kl H_kl delta_k delta_l`` (made symmetric, ``Hs = (H + H^T) / 2``:
    the exact M is symmetric, so the average of the two triangles' forms encloses it),
    ``Q_0 = sum_k Hs_kk r_k^2 / 2`` (the midpoint :func:`quadratic_spread` moved into the centre) and
    ``W`` ``(B, V, n, n)`` any matrices (each vertex's eigenvectors):

        W^T (Q - Q_0) W = sum_k (W^T Hs_kk W) (delta_k^2 - r_k^2 / 2) + sum_{k<l} (W^T (Hs_kl + Hs_lk) W) delta_k delta_l

    with ``|delta_k^2 - r_k^2 / 2| <= r_k^2 / 2`` and ``|delta_k delta_l| <= r_k r_l``. Unlike ``|W|^T T |W|``
    this keeps the signs inside each ``W^T H W``: a light mode's projection of a heavy vehicle's
    curvature cancels where its absolute values add. Round-off: ``Hs`` and the pair sums are within
    ``2u`` of their terms, the products ``W^T P W`` (dot products of ``2n`` terms) within
    ``gamma_{2n}`` of ``|W|^T |P| |W|``: in all at most ``gamma_{2n+4} |W|^T (sum_kl |H_kl| r_k r_l) |W|``
    (``(i, j)`` and ``(j, i)`` taken at their larger), added."""
    batch, d = M.r.shape
    n = M.shape[-1]
    V = W.shape[1]
    if d == 0:
        return np.zeros((batch, V, n, n))                         # no coordinates: no quadratic part
    h = 0.5 * (M.h + np.swapaxes(M.h, -1, -2))                    # (B, d, d, n, n)
    pairs = [(k, k) for k in range(d)] + [(k, l) for k in range(d) for l in range(k + 1, d)]
    H = np.stack([h[:, k, k] if k == l else h[:, k, l] + h[:, l, k] for k, l in pairs], axis=1)   # (B, P, n, n)
    r = M.r
    weight = np.stack([0.5 * r[:, k] * r[:, k] if k == l else r[:, k] * r[:, l] for k, l in pairs], axis=1)
    quad = _symmetric_bound(M.quad())                             # sum_kl |H_kl| r_k r_l, elementwise
    absW = np.abs(W)
    Wt = np.swapaxes(W, -1, -2)
    out = np.empty((batch, V, n, n))
    P = len(pairs)
    Hcat = np.ascontiguousarray(np.swapaxes(H, 1, 2)).reshape(batch, 1, n, P * n)   # [H_1 ... H_P] side by side
    step = max(1, CHUNK_ELEMENTS // max(1, V * P * n * n))
    for b0 in range(0, batch, step):
        sl = slice(b0, b0 + step)
        b = len(range(*sl.indices(batch)))
        # W^T [H_1 ... H_P] (one product per vertex), then the P blocks stacked, times W (one more):
        # the same dot products as W^T H_p W one by one, in two larger matrix products
        left = (Wt[sl] @ Hcat[sl]).reshape(b, V, n, P, n)
        stacked = np.ascontiguousarray(np.moveaxis(left, 3, 2)).reshape(b, V, P * n, n)
        projected = np.abs(stacked @ W[sl]).reshape(b, V, P, n * n)      # |W^T H_p W|
        out[sl] = (weight[sl, None, None, :] @ projected).reshape(b, V, n, n)
    rounding = gamma(2 * n + 4) * (np.swapaxes(absW, -1, -2) @ quad[:, None] @ absW) * (1 + gamma(2 * n))
    return up(out + rounding)


def quadratic_spread(M: Form) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(centre, spread, rounding)``: over the box, ``|sum_kl H_kl delta_k delta_l - (centre - c)| <=
    spread + rounding``.

    The quadratic part joins the remainder as an interval, so that what is left is affine in
    ``delta`` (step 1's concavity). Its square terms ``h_kk delta_k^2`` range over ``h_kk [0, r_k^2]``:
    their midpoint ``h_kk r_k^2 / 2`` moves into the centre and ``|h_kk| r_k^2 / 2`` into the spread
    (half of ``|h_kk| r_k^2``); the cross terms ``h_kl delta_k delta_l`` (``k != l``) count
    ``|h_kl| r_k r_l``. ``rounding``: the centre's round-off (``d + 2`` roundings per element), which
    :func:`basis_spread`'s alternative to ``spread`` does not cover."""
    d = M.r.shape[1]
    tail = (1,) * len(M.shape)
    half = (0.5 * M.r * M.r).reshape(M.r.shape + tail)             # r_k^2 / 2, within 2u
    diagonal = np.diagonal(M.h, axis1=1, axis2=2)                  # (B, *shape, d)
    diagonal = np.moveaxis(diagonal, -1, 1)                        # (B, d, *shape)
    shift = np.sum(diagonal * half, axis=1)
    centre = M.c + shift
    square = np.sum(np.abs(diagonal) * half, axis=1)
    off = ~np.eye(d, dtype=bool)
    rr = (M.r[:, :, None] * M.r[:, None, :]).reshape((M.r.shape[0], d, d) + tail)
    cross = up(np.sum(np.abs(M.h) * rr * off.reshape((1, d, d) + tail), axis=(1, 2)))
    # the centre's error (shift: d products and sums; the sum with c) and the computed square's
    rounding = up(gamma(d + 4) * (np.abs(M.c) + 2.0 * square + np.abs(centre)))
    return centre, up(square + cross), rounding


def _symmetric_bound(E: np.ndarray) -> np.ndarray:
    """``max(E, E^T)``: bounds both triangles of a symmetric matrix's error."""
    return np.maximum(E, np.swapaxes(E, -1, -2))


def _divide(x: np.ndarray, eta: np.ndarray, *, lower: bool) -> np.ndarray:
    """A bound of ``lambda(A) = lambda(B) / theta``, ``theta in [1 - eta, 1 + eta]``, from a bound ``x``
    of ``lambda(B)``: a lower bound stays one (a positive one divided by ``1 + eta``, a negative one by
    ``1 - eta``), an upper bound likewise the other way round."""
    big = up(1.0 + eta)
    small = down(1.0 - eta, 1.0)
    if lower:
        y = np.where(x >= 0, x / big, x / small)
        return down(y, np.abs(y))
    y = np.where(x >= 0, x / small, x / big)
    return y + up(4 * U * np.abs(y))
