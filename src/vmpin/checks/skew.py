"""Property 2: ``Mdot - 2C`` skew-symmetric, with ``Mdot`` never taken from the formulation.

``Mdot`` for the verdict is a central difference of ``inertia()`` along the motion
(``integrate``, on the manifold for Pinocchio coordinates), so a wrong ``C`` cannot hide
behind a matching wrong ``Mdot``; the formulation's own ``inertia_dot`` is only compared
with it.

Judged row by row on the Jacobi-scaled matrices (``X~ = D^-1/2 X D^-1/2``, ``D = diag M``,
invariant to any diagonal change of units and to the overall mass):

    s_k = |(N~ + N~^T)_k| / (|Mdot~_k| + 2 |C~_k| + 2 |C~^T_k| + FD_NOISE |M~_k| / (h SKEW_TOL)),

``N = Mdot - 2C``, so the light arm's rows count as much as the heavy vehicle's. The last
term is what the central difference resolves (its round-off, ``FD_NOISE |M~_k| / h``) over
the tolerance: a row that barely moves at a state (a heavy vehicle while a 1e-9 kg link
spins) is judged against what can be seen there, not against nothing; it adds ~2 % to a
row that moves. The largest s_k over rows
and states is the residual; NaN or inf anywhere is a failure.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import kernels
from .rows import row_floors
from ..search.state_stack import all_finite, finite_inputs, judged_rows_stack, last_argmax, scaling_stack
from .protocol import OUTPUT_FAILURES, finite
from .report import state_record
from .tolerances import FD_NOISE, FD_STEP, SKEW_TOL

#: A state whose residual is above this is measured again with a step :data:`RETRY_FACTOR` times
#: longer, and the smaller residual kept: the round-off of the difference quotient (``~1/h``) then
#: shrinks tenfold while its truncation (``~h^2``, 1e-10 at the first step) stays far below
#: ``SKEW_TOL``, and a C that breaks Property 2 gives the same residual at both steps (issue 25:
#: 1e9 kg of added mass on a 0.1 kg link measured 1.8e-6 at the first step, 5e-7 at the second).
RETRY_ABOVE = 0.1 * SKEW_TOL
RETRY_FACTOR = 10.0
#: The formulation's own (analytic) Mdot is compared with the central difference at the first this
#: many sampled states (``analytic_mdot_error``): a figure reported beside the verdict, which never
#: reads it, so it need not cost a second sum at every state (at nv 38 that sum cost as much as C).
MDOT_COMPARED = 64


@dataclass
class Skew:
    holds: bool
    max_rel_residual: float
    tolerance: float
    worst_state: dict[str, list[float]] = field(default_factory=dict)
    analytic_mdot_error: float | None = None    #: max |Mdot_analytic - Mdot_fd| / |Mdot_fd|
    worst_row: int | None = None
    analytic_mdot_states: int | None = None     #: the states it is the max over (:data:`MDOT_COMPARED`)
    method: str = "row-wise on the Jacobi-scaled matrices; Mdot by central differences of M along the motion"
    coverage: dict[str, Any] = field(default_factory=dict)
    failure: dict[str, Any] | None = None

    def to_dict(self) -> dict[str, Any]:
        return dict(vars(self))


def inertia_dot_fd(f, q: np.ndarray, v: np.ndarray, h: float = FD_STEP) -> np.ndarray:
    """Central difference of ``inertia()`` along the motion, on the manifold via ``integrate``."""
    return (finite(f.inertia(f.integrate(q, v, h)), f"{f.name}: inertia")
            - finite(f.inertia(f.integrate(q, v, -h)), f"{f.name}: inertia")) / (2 * h)


def skew(f, run) -> Skew:
    """Row-wise ``|N~ + N~^T| / (|Mdot~| + 2|C~| + 2|C~^T|)``, Mdot from differences of M."""
    has_analytic = getattr(f, "has_inertia_dot", True)
    worst, worst_state, worst_k, mdot_err = 0.0, {}, None, 0.0
    floors = row_floors(f, run)
    if getattr(run, "stack", None) is not None:
        stacked = _stacked(run.stack, run.box, floors, has_analytic, run.coverage)
        if stacked is not None:
            return stacked
    for index, (q, v) in enumerate(run.states):
        try:
            T = finite(f.velocity_transform(q), f"{f.name}: velocity_transform")
            h = FD_STEP / max(run.box.speed(T @ v), 1e-300)
            Md = inertia_dot_fd(f, q, v, h)
            M = finite(f.inertia(q), f"{f.name}: inertia")
            C = finite(f.coriolis(q, v), f"{f.name}: coriolis")
        except OUTPUT_FAILURES as exc:
            return Skew(False, float("inf"), SKEW_TOL, state_record(q, v), None, None, coverage=run.coverage,
                        failure={"reason": f"{exc}: a failure, not a skipped sample", "what": getattr(exc, "what", None)})
        res = row_residuals(M[None], C[None], Md[None], np.array([h]), floors)[0]
        if res.max() > RETRY_ABOVE:                # again with a longer step: round-off shrinks, an error stays
            try:
                longer = row_residuals(M[None], C[None], inertia_dot_fd(f, q, v, RETRY_FACTOR * h)[None],
                                       np.array([RETRY_FACTOR * h]), floors)[0]
            except OUTPUT_FAILURES:
                longer = res
            res = longer if longer.max() < res.max() else res
        k = int(np.argmax(res))
        if res[k] >= worst:
            worst, worst_state, worst_k = float(res[k]), state_record(q, v), k
        if has_analytic and index < MDOT_COMPARED:
            try:
                Ma = finite(f.inertia_dot(q, v), f"{f.name}: inertia_dot")
            except NotImplementedError:
                has_analytic = False
                continue
            except OUTPUT_FAILURES:
                mdot_err = float("inf")
                continue
            mdot_err = max(mdot_err, float(np.linalg.norm(Ma - Md) / (np.linalg.norm(Md) + 1e-300)))
    compared = min(len(run.states), MDOT_COMPARED) if has_analytic else None
    return Skew(bool(worst <= SKEW_TOL), worst, SKEW_TOL, worst_state, mdot_err if has_analytic else None, worst_k,
                analytic_mdot_states=compared, coverage=run.coverage)


def row_residuals(M: np.ndarray, C: np.ndarray, Md: np.ndarray, h: np.ndarray, floors) -> np.ndarray:
    """``s_k`` of the module docstring for each state of stacks (n, nv, nv) and each row (n, nv)."""
    return judged_rows_stack(*row_sums(M, C, Md, h, floors))


def row_sums(M: np.ndarray, C: np.ndarray, Md: np.ndarray, h: np.ndarray, floors
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The numerator and denominator of each ``s_k`` (rows of (n, nv) arrays) and the rows without
    inertia (``judged_rows_stack`` judges them): the norms of the rows (and of C's columns) of
    ``X~ = D^-1/2 X D^-1/2`` without forming ``X~``, ``|X~_k| = s_k sqrt(sum_j X_kj^2 s_j^2)``.
    A NaN or inf anywhere in ``M``, ``C`` or ``Md`` makes one of them NaN or inf."""
    s = scaling_stack(M, floors)
    noise = FD_NOISE / (h * SKEW_TOL)
    empty = ~(np.diagonal(M, axis1=1, axis2=2) > floors)
    if kernels.ENABLED and M.shape[-1]:             # one pass over the stacks (kernels/residuals.py)
        from ..kernels.residuals import skew_rows

        residual, terms = np.empty(s.shape), np.empty(s.shape)
        skew_rows(*(np.ascontiguousarray(x, dtype=float) for x in (M, C, Md, s, noise)), residual, terms)
        return residual, terms, empty
    s2 = s * s
    K = Md - 2 * C
    K += K.transpose(0, 2, 1)

    def rows(X):
        return s * np.sqrt(np.einsum("nkj,nkj,nj->nk", X, X, s2))

    columns = s * np.sqrt(np.einsum("njk,njk,nj->nk", C, C, s2))
    terms = rows(Md) + 2 * rows(C) + 2 * columns + noise[:, None] * rows(M)
    return rows(K), terms, empty


def _stacked(stack, box, floors, has_analytic: bool, covered) -> Skew | None:
    """The loop of :func:`skew` on a :class:`~vmpin.search.state_stack.StateStack` (a built-in
    formulation): the same residuals, ``M`` at ``q`` and at ``q +- h v`` and ``C`` of all states of a
    part in one call each; None when anything is not finite (the loop then names the state)."""
    worst, where, mdot_err, offset = -1.0, None, 0.0 if has_analytic else None, 0
    for part in stack.parts():
        speeds = box.speeds(part.pinocchio_velocities.T)
        h = FD_STEP / np.maximum(speeds, 1e-300)
        M, C = part.inertia, part.coriolis
        Md = _difference_quotient(part, h)
        if Md is None:
            return None
        residual, terms, empty = row_sums(M, C, Md, h, floors)
        if not finite_inputs((residual, terms), (M, C, Md)):
            return None
        res = judged_rows_stack(residual, terms, empty)
        _retry(part, M, C, h, res, floors, worst)  # again with a longer step: round-off shrinks, an error stays
        rows = np.argmax(res, axis=1)
        per_state = res[np.arange(part.n), rows]
        i = last_argmax(per_state)
        if per_state[i] >= worst:
            worst, where = float(per_state[i]), (state_record(part.qs[i], part.vs[i]), int(rows[i]))
        compared, offset = min(part.n, MDOT_COMPARED - offset), offset + part.n
        if mdot_err is not None and compared > 0:
            try:
                Ma = (part if compared == part.n else part.subset(np.arange(compared))).inertia_dot
            except NotImplementedError:
                mdot_err = None
                continue
            mdot_err = max(mdot_err, float(np.max(relative_differences(Ma, Md[:compared]))) if all_finite(Ma)
                           else float("inf"))
    return Skew(bool(worst <= SKEW_TOL), max(worst, 0.0), SKEW_TOL, where[0], mdot_err, where[1],
                analytic_mdot_states=None if mdot_err is None else min(stack.n, MDOT_COMPARED), coverage=covered)


def _retry(part, M: np.ndarray, C: np.ndarray, h: np.ndarray, res: np.ndarray, floors, worst: float) -> None:
    """Measure the states of a part whose residual is above :data:`RETRY_ABOVE` again with the
    longer step and keep, per state, the smaller residual (in ``res``), where it can change the
    figures: from the largest residual down, in batches, and only while a state's first residual
    is at least the largest kept one (of this part and of the parts before, ``worst``), since its
    kept residual is at most its first and only the largest state is reported (a C that breaks
    Property 2, newton-euler's, is measured again at a few states, not at all of them). A batch
    whose longer step leaves the finite states keeps its first residuals."""
    first = res.max(axis=1)
    order = np.argsort(-first, kind="stable")
    order = order[first[order] > RETRY_ABOVE]
    kept, start, size = worst, 0, 4
    while start < len(order) and first[order[start]] >= kept:
        batch = order[start:start + size]
        batch = batch[first[batch] >= kept]
        start, size = start + size, 2 * size
        longer = _difference_quotient(part.subset(batch), RETRY_FACTOR * h[batch])
        if longer is not None and all_finite(longer):
            res_longer = row_residuals(M[batch], C[batch], longer, RETRY_FACTOR * h[batch], floors)
            better = res_longer.max(axis=1) < first[batch]
            res[batch[better]] = res_longer[better]
        kept = max(kept, float(res[batch].max(axis=1).max()))


def _difference_quotient(part, h: np.ndarray) -> np.ndarray | None:
    """Central differences of M along each state's motion, step ``h[k]`` (None when a moved state is not finite)."""
    ahead, behind = part.moved(h), part.moved(-h)
    if not all_finite(ahead, behind):
        return None
    return part.inertia_difference(ahead, behind, 2 * h)


def relative_differences(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """``|A[n] - B[n]|_F / (|B[n]|_F + 1e-300)`` of each pair of matrices of two stacks (n,)."""
    if kernels.ENABLED and A.size:
        from ..kernels.residuals import relative_differences as compiled

        out = np.empty(len(A))
        compiled(np.ascontiguousarray(A, dtype=float), np.ascontiguousarray(B, dtype=float), out)
        return out
    return np.linalg.norm(A - B, axis=(1, 2)) / (np.linalg.norm(B, axis=(1, 2)) + 1e-300)
