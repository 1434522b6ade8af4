"""Adaptive Slotine-Li (Slotine and Li, 1987): tracking with unknown parameters, by Property 3.

With the regressor of the formulation (``identification/link_regressor.py``),
``Y(q, v, v_r, a_r) theta = M a_r + C(q, v) v_r + D(q, v) v_r + g`` (in water ``theta`` holds the
fluid's added mass, damping and buoyancy too: ``identification/fluid_parameters.py``), the law is

    tau = Y(q, v, v_r, a_r) theta_hat - K s,        theta_hat' = -Gamma Y^T s,       s = v - v_r

and with ``V = 1/2 s^T M s + 1/2 theta~^T Gamma^-1 theta~`` (``theta~ = theta_hat - theta``):

    V_dot = s^T (Y theta~ - K s - C s - D s) + 1/2 s^T Mdot s + theta~^T Gamma^-1 theta_hat'
          = -s^T (K + D) s + 1/2 s^T (Mdot - 2C) s

so V never increases only when ``Mdot - 2C`` is skew **in the coordinates of Y, M and C**
(Properties 1 to 3 in one formulation): with newton-euler's C the skew term stays and V can
rise (shown in the tests). ``theta_hat`` is a state of the controller that ``vmpin.simulate``
integrates with the plant (``state0``, ``state_rate``). With a current ``v_c`` the regressor is
that of the equations relative to the water (``link_regressor.water_regressor``:
``M (a_r - vc_dot) + C(q, w) (v_r - v_c) + D (v_r - v_c) + g``, ``w = v - v_c``), the law of
``slotine_li.py`` written with ``theta_hat``: the closed loop is again
``M s_dot = -(C(q, w) + D + K) s + Y theta~``.

On a dry robot (body, newton-euler, pinocchio; a screw motion) ``torque`` is one compiled call
(``compiled_law.py``: ``Y theta_hat`` as the feedforward's recursion with the link inertias
``theta_hat`` encodes, no Y); ``state_rate``'s ``Y^T s`` and ``record`` keep the regressor.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..errors import InvalidOption
from ..identification.link_regressor import water_regressor
from . import compiled_law
from .base import gain
from .desired import Desired
from .slotine_li import SlotineLi


def wrong_parameters(theta: np.ndarray, error: float, seed: int = 0) -> np.ndarray:
    """``theta`` with each parameter off by ``error`` (a fraction), up or down at random (seeded)."""
    if not 0 <= error < 1:
        raise InvalidOption(f"the parameter error must be a fraction in [0, 1), got {error}", option="parameter_error")
    signs = np.random.default_rng(seed).choice([-1.0, 1.0], size=np.size(theta))
    return np.asarray(theta, dtype=float) * (1.0 + error * signs)


class AdaptiveSlotineLi(SlotineLi):
    """Slotine-Li with the parameters adapted online from ``theta0`` (the model's own by default).

    ``Gamma`` is the adaptation gain (a number, p numbers or a p x p matrix); by default
    ``adaptation * diag((|theta0| + floor)^2)`` so every parameter adapts at a rate of its own
    size (``floor``: 1e-3 of the largest |theta0|, for parameters that are zero).
    ``adaptation=0`` is the fixed-parameter law with ``theta0`` (the certainty-equivalent
    Slotine-Li): then ``V = 1/2 s^T M s`` and ``V_dot`` gains ``s^T Y theta~``, which nothing
    cancels. :attr:`estimates` keeps ``theta_hat`` at every recorded step."""

    name = "adaptive-slotine-li"

    def __init__(self, robot: Any, formulation: Any, desired: Desired, *, theta0: Any = None, Gamma: Any = None,
                 adaptation: float = 0.01, Lambda: Any = 1.0, K: Any = None, rate: float = 5.0,
                 in_pinocchio: bool = True) -> None:
        super().__init__(robot, formulation, desired, Lambda=Lambda, K=K, rate=rate, in_pinocchio=in_pinocchio)
        params = robot.parameters()
        self.theta = params.values.copy()                    # the truth, for the records only
        self.names = params.names
        theta0 = self.theta if theta0 is None else np.asarray(theta0, dtype=float)
        if theta0.shape != self.theta.shape:
            raise InvalidOption(f"theta0 needs {self.theta.size} parameters, got {theta0.size}", option="theta0")
        self.adapting = not (Gamma is None and adaptation == 0)
        if not self.adapting:
            self.Gamma = self.Gamma_inv = np.zeros((theta0.size, theta0.size))
        else:
            if Gamma is None:
                floor = 1e-3 * max(float(np.abs(theta0).max()), 1e-300)
                Gamma = adaptation * (np.abs(theta0) + floor) ** 2
            self.Gamma = gain(Gamma, theta0.size, "Gamma")
            self.Gamma_inv = np.linalg.inv(self.Gamma)
        #: theta_hat at every recorded step (``record``), in order.
        self.estimates: list[np.ndarray] = []
        self.state0 = theta0.copy()
        #: theta_hat: set by the simulation before each call (its integrated state).
        self.state = theta0.copy()
        self._last: tuple | None = None
        if self._law is not None:                 # Y theta_hat as one recursion: the rigid parameters only
            self._law = compiled_law.law_tables(self.formulation, robot, self.theta.size)
        q_d, v_d, a_d = self.desired(0.0)
        water_regressor(self.formulation, q_d, v_d, v_d, a_d)   # refuses now what it could not do later

    def _regressor(self, t: float, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(Y, s)`` at a state; the last state's are reused (an integrator stage asks for the torque
        and the rate of theta_hat at the same state)."""
        key = (float(t), np.asarray(q, dtype=float).tobytes(), np.asarray(v, dtype=float).tobytes())
        if self._last is not None and self._last[0] == key:
            return self._last[1]
        v_r, a_r, _ = self.reference(t, q, v)
        out = water_regressor(self.formulation, q, v, v_r, a_r), v - v_r
        self._last = (key, out)
        return out

    def torque(self, t: float, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``Y theta_hat - K s``: in one compiled call where it applies (``compiled_law.py``: the
        recursion with the inertias ``theta_hat`` encodes, no Y), else from the regressor."""
        theta = self.state
        if self._law is not None and theta.__class__ is np.ndarray and theta.shape == self.theta.shape \
                and theta.dtype == np.float64:
            tau = self._compiled(t, q, v, theta)
            if tau is not None:
                return tau
        Y, s = self._regressor(t, q, v)
        return Y @ self.state - self.K @ s

    def state_rate(self, t: float, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``theta_hat' = -Gamma Y^T s``."""
        Y, s = self._regressor(t, q, v)
        return -self.Gamma @ (Y.T @ s)

    def record(self, t: float, q: np.ndarray, v: np.ndarray) -> dict[str, float]:
        out = super().record(t, q, v)
        self.estimates.append(np.array(self.state, dtype=float))
        error = self.state - self.theta
        adaptation_energy = 0.5 * float(error @ self.Gamma_inv @ error)
        if not self.adapting:                      # nothing cancels s^T Y theta~
            Y, s = self._regressor(t, q, v)
            out["V_dot"] = out["V_dot"] + float(s @ Y @ error)
        out["V_motion"] = out["V"]
        out["V"] = out["V"] + adaptation_energy
        out["V_parameters"] = adaptation_energy
        out["parameter_error"] = float(np.linalg.norm(error) / max(np.linalg.norm(self.theta), 1e-300))
        out["tau_norm"] = float(np.linalg.norm(self.torque(t, q, v)))
        return out
