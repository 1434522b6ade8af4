"""The identifiable (base) parameters: which combinations of ``theta`` the torques can tell apart.

Stacking the regressor at random states, ``W theta`` is what any trajectory can measure. A
rank-revealing QR with column pivoting (``scipy.linalg.qr``, on the column-equilibrated ``W``, so
units do not choose the pivots) splits ``theta`` into independent columns ``b`` and dependent
ones ``d`` with ``W_d = W_b K``; then ``W theta = W_b beta`` with ``beta = theta_b + K theta_d``
(Gautier and Khalil's base parameters). Columns that are zero at every state (a parameter no
torque depends on) are dependent with ``K = 0``: dropping them changes no torque.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: A pivot counts as independent above this fraction of the largest (the equilibrated W has unit
#: columns; round-off of a rank-deficient one is ~1e-15 of it).
RANK_TOLERANCE = 1e-9


@dataclass(frozen=True)
class BaseParameters:
    """``beta = theta[independent] + combination @ theta[dependent]``, named."""

    independent: np.ndarray
    dependent: np.ndarray
    combination: np.ndarray
    names: tuple[str, ...]

    @property
    def rank(self) -> int:
        return len(self.independent)

    def of(self, theta: np.ndarray) -> np.ndarray:
        """``beta`` of a full parameter vector."""
        theta = np.asarray(theta, dtype=float)
        return theta[self.independent] + self.combination @ theta[self.dependent]

    def regressor(self, Y: np.ndarray) -> np.ndarray:
        """``Y_b`` with ``Y_b beta = Y theta``."""
        return Y[..., self.independent]


def base_parameters(stacked: np.ndarray, names: tuple[str, ...]) -> BaseParameters:
    """The base parameters of a stacked regressor ``W`` (rows: states x coordinates)."""
    from scipy.linalg import qr

    norms = np.linalg.norm(stacked, axis=0)
    scale = np.where(norms > 0, norms, 1.0)
    _, R, pivots = qr(stacked / scale, mode="economic", pivoting=True)
    diagonal = np.abs(np.diag(R))
    rank = int(np.count_nonzero(diagonal > RANK_TOLERANCE * diagonal.max())) if diagonal.size else 0
    independent, dependent = np.sort(pivots[:rank]), np.sort(pivots[rank:])
    Wb, Wd = stacked[:, independent], stacked[:, dependent]
    K = np.linalg.lstsq(Wb, Wd, rcond=None)[0] if dependent.size else np.zeros((rank, 0))
    K[np.abs(K) < 1e-12 * max(1.0, np.abs(K).max(initial=0.0))] = 0.0
    labels = []
    for row, i in enumerate(independent):
        terms = [names[i]] + [f"{'+' if c > 0 else '-'} {abs(c):.6g} {names[j]}"
                              for c, j in zip(K[row], dependent) if c != 0.0]
        labels.append(" ".join(terms))
    return BaseParameters(independent, dependent, K, tuple(labels))
