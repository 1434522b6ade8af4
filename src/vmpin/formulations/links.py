"""The paper's per-link objects: ``P_i``, ``Pdot_i``, ``I_i``, ``h_i``, ``W_i``.

``P_i(q)`` (eq. 19) maps the velocity ``v = [nu_b^b; qdot]`` to the twist of link
``i`` in its own frame; it is Pinocchio's joint Jacobian in ``LOCAL`` frame.
Link ``i`` is the body carried by joint ``i`` (``i = 1`` is the vehicle).

Two routes compute them. :meth:`LinkKinematics.compute_reference` asks Pinocchio
for each link's ``LOCAL`` Jacobian and its time variation one at a time: the
straightforward route, kept for the tests. :meth:`LinkKinematics.compute` is the
fast one, with no Python loop over Pinocchio's per-joint data (1-2 us an
element on pin 4.1.0). It runs ``computeJointJacobiansTimeVariation`` once on a
*probe model*: the robot plus a massless spherical joint, at rest, at every
link's centre of mass along its principal axes. The probes are leaves, so the
robot's own columns of ``data.J``/``data.dJ`` are unchanged, and the probe
columns of link ``i`` are ``Ad(oM_c) [0; I3] = [hat(c) E; E]``: every link's
placement, in bulk, in one array. Then ``X_i = Ad(oMi^-1)``, ``P_i = X_i J_i``
and ``Pdot_i = X_i dJ_i - (P_i v) x P_i`` with batched numpy.

:meth:`LinkKinematics.link_sum` evaluates the sums the formulations need,
``sum_i J_i^T [oI_i | B_i] [dJ_i; J_i]`` (``J_i`` the world Jacobian masked to link
i's support, ``oI_i`` its world inertia), without forming the dense per-link
``6 x nv`` products: like CRBA, the sum over links is a sum over each joint's
subtree (composite quantities), and only ``nv x nv`` and ``n x 72`` arrays appear.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..kernels import link_sums as kernels
from ..spatial import MOMENTUM_SKEW_MAP, MOTION_CROSS_MAP, motion_cross

#: Name prefix of the probe joints (never part of a user's model).
PROBE_PREFIX = "_vmpin_probe_"
_NO_TRANSFORM = np.zeros((0, 0))


@dataclass
class LinkState:
    """Per-link quantities at one state, stacked over links 1..n (axis 0)."""

    P: np.ndarray        #: (n, 6, nv) eq. (19)
    Pdot: np.ndarray     #: (n, 6, nv), zero when no velocity was given
    twist: np.ndarray    #: (n, 6) body twists P_i v


@dataclass
class WorldLinks:
    """World-frame link quantities at one state (internal buffers: read, never keep)."""

    JR: np.ndarray       #: (12, nv) ``[dJ; J]``, the world Jacobian and its time derivative
    inertia: np.ndarray  #: (n, 6, 6) world spatial inertias oI_i
    cross: np.ndarray    #: (n, 6, 6) ``oI_i (nu_i x)``, nu_i the world twist of link i
    skew: np.ndarray     #: (n, 6, 6) ``W(oI_i nu_i)``, eq. (13) in the world frame

    @property
    def J(self) -> np.ndarray:
        return self.JR[6:]

    @property
    def dJ(self) -> np.ndarray:
        return self.JR[:6]


def _principal_placement(inertia: pin.Inertia) -> tuple[pin.SE3, np.ndarray]:
    """Centre-of-mass principal frame of a link (rotation with det +1) and the diagonal
    ``(m, m, m, l1, l2, l3)`` of its spatial inertia there."""
    lam, E = np.linalg.eigh(np.asarray(inertia.inertia))
    if np.linalg.det(E) < 0:
        E[:, 0] = -E[:, 0]
    d = np.concatenate([np.full(3, inertia.mass), np.maximum(lam, 0.0)])
    return pin.SE3(E, np.asarray(inertia.lever)), d


def _inverse_action_index(nv_probe: int, first: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Flat indices into ``data.J.T`` (C order) of ``X = Ad(g^-1) = [[E^T, (hat(c) E)^T], [0, E^T]]``
    from probe blocks ``[hat(c) E; E]`` at columns ``first[k]..first[k]+2``, and the mask of
    the structurally zero lower-left block."""
    rows = np.zeros((6, 6), dtype=int)   # row of the probe block (0..5)
    cols = np.zeros((6, 6), dtype=int)   # column within the block (0..2)
    zero = np.zeros((6, 6), dtype=bool)
    for r in range(6):
        for c in range(6):
            if r < 3 and c < 3:          # E^T: X[r, c] = E[c, r] = block[3 + c, r]
                rows[r, c], cols[r, c] = 3 + c, r
            elif r < 3:                  # (hat(c) E)^T: X[r, c] = (hat(c) E)[c - 3, r] = block[c - 3, r]
                rows[r, c], cols[r, c] = c - 3, r
            elif c >= 3:                 # E^T: X[r, c] = E[c - 3, r - 3] = block[c, r - 3]
                rows[r, c], cols[r, c] = c, r - 3
            else:
                zero[r, c] = True
    # data.J is (6, nv_probe); its transpose is C-contiguous: element (col, row) at col * 6 + row.
    index = (first[:, None, None] + cols[None]) * 6 + rows[None]
    return np.where(zero[None], 0, index), zero


class LinkKinematics:
    """Computes :class:`LinkState` (and the link sums of :meth:`link_sum`) for one Pinocchio model."""

    def __init__(self, model: pin.Model) -> None:
        self.model = model
        self.data = model.createData()
        self.links = list(range(1, model.njoints))
        n, nv = len(self.links), model.nv
        self.n, self.nv = n, nv
        #: (n, 6, 6) spatial inertias I_i in the joint frames (not diagonal: docs/conventions.md)
        self.inertias = np.array([model.inertias[i].matrix() for i in self.links]).reshape(n, 6, 6)
        mask = np.zeros((n, nv))
        for k, i in enumerate(self.links):
            for j in model.supports[i]:
                if j > 0:
                    joint = model.joints[j]
                    mask[k, joint.idx_v:joint.idx_v + joint.nv] = 1.0
        self._mask = mask[:, None, :]
        self._build_probe()
        self._build_link_sum(mask)
        self._key: bytes | None = None
        self._probe_key: bytes | None = None
        self._probe: tuple[np.ndarray, np.ndarray | None] = (np.zeros(0), None)
        self._build_compiled()

    # --- set-up -------------------------------------------------------------------------
    def _build_probe(self) -> None:
        model, n, nv = self.model, self.n, self.nv
        probe = pin.Model(model)
        scale = np.zeros((n, 6, 6))
        to_joint = np.zeros((n, 6, 6))
        for k, i in enumerate(self.links):
            placement, d = _principal_placement(model.inertias[i])
            probe.addJoint(i, pin.JointModelSpherical(), placement, f"{PROBE_PREFIX}{i}")
            scale[k] = np.sqrt(d)[:, None]
            to_joint[k] = placement.action          # X_joint = Ad(placement) X_principal
        first = nv + 3 * np.arange(n)
        index, zero = _inverse_action_index(probe.nv, first)
        scale[:, zero] = 0.0
        self._probe_model = probe
        self._probe_data = probe.createData()
        self._qa = pin.neutral(probe)
        self._va = np.zeros(probe.nv)
        self._qa_head, self._va_head = self._qa[:model.nq], self._va[:nv]
        # data.J / data.dJ are views of Pinocchio's own buffers, updated in place by every pass
        self._J, self._dJ = self._probe_data.J, self._probe_data.dJ
        self._x_index = index
        self._x_keep = (~zero).astype(float)[None]  # zeroes the lower-left block
        self._x_scale = scale                       # sqrt(diag) rows, and the zero block
        self._to_joint = to_joint
        self._X = np.empty((n, 6, 6))

    def _build_link_sum(self, mask: np.ndarray) -> None:
        n, nv, model = self.n, self.nv, self.model
        owner = np.zeros(nv, dtype=int)             # link (0-based) whose joint owns column b
        for k, i in enumerate(self.links):
            joint = model.joints[i]
            owner[joint.idx_v:joint.idx_v + joint.nv] = k
        #: support[i, b] = 1 when column b moves link i; subtree sums are support.T @ (n, ...)
        self._support_t = np.ascontiguousarray(mask.T)
        # upper[a, b]: a supports the owner of b (the deeper link is b's); lower: the reverse, strictly.
        self._upper = mask[owner].T.astype(bool)
        self._lower_f = (mask[owner].astype(bool) & (owner[:, None] != owner[None, :])).astype(float)
        self._E = np.zeros((n, 6, 12))
        self._oI = np.empty((n, 6, 6))
        self._JR = np.empty((12, nv))
        self._Xs = np.empty((n, 6, 6))
        self._Vm = np.empty((nv, n))

    # --- the probe pass -----------------------------------------------------------------
    def _probe_pass(self, q: np.ndarray, v: np.ndarray | None) -> tuple[np.ndarray, np.ndarray | None]:
        """Probe-model Jacobians at ``(q, v)``: ``data.J`` (and ``data.dJ`` when ``v`` is given)."""
        key = q.tobytes() + (b"" if v is None else v.tobytes())
        if key == self._probe_key:
            return self._probe
        self._probe_key = self._key = None
        np.copyto(self._qa_head, q)
        if v is None:
            pin.computeJointJacobians(self._probe_model, self._probe_data, self._qa)
            self._probe = (self._J, None)
        else:
            np.copyto(self._va_head, v)
            pin.computeJointJacobiansTimeVariation(self._probe_model, self._probe_data, self._qa, self._va)
            self._probe = (self._J, self._dJ)
        self._probe_key = key
        return self._probe

    def compute(self, q: np.ndarray, v: np.ndarray | None = None) -> LinkState:
        """Fast route (probe model + batched numpy); ``q``, ``v`` already checked."""
        nv = self.nv
        Ja, dJa = self._probe_pass(q, v)
        X = np.take(Ja.T, self._x_index, out=self._X)
        X *= self._x_keep
        X = self._to_joint @ X                      # Ad(oMi^-1), joint frames
        P = X @ (Ja[:, :nv] * self._mask)
        if v is None:
            return LinkState(P, np.zeros_like(P), np.zeros(P.shape[:2]))
        twist = P @ v
        Pdot = X @ (dJa[:, :nv] * self._mask) - motion_cross(twist) @ P
        return LinkState(P, Pdot, twist)

    def compute_reference(self, q: np.ndarray, v: np.ndarray | None = None) -> LinkState:
        """Straightforward route: Pinocchio's LOCAL Jacobian and its time variation per link."""
        model, data = self.model, self.data
        v0 = np.zeros(model.nv) if v is None else v
        pin.computeJointJacobiansTimeVariation(model, data, q, v0)
        P = np.array([pin.getJointJacobian(model, data, i, pin.LOCAL) for i in self.links])
        Pdot = np.array([pin.getJointJacobianTimeVariation(model, data, i, pin.LOCAL) for i in self.links])
        return LinkState(P, Pdot, P @ v0)

    # --- world-frame route for M-, C- and Mdot-like sums ----------------------------------
    def sums(self, q: np.ndarray, v: np.ndarray, kind: int, Tb: np.ndarray | None = None,
             Tb_dot: np.ndarray | None = None) -> np.ndarray:
        """``sum_i J_i'^T (oI_i dJ_i' - B_i J_i')`` (nv x nv, a new array) at a checked state, with
        ``B_i`` of ``kind`` (``vmpin.kernels.link_sums.BODY``, ``NEWTON_EULER``, ``MDOT_HALF``) and
        ``J' = J T`` for ``T = blockdiag(Tb, I)``: one compiled call when numba is there,
        else :meth:`world` + :meth:`link_sum`. ``v`` is Pinocchio's (body) velocity."""
        if self._compiled is not None:
            Ja, dJa = self._probe_pass(q, v)
            out = np.empty((self.nv, self.nv))
            if Tb is None:
                Tb = Tb_dot = _NO_TRANSFORM
            return self._compiled(Ja, dJa, v, self._kernel_ints, self._kernel_scale, kind, Tb, Tb_dot,
                                  self._kernel_work, out)
        world = self.world(q, v)
        if kind == kernels.BODY:
            B = world.cross + world.skew
        elif kind == kernels.NEWTON_EULER:
            B = world.cross + world.cross.transpose(0, 2, 1)
        else:
            B = world.cross
        if Tb is None:
            JL, JR = world.J, world.JR
        else:
            JR = world.JR.copy()
            J6, dJ6 = world.J[:, :6], world.dJ[:, :6]
            JR[6:, :6] = J6 @ Tb
            JR[:6, :6] = dJ6 @ Tb + J6 @ Tb_dot
            JL = JR[6:]
        return self.link_sum(np.negative(B), JL, JR)

    def _build_compiled(self) -> None:
        """Arguments of :func:`vmpin.kernels.link_sums.link_sums` (None without numba)."""
        self._compiled = kernels.link_sums if kernels.ENABLED else None
        model, n, nv = self.model, self.n, self.nv
        parent = np.array([model.parents[i] - 1 for i in self.links], dtype=np.int64)
        owner = np.zeros(nv, dtype=np.int64)
        own_start, own_end = np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int64)
        for k, i in enumerate(self.links):
            joint = model.joints[i]
            owner[joint.idx_v:joint.idx_v + joint.nv] = k
            own_start[k], own_end[k] = joint.idx_v, joint.idx_v + joint.nv
        support = [np.flatnonzero(self._support_t[:, k]) for k in range(n)]
        sup_ptr = np.concatenate([[0], np.cumsum([len(s) for s in support])]).astype(np.int64)
        sup_idx = np.concatenate(support).astype(np.int64) if n else np.zeros(0, dtype=np.int64)
        first = (nv + 3 * np.arange(n)).astype(np.int64)
        self._kernel_scale = np.ascontiguousarray(self._x_scale[:, :, 5])   # sqrt(m, m, m, l1, l2, l3)
        self._kernel_work = np.empty(kernels.work_size(n, nv))
        self._kernel_ints = kernels.pack_links(n, nv, first, parent, owner, own_start, own_end, sup_ptr, sup_idx)

    def world(self, q: np.ndarray, v: np.ndarray) -> WorldLinks:
        """World-frame quantities at ``(q, v)`` (checked), recomputed only when the state changes."""
        Ja, dJa = self._probe_pass(q, v)
        key = self._probe_key
        if key == self._key:
            return self._world
        n, nv = self.n, self.nv
        JR = self._JR
        JR[:6] = dJa[:, :nv]
        JR[6:] = Ja[:, :nv]
        J = JR[6:]
        # oI_i = X^T diag(d) X = Xs^T Xs with X = Ad(oM_c^-1) at the principal frame
        Xs = np.take(Ja.T, self._x_index, out=self._Xs)
        Xs *= self._x_scale
        oI = np.matmul(Xs.transpose(0, 2, 1), Xs, out=self._oI)
        nu = J @ np.multiply(self._support_t, v[:, None], out=self._Vm)      # (6, n) world twists
        h = np.matmul(oI, nu.T[:, :, None])[:, :, 0]                          # world momenta
        cross = np.matmul(oI, (nu.T @ MOTION_CROSS_MAP).reshape(n, 6, 6))
        skew = (h @ MOMENTUM_SKEW_MAP).reshape(n, 6, 6)
        self._world = WorldLinks(JR, oI, cross, skew)
        self._key = key
        return self._world

    def link_sum(self, B: np.ndarray, JL: np.ndarray, JR: np.ndarray) -> np.ndarray:
        """``sum_i JL_i^T [oI_i | B_i] JR_i`` (nv x nv), ``JL_i``/``JR_i`` masked to link i's support.

        ``B`` (n, 6, 6) and ``oI`` come from :meth:`world` at the same state; ``JL`` (6, nv)
        and ``JR`` (12, nv) are world Jacobians (``[dJ; J]``) possibly times a velocity change.
        Entry ``(a, b)`` only involves links supported by both columns: the subtree of the
        deeper one, so each column needs one composite ``sum_{i in subtree} [oI_i | B_i]``.
        """
        n, nv = self.n, self.nv
        E = self._E
        E[:, :, :6] = self._oI
        E[:, :, 6:] = B
        Ecol = (self._support_t @ E.reshape(n, 72)).reshape(nv, 6, 12)   # composite of each column's link
        f = np.matmul(Ecol, JR.T[:, :, None])[:, :, 0]                    # column b deeper: J_a^T f_b
        out = np.matmul(JL.T[:, None, :], Ecol)[:, 0, :] @ JR             # row a deeper
        out *= self._lower_f
        np.copyto(out, JL.T @ f.T, where=self._upper)
        return out
