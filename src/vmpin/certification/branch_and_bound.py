"""Branch and bound on the joint box: bounds of inf lambda_min(M) and sup lambda_max(M).

The box (``InertiaEnclosure.coordinates``) is cut into sub-boxes; each gets rigorous bounds
(``eigen_bounds.box_bounds``: ``lower_min`` below every ``lambda_min`` in it, ``upper_max`` above
every ``lambda_max``) and each actual configuration evaluated gets the other sides
(``lambda_min(M(q)) <= point_min``, so ``inf lambda_min <= point_min``). At every moment

    d1_lower = min over the sub-boxes (kept or discarded) of lower_min  <=  inf lambda_min  <=  d1_upper
    d2_lower  <=  sup lambda_max  <=  d2_upper = max over the sub-boxes of upper_max

because the sub-boxes cover the box (a split box's children cover it: their radii are rounded
up, :func:`_split`) and the ``d*_upper``/``d*_lower`` ends are values at configurations
inside the joint limits. A sub-box is discarded for d1 once its ``lower_min`` is within the gap
of ``d1_upper`` (it cannot hold a point that would widen the gap; its bound stays in ``d1_lower``),
likewise for d2; the search ends when no sub-box is left (both gaps reached) or at the time limit
(the bounds reached are still valid). Best first: each round splits the sub-boxes with the
lowest ``lower_min`` and the highest ``upper_max``, halving two coordinates of each
(:func:`_split`: four children; with the first-order enclosure dip_arm took 1,105 boxes to 10 % this
way, 2,805 halving one): the two widest while the box is wider than :data:`WIDE`, then the two whose
Taylor terms are largest relative to M's diagonal (:func:`_scores`); a coordinate M barely depends on
is split last (:func:`_relevance`). Each round's boxes may be shared between processes
(:class:`_Workers`): what is computed does not change, only where.
"""

from __future__ import annotations

import multiprocessing
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from ..search.sampling import latin_hypercube
from ..structure import SINGULAR_TOL, scaled_min_eigenvalue
from .taylor import U, up
from .eigen_bounds import BoxBounds, box_bounds
from .enclosure import InertiaEnclosure

#: Sub-boxes split per round on each side (d1, d2): the batch the enclosure is computed for.
SPLITS_PER_ROUND = 64
#: Coordinates halved at once per split (2^SPLIT_WAYS children): fewer boxes evaluated above the
#: leaves than halving one (a binary tree evaluates about as many inner boxes as leaves).
SPLIT_WAYS = 2
#: Configurations evaluated before the first split (stratified, Latin hypercube): first incumbents.
SEED_POINTS = 64
#: Vertices re-evaluated as points each round (per side): the incumbents' candidates.
CANDIDATES = 4


@dataclass
class Extreme:
    """A bound reached at a configuration (the box coordinates ``x``)."""

    value: float
    x: np.ndarray
    scaled: float = 1.0         #: the Jacobi-scaled lambda_min there (floating point): how singular M is


@dataclass
class SearchResult:
    d1_lower: float
    d1_upper: Extreme
    d2_lower: Extreme
    d2_upper: float
    boxes: int                  #: sub-boxes and points whose enclosure was computed
    rounds: int
    seconds: float
    finished: bool              #: every sub-box discarded (both gaps reached) before the time limit
    singular: bool              #: M singular to round-off at d1_upper's point: no positive d1 to certify
    notes: list[str] = field(default_factory=list)


def gap_of_d1(lower: float, upper: float) -> float:
    """``(d1_upper - d1_lower) / d1_upper``, infinite unless ``d1_upper > 0``."""
    return (upper - lower) / upper if upper > 0 else float("inf")


def gap_of_d2(lower: float, upper: float) -> float:
    """``(d2_upper - d2_lower) / d2_lower``, infinite unless ``d2_lower > 0``."""
    return (upper - lower) / lower if lower > 0 else float("inf")


def branch_and_bound(enclosure: InertiaEnclosure, gap: float, time_limit: float,
                     rng: np.random.Generator | None = None, start: np.ndarray | None = None,
                     workers: int = 1) -> SearchResult:
    """Bounds of inf lambda_min and sup lambda_max of the enclosed M over the whole box; ``start``:
    configurations (box coordinates) evaluated first, besides the stratified ones (the structural
    analysis's rank-loss configurations: where M is singular, if anywhere). ``workers``: processes
    that evaluate each round's boxes (this one and ``workers - 1`` forked ones, :class:`_Workers`);
    each box's bounds do not depend on which process computes them, so the search is the same."""
    with _Workers(enclosure, workers) as pool:
        return _search(enclosure, gap, time_limit, rng, start, pool)


def _search(enclosure, gap, time_limit, rng, start, pool) -> SearchResult:
    began = time.perf_counter()
    lo, hi = enclosure.lo, enclosure.hi
    d = len(lo)
    rng = np.random.default_rng(0) if rng is None else rng
    seeds = lo + (hi - lo) * latin_hypercube(rng, SEED_POINTS, d) if d else np.zeros((1, 0))
    if start is not None and len(start):
        seeds = np.concatenate([seeds, np.asarray(start, dtype=float).reshape(-1, d)])
    best1, best2 = _points(enclosure, seeds)
    evaluated = len(seeds)
    unit = _relevance(enclosure, seeds)
    centre = 0.5 * (lo + hi)
    radius = up(0.5 * (hi - lo) + U * (np.abs(lo) + np.abs(hi)))

    def evaluate(C: np.ndarray, R: np.ndarray, need1=None, need2=None) -> tuple[BoxBounds, np.ndarray]:
        return pool.evaluate(C, R, unit, need1, need2)

    C, R = centre[None], radius[None]
    bounds, S = evaluate(C, R)
    best1, best2 = _improve(enclosure, bounds, C, R, best1, best2, lo, hi)
    evaluated += 1 + 2 * CANDIDATES
    L1, H2 = bounds.lower_min, bounds.upper_max
    a1, a2 = np.ones(1, bool), np.ones(1, bool)
    dead1, dead2 = np.inf, -np.inf
    rounds, singular, notes = 0, False, []
    while True:
        if not singular and best1.scaled <= SINGULAR_TOL:
            singular = True             # M singular to round-off somewhere: no positive d1 to certify
            notes.append(f"the Jacobi-scaled lambda_min(M) is {best1.scaled:.2g} <= {SINGULAR_TOL:g} at a configuration "
                         "of the box: M is singular there (to round-off), so no positive d1 exists; d1's search stopped")
        kill1 = a1 & ((L1 >= best1.value - gap * abs(best1.value)) | singular)
        kill2 = a2 & (H2 <= best2.value + gap * abs(best2.value))
        if kill1.any():
            dead1 = min(dead1, float(np.min(L1[kill1])))
        if kill2.any():
            dead2 = max(dead2, float(np.max(H2[kill2])))
        a1, a2 = a1 & ~kill1, a2 & ~kill2
        keep = a1 | a2
        C, R, L1, H2, S, a1, a2 = C[keep], R[keep], L1[keep], H2[keep], S[keep], a1[keep], a2[keep]
        if not keep.any() or d == 0 or time.perf_counter() - began > time_limit:
            break
        pick = np.zeros(len(C), bool)
        pick[_lowest(np.where(a1, L1, np.inf), SPLITS_PER_ROUND)] = True
        pick[_lowest(np.where(a2, -H2, np.inf), SPLITS_PER_ROUND)] = True
        C_new, R_new, blocks = _split(C[pick], R[pick], S[pick], SPLIT_WAYS)
        # a child is open on a side where its parent is (below): only those sides' bounds are used
        bounds, S_new = evaluate(C_new, R_new, np.tile(a1[pick], blocks), np.tile(a2[pick], blocks))
        best1, best2 = _improve(enclosure, bounds, C_new, R_new, best1, best2, lo, hi)
        evaluated += len(C_new) + 2 * CANDIDATES
        rounds += 1
        C = np.concatenate([C[~pick], C_new])
        R = np.concatenate([R[~pick], R_new])
        L1 = np.concatenate([L1[~pick], bounds.lower_min])
        H2 = np.concatenate([H2[~pick], bounds.upper_max])
        S = np.concatenate([S[~pick], S_new])
        a1 = np.concatenate([a1[~pick]] + [a1[pick]] * blocks)     # _split: the children in blocks
        a2 = np.concatenate([a2[~pick]] + [a2[pick]] * blocks)
    d1_lower = min(dead1, float(np.min(L1[a1], initial=np.inf)))
    d2_upper = max(dead2, float(np.max(H2[a2], initial=-np.inf)))
    finished = not (a1.any() or a2.any())
    if not finished:
        notes.append(f"time limit ({time_limit:g} s) reached with {int(a1.sum())} sub-boxes open for d1 and "
                     f"{int(a2.sum())} for d2: the bounds reached are valid, the gap is not")
    return SearchResult(d1_lower, best1, best2, d2_upper, evaluated, rounds, time.perf_counter() - began,
                        finished, singular, notes)


def _evaluate(enclosure: InertiaEnclosure, C: np.ndarray, R: np.ndarray, unit: np.ndarray, need1=None,
              need2=None) -> tuple[BoxBounds, np.ndarray]:
    """The bounds and split scores of the boxes ``(C, R)`` (``need1``/``need2``: the boxes whose
    ``lower_min``/``upper_max`` is wanted, :func:`~vmpin.certification.eigen_bounds.box_bounds`)."""
    M = enclosure.enclose(C, R)
    return box_bounds(M, need1, need2), _scores(M, unit)


#: Boxes below which a batch is not shared between processes (the hand-over costs more).
SHARED_BATCH = 32
_ENCLOSURE: InertiaEnclosure | None = None         # a worker process's copy (set by its initializer)


def _adopt(enclosure: InertiaEnclosure) -> None:
    global _ENCLOSURE
    _ENCLOSURE = enclosure


def _evaluate_here(C, R, unit, need1, need2) -> tuple[BoxBounds, np.ndarray]:
    return _evaluate(_ENCLOSURE, C, R, unit, need1, need2)


class _Workers:
    """This process and ``workers - 1`` forked ones evaluating a batch of boxes in equal shares.

    A worker holds a copy of the enclosure taken at the fork (nothing of it changes afterwards) and
    returns, for its share, exactly the arrays this process would compute for it: every box's bound is
    a function of that box alone (``enclose`` and ``box_bounds`` work box by box over the batch).
    Where forking is unavailable, or ``workers <= 1``, everything is evaluated here."""

    def __init__(self, enclosure: InertiaEnclosure, workers: int) -> None:
        self.enclosure, self.pool = enclosure, None
        if workers > 1 and "fork" in multiprocessing.get_all_start_methods():
            self.pool = ProcessPoolExecutor(workers - 1, mp_context=multiprocessing.get_context("fork"),
                                            initializer=_adopt, initargs=(enclosure,))
        self.workers = workers if self.pool is not None else 1

    def __enter__(self) -> "_Workers":
        return self

    def __exit__(self, *exc) -> None:
        if self.pool is not None:
            self.pool.shutdown(cancel_futures=True)

    def evaluate(self, C: np.ndarray, R: np.ndarray, unit: np.ndarray, need1=None, need2=None
                 ) -> tuple[BoxBounds, np.ndarray]:
        if self.pool is None or len(C) < SHARED_BATCH:
            return _evaluate(self.enclosure, C, R, unit, need1, need2)
        parts = np.array_split(np.arange(len(C)), self.workers)
        share = (lambda m, p: None if m is None else m[p])
        futures = [self.pool.submit(_evaluate_here, C[p], R[p], unit, share(need1, p), share(need2, p))
                   for p in parts[1:]]
        p = parts[0]
        results = ([_evaluate(self.enclosure, C[p], R[p], unit, share(need1, p), share(need2, p))]
                   + [f.result() for f in futures])
        bounds = BoxBounds(*(np.concatenate([getattr(b, name) for b, _ in results]) for name in (
            "lower_min", "upper_max", "point_min", "point_max", "point_min_vertex", "point_max_vertex")))
        return bounds, np.concatenate([score for _, score in results])


def _points(enclosure: InertiaEnclosure, X: np.ndarray) -> tuple[Extreme, Extreme]:
    """The best ``d1_upper`` and ``d2_lower`` among the configurations ``X`` (inside the box)."""
    M = enclosure.enclose(X, np.zeros_like(X))
    b = box_bounds(M)
    i, j = int(np.argmin(b.point_min)), int(np.argmax(b.point_max))
    scaled = float(scaled_min_eigenvalue(M.c[i]))
    return Extreme(float(b.point_min[i]), X[i].copy(), scaled), Extreme(float(b.point_max[j]), X[j].copy())


def _improve(enclosure, bounds: BoxBounds, C, R, best1: Extreme, best2: Extreme, lo, hi) -> tuple[Extreme, Extreme]:
    """Evaluate, as points, the vertices of the new sub-boxes with the lowest ``point_min`` and the
    highest ``point_max`` (moved into the joint limits: a rounded-up radius may reach past them)."""
    k = min(CANDIDATES, len(C))
    i = np.argsort(bounds.point_min)[:k]
    j = np.argsort(-bounds.point_max)[:k]
    X = np.concatenate([C[i] + bounds.point_min_vertex[i] * R[i], C[j] + bounds.point_max_vertex[j] * R[j]])
    p1, p2 = _points(enclosure, np.clip(X, lo, hi))
    return (p1 if p1.value < best1.value else best1), (p2 if p2.value > best2.value else best2)


#: A coordinate whose Jacobi-scaled first and second derivatives of M stay below this fraction of the
#: largest coordinate's at every seed configuration is split last (its unit multiplied by 1e3).
IRRELEVANT = 1e-6


def _relevance(enclosure: InertiaEnclosure, X: np.ndarray) -> np.ndarray:
    """Per coordinate, 1 or 1e3: the divisor of its radius in the split score (:func:`_scores`).

    The exact derivatives at the configurations ``X`` (the forms at radius 0 carry them): a coordinate
    M barely depends on (a leaf link symmetric about its axis to 1e-9, bluerov2_heavy_arm4's wrist with
    its symmetry broken) adds next to nothing to a box's remainder once the axial part is carried apart
    (``enclosure.axial_average``), and halving it would only double the boxes. Only the order of the
    splits changes: the bounds' validity does not depend on it."""
    d = X.shape[1]
    if d == 0:
        return np.ones(0)
    M = enclosure.enclose(X, np.zeros_like(X))
    diag = np.abs(np.diagonal(M.c, axis1=-2, axis2=-1))
    scale = np.sqrt(diag[:, :, None] * diag[:, None, :])
    scale = np.where(scale > 0, scale, np.inf)[:, None]
    curvature = np.abs(np.diagonal(M.h, axis1=1, axis2=2))            # (B, n, n, d)
    size = np.abs(M.g) + np.moveaxis(curvature, -1, 1)
    rel = np.max(size / scale, axis=(0, 2, 3))
    top = np.max(rel)
    return np.where(rel >= IRRELEVANT * top, 1.0, 1e3) if top > 0 else np.ones(d)


def _lowest(values: np.ndarray, k: int) -> np.ndarray:
    """Indices of the ``k`` smallest finite-or-not entries that are below +inf."""
    order = np.argsort(values)[:k]
    return order[values[order] < np.inf]


#: Boxes with a coordinate wider than this (radius, rad or length) are split widest first.
WIDE = 0.5


def _scores(M, unit: np.ndarray) -> np.ndarray:
    """Per sub-box and coordinate, how much splitting it tightens the bounds: the size of the terms
    of the box's Taylor form that coordinate ``k`` carries, ``r_k |M_k| + r_k sum_l r_l |H_kl|``, made
    relative entry by entry (Jacobi: divided by ``sqrt(|M0_ii M0_jj|)``, so a light link's rows count
    as much as a heavy vehicle's) and taken at its largest entry; divided by ``unit``'s relevance
    factor (1, or 1e3 for a coordinate M barely depends on, :func:`_relevance`).

    Why not the widest coordinate (the rule until issue 28's 4-joint arms): the remainder is cubic in
    the radii, but not equally in each: on rov_arm4 at radius 0.25 rad halving the shoulder pitch or
    the elbow lifted a box's d1 bound from -0.036 to 0.0015 where halving the yaw or the wrist roll
    (the widest ranges) left it at -0.02 and -0.03; this size ranks the two best of the four first in
    7 of 8 boxes (``python benchmarks/certify.py --split-gain rov_arm4``). Past :data:`WIDE` the size
    at the centre says little (a wide box's remainder is its width cubed, whatever the slopes there):
    widest first. Only the order of the splits changes: the bounds' validity does not depend on it."""
    batch, d = M.r.shape
    n = M.shape[-1]
    if d == 0:
        return np.zeros((batch, 0))
    diag = np.abs(np.diagonal(M.c, axis1=-2, axis2=-1))
    scale = np.sqrt(diag[:, :, None] * diag[:, None, :])
    inverse = np.where(scale > 0, 1.0 / np.where(scale > 0, scale, 1.0), 0.0).reshape(batch, 1, n * n)
    curvature = (M.r[:, None, None, :] @ np.abs(M.h).reshape(batch, d, d, n * n)).reshape(batch, d, n * n)
    size = M.r[:, :, None] * (np.abs(M.g).reshape(batch, d, n * n) + curvature)
    score = np.max(size * inverse, axis=-1) / unit
    wide = np.max(M.r / unit, axis=1) > WIDE
    return np.where(wide[:, None], M.r / unit, score)


def _split(C: np.ndarray, R: np.ndarray, S: np.ndarray, ways: int = 2) -> tuple[np.ndarray, np.ndarray, int]:
    """Each box halved along each of its ``ways`` best-scoring coordinates (``2^ways`` children, in
    blocks: all first children, then all second ones, ...). A half's centre ``c +- r/2`` is rounded,
    so its radius is ``r/2`` plus that rounding, rounded up: together the children cover the box."""
    ways = max(1, min(ways, C.shape[1]))
    order = np.argsort(-S, axis=1)[:, :ways]
    rows = np.arange(len(C))
    centres, radii = [C], [R]
    for w in range(ways):
        k = order[:, w]
        nxt_c, nxt_r = [], []
        for Cb, Rb in zip(centres, radii):
            half = Rb[rows, k] * 0.5
            radius = Rb.copy()
            radius[rows, k] = up(half + U * (np.abs(Cb[rows, k]) + Rb[rows, k]))
            for sign in (-1.0, 1.0):
                child = Cb.copy()
                child[rows, k] += sign * half
                nxt_c.append(child)
                nxt_r.append(radius)
        centres, radii = nxt_c, nxt_r
    return np.concatenate(centres), np.concatenate(radii), len(centres)
