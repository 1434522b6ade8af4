"""Forward dynamics in a formulation's own coordinates, with a solve that refuses singular M.

    M(q) v_dot = tau - C(q, v) v - D(v_r) v_r - g(q)

``C v`` is the formulation's ``bias`` (gravity is not in vmpin's C). ``g`` is the
formulation's ``restoring(q)`` and ``D`` its ``damping(q, v)`` when it has them (the
hydrodynamics methods; ``v_r = relative_velocity(q, v)`` when the formulation has a current,
else ``v``); without ``restoring`` the dynamics are gravity-free unless ``tau`` holds it.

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


class ForwardDynamics:
    """``v_dot`` of a formulation at ``(q, v)`` under a generalized force ``tau``."""

    def __init__(self, formulation: Any, *, max_condition: float = MAX_CONDITION) -> None:
        if not max_condition > 1:
            raise ValueError(f"max_condition must be > 1, got {max_condition}")
        self.f = formulation
        self.max_condition = float(max_condition)
        self.restoring = getattr(formulation, "restoring", None)
        self.damping = getattr(formulation, "damping", None)
        self.relative_velocity = getattr(formulation, "relative_velocity", None)
        self.time = 0.0                 # of the state being solved, for the error's message

    def relative(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``v_r``: the velocity relative to the fluid (``v`` without a current)."""
        return v if self.relative_velocity is None else np.asarray(self.relative_velocity(q, v), dtype=float)

    def passive_forces(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``C v + D(v_r) v_r + g(q)``: every left-hand-side term but ``M v_dot``."""
        out = np.array(self.f.bias(q, v), dtype=float)
        if self.damping is not None:
            v_r = self.relative(q, v)
            out += np.asarray(self.damping(q, v), dtype=float) @ v_r
        if self.restoring is not None:
            out += np.asarray(self.restoring(q), dtype=float)
        return out

    def acceleration(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(v_dot, M)``; :class:`SingularConfiguration` when M cannot be solved with."""
        M = np.asarray(self.f.inertia(q), dtype=float)
        rhs = tau - self.passive_forces(q, v)
        return self.solve(M, rhs, q, v), M

    def solve(self, M: np.ndarray, rhs: np.ndarray, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``M^-1 rhs`` through the Jacobi-scaled Cholesky factor, refusing a singular M."""
        diag = M.diagonal()
        if not math.isfinite(float(M.sum()) + float(rhs.sum())):      # a finite sum: all finite
            if not (np.all(np.isfinite(M)) and np.all(np.isfinite(rhs))):
                what = "M" if not np.all(np.isfinite(M)) else "tau - C v - D v_r - g"
                raise self._singular(f"{what} is not finite", M, q, v)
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
