"""Identification: the base parameters from measured ``(q, v, a, tau)`` by least squares.

``tau_k = Y(q_k, v_k, v_k, a_k) theta = Y_b beta`` at every sample (``v_r = v``, ``a_r = a``:
the equations of motion), so ``beta_hat = argmin sum_k |Y_b,k beta - tau_k|^2`` (numpy's
``lstsq``). Noise-free samples recover ``beta`` to round-off. Each link's physical consistency
is reported for the full vector ``theta_hat`` that puts the dependent parameters at a prior (the
loaded model's own values) and the independent ones at ``beta_hat - K theta_d,prior``: its
pseudo-inertia ``[[Sigma, h], [h^T, m]]`` (``Sigma = tr(I)/2 1 - I`` about the link frame,
``h = m c``) must be positive definite (Wensing, Kim, Slotine 2017).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .base_parameters import BaseParameters
from .parameters import PER_BODY


@dataclass(frozen=True)
class Identification:
    """``beta`` (the estimate of the base parameters), its ``base`` structure, the fit's
    relative ``residual`` and each body's pseudo-inertia's smallest eigenvalue (``consistency``:
    positive means physically consistent)."""

    beta: np.ndarray
    base: BaseParameters
    residual: float
    theta: np.ndarray
    consistency: dict[str, float]

    @property
    def consistent(self) -> bool:
        return all(value > 0 for value in self.consistency.values())


def pseudo_inertia(theta_body: np.ndarray) -> np.ndarray:
    """``[[Sigma, h], [h^T, m]]`` of one body's ten parameters (PER_BODY order)."""
    m, h = theta_body[0], theta_body[1:4]
    xx, xy, yy, xz, yz, zz = theta_body[4:]
    I = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    Sigma = 0.5 * np.trace(I) * np.eye(3) - I
    return np.block([[Sigma, h[:, None]], [h[None, :], np.array([[m]])]])


def estimate(Y_rows: np.ndarray, tau_rows: np.ndarray, base: BaseParameters, prior: np.ndarray,
             names: tuple[str, ...]) -> Identification:
    Yb = base.regressor(Y_rows)
    beta, *_ = np.linalg.lstsq(Yb, tau_rows, rcond=None)
    residual = float(np.linalg.norm(Yb @ beta - tau_rows) / max(np.linalg.norm(tau_rows), 1e-300))
    theta = np.array(prior, dtype=float)
    theta[base.independent] = beta - base.combination @ prior[base.dependent]
    consistency = {}
    for i, name in enumerate(names):
        if name.endswith(".m") and theta[i] != 0.0:
            consistency[name[:-2]] = float(np.linalg.eigvalsh(pseudo_inertia(theta[i:i + len(PER_BODY)]))[0])
    return Identification(beta, base, residual, theta, consistency)
