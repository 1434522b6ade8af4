"""Thrusters: actuators that push a link along a line, and the matrices that map thrust to force.

A thruster of a simulator file (uuv_simulator's thruster plugin, gz-sim's Thruster system, a
dict: ``readers/``) is read as a :class:`ThrusterSpec`: the link the thrust acts on, where
along which direction (in that link's or its joint's frame), and the thrust limits. Its joint
(the propeller's spin) is an actuator, not a degree of freedom: the loader locks it, so the
propeller link is lumped into the link it is mounted on, and the spec is bound to the reduced
model as a :class:`Thruster` (the Pinocchio frame it moves with, position and unit direction
in that frame, in newtons per unit thrust).

With ``u`` the thrusts (N), a thruster ``k`` at ``p_k`` along the unit ``d_k`` (frame ``F_k``)
applies the wrench ``w_k = [d_k; p_k x d_k] u_k`` about ``F_k``'s origin, in ``F_k``'s axes, and
the generalized force in Pinocchio's coordinates is

    tau = sum_k J_k(q)^T w_k u_k = B(q) u,     J_k = the LOCAL Jacobian of F_k (6 x nv)

(power: ``tau . v = sum_k w_k . (J_k v)``). A formulation with ``v_pin = T(q) v`` gets
``B_f = T^T B`` (:meth:`Formulation.thruster_matrix`), like every generalized force. The 6 x n
vehicle matrix (:func:`vehicle_matrix`) is each ``w_k`` moved to the vehicle's body frame
(force then moment, Pinocchio's wrench order): Fossen's thrust configuration matrix
``T(alpha)`` in vmpin's frame (x forward, y left, z up; ``vmpin.conventions`` maps it to FRD).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from ..errors import InvalidModel


@dataclass(frozen=True)
class ThrusterSpec:
    """A thruster as a file states it, before the model is reduced.

    Exactly one way to place it: ``joint`` with ``along="joint axis"`` (gz-sim: thrust along the
    joint's axis at its origin), ``link`` with ``along="link x"`` (uuv_simulator: along the
    thruster link's x axis at its origin), or ``link`` with an explicit ``position`` and
    ``direction`` in that link's frame (a dict)."""

    name: str
    link: str | None = None
    joint: str | None = None
    along: str = "link x"
    position: tuple[float, float, float] | None = None
    direction: tuple[float, float, float] | None = None
    thrust_min: float = -np.inf
    thrust_max: float = np.inf
    #: The file's own parameters (rotor constant, thrust coefficient, ...), kept as read.
    parameters: dict = field(default_factory=dict)
    source: str = ""


@dataclass(frozen=True)
class Thruster:
    """A thruster bound to a model: it pushes ``link`` at ``position`` along ``direction``
    (unit, both in ``link``'s frame), between ``thrust_min`` and ``thrust_max`` newtons."""

    name: str
    link: str
    position: np.ndarray
    direction: np.ndarray
    thrust_min: float
    thrust_max: float
    #: The locked actuator joint (the propeller's spin), or None.
    joint: str | None
    parameters: dict
    source: str
    #: Pinocchio's frame of ``link`` (what the thrust moves with).
    frame_id: int

    def wrench(self) -> np.ndarray:
        """``[d; p x d]`` (6,): the wrench of a unit thrust about the link frame's origin."""
        return np.concatenate([self.direction, np.cross(self.position, self.direction)])


def bind(model: pin.Model, specs: list[ThrusterSpec], joints: dict[str, tuple[np.ndarray, str]],
         where: str) -> list[Thruster]:
    """Bind ``specs`` to ``model`` (the reduced one: thruster joints locked, so each is a frame).

    ``joints`` gives each moving joint of the file its axis (in its own frame) and its parent
    link, read from the file before the joints were locked (Pinocchio keeps a locked joint as a
    frame, without its axis, and without a link to its parent frame)."""
    out, names = [], set()
    for spec in specs:
        if spec.name in names:
            raise InvalidModel(f"two thrusters are named '{spec.name}'", file=where, value=spec.name)
        names.add(spec.name)
        out.append(_bind_one(model, spec, joints, where))
    return out


def _bind_one(model: pin.Model, spec: ThrusterSpec, joints: dict[str, tuple[np.ndarray, str]],
              where: str) -> Thruster:
    if spec.along == "joint axis":
        if spec.joint is None or not model.existFrame(spec.joint):
            raise InvalidModel(f"thruster '{spec.name}': the model has no joint '{spec.joint}'", file=where,
                               value=spec.joint)
        if spec.joint not in joints:
            raise InvalidModel(f"thruster '{spec.name}': joint '{spec.joint}' has no axis (a fixed joint?)",
                               file=where, value=spec.joint)
        at = model.frames[model.getFrameId(spec.joint)]
        local = (np.zeros(3), np.asarray(joints[spec.joint][0], dtype=float))
    else:
        if spec.link is None or not model.existFrame(spec.link, pin.FrameType.BODY):
            raise InvalidModel(f"thruster '{spec.name}': the model has no link '{spec.link}'", file=where,
                               value=spec.link)
        at = model.frames[model.getFrameId(spec.link, pin.FrameType.BODY)]
        if spec.along == "link x":
            local = (np.zeros(3), np.array([1.0, 0.0, 0.0]))
        else:
            local = (np.asarray(spec.position, dtype=float), np.asarray(spec.direction, dtype=float))
    position, direction = local
    norm = float(np.linalg.norm(direction))
    if not (np.all(np.isfinite(direction)) and norm > 0):
        raise InvalidModel(f"thruster '{spec.name}': direction {direction.tolist()} is not a direction", file=where)
    if not spec.thrust_min <= spec.thrust_max:
        raise InvalidModel(f"thruster '{spec.name}': thrust limits [{spec.thrust_min:g}, {spec.thrust_max:g}] are "
                           "empty", file=where)
    # The link the thrust acts on: the one the thruster is mounted on (the parent link of its
    # locked joint when it has one; else the body frame that carries the point).
    link_frame = at
    if spec.joint is not None and spec.joint in joints and model.existFrame(joints[spec.joint][1], pin.FrameType.BODY):
        link_frame = model.frames[model.getFrameId(joints[spec.joint][1], pin.FrameType.BODY)]
    elif at.type != pin.FrameType.BODY:
        raise InvalidModel(f"thruster '{spec.name}': the link joint '{spec.joint}' is mounted on is unknown",
                           file=where)
    if link_frame.parentJoint != at.parentJoint:
        raise InvalidModel(f"thruster '{spec.name}': link '{at.name}' does not move with '{link_frame.name}'",
                           file=where)
    in_link = link_frame.placement.actInv(at.placement)                # at's frame in the link's
    return Thruster(spec.name, link_frame.name, in_link.act(position), in_link.rotation @ (direction / norm),
                    float(spec.thrust_min), float(spec.thrust_max), spec.joint, dict(spec.parameters), spec.source,
                    model.getFrameId(link_frame.name, pin.FrameType.BODY))


def generalized_matrix(model: pin.Model, data: pin.Data, thrusters: list[Thruster], q: np.ndarray) -> np.ndarray:
    """``B(q)`` (nv x n) in Pinocchio's coordinates: ``tau = B u``."""
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    B = np.zeros((model.nv, len(thrusters)))
    for k, t in enumerate(thrusters):
        J = pin.getFrameJacobian(model, data, t.frame_id, pin.LOCAL)
        B[:, k] = J.T @ t.wrench()
    return B


def vehicle_matrix(model: pin.Model, data: pin.Data, thrusters: list[Thruster], q: np.ndarray) -> np.ndarray:
    """The 6 x n thrust configuration matrix: each unit thrust's wrench on the vehicle (joint 1),
    force then moment about the vehicle frame's origin, in its axes, at configuration ``q``."""
    pin.framesForwardKinematics(model, data, q)
    vehicle = data.oMi[1]
    out = np.zeros((6, len(thrusters)))
    for k, t in enumerate(thrusters):
        in_vehicle = vehicle.actInv(data.oMf[t.frame_id])
        out[:, k] = in_vehicle.act(pin.Force(t.wrench())).vector
    return out
