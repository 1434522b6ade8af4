"""The restoring terms against the potential: ``g(q) = dU/dq``, by central differences on the manifold.

``g = f.restoring(q)`` (gravity and buoyancy, generalized, in the formulation's coordinates)
must be the gradient of ``U(q) = sum_i w_i z_i(q)``: the weights (gravity ``m g``, buoyancy
``-rho V g``) times the heights of the points they act at (``dynamics/restoring.py``, from the
placements, not from the generalized-gravity recursion). Along each coordinate ``k``,
``dU/dq_k = sum_i w_i (z_i(q + h e_k) - z_i(q - h e_k)) / 2h``, each height differenced before
the sum (so a heavy vehicle's level does not drown a light link's change) and ``q +- h e_k`` from
the formulation's ``integrate`` (on the manifold). Each equation is judged on its own, relative
to its gross term ``sum_i |w_i dz_i/dq_k|`` (the same units as ``g_k``: m and mm, kg and t give the
same figure), with the differences' round-off ``ROUND_OFF sum_i |w_i z_i| / h`` allowed for
(a rotation about the vertical lifts nothing: there ``g_k`` and ``dU/dq_k`` are both round-off).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .report import state_record
from .tolerances import FD_STEP, RESTORING_STATES, RESTORING_TOL

#: Relative round-off of one height (a few products from q to a placement; measured ~1 eps).
ROUND_OFF = 16 * np.finfo(float).eps


@dataclass
class RestoringCheck:
    holds: bool
    max_rel_error: float
    tolerance: float
    reason: str
    states: int = 0
    worst_state: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"holds": self.holds, "max_rel_error": self.max_rel_error, "tolerance": self.tolerance,
                "reason": self.reason, "states": self.states, "worst_state": self.worst_state}


def potential_gradient(f, robot, q: np.ndarray, h: float = FD_STEP) -> tuple[np.ndarray, np.ndarray, float]:
    """``dU/dq`` by central differences along each coordinate, each equation's gross term, and
    the round-off of a difference (``ROUND_OFF sum_i |w_i z_i| / h``: the heights are absolute)."""
    terms = robot.environment.restoring_terms
    zero = np.zeros(f.nv)
    moved = [q]
    for k in range(f.nv):
        e = np.zeros(f.nv)
        e[k] = 1.0
        moved += [f.integrate(q, e, h), f.integrate(q, e, -h)]
    w, Z = terms.heights_at([f.to_pinocchio(x, zero)[0] for x in moved])
    noise = ROUND_OFF * float(np.abs(w * Z[0]).sum() + np.abs(w).sum()) / h
    change = w * (Z[1::2] - Z[2::2]) / (2 * h)          # (nv, N): each height differenced before the sum
    return change.sum(axis=1), np.abs(change).sum(axis=1), noise


def restoring(f, robot, rng: np.random.Generator) -> RestoringCheck:
    """max over states and coordinates of ``|g_k - dU/dq_k| / gross_k``."""
    if not hasattr(f, "restoring"):
        return RestoringCheck(True, 0.0, RESTORING_TOL, "the formulation gives no restoring(q): nothing to judge")
    worst, worst_state, count = 0.0, {}, 0
    for _ in range(RESTORING_STATES):
        q, _ = f.random_state(rng)
        g = np.asarray(f.restoring(q), dtype=float)
        grad, gross, noise = potential_gradient(f, robot, q)
        # |g_k - dU/dq_k| <= TOL gross_k + noise: round-off of the heights is allowed for
        err = np.abs(g - grad) / np.maximum(gross + noise / RESTORING_TOL, 1e-300)
        err[~np.isfinite(err)] = np.inf                # NaN or inf is a failure, never a skipped sample
        count += 1
        k = int(np.argmax(err))
        if err[k] >= worst:
            worst, worst_state = float(err[k]), {**state_record(q), "coordinate": k, "g": g.tolist(),
                                                  "dU_dq": grad.tolist()}
    holds = worst <= RESTORING_TOL
    terms = robot.environment.restoring_terms
    what = f"gravity and the buoyancy of {len(terms.bodies)} links" if terms.bodies else "gravity"
    reason = (f"{what}: g = dU/dq per coordinate over {count} sampled configurations (central differences on the "
              f"manifold, step {FD_STEP:g})" + ("" if holds else f"; worst at coordinate {worst_state['coordinate']}"))
    return RestoringCheck(bool(holds), worst, RESTORING_TOL, reason, count, worst_state)
