"""Desired motions for the controllers: defined once in Pinocchio's coordinates (the same
physical motion for every formulation) and mapped into a formulation's.

:class:`ScrewMotion` moves the vehicle along one fixed body twist ``xi_b`` with a scalar
profile and each joint on its own sinusoid,

    q_d(t) = pin.integrate(q_c, [phi(t) xi_b; theta(t)]),   phi(t) = sin(w t),  theta_j(t) = A_j sin(w_j t + p_j),

so that its Pinocchio velocity and acceleration are exact: a one-parameter subgroup has body
twist ``phi_dot xi_b`` (no ``dexp`` correction), and 1-DoF joints are abelian. :class:`SetPoint`
holds one configuration. :func:`in_formulation` maps either into a formulation's
coordinates: ``(q, v) = from_pinocchio(q_pin, v_pin)`` and ``a = T^-1 (a_pin - Tdot v)``
with ``v_pin = T(q) v`` (``velocity_transform``; ``Tdot`` the formulation's, else central
differences along the desired motion).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin

from ..state import as_vector

#: ``t -> (q_d, v_d, a_d)``
Desired = Callable[[float], tuple[np.ndarray, np.ndarray, np.ndarray]]
#: The fields of :class:`ScrewMotion` held in its ``packed`` array, in order.
_PACKED = ("q_c", "xi_b", "omega", "joint_amplitude", "joint_omega", "joint_phase")


@dataclass
class ScrewMotion:
    """The vehicle along ``sin(omega t) xi_b`` (body twist, from ``q_c``), joints on sinusoids."""

    model: pin.Model
    q_c: np.ndarray
    xi_b: np.ndarray                    #: base twist [linear; angular] reached at phi = 1
    omega: float
    joint_amplitude: np.ndarray         #: per joint velocity index (nv - 6)
    joint_omega: np.ndarray
    joint_phase: np.ndarray
    reduction: Any = None               #: the mimic joints' (``robot.mimic.reduction()``), or None

    def __post_init__(self) -> None:
        self._pack()

    def __setattr__(self, name: str, value: Any) -> None:
        object.__setattr__(self, name, value)
        if name in _PACKED and "packed" in self.__dict__:
            self._pack()

    def __setstate__(self, state: dict) -> None:
        """A copy or an unpickled motion: its fields views of its own ``packed`` again."""
        self.__dict__.update(state)
        self._pack()

    def _pack(self) -> None:
        """:attr:`packed`: ``q_c, xi_b, omega, joint_amplitude, joint_omega, joint_phase`` in one array
        (what the compiled law reads, ``compiled_law.screw_state``); the array fields become views of
        it, so an edit in place is seen there too, and assigning a field packs again."""
        parts = [np.asarray(getattr(self, name), dtype=float).reshape(-1) for name in _PACKED]
        packed = np.concatenate(parts)
        object.__setattr__(self, "packed", packed)
        start = 0
        for name, part in zip(_PACKED, parts):
            if name != "omega":
                object.__setattr__(self, name, packed[start:start + part.size])
            start += part.size

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        w, wj = self.omega, self.joint_omega
        arg = wj * t + self.joint_phase
        xi = np.concatenate([np.sin(w * t) * self.xi_b, self.joint_amplitude * np.sin(arg)])
        v = np.concatenate([w * np.cos(w * t) * self.xi_b, self.joint_amplitude * wj * np.cos(arg)])
        a = np.concatenate([-w * w * np.sin(w * t) * self.xi_b, -self.joint_amplitude * wj * wj * np.sin(arg)])
        red = self.reduction
        if red is not None:             # mimic joints follow the joints they mimic: G is constant
            xi, v, a = (red.expand_v(red.reduce_v(x)) for x in (xi, v, a))
        return pin.integrate(self.model, self.q_c, xi), v, a


def screw_motion(robot: Any, q_c: Any = None, *, base_twist: Any = (0.2, 0.0, 0.1, 0.1, 0.3, 0.2),
                 omega: float = 1.0, joint_amplitude: float | Any = 0.3, joint_omega: float | Any = 1.5,
                 seed: int = 0) -> ScrewMotion:
    """A :class:`ScrewMotion` of ``robot`` about ``q_c`` (default: neutral): the vehicle along
    ``sin(omega t) base_twist`` (body frame, [linear; angular]; default surging 0.2 m, heaving
    0.1 m, rolling 0.1, pitching 0.3, yawing 0.2 rad), joint ``j`` by ``joint_amplitude`` at
    ``joint_omega`` rad/s with a phase drawn from ``seed``."""
    model = robot.model
    mimic = getattr(robot, "mimic", None)
    q_c = robot.neutral() if q_c is None else robot.state_space.check_q(q_c)
    if mimic:
        mimic.check_state(q_c)                 # the centre keeps the constraints: then every q_d does
    nj = model.nv - 6
    phases = np.random.default_rng(seed).uniform(0.0, 2 * np.pi, nj)
    return ScrewMotion(model, q_c, as_vector(base_twist, 6, "base_twist"), float(omega),
                       np.broadcast_to(np.asarray(joint_amplitude, dtype=float), (nj,)).copy(),
                       np.broadcast_to(np.asarray(joint_omega, dtype=float), (nj,)).copy(), phases,
                       mimic.reduction() if mimic else None)


@dataclass
class SetPoint:
    """One Pinocchio configuration, held: ``v_d = a_d = 0``."""

    q_d: np.ndarray

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        zero = np.zeros(0)
        return self.q_d, zero, zero


def in_formulation(formulation: Any, desired: Desired) -> Desired:
    """``desired`` (Pinocchio coordinates) as ``t -> (q, v, a)`` in ``formulation``'s coordinates
    (the last few times are remembered: a Runge-Kutta step asks for ``t + h/2`` twice)."""
    has_dot = hasattr(formulation, "velocity_transform_dot")
    same = getattr(formulation, "keeps_pinocchio_state", False)     # T = I: Pinocchio's own (q, v, a)
    cache: dict[float, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}

    def mapped(t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        if t in cache:
            return cache[t]
        q_pin, v_pin, a_pin = desired(t)
        if len(v_pin) == 0:                                   # a set-point
            q, _ = formulation.from_pinocchio(q_pin, None)
            zero = np.zeros(formulation.nv)
            out = np.asarray(q, dtype=float), zero, zero
        elif same:
            out = formulation.check_q(q_pin), formulation.check_v(v_pin), formulation.check_v(a_pin, "a")
        else:
            q, v = formulation.from_pinocchio(q_pin, v_pin)
            T = np.asarray(formulation.velocity_transform(q), dtype=float)
            if has_dot:
                Tdot = np.asarray(formulation.velocity_transform_dot(q, v), dtype=float)
            else:
                h = 1e-5
                Tdot = (_transform_at(formulation, desired, t + h)
                        - _transform_at(formulation, desired, t - h)) / (2 * h)
            rhs = a_pin - Tdot @ v
            a = np.linalg.solve(T, rhs) if T.shape[0] == T.shape[1] else np.linalg.lstsq(T, rhs, rcond=None)[0]
            out = np.asarray(q, dtype=float), np.asarray(v, dtype=float), a
        if len(cache) >= 4:
            cache.pop(next(iter(cache)))
        cache[t] = out
        return out

    return mapped


def _transform_at(formulation: Any, desired: Desired, t: float) -> np.ndarray:
    q, _ = formulation.from_pinocchio(desired(t)[0], None)
    return np.asarray(formulation.velocity_transform(q), dtype=float)
