"""The fluid's columns of the regressor: added mass, damping and buoyancy, each linear in its parameters.

With the link state of :mod:`.link_regressor` (``nu = P v``, ``nu_r = P v_r``, ``alpha = P a_r +
Pdot v_r``, LOCAL frames) and the parameters of :mod:`.fluid_parameters`:

- **added mass** (``dynamics/added_mass.py``, eqs. 6, 7 corrected, 13 with ``I -> A``): the
  formulation's ``M_A a_r + C_A v_r`` is ``sum_j P_j^T (A_j alpha_j + nu_r x* A_j nu)`` for the skew
  ``C_A`` (body, pinocchio and the velocity-change formulations: ``-W(A nu) nu_r = nu_r x* A nu``)
  and ``sum_j P_j^T (A_j alpha_j + nu x* A_j nu_r)`` for newton-euler's. ``A x = S(x) a`` with
  ``a`` the 21 entries ``A_ik, i <= k`` and ``S(x)`` (6 x 21) the column ``e_i x_k + e_k x_i``
  (``e_i x_i`` on the diagonal): :func:`symmetric_regressor`. No gravity: added mass has no weight.
- **damping** (``dynamics/damping.py``): ``D(q, v) v_r = sum_b Pb^T D_b(nu_b) Pb v_r``,
  ``nu_b = Pb w`` with ``w`` the velocity relative to the water, so with ``x = Pb v_r`` the entry
  ``L_ik`` has the column ``Pb^T e_i x_k``, ``Q_ikl`` has ``Pb^T e_i |nu_b,l| x_k`` and ``S_ikl``
  ``Pb^T e_i nu_b,l x_k``: :func:`damping_columns`.
- **buoyancy** (``dynamics/restoring.py``): the force ``-rho V g`` at ``c`` is, on the left-hand
  side, the wrench ``[rho V R^T g; (rho V c) x R^T g]`` in the joint frame (``g`` the model's
  gravity, ``R`` the joint's rotation), columns ``[R^T g; 0]`` for ``rho V`` and ``[0; e_x x R^T g]``
  ... for ``rho V c``: :func:`buoyancy_block`.
"""

from __future__ import annotations

import numpy as np

from .fluid_parameters import UPPER

_ROWS = np.array([i for i, _ in UPPER])
_COLS = np.array([k for _, k in UPPER])
_OFF = _ROWS != _COLS


def symmetric_regressor(x: np.ndarray) -> np.ndarray:
    """``S(x)`` (6 x 21) with ``S(x) a = A x`` for the symmetric ``A`` whose upper triangle is ``a``."""
    S = np.zeros((6, 21))
    n = np.arange(21)
    S[_ROWS, n] = x[_COLS]
    S[_COLS[_OFF], n[_OFF]] += x[_ROWS[_OFF]]
    return S


def force_cross(nu: np.ndarray) -> np.ndarray:
    """``nu x*`` (6 x 6) on a force ``[f; n]``: ``[w x f; v x f + w x n]`` for ``nu = [v; w]``."""
    v, w = nu[:3], nu[3:]
    X = np.zeros((6, 6))
    X[:3, :3] = X[3:, 3:] = _skew(w)
    X[3:, :3] = _skew(v)
    return X


def _skew(x: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -x[2], x[1]], [x[2], 0.0, -x[0]], [-x[1], x[0], 0.0]])


def added_mass_block(alpha: np.ndarray, nu: np.ndarray, nu_r: np.ndarray, skew: bool) -> np.ndarray:
    """The 6 x 21 wrench regressor of ``A alpha + nu_r x* A nu`` (``skew``) or ``A alpha + nu x* A nu_r``."""
    if skew:
        return symmetric_regressor(alpha) + force_cross(nu_r) @ symmetric_regressor(nu)
    return symmetric_regressor(alpha) + force_cross(nu) @ symmetric_regressor(nu_r)


def damping_columns(Pb: np.ndarray, nu: np.ndarray, x: np.ndarray, entries) -> np.ndarray:
    """nv x (entries.count): the generalized force of each damping entry of one link
    (``Pb`` its 6 x nv Jacobian, ``nu`` its twist relative to the water, ``x = Pb v_r``)."""
    L, Q, S = entries.linear, entries.quadratic, entries.signed
    rows = np.concatenate([L[:, 0], Q[:, 0], S[:, 0]]).astype(int)
    coefficient = np.concatenate([x[L[:, 1]], np.abs(nu[Q[:, 2]]) * x[Q[:, 1]], nu[S[:, 2]] * x[S[:, 1]]])
    return Pb.T[:, rows] * coefficient


def buoyancy_block(rotation: np.ndarray, gravity: np.ndarray) -> np.ndarray:
    """The 6 x 4 wrench regressor of the buoyancy on the left-hand side, for ``(rho V, rho V c)``."""
    g = rotation.T @ gravity
    B = np.zeros((6, 4))
    B[:3, 0] = g
    B[3:, 1:] = -_skew(g)          # (e_k x g) is column k of -[g]x
    return B
