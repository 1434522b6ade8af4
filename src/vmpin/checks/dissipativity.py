"""Dissipativity of the hydrodynamic damping: ``v_r^T D(q, v_r) v_r >= 0``, with the worst state.

For a link's ``D(nu) = L + sum_k Q_k |nu_k| + sum_k S_k nu_k`` the power along a direction ``d``
of the relative velocity at speed ``s`` is exactly ``s^2 a(d) + s^3 b(d)`` (``a`` from ``D`` at
rest, ``b`` from ``D`` at ``s = 1``), so each sampled direction is judged at *every* speed: it
dissipates iff ``a >= 0`` and ``b >= 0`` for ``d`` and ``-d``; else the state at the speed where
it fails (``s = 2a/|b|``) is the counter-example. The directions are the run's sampled
states, plus, for each link whose damping is not dissipative term by term, the robot moving
rigidly (joints at rest) with that link's worst twist from ``dynamics/validation.py``.

Where every link's damping terms are positive semidefinite and none is signed, ``D``
dissipates at every state: the verdict says so, ``proven`` (a structural reason, not a search;
for linear damping this is exact, the smallest eigenvalue of its symmetric part). Otherwise no
search proves it: a state that creates energy ``fails``; none found is ``not proven``, with the
search's coverage, never "holds" (issue 25: a cone of negative power 0.1 rad wide was missed).
Residuals are relative to the gross power ``sum_k |v_r,k (D v_r)_k|`` (each term a power, so
the figure does not depend on units).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..dynamics.validation import dissipation_search
from ..errors import VmpinError
from .report import state_record
from .tolerances import DISSIPATION_TOL


@dataclass
class Dissipativity:
    holds: bool
    min_rel_power: float          #: smallest v_r^T D v_r / sum_k |v_r,k (D v_r)_k| found (0: no damping)
    tolerance: float
    reason: str
    directions: int = 0
    worst_state: dict[str, Any] = field(default_factory=dict)
    status: str = "proven"        #: "proven" (holds), "not proven" (nothing found, no argument), "fails"

    @property
    def refuted(self) -> bool:
        """A state that creates energy was found (``not proven`` is not refuted)."""
        return self.status == "fails"

    def to_dict(self) -> dict[str, Any]:
        return {"holds": self.holds, "status": self.status, "min_rel_power": self.min_rel_power,
                "tolerance": self.tolerance, "reason": self.reason, "directions": self.directions,
                "worst_state": self.worst_state}


def _power(f, q: np.ndarray, v_c: np.ndarray, v_r: np.ndarray) -> tuple[float, float]:
    """``v_r^T D v_r`` and the gross power at the relative velocity ``v_r``."""
    Dv = f.damping(q, v_c + v_r) @ v_r
    return float(v_r @ Dv), float(np.abs(v_r * Dv).sum())


def _candidates(f, robot, q: np.ndarray) -> list[np.ndarray]:
    """Relative velocities moving the robot rigidly with each non-structural link's worst twist."""
    env, out = robot.environment, []
    if not robot.has_free_flyer:                      # no base to carry a link's twist
        return out
    try:
        q_pin, _ = f.to_pinocchio(q, np.zeros(f.nv))
        jacobians = env.damped_jacobians(q_pin)
    except (NotImplementedError, AttributeError):
        return out
    for body, Pb in zip(env.damped, jacobians):
        r = body.record
        if r.structurally_dissipative:
            continue
        _, e = dissipation_search(r.quadratic_damping, r.signed_damping)
        v_pin = np.zeros(robot.nv)
        v_pin[:6] = np.linalg.solve(Pb[:, :6], e)      # joints at rest: the link's twist through the base
        try:
            _, v = f.from_pinocchio(q_pin, v_pin)
        except (NotImplementedError, VmpinError):      # no inverse map (a user's), or singular there
            continue
        out.append(np.asarray(v, dtype=float))
    return out


def _speed(a: float, b: float, sampled: float) -> float:
    """The speed to judge a direction with power ``s^2 a + s^3 b`` at: the sampled one when it
    dissipates at every speed, else one where it does not."""
    if a < 0 and b > 0:
        return 0.5 * -a / b               # negative below -a / b
    if a > 0 and b < 0:
        return 2.0 * a / -b               # negative beyond a / |b|
    return sampled


def dissipativity(f, robot, states) -> Dissipativity:
    """Judge ``v_r^T D v_r >= 0`` over the sampled directions, at every speed along each."""
    env = robot.environment
    if not env.has_damping:
        return Dissipativity(True, 0.0, DISSIPATION_TOL, "no hydrodynamic damping: D = 0, so v_r^T D v_r = 0 at "
                             "every state")
    if not hasattr(f, "damping"):
        return Dissipativity(True, 0.0, DISSIPATION_TOL, "the formulation gives no damping(q, v): nothing to judge")
    structural = all(b.record.structurally_dissipative for b in env.damped)
    worst, worst_state, tested = np.inf, {}, 0
    for index, (q, v) in enumerate(states):
        v_c = v - f.relative_velocity(q, v) if hasattr(f, "relative_velocity") else np.zeros(f.nv)
        D0 = f.damping(q, v_c)                           # D at rest relative to the water: the s^2 part
        directions = [v - v_c] + (_candidates(f, robot, q) if not structural and index == 0 else [])
        for d0 in directions:
            n = float(np.linalg.norm(d0))
            if n == 0:
                continue
            for d in (d0 / n, -d0 / n):
                tested += 1
                a = float(d @ D0 @ d)
                b = _power(f, q, v_c, d)[0] - a
                s = _speed(a, b, n)
                p, gross = _power(f, q, v_c, s * d)
                rel = p / gross if gross > 0 else 0.0
                if not np.isfinite(rel):
                    rel = -np.inf
                if rel < worst:
                    worst, worst_state = rel, {**state_record(q, v_c + s * d), "v_r": (s * d).tolist(), "power": p}
    found = not bool(worst >= -DISSIPATION_TOL)
    status = "fails" if found else "proven" if structural else "not proven"
    if status == "proven":
        reason = ("every damped link's linear and |nu|-quadratic terms are positive semidefinite and none is signed: "
                  f"v_r^T D v_r >= 0 at every state (also {tested} sampled directions, every speed)")
    elif status == "not proven":
        reason = ("not proven: a damped link has a term that is signed or does not dissipate on its own, so no "
                  f"argument covers every state; searched {tested} sampled directions of v_r, every speed along each (power "
                  "s^2 a + s^3 b), and the worst twist of each such link (4,096 random directions, the axes and "
                  "their pairs, the eigenvectors of its negative terms, refined from the 8 lowest): no energy "
                  "created there")
    else:
        v_r = ", ".join(f"{x:.4g}" for x in worst_state["v_r"])
        reason = (f"energy created: v_r^T D v_r = {worst_state['power']:.3g} at v_r = [{v_r}] (q: worst_state; "
                  f"{tested} directions searched, every speed along each)")
    return Dissipativity(status == "proven", float(worst), DISSIPATION_TOL, reason, tested, worst_state, status)
