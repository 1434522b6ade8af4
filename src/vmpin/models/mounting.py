"""Mounting an arm on a vehicle: :func:`mount` appends the arm's fixed-base model to a
vehicle's free-flyer body (a model, a ``pin.Inertia`` or a mass/inertia mapping).

Vehicle and arm files from different vendors share names (both have a ``base_link``,
the ROS norm): the arm's clashing joints and frames get a prefix (``ur5/base_link``), a
:class:`~vmpin.errors.NameConflictWarning` lists them and ``Robot.renamed`` maps the new
names back. Mimic joints of either part keep their constraints, the hydrodynamics of both
(the vehicle's added mass, damping and buoyancy, the arm's links under their new names) are
kept together, and the joints left with no inertia are found again on the whole.
"""

from __future__ import annotations

from dataclasses import replace

import os
import warnings
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from ..dynamics.parameters import Hydrodynamics
from ..errors import InvalidModel, InvalidOption, NameConflictWarning
from .loading import _inertia_findings, load
from .rebuild import append, frame_names, joint_names, lock_joints, rename
from .robot import Robot
from ..state import has_free_flyer_root


def mount(arm: str | os.PathLike | Robot, vehicle: str | os.PathLike | Robot | Mapping[str, Any] | pin.Inertia,
          placement: pin.SE3 | np.ndarray | None = None, *, name: str | None = None, frame: str | None = None,
          prefix: str | None = None) -> Robot:
    """An arm mounted on a vehicle at ``placement`` (vehicle frame -> arm base).

    ``vehicle`` is a model source or Robot (loaded with a free-flyer root), a
    ``pin.Inertia``, or a mapping ``{"mass", "inertia" (3x3 at the CoM), "com"
    (optional), "name" (optional)}``. ``arm`` is any source; a free-flyer root of
    its own is locked at its neutral pose. ``frame`` names the vehicle frame the arm
    hangs on (default: the vehicle body). The arm's joints and frames named like one of
    the vehicle's are renamed ``prefix + name`` (default prefix ``"<arm name>/"``).
    """
    placement = _as_se3(placement)
    vehicle_robot = _vehicle_robot(vehicle)
    arm_robot = arm if isinstance(arm, Robot) else load(arm, root="fixed")
    arm_model = lock_joints(arm_robot.model, [1]) if arm_robot.has_free_flyer else arm_robot.model
    vmodel = vehicle_robot.model
    if not has_free_flyer_root(vmodel):
        raise InvalidModel("the vehicle must have a free-flyer root joint", file=vehicle_robot.source)
    arm_name = arm.name if isinstance(arm, Robot) else Path(os.fspath(arm)).stem
    renames = _conflicts(vmodel, arm_model, prefix if prefix is not None else f"{arm_name}/")
    notes = list(vehicle_robot.notes) + [f"arm {arm_name}: {note}" for note in arm_robot.notes]
    if renames:
        arm_model = rename(arm_model, renames)
        listed = ", ".join(f"{old} -> {new}" for old, new in renames.items())
        warnings.warn(f"mount({arm_name}, {vehicle_robot.name}): the vehicle also has these names, so the arm's "
                      f"were renamed: {listed} (Robot.renamed maps them back)", NameConflictWarning, stacklevel=2)
        notes.append(f"arm names renamed on conflict with the vehicle's: {listed}")
    model = append(vmodel, arm_model, _mount_frame(vehicle_robot, frame), placement)
    label = name or f"{arm_name}_on_{vehicle_robot.name}"
    mimics = list(vehicle_robot.mimic.mimics if vehicle_robot.mimic else []) + \
        [m.renamed(renames) for m in (arm_robot.mimic.mimics if arm_robot.mimic else [])]
    mimics = [m for m in mimics if model.existJointName(m.joint) and model.existJointName(m.mimicked)]
    model, mimics, massless, _ = _inertia_findings(model, label, "warn", mimics)
    renamed = dict(vehicle_robot.renamed) | {new: old for old, new in renames.items()}
    robot = Robot(model, name=label, source=f"mount({arm_name}, {vehicle_robot.name})", notes=notes,
                  mimic_joints=mimics, renamed=renamed,
                  hydrodynamics=_both_hydrodynamics(vehicle_robot, arm_robot, renames))
    robot.massless_joints = massless
    robot.locked_joints = list(vehicle_robot.locked_joints) + [renames.get(n, n) for n in arm_robot.locked_joints]
    robot.thrusters = _both_thrusters(model, vehicle_robot, arm_robot, renames)
    return robot


def _both_thrusters(model: pin.Model, vehicle: Robot, arm: Robot, renames: Mapping[str, str]) -> list:
    """Both parts' thrusters on the mounted model: each still pushes its own link (renamed on a
    conflict) at the same point of that link's frame."""
    out = []
    for part, names in ((vehicle, {}), (arm, renames)):
        for t in part.thrusters:
            link = names.get(t.link, t.link)
            if not model.existFrame(link, pin.FrameType.BODY):
                raise InvalidModel(f"thruster '{t.name}': its link '{link}' is not in the mounted model")
            out.append(replace(t, name=names.get(t.name, t.name), link=link,
                               frame_id=model.getFrameId(link, pin.FrameType.BODY)))
    return out


def _both_hydrodynamics(vehicle: Robot, arm: Robot, renames: Mapping[str, str]) -> Hydrodynamics | None:
    """The vehicle's and the arm's per-link records together (the arm's links renamed), in the
    vehicle's fluid (its density and current; the arm's when the vehicle has none)."""
    parts = [h for h in (vehicle.hydrodynamics, arm.hydrodynamics) if h is not None]
    if not parts:
        return None
    records = [] if vehicle.hydrodynamics is None else list(vehicle.hydrodynamics.links.values())
    if arm.hydrodynamics is not None:
        records += [r.replace(link=renames.get(r.link, r.link)) for r in arm.hydrodynamics.links.values()]
    fluid = parts[0]
    return Hydrodynamics(records, fluid_density=fluid.fluid_density, current=fluid.current,
                         sources=[s for h in parts for s in h.sources])


def _conflicts(vehicle: pin.Model, arm: pin.Model, prefix: str) -> dict[str, str]:
    """The arm's joint and frame names that the vehicle also uses -> ``prefix + name``, with a
    counter added to the prefix until no new name clashes either."""
    taken = set(joint_names(vehicle)) | set(frame_names(vehicle))
    own = set(joint_names(arm)) | set(frame_names(arm))
    clashing = sorted(own & taken)
    if not clashing:
        return {}
    base, k = prefix, 1
    while True:
        renames = {n: f"{prefix}{n}" for n in clashing}
        if not (set(renames.values()) & (taken | own)):
            return renames
        k += 1
        prefix = f"{base.rstrip('/')}_{k}/" if base.endswith("/") else f"{base}{k}"


def _mount_frame(vehicle: Robot, frame: str | None) -> int:
    """Id of the vehicle frame the arm hangs on: ``frame``, else the vehicle body's (joint 1)."""
    model = vehicle.model
    if frame is None:
        for i, f in enumerate(model.frames):
            if f.type == pin.FrameType.BODY and f.parentJoint == 1:
                return i
        return model.getFrameId(model.names[1], pin.FrameType.JOINT)
    for kind in (pin.FrameType.BODY, pin.FrameType.FIXED_JOINT, pin.FrameType.OP_FRAME, pin.FrameType.JOINT):
        if model.existFrame(frame, kind):
            return model.getFrameId(frame, kind)
    names = sorted({f.name for f in model.frames})
    raise InvalidOption(f"vehicle {vehicle.name} has no frame '{frame}'; its frames: {', '.join(names)}")


def _as_se3(placement: pin.SE3 | np.ndarray | None) -> pin.SE3:
    if placement is None:
        return pin.SE3.Identity()
    if isinstance(placement, pin.SE3):
        return placement
    arr = np.asarray(placement, dtype=float)
    if arr.shape != (4, 4) or not np.all(np.isfinite(arr)):
        raise InvalidOption(f"placement must be a pin.SE3 or a finite 4x4 homogeneous matrix, got shape {arr.shape}")
    R = arr[:3, :3]
    if not np.allclose(R.T @ R, np.eye(3), atol=1e-9) or np.linalg.det(R) < 0:
        raise InvalidOption("placement rotation is not a rotation matrix")
    return pin.SE3(R, arr[:3, 3])


def _vehicle_robot(vehicle) -> Robot:
    if isinstance(vehicle, Robot):
        return vehicle
    if isinstance(vehicle, (str, os.PathLike)):
        return load(vehicle)
    if isinstance(vehicle, Mapping):
        name = str(vehicle.get("name", "vehicle"))
        try:
            mass = float(vehicle["mass"])
            inertia = np.asarray(vehicle["inertia"], dtype=float).reshape(3, 3)
            com = np.asarray(vehicle.get("com", np.zeros(3)), dtype=float).reshape(3)
        except (KeyError, TypeError, ValueError) as exc:
            raise InvalidModel(f"vehicle mapping needs 'mass' and a 3x3 'inertia' ({exc})") from None
        body = _body_inertia(mass, com, inertia, name)
    elif isinstance(vehicle, pin.Inertia):
        name, body = "vehicle", vehicle
    else:
        raise InvalidOption(f"vehicle must be a model source, a Robot, a pin.Inertia or a mapping, "
                            f"got {type(vehicle).__name__}")
    model = pin.Model()
    jid = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "root_joint")
    model.appendBodyToJoint(jid, body, pin.SE3.Identity())
    model.addBodyFrame(name, jid, pin.SE3.Identity(), 0)
    return Robot(model, name=name, source=f"body:{name}")


def _body_inertia(mass: float, com: np.ndarray, inertia: np.ndarray, name: str) -> pin.Inertia:
    """A rigid body's spatial inertia from mass, CoM and rotational inertia at the CoM."""
    values = np.concatenate([[mass], com, inertia.ravel()])
    if not np.all(np.isfinite(values)):
        raise InvalidModel(f"vehicle '{name}': mass, com and inertia must be finite")
    if mass <= 0:
        raise InvalidModel(f"vehicle '{name}': mass must be positive, got {mass}")
    if not np.allclose(inertia, inertia.T, rtol=1e-9, atol=0) or np.linalg.eigvalsh(inertia).min() <= 0:
        raise InvalidModel(f"vehicle '{name}': inertia must be symmetric positive definite, "
                           f"got eigenvalues {np.linalg.eigvalsh((inertia + inertia.T) / 2).round(6).tolist()}")
    return pin.Inertia(mass, com, inertia)
