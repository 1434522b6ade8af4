"""A reference run that shares nothing with vmpin's formulations or integrators:
Pinocchio's ``aba`` for the accelerations and the Runge-Kutta-Munthe-Kaas method of order 4
on the configuration manifold (Munthe-Kaas, BIT 38, 1998) for the steps.

RKMK works in the exponential coordinates ``xi`` around the step's start ``q0``,
``q = pin.integrate(q0, xi)``, where the ODE is ``xi_dot = dexp_xi^-1 v`` with
``dexp_xi = pin.dIntegrate(q0, xi, ARG1)`` (the Jacobian of the exponential): classical RK4
on ``(xi, v)``, then one ``pin.integrate``. vmpin's ``rk4`` (commutator-free, no
``dexp``) and this method are different fourth-order schemes; their difference on one
run is the integrators' error, of order ``dt^4``.

The physics is the rigid body under the model's gravity (``robot.model.gravity`` as it is at
the call: ``vmpin.simulate``'s, which reads the same vector). ``aba`` cannot take a fluid's
added mass (its force depends on the acceleration, and a 6 x 6 added mass is no rigid-body
inertia), so a robot with hydrodynamics is refused (:class:`~vmpin.errors.ReferenceUnavailable`)
unless the caller asks for the dry rigid body (``dry=True``).

With mimic joints (``robot.mimic``: ``v = G v_red``, ``G`` constant) the system is the reduced
one, and so is the reference: Lagrange's equations of the independent coordinates,
``G^T M G a_red = tau_red - G^T h(q, v)`` with Pinocchio's ``crba`` and ``nonLinearEffects``
(``h``: Coriolis, centrifugal and gravity), ``a = G a_red``; ``tau`` is then the reduced
generalized force ``tau_red = G^T tau`` (one entry per independent coordinate). Integrating the
unconstrained model (``aba``) would let the mimic joints drift off their constraints.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin

from ..errors import ReferenceUnavailable
from ..state import as_vector


@dataclass
class ReferenceRun:
    """States of an ``aba`` run in Pinocchio's coordinates, one row per step."""

    t: np.ndarray
    q: np.ndarray
    v: np.ndarray


def fluid_terms(robot: Any) -> list[str]:
    """The terms of ``robot``'s fluid (``robot.environment``) that the ``aba`` reference leaves out."""
    env = robot.environment
    found = [("added mass", env.has_added_mass), ("damping", env.has_damping),
             ("buoyancy", bool(env.restoring_terms.bodies)), ("a current", bool(np.any(env.current)))]
    return [name for name, present in found if present]


def reference_run(robot: Any, q0: Any, v0: Any, duration: float, dt: float,
                  tau: Callable[[float, np.ndarray, np.ndarray], Any] | Any = None, *,
                  dry: bool = False) -> ReferenceRun:
    """Integrate ``aba`` from the Pinocchio state ``(q0, v0)`` (``tau``: None, a vector or
    ``callable(t, q, v)`` in Pinocchio's coordinates) under the model's gravity (zero it with
    ``robot.model.gravity.setZero()`` for a gravity-free run, as ``vmpin.simulate`` reads it too).

    Raises:
        ReferenceUnavailable: the robot has hydrodynamics, which ``aba`` cannot take; ``dry=True``
            runs the rigid body under gravity alone anyway (a comparison the caller must want).
    """
    terms = fluid_terms(robot)
    if terms and not dry:
        raise ReferenceUnavailable(
            f"{robot.name} has hydrodynamics ({', '.join(terms)}): the aba reference is the rigid body under "
            "gravity alone (Pinocchio's aba cannot take an added mass, whose force depends on the acceleration); "
            "compare with hydrodynamics=False, or pass dry=True to run the dry rigid body anyway", terms=terms)
    model = robot.model.copy()
    data = model.createData()
    mimic = getattr(robot, "mimic", None)
    G = mimic.reduction().G if mimic else None
    nv = model.nv
    n_tau = nv if G is None else G.shape[1]           # the size of tau: the reduced force with mimic joints
    if tau is None:
        force: Callable = lambda t, q, v: np.zeros(n_tau)                  # noqa: E731
    elif callable(tau):
        force = lambda t, q, v: as_vector(tau(t, q, v), n_tau, "tau")      # noqa: E731
    else:
        constant = as_vector(tau, n_tau, "tau")
        force = lambda t, q, v: constant                                    # noqa: E731
    steps = int(round(duration / dt))
    q = robot.state_space.check_q(q0)
    v = robot.state_space.check_v(v0).copy()
    ts, qs, vs = [0.0], [q], [v]
    arg = pin.ArgumentPosition.ARG1

    def acceleration(t: float, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        if G is None:
            return pin.aba(model, data, q, v, force(t, q, v)).copy()
        M = pin.crba(model, data, q)
        M = np.triu(M) + np.triu(M, 1).T
        h = pin.nonLinearEffects(model, data, q, v)
        return G @ np.linalg.solve(G.T @ M @ G, force(t, q, v) - G.T @ h)

    def derivative(t: float, q_start: np.ndarray, xi: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        q = pin.integrate(model, q_start, xi)
        return np.linalg.solve(pin.dIntegrate(model, q_start, xi, arg), v), acceleration(t, q, v)

    for k in range(steps):
        t = k * dt
        x1, a1 = derivative(t, q, np.zeros(nv), v)
        x2, a2 = derivative(t + dt / 2, q, dt / 2 * x1, v + dt / 2 * a1)
        x3, a3 = derivative(t + dt / 2, q, dt / 2 * x2, v + dt / 2 * a2)
        x4, a4 = derivative(t + dt, q, dt * x3, v + dt * a3)
        q = pin.normalize(model, pin.integrate(model, q, dt / 6 * (x1 + 2 * x2 + 2 * x3 + x4)))
        v = v + dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
        ts.append((k + 1) * dt), qs.append(q), vs.append(v)
    return ReferenceRun(np.array(ts), np.array(qs), np.array(vs))
