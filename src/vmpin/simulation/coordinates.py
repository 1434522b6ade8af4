"""A formulation's configuration space, as integrators and controllers move on it.

Two kinds of coordinates occur (decided once per formulation, from ``to_pinocchio`` on
two sampled states):

- **Pinocchio's q** (body, pinocchio, newton-euler, mixed, inertial, a ``UserFormulation``
  without its own coordinates). The tangent of the configuration is Pinocchio's velocity
  ``xi = T(q) v`` (``to_pinocchio``'s velocity map; ``T = I`` but for mixed and inertial), a
  step is ``pin.integrate`` (per joint the exponential of its Lie group: the exact flow of
  a constant body twist), a difference is ``pin.difference`` with its Jacobians
  ``pin.dDifference``.
- **the formulation's own coordinates** (euler-zyx: position and ZYX angles in R^6, the
  joints as in Pinocchio). The tangent is ``v`` itself and a step is the formulation's
  ``integrate(q, v, dt)``, which for euler-zyx is the exact flow of a constant ``v``. The
  plant's angles are integrated without wrapping while a desired motion mapped by
  ``from_pinocchio`` wraps them to (-pi, pi]: a difference of angles is taken modulo 2 pi (the
  nearest equal angle; issue 25: across yaw = pi the error jumped by 2 pi).

- **a robot with mimic joints** (``formulations/reduced.py``: any built-in formulation on the
  independent coordinates, ``v_pin = G v_red``). The tangent is the independent coordinates'
  Pinocchio velocity ``xi = T_red v`` (``T_red``: the rows of the formulation's ``T`` of the
  independent coordinates, where ``G`` is the identity); a step is ``pin.integrate`` along
  ``G xi`` (which keeps the mimic constraints: they are linear in 1-DoF joints' q), a difference
  ``pin.difference`` on Pinocchio's configurations, restricted to the independent coordinates.

Errors for controllers are tangent vectors at ``q`` expressed in the formulation's
velocity coordinates: ``e = T(q)^-1 difference(q, q_d)``.
"""

from __future__ import annotations

import weakref
from typing import Any

import numpy as np
import pinocchio as pin

from ..errors import InvalidFormulation
from ..formulations.euler_zyx import EulerZYXFormulation
from ..formulations.reduced import MimicReduced

ARG0, ARG1 = pin.ArgumentPosition.ARG0, pin.ArgumentPosition.ARG1
#: Coordinates by formulation (``Coordinates.of``), forgotten with the formulation.
_MADE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


class Coordinates:
    """Tangents, steps and differences of one formulation's configuration ``q``."""

    def __init__(self, formulation: Any, model: pin.Model) -> None:
        self.f = formulation
        self.model = model
        self.nq, self.nv = int(formulation.nq), int(formulation.nv)
        self.euler = isinstance(formulation, EulerZYXFormulation)
        self.reduction = formulation.reduction if isinstance(formulation, MimicReduced) else None
        rng = np.random.default_rng(0)
        samples = [formulation.random_state(rng)[0] for _ in range(2)]
        self.pinocchio = not self.euler and self.nq == model.nq and self.nv == model.nv and all(
            np.allclose(formulation.to_pinocchio(q, np.zeros(self.nv))[0], q, rtol=0, atol=1e-12)
            for q in samples)
        own = self.reduction is None and (self.euler or not self.pinocchio)     # the tangent is v itself
        self.identity = own or all(np.allclose(self.transform(q), np.eye(self.nv), rtol=0, atol=1e-14)
                                   for q in samples)

    @classmethod
    def of(cls, formulation: Any, model: pin.Model) -> Coordinates:
        """The :class:`Coordinates` of ``formulation`` on ``model``, made once per pair (the kind of
        coordinates is decided from sampled states, which costs more than a short run's steps) and
        kept while the formulation lives."""
        try:
            known = _MADE.get(formulation)
        except TypeError:                        # not weakly referenceable: made afresh
            return cls(formulation, model)
        if known is not None and known.model is model:
            return known
        made = cls(formulation, model)
        _MADE[formulation] = made
        return made

    # --- the velocity map -------------------------------------------------------------
    def transform(self, q: np.ndarray) -> np.ndarray:
        """``T(q)``: formulation velocity -> configuration tangent (I in own coordinates)."""
        if self.reduction is not None:
            return np.asarray(self.f.velocity_transform(q), dtype=float)[self.reduction.keep_v]
        if not self.pinocchio:
            return np.eye(self.nv)
        if hasattr(self.f, "velocity_transform"):
            return np.asarray(self.f.velocity_transform(q), dtype=float)
        return np.column_stack([self.f.to_pinocchio(q, e)[1] for e in np.eye(self.nv)])

    def transform_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``d/dt T(q)`` along ``v`` (the formulation's, else central differences in time)."""
        if self.identity:
            return np.zeros((self.nv, self.nv))
        if hasattr(self.f, "velocity_transform_dot"):
            Tdot = np.asarray(self.f.velocity_transform_dot(q, v), dtype=float)
            return Tdot if self.reduction is None else Tdot[self.reduction.keep_v]
        h = 1e-6 / max(float(np.max(np.abs(v))), 1e-300)
        return (self.transform(self.step(q, self.tangent(q, v), h))
                - self.transform(self.step(q, self.tangent(q, v), -h))) / (2 * h)

    def tangent(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """The configuration tangent ``T(q) v`` of the velocity ``v`` at ``q``."""
        return v if self.identity else self.transform(q) @ v

    def velocity(self, q: np.ndarray, xi: np.ndarray) -> np.ndarray:
        """The formulation velocity whose tangent at ``q`` is ``xi``."""
        return xi if self.identity else np.linalg.solve(self.transform(q), xi)

    # --- moving -----------------------------------------------------------------------
    def step(self, q: np.ndarray, xi: np.ndarray, h: float) -> np.ndarray:
        """``q`` moved for time ``h`` along the constant tangent ``xi`` (exact flow)."""
        if self.pinocchio:
            return pin.integrate(self.model, q, h * xi)
        if self.reduction is not None:
            return self._own(pin.integrate(self.model, self._pin(q), h * (self.reduction.G @ xi)))
        return np.asarray(self.f.integrate(q, xi, h), dtype=float)

    def normalized(self, q: np.ndarray) -> np.ndarray:
        """``q`` with its unit groups (quaternions, (cos, sin) pairs) back on the unit sphere."""
        if self.pinocchio:
            return pin.normalize(self.model, q)
        if self.reduction is not None:
            return self._own(pin.normalize(self.model, self._pin(q)))
        if self.euler:
            return np.concatenate([q[:6], pin.normalize(self.model, self.f.pinocchio_configuration(q))[7:]])
        return q

    # --- differences (controllers) ------------------------------------------------------
    def difference(self, q0: np.ndarray, q1: np.ndarray) -> np.ndarray:
        """The tangent at ``q0`` reaching ``q1`` in unit time (``pin.difference``)."""
        if self.pinocchio:
            return pin.difference(self.model, q0, q1)
        if self.reduction is not None:
            return pin.difference(self.model, self._pin(q0), self._pin(q1))[self.reduction.keep_v]
        if self.euler:
            joints = pin.difference(self.model, self._joints(q0), self._joints(q1))[6:]
            angles = np.remainder(q1[3:6] - q0[3:6] + np.pi, 2 * np.pi) - np.pi     # unwrapped: see below
            return np.concatenate([q1[:3] - q0[:3], angles, joints])
        if self.nq == self.nv:
            return q1 - q0
        raise InvalidFormulation(f"{self.f.name}: own coordinates with nq {self.nq} != nv {self.nv}: "
                                 "no difference of configurations is known for them")

    def difference_rate(self, q0: np.ndarray, xi0: np.ndarray, q1: np.ndarray, xi1: np.ndarray) -> np.ndarray:
        """``d/dt difference(q0, q1)`` while ``q0`` moves along tangent ``xi0`` and ``q1`` along ``xi1``."""
        if self.pinocchio:
            return (pin.dDifference(self.model, q0, q1, ARG0) @ xi0
                    + pin.dDifference(self.model, q0, q1, ARG1) @ xi1)
        if self.reduction is not None:
            G, p0, p1 = self.reduction.G, self._pin(q0), self._pin(q1)
            rate = (pin.dDifference(self.model, p0, p1, ARG0) @ (G @ xi0)
                    + pin.dDifference(self.model, p0, p1, ARG1) @ (G @ xi1))
            return rate[self.reduction.keep_v]
        if self.euler:
            p0, p1 = self._joints(q0), self._joints(q1)
            J0 = pin.dDifference(self.model, p0, p1, ARG0)[6:, 6:]
            J1 = pin.dDifference(self.model, p0, p1, ARG1)[6:, 6:]
            return np.concatenate([xi1[:6] - xi0[:6], J0 @ xi0[6:] + J1 @ xi1[6:]])
        return xi1 - xi0

    def position_error(self, q: np.ndarray, q_d: np.ndarray) -> np.ndarray:
        """The ``e`` of :meth:`error` alone (a set-point law needs no ``e_dot``)."""
        diff = self.difference(q, q_d)
        return diff if self.identity else np.linalg.solve(self.transform(q), diff)

    def error(self, q: np.ndarray, v: np.ndarray, q_d: np.ndarray, v_d: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray]:
        """Tracking error ``e`` (tangent at ``q`` towards ``q_d``, formulation velocity
        coordinates) and its exact time derivative ``e_dot``, for ``q`` moving with ``v``
        and ``q_d`` with ``v_d``. In a vector space ``e = q_d - q``, ``e_dot = v_d - v``."""
        diff = self.difference(q, q_d)
        rate = self.difference_rate(q, self.tangent(q, v), q_d, self.tangent(q_d, v_d))
        if self.identity:
            return diff, rate
        T = self.transform(q)
        e = np.linalg.solve(T, diff)
        return e, np.linalg.solve(T, rate - self.transform_dot(q, v) @ e)

    def _pin(self, q: np.ndarray) -> np.ndarray:
        """The Pinocchio configuration of ``q`` (mimic joints set from the joints they mimic)."""
        return np.asarray(self.f.to_pinocchio(q, np.zeros(self.nv))[0], dtype=float)

    def _own(self, q_pin: np.ndarray) -> np.ndarray:
        """The formulation's ``q`` of a Pinocchio configuration."""
        return np.asarray(self.f.from_pinocchio(q_pin, None)[0], dtype=float)

    def _joints(self, q: np.ndarray) -> np.ndarray:
        """A Pinocchio q with this euler-zyx q's joints (the base's own part is not used)."""
        return self.f.pinocchio_configuration(q)
