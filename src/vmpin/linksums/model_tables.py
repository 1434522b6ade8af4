"""What ``LinkKinematics`` derives from a model once: the route (``routes.choose``), the tree, the
origin of the sums' world frame, and the packed tables every route works on (``layout.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..joints import kind_of
from . import layout, routes
from .compiled_kinematics import joint_code, motion_subspace, origin_link
from ..state import ROUND_OFF, UNIT_TOLERANCE, StateSpace

@dataclass
class LinkModel:
    route: str                  #: "compiled", "pinocchio" or "numpy"
    origin: int                 #: the link whose position is the origin of the sums' world frame
    dj_from_pinocchio: bool     #: a joint's motion subspace is not constant: Pinocchio's dJ, not nu x J
    j_from_subspaces: bool      #: the Pinocchio route's pass is forwardKinematics (layout.J_FROM_SUBSPACES)
    owner: np.ndarray           #: (nv,) link (0-based) whose joint has velocity column b
    support_t: np.ndarray       #: (nv, n) 1 when column b moves link k
    armature: np.ndarray        #: (nv,)
    ints: np.ndarray            #: the kernels' int tables (layout.py)
    buf: np.ndarray             #: the kernels' float tables


def rigid_inertias(model: pin.Model) -> np.ndarray:
    """``(n, 6, 6)`` spatial inertias of links 1..n in their joint frames (not diagonal)."""
    n = model.njoints - 1
    return np.array([model.inertias[i].matrix() for i in range(1, model.njoints)]).reshape(n, 6, 6)


def build(model: pin.Model, data: pin.Data, space: StateSpace, armature: np.ndarray | None, route: str) -> LinkModel:
    """The :class:`LinkModel` of ``model`` (one Pinocchio pass on ``data`` reads the joint axes
    that the bindings do not expose)."""
    links = list(range(1, model.njoints))
    n, nv = len(links), model.nv
    pin.forwardKinematics(model, data, pin.neutral(model))          # data.joints[i].S: some joint axes
    codes = [joint_code(model.joints[i], lambda i=i: data.joints[i].S) for i in links]
    route = routes.choose(route, {model.joints[i].shortname() for i, (c, _) in zip(links, codes) if c < 0})
    origin = origin_link([model.parents[i] - 1 for i in links], [c for c, _ in codes])
    owner, support_t = _tree(model, links)
    # joints the compiled kinematics do not know whose S is constant in their own frame (helical:
    # ``S = [pitch * axis; axis]``) have ``J = Ad(oM) S`` and ``dJ = nu x J`` as the known ones do
    constant = all(kind_of(model.joints[i]).constant_subspace for i in links)
    j_from_subspaces = route == "pinocchio" and constant
    subspaces = np.zeros((nv, 6))
    for k, (code, axis) in enumerate(codes):
        joint = model.joints[links[k]]
        if j_from_subspaces:                    # Pinocchio's own S of every joint (constant: read once)
            S = np.asarray(data.joints[links[k]].S, dtype=float).reshape(6, joint.nv)
            subspaces[joint.idx_v:joint.idx_v + joint.nv] = S.T
        elif code >= 0:
            subspaces[joint.idx_v:joint.idx_v + joint.nv] = motion_subspace(code, axis).T
    armature = np.zeros(nv) if armature is None else np.array(armature, dtype=float).reshape(nv)
    groups = [list(range(s[0], s[0] + len(s))) for s in (*space._quat_slices, *space._circle_slices)]
    ints, buf = layout.pack(model, rigid_inertias(model), armature, np.array([c for c, _ in codes]),
                            np.array([a for _, a in codes]).reshape(n, 3), subspaces, groups, UNIT_TOLERANCE, ROUND_OFF,
                            not constant, rigid=True, origin=origin, j_from_subspaces=j_from_subspaces)
    return LinkModel(route, origin, not constant, j_from_subspaces, owner, support_t, armature, ints, buf)


def _tree(model: pin.Model, links: list[int]) -> tuple[np.ndarray, np.ndarray]:
    """``owner[b]``: the link (0-based) whose joint has velocity column b; ``support_t[b, k] = 1``
    when column b moves link k."""
    owner, support_t = np.zeros(model.nv, dtype=int), np.zeros((model.nv, len(links)))
    for k, i in enumerate(links):
        joint = model.joints[i]
        owner[joint.idx_v:joint.idx_v + joint.nv] = k
        for j in model.supports[i]:
            if j > 0:
                support_t[model.joints[j].idx_v:model.joints[j].idx_v + model.joints[j].nv, k] = 1.0
    return owner, support_t
