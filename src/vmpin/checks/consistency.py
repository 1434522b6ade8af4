"""Consistency: ``M a + C v`` against Pinocchio's RNEA (with the fluid's added-mass wrenches when
the robot has them, ``dynamics/fluid_rnea.py``), mapped into the formulation's coordinates (the
check that catches a wrong C whose skew test passes), judged per equation.

The reference is ``tau = T^T rnea(q_pin, T v, T a + Tdot v, fext)`` with gravity off and
``fext`` Kirchhoff's added-mass wrench of each link in a fluid (damping, buoyancy and current
off: ``M`` and ``C`` hold the added mass, ``dissipativity.py`` and ``potential.py`` judge the
rest). Each equation k is judged against its own terms,

    e_k = |M a + C v - tau|_k / (sum_j |M_kj a_j| + sum_j |C_kj v_j| + |tau_k|),

so the light arm's equations count as much as the heavy vehicle's, and a change of
units (which scales each equation by a constant) changes nothing. The largest e_k
over equations and states is the residual; NaN or inf anywhere is a failure. An equation whose
coordinate moves no inertia (``0 = 0``) is judged against the others' terms (``rows.py``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import kernels
from ..dynamics import Reference
from ..formulations.base import Formulation
from .protocol import OUTPUT_FAILURES, finite
from .report import state_record
from .rows import judged_rows, row_floors, scaling
from ..search.state_stack import finite_inputs, judged_rows_stack, last_argmax, scaling_stack
from .tolerances import CONSISTENCY_TOL, CONSISTENCY_TOL_FD, FD_STEP


@dataclass
class Consistency:
    holds: bool
    max_rel_error: float            #: largest e_k over equations and states
    tolerance: float
    method: str
    worst_state: dict[str, list[float]] = field(default_factory=dict)
    worst_equation: int | None = None
    coverage: dict[str, Any] = field(default_factory=dict)
    failure: dict[str, Any] | None = None

    def to_dict(self) -> dict[str, Any]:
        return dict(vars(self))


def consistency(f, run) -> Consistency:
    """Per-equation ``|M a + C v - tau_ref|`` with ``tau_ref = T^T rnea(q_pin, T v, T a + Tdot v, fext)``."""
    reference = Reference(run.robot.environment, run.robot.data)
    analytic = isinstance(f, Formulation)
    tol = CONSISTENCY_TOL if analytic else CONSISTENCY_TOL_FD
    method = ("per equation; analytic T, Tdot" if analytic else
              "per equation; T from to_pinocchio, Tdot v by central differences; speeds over four decades, "
              f"and C(q, {HOMOGENEITY_FACTOR:g} v) = {HOMOGENEITY_FACTOR:g} C(q, v)")
    floors = row_floors(f, run)
    if getattr(run, "stack", None) is not None and analytic:
        stacked = _stacked(run.stack, floors, tol, method, run.coverage)
        if stacked is not None:
            return stacked
    worst, worst_state, worst_k = 0.0, {}, None
    for (q, v), a in zip(run.states, run.accelerations):
        try:
            q_pin, v_pin = f.to_pinocchio(q, v)
            T = finite(f.velocity_transform(q), f"{f.name}: velocity_transform")
            if analytic:
                Tdot_v = f.velocity_transform_dot(q, v) @ v
            else:
                h = FD_STEP / max(run.box.speed(T @ v), 1e-300)
                ahead = finite(f.velocity_transform(f.integrate(q, v, h)), f"{f.name}: velocity_transform")
                behind = finite(f.velocity_transform(f.integrate(q, v, -h)), f"{f.name}: velocity_transform")
                Tdot_v = (ahead - behind) @ v / (2 * h)
            tau = T.T @ reference.torque(q_pin, v_pin, T @ a + Tdot_v)
            M = finite(f.inertia(q), f"{f.name}: inertia")
            C = finite(f.coriolis(q, v), f"{f.name}: coriolis")
        except OUTPUT_FAILURES as exc:
            return Consistency(False, float("inf"), tol, method, {**state_record(q, v), "a": a.tolist()}, None,
                               run.coverage, {"reason": f"{exc}: a failure, not a skipped sample",
                                              "what": getattr(exc, "what", None)})
        Ma, Cv = M * a, C * v
        terms = np.abs(Ma).sum(axis=1) + np.abs(Cv).sum(axis=1) + np.abs(tau)
        empty = ~(np.diagonal(M) > floors)            # rows without inertia: 0 = 0 (``rows.py``)
        e = judged_rows(Ma.sum(axis=1) + Cv.sum(axis=1) - tau, terms, empty, scaling(M, floors))
        k = int(np.argmax(np.where(np.isnan(e), np.inf, e)))
        if not np.isfinite(e[k]):                  # a residual where every term vanishes (or NaN): the worst
            return Consistency(False, float("inf"), tol, method, {**state_record(q, v), "a": a.tolist()}, k,
                               run.coverage, {"reason": f"equation {k} has a residual {Ma.sum(axis=1)[k] + Cv.sum(axis=1)[k] - tau[k]:.3g} "
                                              "where all its terms vanish"})
        if not analytic:                           # a user's C must also be linear in v
            try:
                e = np.maximum(e, homogeneity(f, q, v, C, empty, scaling(M, floors)) * (tol / HOMOGENEITY_TOL))
            except OUTPUT_FAILURES as exc:
                return Consistency(False, float("inf"), tol, method, {**state_record(q, v), "a": a.tolist()}, None,
                                   run.coverage, {"reason": f"{exc}: a failure, not a skipped sample",
                                                  "what": getattr(exc, "what", None)})
            k = int(np.argmax(np.where(np.isnan(e), np.inf, e)))
        if e[k] >= worst:
            worst, worst_state, worst_k = float(e[k]), {**state_record(q, v), "a": a.tolist()}, k
    return Consistency(bool(worst <= tol), worst, tol, method, worst_state, worst_k, run.coverage)


def _stacked(stack, floors, tol: float, method: str, covered: dict[str, Any]) -> Consistency | None:
    """The loop of :func:`consistency` on a :class:`~vmpin.search.state_stack.StateStack` (a built-in
    formulation): the same residuals, M and C of all states of a part in one call each; None when
    anything is not finite (the loop then names the state)."""
    worst, where = -1.0, None
    for part in stack.parts():
        M, C = part.inertia, part.coriolis
        tau = part.to_formulation(part.reference_torques())
        A, V = part.accelerations, part.vs
        residual, terms = residual_rows(M, C, A, V, tau)
        if not finite_inputs((residual, terms), (M, C, tau)):
            return None
        empty = ~(np.diagonal(M, axis1=1, axis2=2) > floors)
        e = judged_rows_stack(residual, terms, empty, scaling_stack(M, floors))
        e = np.where(np.isnan(e), np.inf, e)
        rows = np.argmax(e, axis=1)
        per_state = e[np.arange(part.n), rows]
        bad = np.flatnonzero(~np.isfinite(per_state))
        if len(bad):
            i, k = int(bad[0]), int(rows[bad[0]])
            return Consistency(False, float("inf"), tol, method, {**state_record(part.qs[i], V[i]), "a": A[i].tolist()},
                               k, covered, {"reason": f"equation {k} has a residual {residual[i, k]:.3g} "
                                            "where all its terms vanish"})
        i = last_argmax(per_state)
        if per_state[i] >= worst:
            worst, where = float(per_state[i]), ({**state_record(part.qs[i], V[i]), "a": A[i].tolist()}, int(rows[i]))
    return Consistency(bool(worst <= tol), max(worst, 0.0), tol, method, where[0], where[1], covered)


def residual_rows(M: np.ndarray, C: np.ndarray, A: np.ndarray, V: np.ndarray,
                  tau: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``M a + C v - tau`` and its terms ``sum_j |M_kj a_j| + sum_j |C_kj v_j| + |tau_k|`` of each
    state of stacks (rows of (n, nv) arrays): one compiled pass with numba (``kernels/residuals.py``)."""
    if kernels.ENABLED and M.shape[-1]:
        from ..kernels.residuals import consistency_rows

        residual, terms = np.empty(tau.shape), np.empty(tau.shape)
        consistency_rows(*(np.ascontiguousarray(x, dtype=float) for x in (M, C, A, V, tau)), residual, terms)
        return residual, terms
    lhs = np.einsum("nkj,nj->nk", M, A) + np.einsum("nkj,nj->nk", C, V)
    terms = (np.einsum("nkj,nj->nk", np.abs(M), np.abs(A)) + np.einsum("nkj,nj->nk", np.abs(C), np.abs(V))
             + np.abs(tau))
    return lhs - tau, terms


#: The speed factor of the homogeneity test of a user's C.
HOMOGENEITY_FACTOR = 10.0
#: What the homogeneity test allows, relative to its row's terms: it is there to catch a C that is
#: wrong away from the sampled speeds (errors of order 1: 0.67 at |v| = 3 in issue 25), not
#: round-off; a light row beside a 1e5 kg vehicle (heavy_rov_slider.urdf) measured 3.2e-6 with
#: Pinocchio's exactly linear C, above the consistency tolerance of 1e-6.
HOMOGENEITY_TOL = 1e-4


def homogeneity(f, q: np.ndarray, v: np.ndarray, C: np.ndarray, empty: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Per equation, ``|(C(q, c v) - c C(q, v)) v|_k`` over ``sum_j (|C(q, c v)_kj| + c |C_kj|) |v_j|``
    (``c`` = :data:`HOMOGENEITY_FACTOR`): a Coriolis matrix is linear in v, so ``C(q, c v) = c C(q, v)``
    to round-off; a user's C that is right at the sampled speeds only is caught here too."""
    c = HOMOGENEITY_FACTOR
    Cc = finite(f.coriolis(q, c * v), f"{f.name}: coriolis")
    terms = (np.abs(Cc) + c * np.abs(C)) @ np.abs(v)
    return judged_rows((Cc - c * C) @ v, terms, empty, s)
