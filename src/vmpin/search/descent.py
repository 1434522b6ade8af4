"""Estimates of d1 = inf sigma_min(M) and d2 = sup sigma_max(M) over the compact coordinates.

A search can only find configurations, so d1 is an estimate *from above* of the
infimum and d2 one *from below* of the supremum; the report says how each was found.

- :func:`gradient_search` (Pinocchio's coordinates, mimic joints reduced: ``space.py``; the
  M that body, pinocchio, newton-euler and mixed share): from the ``starts`` best sampled
  configurations, projected quasi-Newton descent of sigma_min (ascent of sigma_max) with the
  gradient ``d lambda / d q_k = u^T (dM/dq_k) u`` (``SearchSpace.gradient``: RNEA
  derivatives, the fluid's added mass by differences). Every step is projected onto the
  joint limits.
- :func:`line_search` (any formulation, its own coordinates): coordinate-wise grid and
  golden-section line searches from the extreme samples; a point whose Pinocchio
  configuration breaks a joint limit is not admissible.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .minimize import golden_line
from .space import SearchSpace

MAX_STEPS = 200                 #: accepted steps per descent, at most
STALL_STEPS, STALL_GAIN = 20, 1e-10  #: a descent that gains less than 1e-10 in 20 steps has converged
LINE_POINTS, LINE_ITERATIONS = 17, 30    #: a line search: grid, then golden section to ~1e-6 of the bracket
SCOUTS = 32                     #: short descents from this many of the best samples ...
SCOUT_STEPS = 8                 #: ... of this many steps each


@dataclass
class Extreme:
    """One estimate (d1 or d2): the value, where, and how it was found."""

    value: float
    q: np.ndarray
    found_by: str
    evaluations: int = 0
    details: dict[str, Any] = field(default_factory=dict)


class GradientSearch:
    """Projected gradient descent of sigma_min / ascent of sigma_max of the shared M, in a
    :class:`~vmpin.search.space.SearchSpace` (Pinocchio's coordinates, mimic joints reduced)."""

    def __init__(self, space: SearchSpace, free: np.ndarray) -> None:
        self.space = space
        self.free = free                            # (nv,) bool: coordinates the search moves
        self.exact = space.exact

    @property
    def evaluations(self) -> int:
        return self.space.evaluations

    def gradient(self, q: np.ndarray, u: np.ndarray, sign: float) -> np.ndarray:
        """``d lambda / d q`` (tangent coordinates) of the eigenvalue whose eigenvector is ``u``."""
        return self.space.gradient(q, u, sign, self.free)

    def run(self, q0: np.ndarray, sign: float, max_steps: int = MAX_STEPS) -> tuple[float, np.ndarray, int]:
        """Minimize ``sign * lambda`` from ``q0`` (sign +1: lambda_min, -1: lambda_max) by
        projected quasi-Newton steps (BFGS on the free coordinates, steepest descent when
        that is no descent direction), each step clipped to the joint limits.
        Returns (lambda, q, accepted steps)."""
        space, n = self.space, self.space.nv
        eye = np.eye(n)
        q = space.clip(q0)
        lam, u = space.eigenpair(q, sign)
        g = sign * self.gradient(q, u, sign)
        H = eye
        steps, active, history = 0, None, [lam]
        while steps < max_steps:
            moving = self.free & ~space.blocked(q, -g)
            if active is None or not np.array_equal(moving, active):
                H, active = eye, moving                        # a new active set: restart the curvature
            idx = np.flatnonzero(moving)
            d = np.zeros(n)
            d[idx] = -(H[idx[:, None], idx] @ g[idx])
            if not g @ d < 0:
                d = np.where(moving, -g, 0.0)
                H = eye
            if not g @ d < 0:
                break                                   # no descent direction left: a (local) optimum
            scale = np.abs(d).max()
            t = min(1.0, 0.5 / scale)                   # at most half a radian per coordinate
            accepted = False
            slope = 1e-4 * (g @ d)
            while t * scale > 1e-10:
                trial = space.clip(space.integrate(q, t * d))
                # the pair at once: the value is the one the eigenvalue alone gives (the same compiled
                # route), and most trials are accepted (about 4 in 5 on talos), where the vector is needed
                lam_t, u_t = space.eigenpair(trial, sign)
                if sign * lam_t < sign * lam + t * slope:
                    accepted = True
                    break
                t /= 2
            if not accepted:
                break
            g_t = sign * self.gradient(trial, u_t, sign)
            s_k = space.difference(q, trial)
            y_k = g_t - g
            sy = s_k @ y_k
            if sy > 1e-12 * np.sqrt(s_k @ s_k) * np.sqrt(y_k @ y_k):        # np.linalg.norm's sums
                H = bfgs_update(H, s_k, y_k, 1.0 / sy)
            q, lam, u, g = trial, lam_t, u_t, g_t
            steps += 1
            history.append(lam)
            if len(history) > STALL_STEPS and abs(history[-1 - STALL_STEPS] - lam) <= STALL_GAIN * abs(lam):
                break                                   # stalled: less than STALL_GAIN in STALL_STEPS steps
        return lam, q, steps


def bfgs_update(H: np.ndarray, s: np.ndarray, y: np.ndarray, rho: float) -> np.ndarray:
    """The BFGS update of the inverse Hessian ``H`` (symmetric) for the step ``s`` and gradient change
    ``y``, ``rho = 1 / s^T y`` (Nocedal and Wright, *Numerical Optimization*, 2nd ed., eq. 6.17):
    ``(I - rho s y^T) H (I - rho y s^T) + rho s s^T``, expanded to
    ``H - rho (s (Hy)^T + (Hy) s^T) + (rho^2 y^T H y + rho) s s^T``: O(n^2), no n x n products (the
    same matrix to round-off, exactly symmetric)."""
    Hy = H @ y
    cross = s[:, None] * Hy
    cross += cross.T
    return H - rho * cross + (rho * rho * (y @ Hy) + rho) * (s[:, None] * s)


def gradient_search(space: SearchSpace, free: np.ndarray, qs: list[np.ndarray], lams: np.ndarray,
                    starts: int) -> tuple[Extreme, Extreme]:
    """d1 and d2 from the sampled ``lams`` (n, 2) at the Pinocchio configurations ``qs``, then
    descents in two rounds: a short one (``SCOUT_STEPS``) from the ``SCOUTS`` best samples,
    then to convergence from the ``starts`` best of those (a sample's value alone picks the
    basin badly). The extremes' ``q`` are Pinocchio configurations."""
    search = GradientSearch(space, free)
    gradient = ("exact (RNEA derivatives" + (", the added mass by central differences)" if space.fluid else ")")
                if search.exact else "finite differences")
    results = []
    for column, sign in ((0, 1.0), (1, -1.0)):
        # stable: a sample ruled out by a certificate holds the bound, which equals an exact
        # sample's value only when that one came first (search/spectrum.stack_extremes, keep)
        order = np.argsort(sign * lams[:, column], kind="stable")[:max(SCOUTS, starts)]
        scouted = [search.run(qs[i], sign, SCOUT_STEPS) for i in order]
        finalists = sorted(scouted, key=lambda r: sign * r[0])[:starts]
        best, best_q = lams[order[0], column], qs[order[0]]
        steps = [n for _, _, n in scouted]
        for lam0, q0, _ in finalists:
            lam, q, n = search.run(q0, sign)
            steps.append(n)
            if sign * lam < sign * best:
                best, best_q = lam, q
        how = (f"{len(qs)} stratified samples, then projected {'descent' if sign > 0 else 'ascent'} with the "
               f"{'exact' if search.exact else 'finite-difference'} gradient u^T (dM/dq) u: {SCOUT_STEPS} steps "
               f"from each of the {len(order)} {'smallest' if sign > 0 else 'largest'}, to convergence from the "
               f"{len(finalists)} best of those ({sum(steps)} accepted steps)")
        results.append(Extreme(abs(float(best)), np.asarray(best_q), how, search.evaluations,
                               {"samples": len(qs), "scouts": len(order), "finalists": len(finalists),
                                "steps": int(sum(steps)), "gradient": gradient}))
    return results[0], results[1]


def line_search(f, admissible, q1: np.ndarray, q2: np.ndarray, d1: float, d2: float, axes: list[int],
                sigma_of) -> tuple[Extreme, Extreme]:
    """Coordinate-wise line searches in ``f``'s own coordinates over ``[-pi, pi]`` displacements
    along each of ``axes``, from the samples ``q1`` (smallest sigma_min) and ``q2`` (largest
    sigma_max); ``admissible(q)`` refuses a point outside the joint limits; ``sigma_of(q)``
    gives (sigma_min, sigma_max)."""
    evaluations = 0
    out = []
    for q0, best, sign in ((q1, d1, 1.0), (q2, d2, -1.0)):
        q_best = q0
        for k in axes:
            e = np.zeros(f.nv)
            e[k] = 1.0
            base = q_best

            def value(t: float, base=base, e=e) -> float:
                q = f.integrate(base, e, t)
                if not admissible(q):
                    return np.inf
                lo, hi = sigma_of(q)
                return sign * (lo if sign > 0 else hi)

            t, val, n = golden_line(value, -np.pi, np.pi, LINE_POINTS, LINE_ITERATIONS)
            evaluations += n
            if np.isfinite(val) and val < sign * best:
                best, q_best = sign * val, f.integrate(base, e, t)
        out.append(Extreme(float(best), np.asarray(q_best), "", evaluations))
    how = (f"line searches over {len(axes)} coordinates (grid of {LINE_POINTS} + {LINE_ITERATIONS} golden-section "
           "steps, inside the joint limits)")
    out[0].found_by = out[1].found_by = how
    return out[0], out[1]
