"""Thrust allocation: the thrusts that give the vehicle a wrench (Fossen, *Handbook of Marine
Craft Hydrodynamics and Motion Control*, 2021, Sec. 11.2).

With ``B`` the 6 x n thrust configuration matrix (:meth:`Robot.thruster_matrix`) and ``w`` the
wanted wrench on the vehicle (force then moment, its body frame):

- when the minimum-norm solution ``u = B^+ w`` (numpy's ``lstsq``) meets ``B u = w`` and the
  thrust limits, it is the answer (``saturated`` all False);
- otherwise the limits bind (or ``w`` is out of ``B``'s range): a bounded least-squares
  solution ``argmin |B u - w|`` over ``lo <= u <= hi`` (SciPy's ``lsq_linear``, bounded-variable
  least squares), whose ``residual`` says how far from ``w`` the achieved wrench is. When several
  thrust sets reach the same residual, it is the one the solver finds, not the least-norm one.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import InvalidOption
from .models.robot import Robot
from .state import as_vector

#: ``B u = w`` counts as met within this relative error (round-off of ``lstsq`` on n <= 100
#: thrusters is ~1e-15; 1e-10 leaves room for ill-conditioned layouts).
EXACT = 1e-10


@dataclass(frozen=True)
class Allocation:
    """Thrusts for a wrench: ``thrust`` (n, N), the ``achieved`` wrench ``B thrust``, the
    ``residual`` ``|B thrust - wrench|``, and which thrusters sit at a limit (``saturated``)."""

    thrust: np.ndarray
    achieved: np.ndarray
    residual: float
    saturated: np.ndarray
    method: str

    @property
    def exact(self) -> bool:
        """The wanted wrench is reached (within :data:`EXACT` of its size)."""
        return self.residual <= EXACT * max(1.0, float(np.linalg.norm(self.achieved)))


def allocate(robot: Robot, wrench: object, q: object = None) -> Allocation:
    """Thrusts of ``robot.thrusters`` that give the vehicle ``wrench`` (6,), at Pinocchio's ``q``
    (the neutral configuration by default; it matters for thrusters on arm links)."""
    if not robot.thrusters:
        raise InvalidOption(f"{robot.name} has no thrusters (robot.thrusters is empty)", option="thrusters")
    w = as_vector(wrench, 6, "wrench")
    B = robot.thruster_matrix(None if q is None else q)
    lo = np.array([t.thrust_min for t in robot.thrusters])
    hi = np.array([t.thrust_max for t in robot.thrusters])
    return allocate_columns(B, w, lo, hi)


def allocate_columns(B: np.ndarray, w: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> Allocation:
    """Thrusts ``lo <= u <= hi`` with ``B u`` as close to ``w`` as they can be (module docstring):
    the matrix-level step, for any rows of a thruster matrix (a formulation's vehicle rows)."""
    u = np.linalg.lstsq(B, w, rcond=None)[0]
    scale = max(1.0, float(np.linalg.norm(w)))
    if np.linalg.norm(B @ u - w) <= EXACT * scale and np.all(u >= lo) and np.all(u <= hi):
        return _result(B, u, w, lo, hi, "minimum norm")
    from scipy.optimize import lsq_linear

    bounded = np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))
    solution = lsq_linear(B, w, bounds=(lo, hi), method="bvls" if bounded else "trf", tol=1e-12)
    return _result(B, np.clip(solution.x, lo, hi), w, lo, hi, "bounded least squares")


def _result(B: np.ndarray, u: np.ndarray, w: np.ndarray, lo: np.ndarray, hi: np.ndarray, method: str) -> Allocation:
    achieved = B @ u
    span = np.maximum(1.0, np.abs(np.where(np.isfinite(hi), hi, 0.0)) + np.abs(np.where(np.isfinite(lo), lo, 0.0)))
    at_limit = (np.abs(u - lo) <= 1e-9 * span) | (np.abs(u - hi) <= 1e-9 * span)
    return Allocation(u, achieved, float(np.linalg.norm(achieved - w)), at_limit, method)
