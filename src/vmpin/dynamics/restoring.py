"""Gravity and buoyancy: the restoring vector ``g(q)`` and its potential ``U(q)``.

On the left of ``M v_dot + C v + D v_r + g(q) = tau``:

    g(q) = sum_j J_cj^T (-m_j g)  +  sum_b J_bb^T (rho V_b g)   = dU/dq
    U(q) = -sum_j m_j g . p_cj(q) + sum_b rho V_b g . p_bb(q)

with ``g`` the model's gravity vector (Pinocchio's ``model.gravity``, ``(0, 0, -9.81)`` by
default), ``p_cj`` the centre of mass of the body of joint j and ``p_bb`` the centre of buoyancy
of link b. Gravity is Pinocchio's ``computeGeneralizedGravity``. Buoyancy is a force ``-rho V g``
at the centre of buoyancy, the same as the weight of a body of mass ``rho V`` there turned
upside down: it is ``computeGeneralizedGravity`` of a copy of the model whose joints carry those
masses (the buoyancy model), subtracted. The potential takes the other route, the placements
of ``forwardKinematics`` summed in Python, so ``g = dU/dq`` (``checks/potential.py``) compares
two computations.

For one neutrally buoyant body with its centre of buoyancy ``r_b`` above its centre of
gravity ``r_g`` this is Fossen's ``g(eta)`` (his eq. 4.6, ``gvect``): the moment
``-(r_g - r_b) x (R^T W e_z)`` for every roll and pitch (tests).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin


@dataclass(frozen=True)
class BuoyantBody:
    """A link's displaced volume at its centre of buoyancy, in the frame of its Pinocchio joint."""

    link: str
    joint: int
    volume: float
    center: np.ndarray        #: centre of buoyancy in the joint frame


class Restoring:
    """``g(q)`` and ``U(q)`` of one model and its buoyant bodies (fluid density ``rho``)."""

    def __init__(self, model: pin.Model, bodies: list[BuoyantBody], rho: float, data: pin.Data | None = None) -> None:
        """``data``: the ``pin.Data`` to compute in, for ``model`` and for the buoyancy model (the same
        joints, so one Data serves both: each method computes and reads before the next pass);
        default a new one."""
        self.model = model
        self.data = model.createData() if data is None else data
        self.bodies = [b for b in bodies if b.volume > 0]
        self.rho = rho
        self.buoyancy_model = pin.Model(model)
        for j in range(model.njoints):
            self.buoyancy_model.inertias[j] = pin.Inertia.Zero()
        for j in {b.joint for b in self.bodies}:
            on = [b for b in self.bodies if b.joint == j]
            volume = sum(b.volume for b in on)
            centre = sum(b.volume * b.center for b in on) / volume
            self.buoyancy_model.inertias[j] = pin.Inertia(rho * volume, centre, np.zeros((3, 3)))
        self.buoyancy_data = self.data

    def vector(self, q: np.ndarray) -> np.ndarray:
        """``g(q)`` (nv): gravity minus buoyancy, generalized, on the left-hand side."""
        g = pin.computeGeneralizedGravity(self.model, self.data, q).copy()
        if self.bodies:
            self.buoyancy_model.gravity = self.model.gravity
            g -= pin.computeGeneralizedGravity(self.buoyancy_model, self.buoyancy_data, q)
        return g

    def heights(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Weights ``w`` (N, signed: gravity positive, buoyancy negative) and the positions
        along ``-g`` of the points they act at, so that ``U = w . heights``."""
        w, Z = self.heights_at([q])
        return w, Z[0]

    def heights_at(self, qs) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`heights` at each configuration of ``qs``: the weights (N,) and the heights (k, N)."""
        model, data = self.model, self.data
        g = np.asarray(model.gravity.linear, dtype=float)
        norm = np.linalg.norm(g)
        up = -g / max(norm, 1e-300)
        joints, weights, points = self._acting_points()
        if not len(joints):
            return np.zeros(0), np.zeros((len(qs), 0))
        H = np.empty((len(qs), len(joints), 4, 4))
        for k, q in enumerate(qs):
            pin.forwardKinematics(model, data, q)
            every = data.oMi.tolist()              # one conversion (indexing data.oMi costs ~7 us a call)
            H[k] = [every[j].homogeneous for j in joints]
        # the height of R c + p along up
        return weights * norm, np.einsum("knij,i,nj->kn", H[:, :, :3, :3], up, points) + H[:, :, :3, 3] @ up

    def _acting_points(self) -> tuple[list[int], np.ndarray, np.ndarray]:
        """The joints whose frames carry a weight or a buoyancy, the weight per unit gravity (mass,
        or minus rho V) and the point in the joint frame; read from the model at each call (a
        user may edit ``model.inertias``), cheap beside the kinematics."""
        joints, weights, points = [], [], []
        inertias = self.model.inertias.tolist()
        for j in range(1, self.model.njoints):
            inertia = inertias[j]
            if inertia.mass != 0:
                joints.append(j)
                weights.append(inertia.mass)
                points.append(inertia.lever)
        for b in self.bodies:
            joints.append(b.joint)
            weights.append(-self.rho * b.volume)
            points.append(b.center)
        return joints, np.array(weights, dtype=float), np.array(points, dtype=float).reshape(len(points), 3)

    def potential(self, q: np.ndarray) -> float:
        """``U(q)`` (J): the placements' route (module docstring)."""
        w, z = self.heights(q)
        return float(w @ z)
