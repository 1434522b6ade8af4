"""A robot's inertial parameters as one vector, in Pinocchio's order (Property 3's ``theta``).

Per Pinocchio joint body (the links a joint moves, lumped as Pinocchio lumps them), ten
numbers: ``m``, the first moments ``m c_x, m c_y, m c_z`` and the inertia about the link frame
``I_xx, I_xy, I_yy, I_xz, I_yz, I_zz`` (``pin.Inertia.toDynamicParameters``). Every term of
``M a_r + C v_r + g`` is linear in them (:mod:`.link_regressor`). Mimic joints and the simple
joints a composite joint is split into keep the parameters of the bodies they move (massless
intermediate bodies have zeros).

A robot in water has the fluid's parameters after these (added mass, damping, buoyancy:
``fluid_parameters.py``, names like ``"base_link.Ma_11"``, ``"base_link.D_quad_111"``,
``"base_link.rhoV"``), so that ``Y theta`` holds its damping and buoyancy too.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

#: The ten names of a body's parameters, in ``toDynamicParameters`` order.
PER_BODY = ("m", "mc_x", "mc_y", "mc_z", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz")


@dataclass(frozen=True)
class Parameters:
    """``values`` (p,) and their ``names`` ("link.m", "link.mc_x", ..., "link.Ixx" about the link frame)."""

    values: np.ndarray
    names: tuple[str, ...]

    def __len__(self) -> int:
        return len(self.names)

    def of(self, name: str) -> float:
        return float(self.values[self.names.index(name)])


def body_names(model: pin.Model) -> list[str]:
    """Each joint's own link (its first body frame), or the joint's name when it has none."""
    first: dict[int, str] = {}
    for frame in model.frames:
        if frame.type == pin.FrameType.BODY and frame.parentJoint not in first:
            first[int(frame.parentJoint)] = frame.name
    return [first.get(j, model.names[j]) for j in range(1, model.njoints)]


def armature_joints(model: pin.Model) -> list[int]:
    """Velocity indices whose rotor inertia is a parameter (none unless the model has armature)."""
    armature = np.asarray(model.armature, dtype=float).reshape(-1)
    return [k for k in range(model.nv) if armature[k] != 0.0] if np.any(armature) else []


def velocity_names(model: pin.Model) -> list[str]:
    out = []
    for j in range(1, model.njoints):
        nv = model.joints[j].nv
        out += [model.names[j]] if nv == 1 else [f"{model.names[j]}[{k}]" for k in range(nv)]
    return out


def rigid_count(model: pin.Model) -> int:
    """How many of the parameters are the rigid bodies' (ten per body, then the rotor inertias)."""
    return 10 * (model.njoints - 1) + len(armature_joints(model))


def parameters_of(model: pin.Model, environment=None) -> Parameters:
    """Ten per body, then one rotor inertia per joint that has one (``model.armature``), then the
    fluid's parameters when ``environment`` has hydrodynamics (:func:`fluid_layout`)."""
    extra = armature_joints(model)
    armature = np.asarray(model.armature, dtype=float).reshape(-1)
    values = np.concatenate([model.inertias[j].toDynamicParameters() for j in range(1, model.njoints)]
                            + [armature[extra]])
    joint = velocity_names(model)
    names = tuple(f"{link}.{p}" for link in body_names(model) for p in PER_BODY) + \
        tuple(f"{joint[k]}.armature" for k in extra)
    if environment is not None and environment.hydrodynamics is not None:
        from .fluid_parameters import fluid_layout

        fluid = fluid_layout(environment, body_names(model), len(names))
        values, names = np.concatenate([values, fluid.values]), names + fluid.names
    return Parameters(values, names)


def with_parameters(model: pin.Model, values: np.ndarray) -> pin.Model:
    """A copy of ``model`` whose bodies have the parameters ``values`` (may be non-physical; a wet
    robot's fluid parameters after the rigid ones are not read: they belong to ``robot.hydrodynamics``)."""
    out = model.copy()
    values = np.asarray(values, dtype=float)
    for j in range(1, model.njoints):
        out.inertias[j] = pin.Inertia.FromDynamicParameters(values[10 * (j - 1):10 * j])
    extra = armature_joints(model)
    if extra:
        armature = np.array(model.armature, dtype=float).reshape(-1)
        armature[extra] = values[10 * (model.njoints - 1):10 * (model.njoints - 1) + len(extra)]
        out.armature = armature
    return out
