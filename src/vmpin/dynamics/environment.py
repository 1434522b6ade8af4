"""The environment of a robot: what enters its equations beside the rigid body.

    M v_dot + C v + D(v_r) v_r + g(q) = tau,    M = M_RB + M_A,  C = C_RB + C_A

:class:`Environment` binds the per-link records of :class:`~vmpin.dynamics.parameters.Hydrodynamics`
(named by URDF link) to a Pinocchio model (Pinocchio joint and placement of each link) and
gives every term in Pinocchio's own coordinates (the body velocity ``v = [nu_b^b; qdot]``):
the added mass ``M_A``, ``C_A``, ``Mdot_A`` (``added_mass.py``), ``D`` (``damping.py``), ``g`` and
``U`` (``restoring.py``), and the current. The formulations take them from here and map
them into their coordinates (``formulations/base.py``, ``formulations/body.py``): a new
environment term is added here, once.

The current ``v_c`` is a constant world-frame velocity, irrotational. Seen in link i it is the
twist ``nu_c,i = [R_i^T v_c; 0]``; with the vehicle's free-flyer it is the generalized velocity
``v_c = [R_b^T v_c; 0; ...; 0]`` (``P_i v_c = nu_c,i`` for every link), and ``v_r = v - v_c`` is each
link's motion relative to the water. In the water's frame (inertial, since the current is
constant) the robot moves with ``v_r``; M and C do not depend on the vehicle's position, so

    M v_r_dot + C(q, v_r) v_r + D(q, v_r) v_r + g(q) = tau,   v_r_dot = v_dot + [omega_b x R_b^T v_c; 0]

is exact (Fossen's relative-velocity form, here for the rigid-body terms too), and
``Mdot(q, v) = Mdot(q, v_r)``: Properties 1 and 2 of ``M`` and ``C`` are the same with a current.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..errors import InvalidHydrodynamics
from ..state import base_rotation, has_free_flyer_root
from . import added_mass
from .damping import DampedBody, damping_matrix, link_jacobians
from .parameters import Hydrodynamics
from .restoring import BuoyantBody, Restoring


def link_frame(model: pin.Model, link: str) -> tuple[int, pin.SE3]:
    """Pinocchio joint of URDF link ``link`` and the link's placement in that joint's frame."""
    if model.existFrame(link, pin.FrameType.BODY):
        frame = model.frames[model.getFrameId(link, pin.FrameType.BODY)]
        return int(frame.parentJoint), pin.SE3(frame.placement)
    bodies = [f.name for f in model.frames if f.type == pin.FrameType.BODY]
    raise InvalidHydrodynamics(f"hydrodynamic parameters name link '{link}', which the model does not have; "
                               f"its links: {', '.join(bodies)}", link=link)


class Environment:
    """Gravity and (optionally) hydrodynamics of one model, in Pinocchio's coordinates."""

    def __init__(self, model: pin.Model, hydrodynamics: Hydrodynamics | None = None,
                 data: pin.Data | None = None) -> None:
        """``data``: the ``pin.Data`` of ``model`` to compute in (a robot passes its own, which its
        formulations share: a Data is cubic in nv, 861 MB at nv 240; every method here runs its
        Pinocchio pass and reads the results before returning); default a new one."""
        self.model = model
        self.hydrodynamics = hydrodynamics
        self.revision = None if hydrodynamics is None else hydrodynamics.revision
        self.free_flyer = has_free_flyer_root(model)
        self.data = model.createData() if data is None else data
        self._key: tuple[bytes, bytes | None] | None = None
        self._state: tuple[np.ndarray, np.ndarray | None] = (np.zeros(0), None)
        n = model.njoints - 1
        A = np.zeros((n, 6, 6))
        damped: list[DampedBody] = []
        buoyant: list[BuoyantBody] = []
        self.placements: dict[str, tuple[int, pin.SE3]] = {}
        records = [] if hydrodynamics is None else list(hydrodynamics.links.values())
        for record in records:
            joint, placement = link_frame(model, record.link)
            self.placements[record.link] = (joint, placement)
            if joint == 0:               # fixed to the world: the fluid's forces do no work
                continue
            identity = placement.isIdentity()
            X = None if identity else np.asarray(placement.inverse().action)
            if record.has_added_mass:
                A[joint - 1] += record.added_mass if identity else X.T @ record.added_mass @ X
            if record.has_damping:
                damped.append(DampedBody(record, joint, X))
            if record.volume > 0:
                buoyant.append(BuoyantBody(record.link, joint, record.volume,
                                           np.asarray(placement.act(record.center_of_buoyancy))))
        #: Links (0-based index into links 1..n) with added mass, and their A in the joint frames.
        self.added_links = np.flatnonzero(np.any(A != 0, axis=(1, 2)))
        self.added_mass = np.ascontiguousarray(A[self.added_links])
        self.damped = damped
        self.damped_joints = sorted({b.joint for b in damped})
        rho = hydrodynamics.fluid_density if hydrodynamics is not None else 1.0
        self.restoring_terms = Restoring(model, buoyant, rho, self.data)
        self.current = np.zeros(3) if hydrodynamics is None else np.array(hydrodynamics.current)
        if np.any(self.current) and not self.free_flyer:
            raise InvalidHydrodynamics("a current needs the vehicle's free-flyer root (joint 1): with a fixed "
                                       "base the relative-velocity form of the equations is not exact")

    def is_current(self, model: pin.Model, hydrodynamics: Hydrodynamics | None) -> bool:
        """Whether this environment still describes ``model`` with ``hydrodynamics`` as it is now."""
        return (model is self.model and hydrodynamics is self.hydrodynamics
                and (hydrodynamics is None or hydrodynamics.revision == self.revision))

    # --- added mass ---------------------------------------------------------------------------
    # ``*_at`` take a Pinocchio state and compute the LOCAL Jacobians of the links with added mass
    # only (measured cheaper than every link's state when few links have it; cached per state);
    # the others take a per-link state of links 1..n (``P``, ``Pdot``, ``twist``: LinkState).
    @property
    def has_added_mass(self) -> bool:
        return self.added_links.size > 0

    def _jacobians(self, q: np.ndarray, v: np.ndarray | None) -> tuple[np.ndarray, np.ndarray | None]:
        """``P`` (and ``Pdot`` along ``v``) of the links with added mass; the last state's are reused
        while ``q`` (and ``v``, when asked for) are the same bytes."""
        key = (q.tobytes(), None if v is None else v.tobytes())
        last = self._key
        same_q = last is not None and last[0] == key[0]
        if same_q and (v is None or last[1] == key[1]):
            return self._state
        model, data, joints = self.model, self.data, self.added_links + 1
        if v is None:
            pin.computeJointJacobians(model, data, q)
        else:
            pin.computeJointJacobiansTimeVariation(model, data, q, v)
        P = self._state[0] if same_q else np.array([pin.getJointJacobian(model, data, int(j), pin.LOCAL)
                                                     for j in joints])
        Pdot = None if v is None else np.array([pin.getJointJacobianTimeVariation(model, data, int(j), pin.LOCAL)
                                                for j in joints])
        self._state, self._key = (P, Pdot), key
        return self._state

    def added_inertia_at(self, q: np.ndarray) -> np.ndarray:
        """``M_A`` (nv x nv) at Pinocchio's ``q``."""
        return added_mass.inertia(self.added_mass, self._jacobians(q, None)[0])

    def added_coriolis_at(self, q: np.ndarray, v: np.ndarray, kind: str = added_mass.SKEW) -> np.ndarray:
        """``C_A`` at Pinocchio's ``(q, v)`` (nv x nv), factorization ``kind``."""
        P, Pdot = self._jacobians(q, v)
        return added_mass.coriolis(self.added_mass, P, Pdot, P @ v, kind)

    def added_inertia(self, links) -> np.ndarray:
        """``M_A`` from a per-link state."""
        return added_mass.inertia(self.added_mass, links.P[self.added_links])

    def added_coriolis(self, links, kind: str = added_mass.SKEW) -> np.ndarray:
        """``C_A`` from a per-link state (at its velocity)."""
        k = self.added_links
        return added_mass.coriolis(self.added_mass, links.P[k], links.Pdot[k], links.twist[k], kind)

    # --- restoring ----------------------------------------------------------------------------
    def restoring(self, q: np.ndarray) -> np.ndarray:
        """``g(q)``: generalized gravity and buoyancy, on the left-hand side (nv)."""
        return self.restoring_terms.vector(q)

    def potential(self, q: np.ndarray) -> float:
        """``U(q)`` with ``dU/dq = g(q)``, computed from the placements (``restoring.py``)."""
        return self.restoring_terms.potential(q)

    # --- current and damping --------------------------------------------------------------------
    @property
    def has_damping(self) -> bool:
        return bool(self.damped)

    def current_velocity(self, q: np.ndarray) -> np.ndarray:
        """``v_c`` (nv): the current as a generalized velocity, ``[R_b^T v_c; 0]`` (zero without one)."""
        out = np.zeros(self.model.nv)
        if np.any(self.current):
            out[:3] = base_rotation(q).T @ self.current
        return out

    def current_rate(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``d/dt v_c`` along the motion ``v``: ``[(R_b^T v_c) x omega_b; 0]`` (a constant world vector
        seen from the turning vehicle, ``omega_b = v[3:6]``; zero without a current)."""
        out = np.zeros(self.model.nv)
        if np.any(self.current):
            out[:3] = np.cross(base_rotation(q).T @ self.current, v[3:6])
        return out

    def damped_jacobians(self, q: np.ndarray) -> list[np.ndarray]:
        """``X_b P_j`` of each damped link (6 x nv)."""
        if not self.damped:
            return []
        pin.computeJointJacobians(self.model, self.data, q)
        P = {j: pin.getJointJacobian(self.model, self.data, j, pin.LOCAL) for j in self.damped_joints}
        return link_jacobians(self.damped, P)

    def damping(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``D(q, v_r)`` (nv x nv) at the velocity ``v``, ``v_r = v - v_c``; ``D v_r`` is the force on the left."""
        v_r = v - self.current_velocity(q)
        return damping_matrix(self.damped, self.damped_jacobians(q), v_r)
