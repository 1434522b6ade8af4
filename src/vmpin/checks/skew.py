"""Property 2: ``Mdot - 2C`` skew-symmetric, with ``Mdot`` never taken from the formulation.

``Mdot`` for the verdict is a central difference of ``inertia()`` along the motion
(``integrate``, on the manifold for Pinocchio coordinates), so a wrong ``C`` cannot hide
behind a matching wrong ``Mdot``; the formulation's own ``inertia_dot`` is only compared
with it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .report import state_record
from .tolerances import FD_STEP, SKEW_TOL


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
            worst, worst_state = res, state_record(q, v)
        if has_analytic:
            try:
                Ma = f.inertia_dot(q, v)
            except NotImplementedError:
                has_analytic = False
                continue
            mdot_err = max(mdot_err, float(np.linalg.norm(Ma - Md) / (np.linalg.norm(Md) + 1e-300)))
    return Skew(worst <= SKEW_TOL, worst, SKEW_TOL, worst_state, mdot_err if has_analytic else None)
