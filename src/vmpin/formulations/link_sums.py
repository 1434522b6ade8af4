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

from ..errors import InvalidModel
from ..kernels.layout import BODY, NEWTON_EULER
from ..spatial import MOMENTUM_SKEW_MAP, MOTION_CROSS_MAP, hat


def checked_inertias(inertias, names: list[str], tolerance: float) -> np.ndarray:
    """``inertias`` as (n, 6, 6) floats, symmetrized, or :class:`~vmpin.errors.InvalidModel`
    naming the link: a wrong shape, a non-finite entry, ``|I - I^T| / |I| > tolerance``."""
    I, n = np.asarray(inertias, dtype=float), len(names)
    if I.shape != (n, 6, 6):
        raise InvalidModel(f"link inertias must have shape ({n}, 6, 6), got {I.shape}", element="inertias",
                           value=I.shape)
    bad = np.flatnonzero(~np.isfinite(I).all(axis=(1, 2)))
    if bad.size:
        k = int(bad[0])
        raise InvalidModel(f"the inertia of link {k + 1} ('{names[k]}') is not finite", element="inertias", value=k + 1)
    asym = np.abs(I - I.transpose(0, 2, 1)).max(axis=(1, 2)) / np.maximum(np.abs(I).max(axis=(1, 2)), 1e-300)
    if np.any(asym > tolerance):
        k = int(np.argmax(asym))
        raise InvalidModel(f"the inertia of link {k + 1} ('{names[k]}') is not symmetric (|I - I^T| / |I| = "
                           f"{asym[k]:.2g}); symmetrize it first", element="inertias", value=k + 1)
    return 0.5 * (I + I.transpose(0, 2, 1))


def inverse_actions(oM: np.ndarray) -> np.ndarray:
    """``X_i = Ad(oM_i^-1) = [[R^T, -R^T hat(p)], [0, R^T]]`` (n, 6, 6) from placements
    ``(n, 12)`` (rotation column-major, then translation: Pinocchio's ``SE3`` layout)."""
    n = len(oM)
    Rt = oM[:, :9].reshape(n, 3, 3)             # column-major R read row-major is R^T
    X = np.zeros((n, 6, 6))
    X[:, :3, :3] = X[:, 3:, 3:] = Rt
    X[:, :3, 3:] = -Rt @ hat(oM[:, 9:])
    return X


def about(oM: np.ndarray, J: np.ndarray, dJ: np.ndarray | None, origin: np.ndarray):
    """Placements, ``J``, ``dJ`` in the world's axes about the point ``origin`` (world): the sums are
    the same about any point, and about one on the robot free of the ``|p|^2 eps`` round-off of a
    robot far from the world's origin (``kernels/kinematics.py``). Twists: ``linear -= o x angular``."""
    oM = oM.copy()
    oM[:, 9:] -= origin
    o_hat = hat(origin)
    shift = lambda A: np.concatenate([A[:3] - o_hat @ A[3:], A[3:]])   # noqa: E731
    return oM, shift(J), None if dJ is None else shift(dJ)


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


def congruence(M: np.ndarray, Tb: np.ndarray) -> np.ndarray:
    """``T^T M T`` for ``T = blockdiag(Tb, I)`` (symmetric to round-off: made exactly so)."""
    out = M.copy()
    out[:, :6] = M[:, :6] @ Tb
    out[:6, :] = Tb.T @ out[:6, :]
    return 0.5 * (out + out.T)


def inertia(composite: CompositeSums, inertias: np.ndarray, armature: np.ndarray, oM: np.ndarray, J: np.ndarray,
            T: np.ndarray) -> np.ndarray:
    """``M' = sum J'^T oI J' + T^T diag(armature) T`` from placements (n, 12) and ``J`` (6, nv)."""
    JT = changed_columns(J, T)
    return composite(world_inertias(inverse_actions(oM), inertias), None, JT, JT) + armature_term(armature, T, False)


def sums(composite: CompositeSums, inertias: np.ndarray, armature: np.ndarray, oM: np.ndarray, J: np.ndarray,
         dJ: np.ndarray | None, v: np.ndarray, kind: int, T: np.ndarray, owner: np.ndarray) -> np.ndarray:
    """``sum J'^T (oI dJ' - B J') + T^T diag(armature) Tdot`` at Pinocchio's velocity ``v`` (``dJ`` None:
    ``nu x J``, the joints' motion subspaces being constant)."""
    nu = twists(J, v, composite.support_t)
    if dJ is None:
        dJ = jacobian_rate(J, nu, owner)
    oI = world_inertias(inverse_actions(oM), inertias)
    JL = changed_columns(J, T)
    JR = np.concatenate([changed_columns(dJ, T, J), JL])
    return composite(oI, np.negative(coupling(kind, oI, nu)), JL, JR) + armature_term(armature, T, True)


def changed_columns(A: np.ndarray, T: np.ndarray, J: np.ndarray | None = None) -> np.ndarray:
    """``A T`` (``J`` None) or ``A T + J Tdot`` for ``T = blockdiag(T[0], I)``: only the base columns change."""
    if T.shape[0] == 0:
        return A
    out = A.copy()
    out[:, :6] = A[:, :6] @ T[0] if J is None else A[:, :6] @ T[0] + J[:, :6] @ T[1]
    return out


def armature_term(armature: np.ndarray, T: np.ndarray, rates: bool) -> np.ndarray:
    """``T^T diag(a) T`` (or ``T^T diag(a) Tdot`` when ``rates``: zero without a change)."""
    nv = len(armature)
    if T.shape[0] == 0:
        return np.zeros((nv, nv)) if rates else np.diag(armature)
    out = np.zeros((nv, nv)) if rates else np.diag(armature)
    out[:6, :6] = T[0].T @ (armature[:6, None] * T[1 if rates else 0])
    return out
