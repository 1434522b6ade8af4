"""Consistency: ``M a + C v`` against Pinocchio's RNEA (with the fluid's added-mass wrenches when
the robot has them, ``dynamics/reference.py``), mapped into the formulation's coordinates (the
check that catches a wrong C whose skew test passes)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..dynamics import Reference
from ..formulations.base import Formulation
from .report import state_record
from .tolerances import CONSISTENCY_TOL, CONSISTENCY_TOL_FD, FD_STEP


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
    Pinocchio's RNEA with gravity off (plus Kirchhoff's added-mass wrench of each link in a fluid)."""
    reference = Reference(robot.environment)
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
        tau_ref = T.T @ reference.torque(q_pin, v_pin, T @ a + Tdot_v)
        M, C = f.inertia(q), f.coriolis(q, v)
        lhs = M @ a + C @ v
        scale = np.linalg.norm(tau_ref) + 1e-12 * (np.linalg.norm(M) * np.linalg.norm(a) + 1e-300)
        err = float(np.linalg.norm(lhs - tau_ref) / scale)
        if err >= worst:
            worst, worst_state = err, {**state_record(q, v), "a": a.tolist()}
    tol = CONSISTENCY_TOL if analytic else CONSISTENCY_TOL_FD
    return Consistency(worst <= tol, worst, tol, "analytic T, Tdot" if analytic else "T from to_pinocchio, Tdot by differences",
                       worst_state)
