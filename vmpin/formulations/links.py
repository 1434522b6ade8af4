"""The paper's per-link objects: ``P_i``, ``Pdot_i``, ``I_i``, ``h_i``, ``W_i``.

``P_i(q)`` (eq. 19) maps the velocity ``v = [nu_b^b; qdot]`` to the twist of link
``i`` in its own frame; it is Pinocchio's joint Jacobian in ``LOCAL`` frame.
Link ``i`` is the body carried by joint ``i`` (``i = 1`` is the vehicle).

Two routes compute them. :meth:`LinkKinematics.compute` is the fast one: one
call to ``computeJointJacobiansTimeVariation``, the world-frame Jacobians
``data.J``/``data.dJ`` in bulk, one ``actionInverse`` per link, then batched
numpy: ``P_i = X_i J_i`` and ``Pdot_i = X_i dJ_i - (P_i v) x P_i`` with
``X_i = Ad(oMi^-1)``. :meth:`LinkKinematics.compute_reference` asks Pinocchio
for each link's ``LOCAL`` Jacobian and its time variation one at a time; the
tests keep the two equal.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..spatial import motion_cross


@dataclass
class LinkState:
    """Per-link quantities at one state, stacked over links 1..n (axis 0)."""

    P: np.ndarray        #: (n, 6, nv) eq. (19)
    Pdot: np.ndarray     #: (n, 6, nv), zero when no velocity was given
    twist: np.ndarray    #: (n, 6) body twists P_i v


class LinkKinematics:
    """Computes :class:`LinkState` for one Pinocchio model."""

    def __init__(self, model: pin.Model) -> None:
        self.model = model
        self.data = model.createData()
        self.links = list(range(1, model.njoints))
        n, nv = len(self.links), model.nv
        #: (n, 6, 6) spatial inertias I_i in the joint frames (not diagonal: math.md)
        self.inertias = np.array([model.inertias[i].matrix() for i in self.links]).reshape(n, 6, 6)
        mask = np.zeros((n, nv))
        for k, i in enumerate(self.links):
            for j in model.supports[i]:
                if j > 0:
                    joint = model.joints[j]
                    mask[k, joint.idx_v:joint.idx_v + joint.nv] = 1.0
        self._mask = mask[:, None, :]

    def compute(self, q: np.ndarray, v: np.ndarray | None = None) -> LinkState:
        """Fast route (bulk world Jacobians + batched numpy); ``q``, ``v`` already checked."""
        model, data = self.model, self.data
        if v is None:
            pin.computeJointJacobians(model, data, q)
        else:
            pin.computeJointJacobiansTimeVariation(model, data, q, v)
        X = np.array([data.oMi[i].actionInverse for i in self.links])
        P = X @ (data.J[None] * self._mask)
        if v is None:
            return LinkState(P, np.zeros_like(P), np.zeros(P.shape[:2]))
        twist = P @ v
        Pdot = X @ (data.dJ[None] * self._mask) - motion_cross(twist) @ P
        return LinkState(P, Pdot, twist)

    def compute_reference(self, q: np.ndarray, v: np.ndarray | None = None) -> LinkState:
        """Straightforward route: Pinocchio's LOCAL Jacobian and its time variation per link."""
        model, data = self.model, self.data
        v0 = np.zeros(model.nv) if v is None else v
        pin.computeJointJacobiansTimeVariation(model, data, q, v0)
        P = np.array([pin.getJointJacobian(model, data, i, pin.LOCAL) for i in self.links])
        Pdot = np.array([pin.getJointJacobianTimeVariation(model, data, i, pin.LOCAL) for i in self.links])
        return LinkState(P, Pdot, P @ v0)
