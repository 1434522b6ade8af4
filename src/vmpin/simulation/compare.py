"""A run checked against the independent ``aba`` reference (``aba_reference.py``), with a
tolerance that the two runs' own accuracy sets.

Both integrators are of order 4, so halving the step estimates each one's error,
``|x(h) - x(h/2)| * 16/15``: for an error ratio r the error is ``15 r / (16 (r - 1))`` times the
estimate, within 3 % of it for the ratios 12 to 20 measured on vmpin's test models (and 1.25
times it even for r = 4). The deviation between the formulation's run and the reference,
mapped to Pinocchio's coordinates (``pin.difference`` for q, plain for v), must be within twice
the sum of the two estimates (room for the errors' directions and for runs not yet in the
asymptotic regime), plus a round-off floor of
``1e-10 (1 + max|v| T)``. A formulation whose M or C v is wrong by 1 % deviates by more than
a thousand times that (tests).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin

from .aba_reference import reference_run
from .run import simulate
from .trajectory import Trajectory


@dataclass
class Comparison:
    """The largest deviation from the reference over the run, and the tolerance it is held to."""

    deviation: float
    tolerance: float
    error_estimate: float           #: of the formulation's run (step halving)
    reference_estimate: float       #: of the reference run

    @property
    def holds(self) -> bool:
        return bool(self.deviation <= self.tolerance)

    def to_dict(self) -> dict[str, Any]:
        return {"holds": self.holds, "deviation": self.deviation, "tolerance": self.tolerance,
                "error_estimate": self.error_estimate, "reference_estimate": self.reference_estimate}


def deviation(model: pin.Model, q_a: np.ndarray, v_a: np.ndarray, q_b: np.ndarray, v_b: np.ndarray) -> float:
    """Largest ``|pin.difference(q_a, q_b)| + |v_a - v_b|`` over the rows (Pinocchio coordinates)."""
    return max(float(np.linalg.norm(pin.difference(model, qa, qb)) + np.linalg.norm(va - vb))
               for qa, va, qb, vb in zip(q_a, v_a, q_b, v_b))


def compare_with_reference(robot: Any, trajectory: Trajectory, formulation: Any, tau: Any = None,
                           **options: Any) -> Comparison:
    """Run the reference at ``dt`` and ``dt/2``, and ``formulation`` again at ``dt/2``, from
    ``trajectory``'s initial state, under the same gravity (``robot.model.gravity``; a robot with
    hydrodynamics: :class:`~vmpin.errors.ReferenceUnavailable`); ``tau`` as given to
    :func:`simulate` (mapped to Pinocchio's coordinates for the reference: ``tau_pin = T^-T tau``)."""
    f = robot.formulation(formulation) if isinstance(formulation, str) else formulation
    dt, duration = trajectory.dt, float(trajectory.t[-1])
    force = _pinocchio_torque(f, tau, robot)
    q0, v0 = trajectory.q_pinocchio[0], trajectory.v_pinocchio[0]
    ref = reference_run(robot, q0, v0, duration, dt, force)       # first: it refuses a robot in water
    ref_half = reference_run(robot, q0, v0, duration, dt / 2, force)
    half = simulate(robot, f, trajectory.q[0], trajectory.v[0], duration, dt / 2, tau,
                    trajectory.integrator, **options)
    model = robot.model
    own = deviation(model, trajectory.q_pinocchio, trajectory.v_pinocchio, half.q_pinocchio[::2],
                    half.v_pinocchio[::2]) * 16 / 15
    theirs = deviation(model, ref.q, ref.v, ref_half.q[::2], ref_half.v[::2]) * 16 / 15
    floor = 1e-10 * (1.0 + float(np.max(np.abs(ref.v))) * duration)
    found = deviation(model, trajectory.q_pinocchio, trajectory.v_pinocchio, ref.q, ref.v)
    return Comparison(found, 2 * (own + theirs) + floor, own, theirs)


def _pinocchio_torque(f: Any, tau: Any, robot: Any = None):
    """``tau`` (formulation coordinates) as a force on Pinocchio's state: ``T^-T tau(from_pinocchio(q, v))``.
    With mimic joints ``T = G T_red`` maps the independent rates, and the force is the reduced one,
    ``G^T tau_pin = T_red^-T tau`` (``T_red``: the rows of ``T`` of the independent coordinates, where
    ``G`` is the identity), which the reference's reduced equations take."""
    if tau is None:
        return None
    mimic = getattr(robot, "mimic", None)
    keep = mimic.reduction().keep_v if mimic else None
    if not (callable(tau) or hasattr(tau, "torque")):
        constant = np.asarray(tau, dtype=float)
        fn = lambda t, q, v: constant                                     # noqa: E731
    else:
        fn = tau.torque if hasattr(tau, "torque") else tau

    def force(t: float, q_pin: np.ndarray, v_pin: np.ndarray) -> np.ndarray:
        q, v = f.from_pinocchio(q_pin, v_pin)
        T = np.asarray(f.velocity_transform(q), dtype=float)
        if keep is not None and T.shape[0] != T.shape[1]:
            T = T[keep]
        return np.linalg.solve(T.T, np.asarray(fn(t, q, v), dtype=float))

    return force
