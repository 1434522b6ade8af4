"""Forward dynamics in a formulation's own coordinates, with a solve that refuses singular M.

    M(q) v_dot = tau - C(q, v) v - D(q, v) v - g(q)                               (still water)
    M(q) v_r_dot = tau - C(q, v_r) v_r - D(q, v) v_r - g(q),   v_r = v - v_c(q)    (a current)

``C v`` is the formulation's ``bias`` (gravity is not in vmpin's C). ``g`` is the
formulation's ``restoring(q)`` (gravity, the model's ``model.gravity`` read at every call,
and buoyancy) and ``D`` its ``damping(q, v)``: every built-in formulation has both (the robot's
environment, ``vmpin.dynamics``); an object without them is taken as having none. With a
current (``current_velocity(q)`` not zero) the equations hold in the velocity relative to the
water (``docs/hydrodynamics.md``: exact for every built-in formulation but inertial, which
``simulate`` refuses then), and ``v_dot = v_r_dot + d/dt v_c`` (``current_acceleration``).
Without a current both forms are the same.

The solve works on the Jacobi-scaled ``S = W^-1/2 M W^-1/2`` (``W = diag M``), whose
condition does not change with units (m or mm) or with mass ratios. A failed Cholesky
factorization of ``S``, or a condition above ``max_condition``, raises
:class:`~vmpin.errors.SingularConfiguration` with the state and ``sigma_min(M)``: a
solve with condition ``kappa`` keeps about ``16 - log10(kappa)`` digits, so the default
``1e8`` keeps eight (bundled and example-robot-data models measure 1 to 4e3 away from
their singular sets).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import SingularConfiguration

#: Largest condition number of the Jacobi-scaled M the solve accepts.
MAX_CONDITION = 1e8


@dataclass
class Numbers:
    """What a state's M says of the solve: ``sigma_min(M)``, ``cond(M)`` (the viewer panel's
    numbers) and the condition of the Jacobi-scaled M (the guard's number)."""

    sigma_min: float
    cond: float
    scaled_cond: float


class Diverged(Exception):
    """A stage met a non-finite state or force (a step the run cannot take, ``run.py``)."""


class ForwardDynamics:
    """``v_dot`` of a formulation at ``(q, v)`` under a generalized force ``tau``."""

    def __init__(self, formulation: Any, *, max_condition: float = MAX_CONDITION,
                 fixed_environment: bool = False) -> None:
        """``fixed_environment``: the robot's gravity and fluid stay as they are now while this
        object is used (one run of ``simulate``): the terms they make zero are then left out
        (:func:`absent_terms`) instead of computed as zeros at every stage."""
        if not max_condition > 1:
            raise ValueError(f"max_condition must be > 1, got {max_condition}")
        self.f = formulation
        self.max_condition = float(max_condition)
        absent = absent_terms(formulation) if fixed_environment else frozenset()
        self.restoring = None if "restoring" in absent else getattr(formulation, "restoring", None)
        self.damping = None if "damping" in absent else getattr(formulation, "damping", None)
        no_current = "current" in absent
        self.relative_velocity = None if no_current else getattr(formulation, "relative_velocity", None)
        self.current_velocity = None if no_current else getattr(formulation, "current_velocity", None)
        self.current_acceleration = None if no_current else getattr(formulation, "current_acceleration", None)
        #: U(q) is zero everywhere (gravity off, a built-in formulation): no need to compute it
        self.no_potential = "restoring" in absent
        self.time = 0.0                 # of the state being solved, for the error's message

    # --- the water ---------------------------------------------------------------------
    def current(self, q: np.ndarray, v: np.ndarray) -> np.ndarray | None:
        """``v_c`` in the formulation's coordinates, or None in still water (or without the methods)."""
        if self.current_velocity is not None:
            v_c = np.asarray(self.current_velocity(q), dtype=float)
        elif self.relative_velocity is not None:
            v_c = v - np.asarray(self.relative_velocity(q, v), dtype=float)
        else:
            return None
        return v_c if np.any(v_c) else None

    def current_rate(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``d/dt v_c`` along ``v``: the formulation's ``current_acceleration``, else central
        differences of ``v_c`` along ``integrate(q, +-h v)`` (``h`` moves the fastest coordinate by
        1e-6: truncation ~1e-12 of ``|v_c|``)."""
        if self.current_acceleration is not None:
            return np.asarray(self.current_acceleration(q, v), dtype=float)
        h = 1e-6 / max(float(np.max(np.abs(v))), 1e-300)
        ahead, behind = (self.current(self.f.integrate(q, v, s), v) for s in (h, -h))
        zero = np.zeros(len(v))
        return ((zero if ahead is None else ahead) - (zero if behind is None else behind)) / (2 * h)

    def relative(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``v_r``: the velocity relative to the fluid (``v`` without a current)."""
        v_c = self.current(q, v)
        return v if v_c is None else v - v_c

    # --- the equations -------------------------------------------------------------------
    def passive_forces(self, q: np.ndarray, v: np.ndarray, v_r: np.ndarray | None = None) -> np.ndarray:
        """``C(q, v_r) v_r + D(q, v) v_r + g(q)``: every left-hand-side term but ``M v_r_dot``
        (``v_r = v`` in still water; pass it when known)."""
        v_r = self.relative(q, v) if v_r is None else v_r
        out = np.array(self.f.bias(q, v_r), dtype=float)
        if self.damping is not None:
            out += np.asarray(self.damping(q, v), dtype=float) @ v_r
        if self.restoring is not None:
            out += np.asarray(self.restoring(q), dtype=float)
        return out

    def acceleration(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(v_dot, M)``; :class:`SingularConfiguration` when M cannot be solved with."""
        M = np.asarray(self.f.inertia(q), dtype=float)
        v_c = self.current(q, v)
        if v_c is None:
            return self.solve(M, tau - self.passive_forces(q, v, v), q, v), M
        a_r = self.solve(M, tau - self.passive_forces(q, v, v - v_c), q, v)
        return a_r + self.current_rate(q, v), M

    def solve(self, M: np.ndarray, rhs: np.ndarray, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``M^-1 rhs`` through the Jacobi-scaled Cholesky factor, refusing a singular M."""
        diag = M.diagonal()
        if not math.isfinite(float(M.sum()) + float(rhs.sum())):      # a finite sum: all finite
            if not np.all(np.isfinite(M)):
                raise self._singular("M is not finite", M, q, v)
            if not np.all(np.isfinite(rhs)):       # M is fine: the forces overflowed, the motion diverged
                raise Diverged(f"tau - C v_r - D v_r - g at t = {self.time:.6g} s is not finite")
        if diag.min() <= 0:
            raise self._singular(f"M has a non-positive diagonal entry {float(diag.min()):.3g}", M, q, v)
        w = 1.0 / np.sqrt(diag)
        S = M * np.outer(w, w)
        try:
            L = np.linalg.cholesky(S)
        except np.linalg.LinAlgError:
            raise self._singular("M is not positive definite (Cholesky failed)", M, q, v) from None
        pivots = L.diagonal()
        # The Cholesky pivots L_ii^2 lie between the extreme eigenvalues of S (interlacing):
        # their ratio is a lower bound of cond(S), exact enough to refuse where it is large
        # (the exact condition is checked at every step, ``run.py``).
        if (pivots.max() / pivots.min()) ** 2 > self.max_condition:
            raise self._singular("M is singular to working precision", M, q, v)
        return w * np.linalg.solve(S, w * rhs)

    def scaled_condition(self, M: np.ndarray) -> float:
        """The condition of the Jacobi-scaled M (exact, from its eigenvalues): the guard's number."""
        diag = M.diagonal()
        if not np.all(np.isfinite(M)) or diag.min() <= 0:
            return float("inf")
        w = 1.0 / np.sqrt(diag)
        return _ratio(np.linalg.eigvalsh(M * np.outer(w, w)))

    def numbers(self, M: np.ndarray) -> Numbers:
        """``sigma_min(M)``, ``cond(M)`` and the condition of the Jacobi-scaled M (one state)."""
        if not np.all(np.isfinite(M)):
            return Numbers(float("nan"), float("inf"), float("inf"))
        eig = np.linalg.eigvalsh(M)
        diag = M.diagonal()
        if diag.min() <= 0:
            return Numbers(float(eig[0]), _ratio(eig), float("inf"))
        w = 1.0 / np.sqrt(diag)
        return Numbers(float(eig[0]), _ratio(eig), _ratio(np.linalg.eigvalsh(M * np.outer(w, w))))

    def _singular(self, reason: str, M: np.ndarray, q: np.ndarray, v: np.ndarray) -> SingularConfiguration:
        numbers = self.numbers(M)
        hint = ("the formulation returned a non-finite value" if "not finite" in reason else
                "the coordinates are singular here or the model has no inertia behind a joint")
        return SingularConfiguration(
            f"{self.f.name}: {reason} at t = {self.time:.6g} s (sigma_min(M) = {numbers.sigma_min:.3g}, "
            f"condition of the Jacobi-scaled M {numbers.scaled_cond:.3g}, limit {self.max_condition:.3g}): {hint}",
            time=self.time, q=np.array(q, dtype=float), v=np.array(v, dtype=float),
            sigma_min=numbers.sigma_min, condition=numbers.scaled_cond)


def _ratio(eig: np.ndarray) -> float:
    """``largest / smallest`` of eigenvalues (inf when the smallest is not positive)."""
    return float(eig[-1] / eig[0]) if eig[0] > 0 else float("inf")


def absent_terms(f: Any) -> frozenset[str]:
    """The terms of the equation that are zero for ``f`` with its robot as it is now:
    ``"restoring"`` (and U) when the model's gravity is zero (buoyancy scales with it), ``"damping"``
    when the robot has no damped link, ``"current"`` without a current; only for the methods a
    built-in formulation inherits from :class:`~vmpin.formulations.base.Formulation` (a user's
    own ``restoring`` or ``damping`` is always called)."""
    from ..formulations.base import Formulation

    robot = getattr(f, "robot", None)
    if not isinstance(f, Formulation) or robot is None:
        return frozenset()
    kind = type(f)
    out = set()
    if kind.restoring is Formulation.restoring and kind.potential is Formulation.potential \
            and not np.any(np.asarray(robot.model.gravity.linear)):
        out.add("restoring")
    dry = getattr(robot, "hydrodynamics", None) is None
    env = None if dry else robot.environment
    if kind.damping is Formulation.damping and (dry or not env.has_damping):
        out.add("damping")
    inherited = all(getattr(kind, name) is getattr(Formulation, name)
                    for name in ("current_velocity", "relative_velocity", "current_acceleration"))
    from ..formulations.velocity_change import VelocityChange

    moving = not dry and np.any(env.current)
    if not moving and (inherited or isinstance(f, VelocityChange)):
        out.add("current")
    return frozenset(out)


def stack_numbers(Ms: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``sigma_min``, ``cond`` of each ``M`` of the stack ``Ms`` (k, n, n) and the condition of its
    Jacobi-scaled M, in one call (the per-state :meth:`ForwardDynamics.numbers` of a whole run):
    the compiled extreme eigenvalues (``kernels/spectrum.py``) with numba, else ``eigvalsh`` of the
    stack. The rows are matrices the guard accepted (positive definite)."""
    from .. import kernels

    Ms = np.ascontiguousarray(Ms, dtype=float)
    if len(Ms) == 0:
        empty = np.zeros(0)
        return empty, empty.copy(), empty.copy()
    diag = np.einsum("kii->ki", Ms)
    with np.errstate(divide="ignore", invalid="ignore"):
        w = 1.0 / np.sqrt(diag)
        Ss = Ms * w[:, :, None] * w[:, None, :]
    if kernels.ENABLED:
        from ..kernels.spectrum import stack_extremes

        out = np.empty((len(Ms), 2))
        stack_extremes(Ms, False, out)
        scaled = np.empty((len(Ms), 2))
        stack_extremes(np.ascontiguousarray(Ss), False, scaled)
        sigma_min, sigma_max = out[:, 0], out[:, 1]
        scaled_min, scaled_max = scaled[:, 0], scaled[:, 1]
    else:
        eig = np.linalg.eigvalsh(Ms)
        sigma_min, sigma_max = eig[:, 0], eig[:, -1]
        seig = np.linalg.eigvalsh(np.nan_to_num(Ss))
        scaled_min, scaled_max = seig[:, 0], seig[:, -1]
    with np.errstate(divide="ignore", invalid="ignore"):
        cond = np.where(sigma_min > 0, sigma_max / sigma_min, np.inf)
        scaled_cond = np.where(scaled_min > 0, scaled_max / scaled_min, np.inf)
    scaled_cond = np.where(np.all(diag > 0, axis=1), scaled_cond, np.inf)
    return sigma_min, cond, scaled_cond
