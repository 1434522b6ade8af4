"""Fixed-step integrators on a formulation's configuration space (``coordinates.py``).

``rk4``: the commutator-free Runge-Kutta method of order 4 (Celledoni, Marthinsen, Owren,
"Commutator-free Lie group methods", FGCS 19(3), 2003): the stages of classical RK4, and
the update composed of two exponential steps,

    q1 = exp(h (1/4 K1 + 1/6 K2 + 1/6 K3 - 1/12 K4)) then exp(h (-1/12 K1 + 1/6 K2 + 1/6 K3 + 1/4 K4)),

the fourth stage starting from the second (``exp(h (K3 - K1/2))`` from ``Q2``). In a vector
space (euler-zyx) it is classical RK4. Classical RK4 with a single ``pin.integrate`` of
the averaged tangent is only of order 2 on SE(3) (it drops the commutators of the
stages' twists; measured: the error falls by 4, not 16, when ``h`` halves).

``semi-implicit-euler`` (symplectic Euler): ``v1 = v + h a(q, v)``, then ``q1 = exp(h T(q) v1) q``; order 1.

Both return an estimate of the step's error for the run's guard: the difference of the
velocity update from a lower-order companion that reuses ``a1 = a(t + h, q1, v1)`` (the next
step's first stage, so it costs nothing): ``h/6 |a1 - K4_v|`` for rk4 (the companion with
weights 1/6, 1/3, 1/3, 0 on the stages and 1/6 on ``a1`` is of order 3), ``h/2 |a1 - a0|``
for Euler (against the trapezoidal rule).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .coordinates import Coordinates

#: ``(t, q, v) -> v_dot``
Acceleration = Callable[[float, np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class Step:
    """One step's result: the new state, the last stage's velocity derivative (for the
    error estimate) and the weight of ``a1 - last`` in that estimate."""

    q: np.ndarray
    v: np.ndarray
    last: np.ndarray
    weight: float


def rk4(space: Coordinates, accel: Acceleration, t: float, q: np.ndarray, v: np.ndarray, h: float,
        a0: np.ndarray) -> Step:
    """One commutator-free RK4 step from ``(q, v)`` at ``t`` (``a0 = accel(t, q, v)``)."""
    K1 = space.tangent(q, v)
    q2 = space.step(q, K1, h / 2)
    v2 = v + (h / 2) * a0
    a2 = accel(t + h / 2, q2, v2)
    K2 = space.tangent(q2, v2)
    q3 = space.step(q, K2, h / 2)
    v3 = v + (h / 2) * a2
    a3 = accel(t + h / 2, q3, v3)
    K3 = space.tangent(q3, v3)
    q4 = space.step(q2, K3 - 0.5 * K1, h)
    v4 = v + h * a3
    a4 = accel(t + h, q4, v4)
    K4 = space.tangent(q4, v4)
    q1 = space.step(q, (K1 / 4 + K2 / 6 + K3 / 6 - K4 / 12), h)
    q1 = space.step(q1, (-K1 / 12 + K2 / 6 + K3 / 6 + K4 / 4), h)
    v1 = v + (h / 6) * (a0 + 2 * a2 + 2 * a3 + a4)
    return Step(space.normalized(q1), v1, a4, h / 6)


def semi_implicit_euler(space: Coordinates, accel: Acceleration, t: float, q: np.ndarray, v: np.ndarray,
                        h: float, a0: np.ndarray) -> Step:
    """One symplectic Euler step: the velocity first, then the configuration with the new velocity."""
    v1 = v + h * a0
    q1 = space.step(q, space.tangent(q, v1), h)
    return Step(space.normalized(q1), v1, a0, h / 2)


#: Integrators by name, with their order (the tests measure it).
INTEGRATORS: dict[str, tuple[Callable[..., Step], int]] = {
    "rk4": (rk4, 4),
    "semi-implicit-euler": (semi_implicit_euler, 1),
}
