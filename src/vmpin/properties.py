"""The three numeric checks: consistency, skew (Property 2), bounded (Property 1).

Each returns a residual as a number, the tolerance it was judged with, the
verdict, and the state that produced the worst number (design: qpsolvers'
``primal_residual`` / ``is_optimal(eps)``). ``Mdot`` is never taken from the
formulation for the skew verdict: it is a central difference of ``inertia()``
along the motion (``integrate``, on the manifold for Pinocchio coordinates), so a
wrong ``C`` cannot hide behind a matching wrong ``Mdot``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin

from .formulations.base import Formulation

#: Relative tolerances, with the reason for each.
CONSISTENCY_TOL = 1e-9      # analytic T, Tdot: round-off of a few hundred 6x6 products ~1e-14
CONSISTENCY_TOL_FD = 1e-6   # Tdot v by central differences (user formulations): O(h^2) ~ 1e-10
SKEW_TOL = 1e-6             # Mdot by central differences, step 1e-5: truncation ~1e-10, round-off ~1e-11
SINGULAR_TOL = 1e-10        # sigma_min / sigma_max below this is a singular M (cond > 1e10)
GROWTH_FACTOR = 100.0       # lambda_max(1000 m) / lambda_max(0) above this: unbounded growth
FD_STEP = 1e-5


def _state(q: np.ndarray, v: np.ndarray | None = None) -> dict[str, list[float]]:
    out = {"q": np.asarray(q, dtype=float).tolist()}
    if v is not None:
        out["v"] = np.asarray(v, dtype=float).tolist()
    return out


# --- consistency ------------------------------------------------------------------------
@dataclass
class Consistency:
    holds: bool
    max_rel_error: float
    tolerance: float
    method: str
    worst_state: dict[str, list[float]] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"holds": self.holds, "max_rel_error": self.max_rel_error, "tolerance": self.tolerance,
                "method": self.method, "worst_state": self.worst_state}


def consistency(f, robot, states, rng: np.random.Generator) -> Consistency:
    """max |M a + C v - tau_ref| / |tau_ref| with ``tau_ref = T^T rnea(q_pin, T v, T a + Tdot v)``,
    Pinocchio's RNEA with gravity off."""
    model = robot.model.copy()
    model.gravity.setZero()
    data = model.createData()
    analytic = isinstance(f, Formulation)
    worst, worst_state = 0.0, {}
    for q, v in states:
        a = rng.normal(size=f.nv)
        q_pin, v_pin = f.to_pinocchio(q, v)
        T = f.velocity_transform(q)
        if analytic:
            Tdot_v = f.velocity_transform_dot(q, v) @ v
        else:
            h = FD_STEP / max(1.0, np.abs(v).max())
            Tdot_v = (f.velocity_transform(f.integrate(q, v, h)) - f.velocity_transform(f.integrate(q, v, -h))) @ v / (2 * h)
        tau_ref = T.T @ pin.rnea(model, data, q_pin, v_pin, T @ a + Tdot_v)
        M, C = f.inertia(q), f.coriolis(q, v)
        lhs = M @ a + C @ v
        scale = np.linalg.norm(tau_ref) + 1e-12 * (np.linalg.norm(M) * np.linalg.norm(a) + 1e-300)
        err = float(np.linalg.norm(lhs - tau_ref) / scale)
        if err >= worst:
            worst, worst_state = err, {**_state(q, v), "a": a.tolist()}
    tol = CONSISTENCY_TOL if analytic else CONSISTENCY_TOL_FD
    return Consistency(worst <= tol, worst, tol, "analytic T, Tdot" if analytic else "T from to_pinocchio, Tdot by differences",
                       worst_state)


# --- skew (Property 2) ----------------------------------------------------------------------
@dataclass
class Skew:
    holds: bool
    max_rel_residual: float
    tolerance: float
    worst_state: dict[str, list[float]] = field(default_factory=dict)
    analytic_mdot_error: float | None = None    #: max |Mdot_analytic - Mdot_fd| / |Mdot_fd|

    def to_dict(self) -> dict[str, Any]:
        return {"holds": self.holds, "max_rel_residual": self.max_rel_residual, "tolerance": self.tolerance,
                "worst_state": self.worst_state, "analytic_mdot_error": self.analytic_mdot_error}


def inertia_dot_fd(f, q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Central difference of ``inertia()`` along the motion, on the manifold via ``integrate``."""
    h = FD_STEP / max(1.0, np.abs(v).max())
    return (f.inertia(f.integrate(q, v, h)) - f.inertia(f.integrate(q, v, -h))) / (2 * h)


def skew(f, states) -> Skew:
    """max |N + N^T| / (|Mdot| + 2|C|), ``N = Mdot - 2C``, Mdot from differences of M."""
    has_analytic = getattr(f, "has_inertia_dot", True)
    worst, worst_state, mdot_err = 0.0, {}, 0.0
    for q, v in states:
        Md = inertia_dot_fd(f, q, v)
        C = f.coriolis(q, v)
        N = Md - 2 * C
        res = float(np.linalg.norm(N + N.T) / (np.linalg.norm(Md) + 2 * np.linalg.norm(C) + 1e-300))
        if res >= worst:
            worst, worst_state = res, _state(q, v)
        if has_analytic:
            try:
                Ma = f.inertia_dot(q, v)
            except NotImplementedError:
                has_analytic = False
                continue
            mdot_err = max(mdot_err, float(np.linalg.norm(Ma - Md) / (np.linalg.norm(Md) + 1e-300)))
    return Skew(worst <= SKEW_TOL, worst, SKEW_TOL, worst_state, mdot_err if has_analytic else None)
