"""What the checks need from any formulation, and how they get it from the published protocol.

The published protocol is ``name nq nv inertia coriolis inertia_dot bias random_state
to_pinocchio from_pinocchio`` (:data:`PROTOCOL`). The checks also move along a velocity
(``integrate``) and map velocities (``velocity_transform``); an object without them gets
them derived from ``to_pinocchio``/``from_pinocchio`` (:class:`Derived`):

    integrate(q, v, dt)   = from_pinocchio(pin.integrate(q_pin, dt v_pin))
    velocity_transform(q) = [to_pinocchio(q, e_k)[1] for each k]    (v_pin = T v is linear in v)

Everything a formulation returns passes :func:`finite`: NaN or inf raises
:class:`~vmpin.errors.NonFiniteOutput`, which the checks report as a failed verdict
with its state (NaN fails every comparison, so an unguarded one would be dropped).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pinocchio as pin

from ..errors import InvalidFormulation, InvalidState, NonFiniteOutput
from ..formulations.base import Formulation, infer_unbounded_coordinates

#: The published formulation protocol (README, ``FormulationProtocol``).
PROTOCOL = ("name", "nq", "nv", "inertia", "coriolis", "inertia_dot", "bias", "random_state", "to_pinocchio",
            "from_pinocchio")
#: What a failure of a formulation's own output is: reported, never raised out of a check.
OUTPUT_FAILURES = (NonFiniteOutput, InvalidState)


def finite(value: Any, what: str, shape: tuple[int, ...] | None = None) -> np.ndarray:
    """``value`` as a float array; NaN or inf raises :class:`NonFiniteOutput` naming ``what``."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InvalidFormulation(f"{what} returned {type(value).__name__}: {exc}") from None
    if shape is not None and arr.shape != shape:
        raise InvalidFormulation(f"{what} must return shape {shape}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise NonFiniteOutput(f"{what} returned NaN or inf", what=what)
    return arr


class Derived:
    """A protocol object with ``integrate`` and ``velocity_transform`` derived where it lacks them."""

    def __init__(self, f: Any, robot: Any) -> None:
        self._f, self.robot = f, robot

    def __getattr__(self, name: str) -> Any:
        return getattr(self._f, name)

    def __repr__(self) -> str:
        return f"<{type(self._f).__name__} '{self._f.name}' (integrate, velocity_transform derived)>"

    def from_pinocchio(self, q: np.ndarray, v: np.ndarray | None) -> tuple[np.ndarray, np.ndarray | None]:
        """The object's own ``from_pinocchio(q, v)``; asked for q alone (``v`` None), it gets zeros
        of size nv, as the protocol names only arrays."""
        if v is not None:
            return self._f.from_pinocchio(q, v)
        return self._f.from_pinocchio(q, np.zeros(self.robot.model.nv))[0], None

    def velocity_transform(self, q: np.ndarray) -> np.ndarray:
        if hasattr(self._f, "velocity_transform"):
            return self._f.velocity_transform(q)
        cols = [finite(self._f.to_pinocchio(q, e)[1], f"{self._f.name}: to_pinocchio v", (self.robot.nv,))
                for e in np.eye(self._f.nv)]
        return np.column_stack(cols)

    def integrate(self, q: np.ndarray, v: np.ndarray, dt: float) -> np.ndarray:
        if hasattr(self._f, "integrate"):
            return self._f.integrate(q, v, dt)
        q_pin, v_pin = self._f.to_pinocchio(q, v)
        q_pin = self.robot.state_space.check_q(finite(q_pin, f"{self._f.name}: to_pinocchio q"))
        v_pin = finite(v_pin, f"{self._f.name}: to_pinocchio v", (self.robot.nv,))
        moved = pin.integrate(self.robot.model, q_pin, dt * v_pin)
        return finite(self.from_pinocchio(moved, None)[0], f"{self._f.name}: from_pinocchio q")

    def unbounded_coordinates(self) -> dict[int, str]:
        declared = getattr(self._f, "unbounded_coordinates", None)
        if declared is not None:
            return declared()
        return infer_unbounded_coordinates(self, self.robot.model)


def adapt(f: Any, robot: Any) -> Any:
    """``f`` itself if it is a built-in or already has what the checks need, else :class:`Derived`."""
    if isinstance(f, Formulation):
        return f
    missing = [attr for attr in PROTOCOL if not hasattr(f, attr)]
    if missing:
        raise InvalidFormulation(f"{type(f).__name__} lacks {', '.join(missing)} of the formulation protocol "
                                 f"({' '.join(PROTOCOL)}); or wrap plain functions in vmpin.UserFormulation")
    needs = ("integrate", "velocity_transform", "unbounded_coordinates")
    return f if all(hasattr(f, attr) for attr in needs) else Derived(f, robot)


def unbounded_coordinates(f: Any) -> dict[int, str]:
    """Velocity index -> name of each unbounded position of ``f`` (declared, or inferred)."""
    return f.unbounded_coordinates()
