"""The world-frame link sums in numpy: the readable route (``VMPIN_NO_NUMBA=1``, or numba
missing) and the twin of ``vmpin/kernels/link_sums.py``, which computes the same sums in
one compiled call (tests compare the two, and both with the per-link reference).

Why the world frame: with ``X_i = Ad(oM_i^-1)`` the paper's per-link objects are
``P_i = X_i J_i`` (eq. 19; ``J_i`` the world Jacobian masked to link i's support) and
``Pdot_i = X_i (dJ_i - (nu_i x) J_i)`` (``nu_i`` the world twist), and ``X_i^T W(h) X_i =
W(X_i^T h)``, so every sum over links becomes

    sum_i P_i^T I_i P_i                     = sum_i J_i^T oI_i J_i                       (eq. 6)
    sum_i P_i^T (I_i Pdot_i - W(h_i) P_i)   = sum_i J_i^T (oI_i dJ_i - B_i J_i)          (eq. 7, 13)

with ``oI_i = X_i^T I_i X_i`` and ``B_i = oI_i (nu_i x) + W(oI_i nu_i)``: no per-link
``6 x nv`` product is formed. Entry ``(a, b)`` only involves the links that both columns
move: the subtree of the deeper one, so each column needs one composite (subtree) sum,
as in CRBA. ``I_i`` is any symmetric 6x6 in the joint frame (a rigid body's, or with the
added mass of a fluid).
"""

from __future__ import annotations

import numpy as np

from ..kernels.layout import BODY, NEWTON_EULER
from ..spatial import MOMENTUM_SKEW_MAP, MOTION_CROSS_MAP, hat


def inverse_actions(oM: np.ndarray) -> np.ndarray:
    """``X_i = Ad(oM_i^-1) = [[R^T, -R^T hat(p)], [0, R^T]]`` (n, 6, 6) from placements
    ``(n, 12)`` (rotation column-major, then translation: Pinocchio's ``SE3`` layout)."""
    n = len(oM)
    Rt = oM[:, :9].reshape(n, 3, 3)             # column-major R read row-major is R^T
    X = np.zeros((n, 6, 6))
    X[:, :3, :3] = X[:, 3:, 3:] = Rt
    X[:, :3, 3:] = -Rt @ hat(oM[:, 9:])
    return X


def world_inertias(X: np.ndarray, inertias: np.ndarray) -> np.ndarray:
    """``oI_i = X_i^T I_i X_i`` (n, 6, 6)."""
    oI = X.transpose(0, 2, 1) @ inertias @ X
    return 0.5 * (oI + oI.transpose(0, 2, 1))


def twists(J: np.ndarray, v: np.ndarray, support_t: np.ndarray) -> np.ndarray:
    """World twists ``nu_i = J_i v`` (n, 6); ``support_t[b, i] = 1`` when column b moves link i."""
    return (J @ (support_t * v[:, None])).T


def jacobian_rate(J: np.ndarray, nu: np.ndarray, owner: np.ndarray) -> np.ndarray:
    """``dJ_b = nu_owner(b) x J_b`` (6, nv): the time derivative of a world Jacobian whose joints
    have constant motion subspaces."""
    cross = (nu @ MOTION_CROSS_MAP).reshape(-1, 6, 6)[owner]       # (nv, 6, 6)
    return np.matmul(cross, J.T[:, :, None])[:, :, 0].T


def coupling(kind: int, oI: np.ndarray, nu: np.ndarray) -> np.ndarray:
    """``B_i`` (n, 6, 6) of ``kind`` (``vmpin.kernels.layout.BODY``, ``NEWTON_EULER``,
    ``MDOT_HALF``): ``oI (nu x) + W(oI nu)``, ``oI (nu x) + (oI (nu x))^T``, ``oI (nu x)``."""
    n = len(oI)
    cross = oI @ (nu @ MOTION_CROSS_MAP).reshape(n, 6, 6)
    if kind == BODY:
        h = np.matmul(oI, nu[:, :, None])[:, :, 0]
        return cross + (h @ MOMENTUM_SKEW_MAP).reshape(n, 6, 6)
    if kind == NEWTON_EULER:
        return cross + cross.transpose(0, 2, 1)
    return cross


class CompositeSums:
    """``sum_i JL_i^T [oI_i | B_i] JR_i`` for one model's tree (the index sets, once)."""

    def __init__(self, support_t: np.ndarray, owner: np.ndarray) -> None:
        #: support_t[b, i] = 1 when column b moves link i; subtree sums are support_t @ (n, ...)
        self.support_t = support_t
        self.owner = owner
        mask = support_t.T                                  # (n, nv)
        # upper[a, b]: a moves the owner of b (b's link is the deeper one); lower: the reverse, strictly
        self.upper = mask[owner].T.astype(bool)
        self.lower = (mask[owner].astype(bool) & (owner[:, None] != owner[None, :])).astype(float)

    def __call__(self, oI: np.ndarray, B: np.ndarray | None, JL: np.ndarray, JR: np.ndarray) -> np.ndarray:
        """``JL`` (6, nv) and ``JR`` (12, nv, ``[dJ; J]``, or (6, nv) ``J`` when ``B`` is None:
        then the sum is ``sum JL_i^T oI_i JR_i``, eq. 6)."""
        n, nv = oI.shape[0], JL.shape[1]
        E = oI if B is None else np.concatenate([oI, B], axis=2)
        width = E.shape[2]
        Ecol = (self.support_t @ E.reshape(n, 6 * width)).reshape(nv, 6, width)   # each column's subtree
        f = np.matmul(Ecol, JR.T[:, :, None])[:, :, 0]                       # column b deeper: JL_a^T f_b
        out = np.matmul(JL.T[:, None, :], Ecol)[:, 0, :] @ JR                # row a deeper
        out *= self.lower
        np.copyto(out, JL.T @ f.T, where=self.upper)
        return out
