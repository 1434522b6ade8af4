"""What the controllers share: the protocol ``vmpin.simulate`` drives, gains, the model terms
a controller cancels, and ``Mdot`` by central differences on the manifold.

A controller is built on one formulation and works in its coordinates: ``torque(t, q, v)`` is
the generalized force of the control law (called at every stage of the integrator), and
``record(t, q, v)`` the numbers its stability proof is about (called once per step): the
Lyapunov function ``V``, its derivative ``V_dot`` from the proof's formula, the term
``skew_term`` that Property 2 makes vanish, and ``tracking_error``.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import numpy as np

from ..errors import InvalidOption, VmpinError
from ..simulation.coordinates import Coordinates
from ..simulation.forward import ForwardDynamics


@runtime_checkable
class Controller(Protocol):
    """The protocol of a controller for :func:`vmpin.simulate` (its ``tau=`` argument)."""

    name: str
    formulation: Any

    def torque(self, t: float, q: np.ndarray, v: np.ndarray) -> np.ndarray: ...
    def record(self, t: float, q: np.ndarray, v: np.ndarray) -> dict[str, float]: ...


def gain(value: Any, n: int, what: str) -> np.ndarray:
    """A symmetric positive-definite ``n x n`` gain from a number (``value I``), a vector
    (diagonal) or a matrix; :class:`VmpinError` naming ``what`` otherwise."""
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0:
        arr = float(arr) * np.eye(n)
    elif arr.ndim == 1 and arr.shape == (n,):
        arr = np.diag(arr)
    if arr.shape != (n, n) or not np.all(np.isfinite(arr)):
        raise InvalidOption(f"gain {what} must be a number, {n} numbers or an {n} x {n} matrix of finite "
                            f"numbers, got shape {np.shape(value)}")
    if not np.allclose(arr, arr.T, rtol=1e-12, atol=0) or np.linalg.eigvalsh(0.5 * (arr + arr.T))[0] <= 0:
        raise InvalidOption(f"gain {what} must be symmetric positive definite")
    return 0.5 * (arr + arr.T)


class ModelTerms:
    """``M``, ``C``, ``D``, ``g`` and the current of one formulation as the control laws use them:
    the plant that ``vmpin.simulate`` integrates (``simulation/forward.py``: ``D`` and ``g`` are
    zero unless the formulation has ``damping`` / ``restoring``; every built-in one has both)."""

    def __init__(self, formulation: Any, model: Any) -> None:
        self.f = formulation
        self.space = Coordinates.of(formulation, model)
        self.plant = ForwardDynamics(formulation)
        self.damping = self.plant.damping
        self.restoring = self.plant.restoring
        # Which terms the robot's environment decides (a built-in formulation's inherited methods):
        # those are skipped at a call where the robot, as it is then, makes them zero (no gravity;
        # no fluid), read at every call as ``simulation/forward.py`` reads them.
        from ..formulations.base import Formulation
        from ..formulations.velocity_change import VelocityChange

        kind = type(formulation)
        builtin = isinstance(formulation, Formulation) and getattr(formulation, "robot", None) is not None
        self._robot = formulation.robot if builtin else None
        self._environment_restoring = builtin and kind.restoring is Formulation.restoring
        self._environment_damping = builtin and kind.damping is Formulation.damping
        self._environment_current = builtin and (isinstance(formulation, VelocityChange) or all(
            getattr(kind, name) is getattr(Formulation, name)
            for name in ("current_velocity", "relative_velocity", "current_acceleration")))

    def _dry(self) -> bool:
        return self._robot is not None and getattr(self._robot, "hydrodynamics", None) is None

    def inertia_and_coriolis(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(M(q), C(q, v))`` in one call where the formulation has one (the same numbers)."""
        both = getattr(self.f, "inertia_and_coriolis", None)
        if both is None:
            return self.inertia(q), self.coriolis(q, v)
        M, C = both(q, v)
        return np.asarray(M, dtype=float), np.asarray(C, dtype=float)

    def inertia(self, q: np.ndarray) -> np.ndarray:
        return np.asarray(self.f.inertia(q), dtype=float)

    def coriolis(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return np.asarray(self.f.coriolis(q, v), dtype=float)

    def damping_matrix(self, q: np.ndarray, v: np.ndarray) -> np.ndarray | None:
        if self.damping is None or (self._environment_damping and self._dry()):
            return None
        return np.asarray(self.damping(q, v), dtype=float)

    def current(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
        """``(v_c, d/dt v_c)``: the water's velocity in these coordinates and its rate along ``v``
        (None in still water). The plant is then ``M (v_dot - vc_dot) + C(q, w) w + D w + g = tau``,
        ``w = v - v_c``."""
        if self._environment_current and self._dry():
            return None
        v_c = self.plant.current(q, v)
        return None if v_c is None else (v_c, self.plant.current_rate(q, v))

    def gravity(self, q: np.ndarray) -> np.ndarray | float:
        """``g(q)``, or 0 without a ``restoring`` (and where the model's gravity is zero: buoyancy
        scales with it)."""
        if self.restoring is None:
            return 0.0
        if self._environment_restoring:
            g = self._robot.model.gravity.linear              # three reads: a fraction of ``any()``'s cost
            if g[0] == 0.0 and g[1] == 0.0 and g[2] == 0.0:
                return 0.0
        return np.asarray(self.restoring(q), dtype=float)

    def inertia_rate(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``Mdot`` along ``v`` by central differences of ``M`` on the manifold:
        ``(M(exp(h xi) q) - M(exp(-h xi) q)) / 2h``, ``xi`` the configuration tangent of ``v``;
        ``h`` moves the fastest coordinate by 1e-5 (truncation ~ 1e-10, round-off ~ 1e-11 of |M|)."""
        xi = self.space.tangent(q, v)
        speed = float(np.max(np.abs(xi)))
        if speed == 0.0:
            return np.zeros((len(v), len(v)))
        h = 1e-5 / speed
        forward = self.inertia(self.space.step(q, xi, h))
        backward = self.inertia(self.space.step(q, xi, -h))
        return (forward - backward) / (2 * h)

    def physical_error(self, q: np.ndarray, q_d: np.ndarray) -> float:
        """``|pin.difference(q_pin, q_d_pin)|``: the distance on the manifold, the same measure in
        every formulation (metres and radians together)."""
        import pinocchio as pin

        zero = np.zeros(self.f.nv)
        q_pin, _ = self.f.to_pinocchio(q, zero)
        qd_pin, _ = self.f.to_pinocchio(q_d, zero)
        return float(np.linalg.norm(pin.difference(self.space.model, q_pin, qd_pin)))
