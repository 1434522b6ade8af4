"""The link sums in numpy: the readable route (``VMPIN_NO_NUMBA=1``, or numba
missing) and the twin of ``vmpin/linksums/compiled_sums.py``, which computes the same sums in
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

Precision: the sums are the same in any fixed frame and about any point, but not their
round-off. About one point ``o`` a link at ``d = |p_i - o|`` has ``oI_i`` entries ``m d^2`` that
cancel back to ``m r_i^2`` (``r_i`` the link's own size): ``eps (d / r_i)^2`` lost (3.8e-9 on a
5000 m rail, 9e-7 in the skew check of a light arm 6 m from a heavy hull, issue 14). So the
"world" here is the frame of the origin link (the vehicle) at this instant, and every entry is
taken about the joint of its deeper column, as CRBA does: ``oI_i``, ``nu_i``, ``J_b`` and ``dJ_b``
are about each link's own joint origin ``p_i``; composites are built up the tree by the shift
``X^T A X`` by ``p_child - p_parent`` (:func:`composites`), and a column's wrench is carried to
the joint of each supporting column (:func:`paired`); no lever arm from a far point is formed
and cancelled. What remains is ``eps d / r_i`` (differences of far positions).
"""

from __future__ import annotations

import numpy as np

from ..errors import InvalidModel
from .layout import BODY, NEWTON_EULER, Views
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


def at_joints(oM: np.ndarray, J: np.ndarray, dJ: np.ndarray | None, origin: int, owner: np.ndarray):
    """Pinocchio's placements (n, 12), ``J`` and ``dJ`` (world, about the world's origin) as the sums
    take them (``linksums/compiled_kinematics.py``): in the frame of link ``origin`` (``oF^-1 oM_k``; a fixed
    frame, so the sums are the same), each column at its own joint's origin ``p_owner(b)``
    (``linear -= p x angular``, ``p`` in the world, then ``R_F^T``): no lever arm from a far point
    and no rotated far point enters a sum (module docstring)."""
    n = len(oM)
    R = oM[:, :9].reshape(n, 3, 3).transpose(0, 2, 1)          # column-major
    RF, pF = R[origin], oM[origin, 9:]
    out = np.empty_like(oM)
    out[:, :9] = (RF.T @ R).transpose(0, 2, 1).reshape(n, 9)
    out[:, 9:] = (oM[:, 9:] - pF) @ RF
    out[origin] = np.eye(3).ravel().tolist() + [0.0, 0.0, 0.0]
    p = oM[:, 9:][owner]                                       # (nv, 3) each column's joint, world
    shift = lambda A: np.concatenate([RF.T @ (A[:3] - np.cross(p, A[3:].T).T), RF.T @ A[3:]])   # noqa: E731
    return out, shift(J), None if dJ is None else shift(dJ)


def world_inertias(oM: np.ndarray, inertias: np.ndarray) -> np.ndarray:
    """``oI_i = blockdiag(R_i, R_i) I_i blockdiag(R_i, R_i)^T`` (n, 6, 6): in the world's axes about
    the joint's own origin."""
    n = len(oM)
    R = np.zeros((n, 6, 6))
    R[:, :3, :3] = R[:, 3:, 3:] = oM[:, :9].reshape(n, 3, 3).transpose(0, 2, 1)   # column-major
    oI = R @ inertias @ R.transpose(0, 2, 1)
    return 0.5 * (oI + oI.transpose(0, 2, 1))


def shifts(d: np.ndarray) -> np.ndarray:
    """``X = [[I, -hat(d)], [0, I]]`` (..., 6, 6): the twist at ``p + d`` of a twist at ``p``."""
    X = np.zeros(d.shape[:-1] + (6, 6))
    X[..., range(6), range(6)] = 1.0
    X[..., :3, 3:] = -hat(d)
    return X


def composites(A: np.ndarray, p: np.ndarray, subtree: np.ndarray) -> np.ndarray:
    """``Ac_k = sum over the subtree of k of X_ik^T A_i X_ik`` (n, 6, 6), ``X_ik`` the shift by
    ``p_i - p_k``: 6x6 maps from twists to wrenches (inertias, couplings ``B``) about each link's
    own joint, made about link k's (``subtree[k, i] = 1`` when link i is in k's subtree)."""
    X = shifts(p[None, :, :] - p[:, None, :])                 # [k, i]
    return np.einsum("ki,kiab->kab", subtree, X.transpose(0, 1, 3, 2) @ A[None] @ X)


def joint_twists(J: np.ndarray, v: np.ndarray, support_t: np.ndarray, p: np.ndarray, owner: np.ndarray):
    """World twists ``nu_k`` (n, 6) at each link's joint ``p_k`` from columns ``J`` at their own
    joints: ``nu_k = sum_b [J_b,lin + omega_b x (p_k - p_owner(b)); omega_b] v_b`` over k's support."""
    Jv = (J * v).T                                            # (nv, 6)
    lin = Jv[:, None, :3] + np.cross(Jv[:, None, 3:], p[None, :, :] - p[owner][:, None, :])   # [b, k]
    return np.concatenate([np.einsum("bk,bkr->kr", support_t, lin), support_t.T @ Jv[:, 3:]], axis=1)


def twists(J: np.ndarray, v: np.ndarray, support_t: np.ndarray) -> np.ndarray:
    """World twists ``nu_i = J_i v`` (n, 6) about the one point all columns of ``J`` are about;
    ``support_t[b, i] = 1`` when column b moves link i."""
    return (J @ (support_t * v[:, None])).T


def jacobian_rate(J: np.ndarray, nu: np.ndarray, owner: np.ndarray) -> np.ndarray:
    """``dJ_b = nu_owner(b) x J_b`` (6, nv): the time derivative of a world Jacobian whose joints
    have constant motion subspaces (``J_b`` and ``nu`` about one point: the world's origin, or
    ``J_b`` and ``nu_owner(b)`` both at that link's joint)."""
    cross = (nu @ MOTION_CROSS_MAP).reshape(-1, 6, 6)[owner]       # (nv, 6, 6)
    return np.matmul(cross, J.T[:, :, None])[:, :, 0].T


def coupling(kind: int, oI: np.ndarray, nu: np.ndarray) -> np.ndarray:
    """``B_i`` (n, 6, 6) of ``kind`` (``vmpin.linksums.layout.BODY``, ``NEWTON_EULER``,
    ``MDOT_HALF``): ``oI (nu x) + W(oI nu)``, ``oI (nu x) + (oI (nu x))^T``, ``oI (nu x)``."""
    n = len(oI)
    cross = oI @ (nu @ MOTION_CROSS_MAP).reshape(n, 6, 6)
    if kind == BODY:
        h = np.matmul(oI, nu[:, :, None])[:, :, 0]
        return cross + (h @ MOMENTUM_SKEW_MAP).reshape(n, 6, 6)
    if kind == NEWTON_EULER:
        return cross + cross.transpose(0, 2, 1)
    return cross


def paired(W: np.ndarray, m: np.ndarray, p: np.ndarray) -> np.ndarray:
    """``out[a, b] = m_a . (W_b about p_a)`` (nv, nv) for wrenches ``W`` (nv, 6) about ``p_b`` and
    twists ``m`` (nv, 6) about ``p_a`` (``p`` (nv, 3)): moment about ``p_a`` = moment + ``(p_b - p_a) x
    force``, and ``omega . (d x f) = d . (f x omega)``."""
    d = p[None, :, :] - p[:, None, :]                         # [a, b] = p_b - p_a
    return m @ W.T + np.einsum("abr,abr->ab", d, np.cross(W[None, :, :3], m[:, None, 3:]))


class CompositeSums:
    """``sum_i JL_i^T [oI_i | B_i] JR_i`` for one model's tree (the index sets, once), each entry
    about the joint of its deeper column (module docstring)."""

    def __init__(self, support_t: np.ndarray, owner: np.ndarray, parents: np.ndarray) -> None:
        #: support_t[b, i] = 1 when column b moves link i; subtree sums are support_t @ (n, ...)
        self.support_t = support_t
        self.owner = owner
        n = len(parents)
        #: subtree[k, i] = 1 when link i is in the subtree of link k (k itself included)
        self.subtree = np.eye(n)
        for i in range(n):
            k = parents[i]
            while k >= 0:
                self.subtree[k, i] = 1.0
                k = parents[k]
        mask = support_t.T                                  # (n, nv)
        # upper[a, b]: a moves the owner of b (b's link is the deeper one); lower: the reverse, strictly
        self.upper = mask[owner].T.astype(bool)
        self.lower = (mask[owner].astype(bool) & (owner[:, None] != owner[None, :])).astype(float)

    def of(self, A: np.ndarray, oM: np.ndarray) -> np.ndarray:
        """The subtree sums (composites) of ``A`` (n, 6, 6, about each link's joint) about each link's joint."""
        return composites(A, oM[:, 9:], self.subtree)

    def __call__(self, oM: np.ndarray, Ic: np.ndarray, Bc: np.ndarray | None, JL: np.ndarray,
                 JR: np.ndarray) -> np.ndarray:
        """``JL`` (6, nv) and ``JR`` (12, nv, ``[dJ; J]``, or (6, nv) ``J`` when ``Bc`` is None: then
        the sum is ``sum JL_i^T oI_i JR_i``, eq. 6), every column at its own joint, ``Ic``, ``Bc`` the
        composites (:meth:`of`) of ``oI`` and ``B`` about each link's joint, ``oM`` (n, 12) the
        placements (the joints' positions)."""
        p, owner = oM[:, 9:], self.owner
        Ic = Ic[owner]                                                       # each column's subtree
        Bc = None if Bc is None else Bc[owner]
        P = p[owner]
        if Bc is None:
            f = np.matmul(Ic, JR.T[:, :, None])[:, :, 0]                     # column b deeper: JL_a . f_b
            low = paired(np.matmul(Ic, JL.T[:, :, None])[:, :, 0], JR.T, P)  # row b deeper
        else:
            f = np.matmul(Ic, JR[:6].T[:, :, None])[:, :, 0] + np.matmul(Bc, JR[6:].T[:, :, None])[:, :, 0]
            g = np.matmul(Ic, JL.T[:, :, None])[:, :, 0], np.matmul(Bc.transpose(0, 2, 1), JL.T[:, :, None])[:, :, 0]
            low = paired(g[0], JR[:6].T, P) + paired(g[1], JR[6:].T, P)
        out = low.T * self.lower
        np.copyto(out, paired(f, JL.T, P), where=self.upper)
        return out


def congruence(M: np.ndarray, Tb: np.ndarray) -> np.ndarray:
    """``T^T M T`` for ``T = blockdiag(Tb, I)`` (symmetric to round-off: made exactly so)."""
    out = M.copy()
    out[:, :6] = M[:, :6] @ Tb
    out[:6, :] = Tb.T @ out[:6, :]
    return 0.5 * (out + out.T)


def load(composite: CompositeSums, views: Views, oM: np.ndarray, J: np.ndarray, dJ: np.ndarray | None) -> None:
    """The state of one configuration into the tables (``views``), as the compiled kernels leave it:
    placements (n, 12) and ``J`` (6, nv; ``dJ`` when Pinocchio's is needed) as :func:`at_joints` makes
    them, then the world inertias ``oI_i`` and their composites ``Ic_i``."""
    views.placements[:] = oM
    views.jacobian[:] = J.T
    if dJ is not None:
        views.jacobian_rate[:] = dJ.T
    views.world_inertias[:] = world_inertias(oM, views.link_inertias)
    views.composite_inertias[:] = composite.of(views.world_inertias, oM)


def inertia(composite: CompositeSums, views: Views, T: np.ndarray) -> np.ndarray:
    """``M' = sum J'^T oI J' + T^T diag(armature) T`` from the state in the tables (:func:`load`)."""
    JT = changed_columns(views.jacobian.T, T)
    return composite(views.placements, views.composite_inertias, None, JT, JT) + armature_term(views.armature, T,
                                                                                               False)


def sums(composite: CompositeSums, views: Views, v: np.ndarray, kind: int, T: np.ndarray, dj_given: bool
         ) -> np.ndarray:
    """``sum J'^T (oI dJ' - B J') + T^T diag(armature) Tdot`` at Pinocchio's velocity ``v`` from the state
    in the tables (:func:`load`), which then hold the twists ``nu_i`` and (unless ``dj_given``: Pinocchio's,
    loaded) ``dJ = nu x J``, the joints' motion subspaces being constant."""
    oM, J = views.placements, views.jacobian.T
    views.twists[:] = joint_twists(J, v, composite.support_t, oM[:, 9:], composite.owner)
    if not dj_given:
        views.jacobian_rate[:] = jacobian_rate(J, views.twists, composite.owner).T
    dJ, oI = views.jacobian_rate.T, views.world_inertias
    JL = changed_columns(J, T)
    JR = np.concatenate([changed_columns(dJ, T, J), JL])
    Bc = composite.of(np.negative(coupling(kind, oI, views.twists)), oM)
    return composite(oM, views.composite_inertias, Bc, JL, JR) + armature_term(views.armature, T, True)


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
