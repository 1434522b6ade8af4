"""An enclosure of the body-frame M of a robot over boxes of its joint coordinates.

M is the paper's eq. (6), ``M(q) = sum_i P_i^T (I_i + A_i) P_i`` (plus the armature on the
diagonal), in body-frame velocities: the vehicle twist in the vehicle frame and the joint rates.
It is computed here by the composite-rigid-body recursion (Featherstone, *Rigid Body Dynamics
Algorithms*, 2008, Sec. 6.2, which is the same sum regrouped):

    Ic_j = I_j + A_j + sum_{children c} X_c Ic_c X_c^T,      F = Ic_j S_j,   M_jj = S_j^T F,
    F <- X_k F,  M_{lambda(k) j} = S_{lambda(k)}^T F      (k = j, lambda(j), ... up to the root)

with ``X_k`` the force transform from joint k's frame to its parent's, ``[[R, 0], [p^ R, R]]``
for Pinocchio's ``liMi = placement_k * motion_k(q_k)``, and ``S_k`` the joint's motion subspace
in its own frame (constant for the joints handled here). Every quantity is a
:class:`~vmpin.certification.taylor.Form` over the box, so the result encloses M(q) for every q of the box.

What M depends on (the reason the box has only these coordinates): the transform of a joint
whose parent is the universe (the vehicle's free-flyer, a fixed base's first joint) is never used,
so its coordinates do not enter M; nor do the positions that translate the whole robot rigidly
(``pinocchio_rigid_translations``: a fixed base's root slides), which only move frames without
rotating them relative to each other (they are held at 0). The box coordinates are the other joints'
angles and limited prismatic positions, within the limits as the checks use them
(:class:`~vmpin.search.sampling.SearchBox`: one turn of a revolute joint whose limits are wider, ``[-pi, pi]``
for a continuous one). With mimic joints M is ``G^T M G`` and a mimic joint's coordinate is
``k q_a + c`` of the joint it mimics. A leaf joint whose link (with its added mass) is exactly
symmetric about its axis is left out too (:func:`symmetric_leaf`: M provably does not depend on it;
bluerov2_heavy_arm4's wrist roll), held at 0. Joints of any other kind inside the chain (spherical,
free-flyer, planar, translation, helical, universal) are not handled: :attr:`InertiaEnclosure.unsupported`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pinocchio as pin

from ..search.sampling import SearchBox
from ..formulations.base import limitless, pinocchio_rigid_translations
from ..joints import PRISMATIC, REVOLUTE, REVOLUTE_UNBOUNDED, joint_kind
from ..structure import added_mass_of, link_inertia
from .taylor import Form, U, cos_sin, stack_blocks, up


def _role(model: pin.Model, joint: int) -> str | None:
    """"revolute" (one angle, limited or continuous), "prismatic" (one length), or None."""
    code = joint_kind(model, joint).code
    return "revolute" if code in (REVOLUTE, REVOLUTE_UNBOUNDED) else "prismatic" if code == PRISMATIC else None


@dataclass(frozen=True)
class Coordinate:
    """One coordinate of the box: a joint's angle (rad) or a limited prismatic position (length)."""

    name: str           #: the joint's name
    joint: int          #: its Pinocchio joint id
    lo: float
    hi: float
    angle: bool         #: an angle (else a length)


@dataclass(frozen=True)
class _Joint:
    """What the recursion needs of one Pinocchio joint."""

    id: int
    parent: int
    rows: slice                          #: its rows of Pinocchio's M
    S: np.ndarray                        #: (6, nv) motion subspace in its own frame
    kind: str                            #: "root", "revolute", "prismatic" or "fixed"
    axis: np.ndarray | None              #: unit axis in its own frame
    aligned: bool                        #: the axis is a basis vector (exact products)
    R0: np.ndarray                       #: placement rotation
    p0: np.ndarray                       #: placement translation
    variable: tuple[int, float, float] | None   #: (box coordinate, multiplier, offset), None: held at 0


def _cross(p: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])


def _cross_form(p: Form) -> Form:
    """``p^`` of a vector form ``(B, 3, 1)``: an exact rearrangement."""
    c = np.zeros(p.c.shape[:1] + (3, 3))
    g = np.zeros(p.g.shape[:2] + (3, 3))
    h = np.zeros(p.h.shape[:3] + (3, 3))
    e = np.zeros_like(c)
    for (i, j, k, sign) in ((0, 1, 2, -1), (0, 2, 1, 1), (1, 0, 2, 1), (1, 2, 0, -1), (2, 0, 1, -1), (2, 1, 0, 1)):
        c[:, i, j], g[:, :, i, j], e[:, i, j] = sign * p.c[:, k, 0], sign * p.g[:, :, k, 0], p.e[:, k, 0]
        h[:, :, :, i, j] = sign * p.h[:, :, :, k, 0]
    return Form(c, g, h, e, p.r)


class InertiaEnclosure:
    """``enclose(center, radius)``: a :class:`Form` of M (the robot's independent coordinates,
    Pinocchio's order) over each box ``|x - center| <= radius`` of :attr:`coordinates`.

    ``scaling`` (a vector of exact floats ``s``): enclose ``diag(s) M diag(s)`` instead."""

    def __init__(self, robot, scaling: np.ndarray | None = None) -> None:
        model = robot.model
        self.robot, self.model = robot, model
        box = SearchBox.for_robot(robot)
        added = added_mass_of(robot)
        rigid = pinocchio_rigid_translations(model)
        mimic = robot.mimic.reduction() if robot.mimic is not None else None
        mimics = {}                                # mimic joint id -> (mimicked joint id, k, c)
        if mimic is not None:
            for (m, a), k, c in zip(mimic.pairs_v, mimic.multiplier, mimic.offset):
                mimics[_joint_of(model, int(m))] = (_joint_of(model, int(a)), float(k), float(c))
        self.unsupported: list[str] = []
        self.unbounded: list[str] = []
        #: joints M does not depend on (:func:`symmetric_leaf`): held at 0, not in the box
        self.invariant: list[str] = []
        mimicked = {a for a, _, _ in mimics.values()}
        needed: set[int] = set()                   # joints whose coordinate enters M
        for j in range(1, model.njoints):
            kind, role = model.joints[j].shortname(), _role(model, j)
            if model.parents[j] == 0:
                if not joint_kind(model, j).constant_subspace:
                    self.unsupported.append(f"joint '{model.names[j]}' ({kind}) at the root: its motion subspace "
                                            "changes with its configuration")
                continue
            if role == "prismatic" and model.joints[j].idx_v in rigid:
                continue
            if role is None:
                self.unsupported.append(f"joint '{model.names[j]}' is a {kind}; the certifier encloses revolute "
                                        "and prismatic joints (one coordinate each) inside the chain")
                continue
            if role == "prismatic" and limitless(model, j, box.length):
                self.unbounded.append(f"joint '{model.names[j]}' (prismatic, no limits)")
            if j not in mimics and j not in mimicked and symmetric_leaf(model, j, link_inertia(model, j, added)):
                self.invariant.append(model.names[j])
                continue
            needed.add(mimics[j][0] if j in mimics else j)
        order = sorted(needed)
        self.coordinates = [Coordinate(model.names[j], j, float(box.lo[model.joints[j].idx_v]),
                                       float(box.hi[model.joints[j].idx_v]), _role(model, j) == "revolute")
                            for j in order]
        index = {j: k for k, j in enumerate(order)}
        self.joints: list[_Joint] = []
        q0 = pin.neutral(model)
        for j in range(1, model.njoints):
            jm = model.joints[j]
            data = jm.createData()
            jm.calc(data, q0)
            S = np.asarray(data.S, dtype=float).reshape(6, jm.nv)
            placement = model.jointPlacements[j]
            variable, axis, aligned, role = None, None, True, "fixed"
            if model.parents[j] == 0:
                role = "root"
            elif _role(model, j) is not None:
                role = _role(model, j)
                axis = S[3:, 0].copy() if role == "revolute" else S[:3, 0].copy()
                aligned = joint_kind(model, j).axis is not None
                if j in mimics:
                    a, k, c = mimics[j]
                    variable = (index[a], k, c)
                elif j in index:
                    variable = (index[j], 1.0, 0.0)
            self.joints.append(_Joint(j, int(model.parents[j]), slice(jm.idx_v, jm.idx_v + jm.nv), S, role, axis,
                                      aligned, np.array(placement.rotation), np.array(placement.translation), variable))
        self.inertias = {j: link_inertia(model, j, added) for j in range(1, model.njoints)}
        self.armature = np.asarray(model.armature, dtype=float).copy()
        self.G = mimic.G if mimic is not None else None
        self.scaling = None if scaling is None else np.asarray(scaling, dtype=float)
        self.nv = robot.nv
        self.length = box.length                   #: the robot's length (the unit of its lengths)

    @property
    def certifiable(self) -> bool:
        return not self.unsupported and not self.unbounded

    @property
    def lo(self) -> np.ndarray:
        return np.array([c.lo for c in self.coordinates])

    @property
    def hi(self) -> np.ndarray:
        return np.array([c.hi for c in self.coordinates])

    def configuration(self, x: np.ndarray) -> np.ndarray:
        """Pinocchio's q (``robot.model``'s, mimic joints set from the joints they mimic) with the box
        coordinates at ``x``, everything else at the neutral configuration (M does not depend on it)."""
        model = self.model
        q = pin.neutral(model)

        def put(joint: int, t: float) -> None:
            jm = model.joints[joint]
            if joint_kind(model, joint).circle is not None:
                q[jm.idx_q:jm.idx_q + 2] = np.cos(t), np.sin(t)
            else:
                q[jm.idx_q] = t

        for k, coordinate in enumerate(self.coordinates):      # a mimicked root joint has no transform
            put(coordinate.joint, float(x[k]))
        for jt in self.joints:
            if jt.variable is not None:
                k, mult, off = jt.variable
                put(jt.id, mult * float(x[k]) + off)
        return q

    def coordinates_of(self, q: np.ndarray) -> np.ndarray | None:
        """The box coordinates of a Pinocchio configuration ``q`` (angles brought into their range by
        whole turns), or None when it lies outside the box."""
        x = np.empty(len(self.coordinates))
        for k, c in enumerate(self.coordinates):
            jm = self.model.joints[c.joint]
            kind = joint_kind(self.model, c.joint)
            t = float(np.arctan2(q[jm.idx_q + 1], q[jm.idx_q])) if kind.circle is not None else float(q[jm.idx_q])
            if c.angle:
                t = c.lo + (t - c.lo) % (2 * np.pi)
            if not c.lo <= t <= c.hi:
                return None
            x[k] = t
        return x

    # --- the recursion ----------------------------------------------------------------------
    def enclose(self, center: np.ndarray, radius: np.ndarray) -> Form:
        """M over each box of the batch (``center``, ``radius``: ``(B, d)``; radii upper bounds)."""
        if not self.certifiable:
            raise ValueError("the enclosure covers revolute and limited prismatic joints only: "
                             + "; ".join(self.unsupported + self.unbounded))
        r = np.ascontiguousarray(radius, dtype=float)
        batch = r.shape[0]
        transforms: dict[int, Form] = {}
        for jt in self.joints:
            if jt.kind in ("revolute", "prismatic", "fixed") and jt.parent != 0:
                transforms[jt.id] = self._transform(jt, center, r)
        composite: dict[int, Form] = {j: Form.constant(K, r) for j, K in self.inertias.items()}
        split: dict[int, tuple[Form, Form, Form]] = {}      # joint -> (placement transform, axial part, rest)
        for jt in reversed(self.joints):
            if jt.parent != 0:
                X = transforms[jt.id]
                if jt.kind == "revolute" and jt.aligned:
                    axial = axial_average(composite[jt.id], int(np.argmax(np.abs(jt.axis))))
                    rest = composite[jt.id] - axial
                    X0 = self._transform(replace(jt, variable=None), center, r)
                    split[jt.id] = (X0, axial, rest)
                    carried = (X0 @ axial) @ X0.T + (X @ rest) @ X.T
                else:
                    carried = (X @ composite[jt.id]) @ X.T
                composite[jt.parent] = composite[jt.parent] + carried
        nv = self.model.nv
        d = r.shape[1]
        c = np.zeros((batch, nv, nv))
        g = np.zeros((batch, d, nv, nv))
        h = np.zeros((batch, d, d, nv, nv))
        e = np.zeros_like(c)
        joints = {jt.id: jt for jt in self.joints}
        for jt in self.joints:
            F = composite[jt.id].right_constant(jt.S)
            blocks = [(jt.rows, F.left_constant(jt.S.T))]
            k = jt.id
            while joints[k].parent != 0:
                if k == jt.id and k in split:             # X(t) Ic S = X0 (axial S) + X(t) (rest S)
                    X0, axial, rest = split[k]
                    F = X0 @ axial.right_constant(jt.S) + transforms[k] @ rest.right_constant(jt.S)
                else:
                    F = transforms[k] @ F
                k = joints[k].parent
                blocks.append((joints[k].rows, F.left_constant(joints[k].S.T)))
            for rows, block in blocks:               # block: rows of joint k, columns of jt
                c[:, rows, jt.rows], g[:, :, rows, jt.rows], e[:, rows, jt.rows] = block.c, block.g, block.e
                h[:, :, :, rows, jt.rows] = block.h
                if rows != jt.rows:
                    c[:, jt.rows, rows] = np.swapaxes(block.c, -1, -2)
                    g[:, :, jt.rows, rows] = np.swapaxes(block.g, -1, -2)
                    h[:, :, :, jt.rows, rows] = np.swapaxes(block.h, -1, -2)
                    e[:, jt.rows, rows] = np.swapaxes(block.e, -1, -2)
        M = Form(c, g, h, e, r)
        if np.any(self.armature):
            M = M.add_constant(np.diag(self.armature))
        if self.G is not None:
            M = M.right_constant(self.G).left_constant(self.G.T)
        M = M.symmetric()                            # centre and slopes exactly symmetric from here
        if self.scaling is not None:
            M = M.times_constant(self.scaling[:, None]).times_constant(self.scaling[None, :])
        return M

    def _transform(self, jt: _Joint, center: np.ndarray, r: np.ndarray) -> Form:
        """The force transform from joint ``jt``'s frame to its parent's over the box."""
        if jt.variable is None:
            t = Form.constant(np.zeros(r.shape[0]), r, batched=True)
        else:
            k, mult, off = jt.variable
            t = Form.variable(center[:, k], k, r, mult, off)
        a = jt.axis
        if jt.kind == "revolute":
            outer = np.outer(a, a)
            exact = 0.0 if jt.aligned else up(U * np.abs(outer) + 4 * U)   # fl(a a^T), and I - a a^T
            cos, sin = cos_sin(t)
            Rm = (cos.outer_constant(np.eye(3) - outer, exact) + sin.outer_constant(_cross(a))).add_constant(outer)
            if not jt.aligned:
                Rm = Form(Rm.c, Rm.g, Rm.h, up(Rm.e + exact), r)
            R = Rm.left_constant(jt.R0)
            P = R.left_constant(_cross(jt.p0))
        else:
            R = Form.constant(jt.R0, r)
            v = jt.R0 @ a
            v_error = 0.0 if jt.aligned else up(3 * U * (np.abs(jt.R0) @ np.abs(a)) + U * np.abs(v))
            p = t.outer_constant(v[:, None], v_error if np.ndim(v_error) == 0 else v_error[:, None]).add_constant(
                jt.p0[:, None])
            P = _cross_form(p).right_constant(jt.R0)
        return stack_blocks([[R, None], [P, R]], r, ([3, 3], [3, 3]))


def axial_average(K: Form, m: int) -> Form:
    """The part of a 6 x 6 inertia form that rotations about basis axis ``m`` leave unchanged: the
    average of ``X(t) K X(t)^T`` over ``t``, ``X(t) = diag(R(t), R(t))``, taken block by block.

    For a 3 x 3 block ``Y`` and ``(i, j)`` the other two axes, the average keeps ``Y_mm``, zeroes
    ``Y_mi, Y_mj, Y_im, Y_jm`` and turns the ``(i, j)`` block ``Z`` into ``tr(Z) / 2 I + (Z - Z^T) / 2``
    (the average of ``R Z R^T`` over plane rotations). It commutes with ``X(t)``, so
    ``X0 X(t) axial X(t)^T X0^T = X0 axial X0^T`` exactly: the recursion carries it without the
    joint's angle (no remainder from it), and only the rest, ``K - axial``, through ``X(t)``: a mass
    block ``m I`` and a link symmetric about the axis are all axial. Linear in ``K`` with coefficients
    ``0, 1/2, 1``: applied to the centre, slopes and curvature, the remainder bounded by the same
    average of ``|e|``, its round-off (``2u`` of the result) added."""
    i, j = [k for k in range(3) if k != m]
    out = []
    for part in (K.c, K.g, K.h):
        a = np.zeros_like(part)
        for r0 in (0, 3):
            for c0 in (0, 3):
                Y = part[..., r0:r0 + 3, c0:c0 + 3]
                A = a[..., r0:r0 + 3, c0:c0 + 3]
                A[..., m, m] = Y[..., m, m]
                trace = 0.5 * (Y[..., i, i] + Y[..., j, j])
                skew = 0.5 * (Y[..., i, j] - Y[..., j, i])
                A[..., i, i] = A[..., j, j] = trace
                A[..., i, j], A[..., j, i] = skew, -skew
        out.append(a)
    e = np.zeros_like(K.e)
    for r0 in (0, 3):
        for c0 in (0, 3):
            Y = K.e[..., r0:r0 + 3, c0:c0 + 3]
            A = e[..., r0:r0 + 3, c0:c0 + 3]
            A[..., m, m] = Y[..., m, m]
            A[..., i, i] = A[..., j, j] = 0.5 * (Y[..., i, i] + Y[..., j, j])
            A[..., i, j] = A[..., j, i] = 0.5 * (Y[..., i, j] + Y[..., j, i])
    c, g, h = out
    averaged = Form(c, g, h, e, K.r)
    return Form(c, g, h, up(e + 2 * U * averaged.poly()), K.r)


def symmetric_leaf(model: pin.Model, joint: int, inertia: np.ndarray) -> bool:
    """Whether M does not depend on the angle of revolute ``joint``, exactly: a leaf of the tree
    (no joint below it) about a basis axis ``a`` of its frame, whose spatial inertia ``K`` (the
    link's, plus its added mass) commutes with ``B = diag(a^, a^)``.

    Why that suffices: the joint's motion is ``Rot(a, t)`` at its frame's origin, whose force
    transform is ``X(t) = diag(R, R) = exp(t B)``; ``B K = K B`` gives ``X(t) K X(t)^T = K``, so its
    composite inertia in the parent's frame, ``X_0 X(t) K X(t)^T X_0^T``, is ``X_0 K X_0^T``; its column
    ``X_0 X(t) K S`` is ``X_0 K X(t) S = X_0 K S`` (``X(t) S = S``, ``S = (0, a)``). Nothing else sees ``t``.
    ``B`` has one entry ``+-1`` per row and column, so ``B K`` and ``K B`` are computed exactly (signed
    copies of K's entries) and compared for equality: a test of the model's numbers as stored, with
    no tolerance (an inertia symmetric only to its last digit keeps its coordinate)."""
    if _role(model, joint) != "revolute" or joint_kind(model, joint).axis is None:
        return False
    if any(model.parents[k] == joint for k in range(1, model.njoints)):
        return False
    jm = model.joints[joint]
    data = jm.createData()
    jm.calc(data, pin.neutral(model))
    a = np.asarray(data.S, dtype=float).reshape(6)[3:]
    if sorted(np.abs(a).tolist()) != [0.0, 0.0, 1.0]:
        return False
    B = np.zeros((6, 6))
    B[:3, :3] = B[3:, 3:] = _cross(a)
    K = np.asarray(inertia, dtype=float)
    return bool(np.array_equal(B @ K, K @ B))


def _joint_of(model: pin.Model, iv: int) -> int:
    for j in range(1, model.njoints):
        jm = model.joints[j]
        if jm.idx_v <= iv < jm.idx_v + jm.nv:
            return j
    raise IndexError(iv)
