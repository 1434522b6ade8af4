"""A controller's vehicle force produced by the robot's thrusters (``vmpin simulate --thrusters``).

The wrapped controller asks a generalized force ``tau`` in its formulation's coordinates. The
vehicle's part (its first six coordinates) is what the thrusters must give: the thrusts are
allocated on those rows of the formulation's thruster matrix ``B_f(q)``
(:meth:`Formulation.thruster_matrix`, :func:`vmpin.allocation.allocate_columns`: exact when the
limits allow, bounded least squares when they bind), and the applied force is

    tau_applied = [ (B_f u)_vehicle ;  tau_joints ]

(the joint motors give the joints what was asked, whatever the thrusters on arm links add
there). When a thruster saturates, ``tau_applied != tau``: the run then integrates what was
applied, and a Lyapunov function's rate is reported with it. For Slotine-Li (``V = 1/2 s^T M s``)
``V_dot = -s^T K s + 1/2 s^T (Mdot - 2C) s + s^T (tau_applied - tau)``: the last term is added
to the wrapped controller's ``V_dot`` (``V_dot_asked`` keeps the one without it).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..allocation import allocate_columns
from ..errors import InvalidOption


class ThrusterActuation:
    """``controller`` with its vehicle force produced by ``robot.thrusters``."""

    def __init__(self, robot: Any, controller: Any) -> None:
        if not robot.thrusters:
            raise InvalidOption(f"{robot.name} has no thrusters (robot.thrusters is empty); nothing to allocate",
                                option="--thrusters")
        if not robot.has_free_flyer:
            raise InvalidOption(f"{robot.name}: thrusters move a free-flyer vehicle; it has none", option="--thrusters")
        self.robot, self.controller = robot, controller
        self.formulation = controller.formulation
        self.name = f"{controller.name} through thrusters"
        self.lo = np.array([t.thrust_min for t in robot.thrusters])
        self.hi = np.array([t.thrust_max for t in robot.thrusters])

    def actuate(self, t: float, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, Any]:
        """``(asked, applied, allocation)`` at a state."""
        asked = np.asarray(self.controller.torque(t, q, v), dtype=float)
        B = self.formulation.thruster_matrix(q)
        allocation = allocate_columns(B[:6], asked[:6], self.lo, self.hi)
        applied = asked.copy()
        applied[:6] = B[:6] @ allocation.thrust
        return asked, applied, allocation

    def torque(self, t: float, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.actuate(t, q, v)[1]

    def record(self, t: float, q: np.ndarray, v: np.ndarray) -> dict[str, float]:
        out = dict(self.controller.record(t, q, v)) if hasattr(self.controller, "record") else {}
        asked, applied, allocation = self.actuate(t, q, v)
        if "V_dot" in out and hasattr(self.controller, "reference"):
            v_r = self.controller.reference(t, q, v)[0]
            out["V_dot_asked"] = out["V_dot"]
            out["V_dot"] = out["V_dot"] + float((v - v_r) @ (applied - asked))
        out.update({f"thrust.{th.name}": float(u) for th, u in zip(self.robot.thrusters, allocation.thrust)})
        out["thrusters_saturated"] = float(np.count_nonzero(allocation.saturated))
        out["allocation_residual"] = allocation.residual
        out["tau_norm"] = float(np.linalg.norm(applied))
        return out
