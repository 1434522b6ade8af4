"""Mounting an arm on a vehicle: :func:`mount` appends the arm's fixed-base model to a
vehicle's free-flyer body (a model, a ``pin.Inertia`` or a mass/inertia mapping)."""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from .errors import InvalidModel, VmpinError
from .loading import _check_inertia, load, lock_joints
from .robot import Robot
from .state import has_free_flyer_root


def mount(arm: str | os.PathLike | Robot, vehicle: str | os.PathLike | Robot | Mapping[str, Any] | pin.Inertia,
          placement: pin.SE3 | np.ndarray | None = None, *, name: str | None = None) -> Robot:
    """An arm mounted on a vehicle at ``placement`` (vehicle frame -> arm base).

    ``vehicle`` is a model source or Robot (loaded with a free-flyer root), a
    ``pin.Inertia``, or a mapping ``{"mass", "inertia" (3x3 at the CoM), "com"
    (optional), "name" (optional)}``. ``arm`` is any source; a free-flyer root of
    its own is locked at its neutral pose.
    """
    placement = _as_se3(placement)
    vehicle_robot = _vehicle_robot(vehicle)
    arm_model = _fixed_base_model(arm)
    vmodel = vehicle_robot.model
    base_frame = vmodel.getFrameId(vehicle_robot.links[0])
    model = pin.appendModel(vmodel, arm_model, base_frame, placement)
    if not has_free_flyer_root(model):
        raise InvalidModel("the vehicle must have a free-flyer root joint", file=vehicle_robot.source)
    arm_name = arm.name if isinstance(arm, Robot) else Path(os.fspath(arm)).stem
    label = name or f"{arm_name}_on_{vehicle_robot.name}"
    model = _check_inertia(model, label, "warn")
    return Robot(model, name=label, source=f"mount({arm_name}, {vehicle_robot.name})")


def _as_se3(placement: pin.SE3 | np.ndarray | None) -> pin.SE3:
    if placement is None:
        return pin.SE3.Identity()
    if isinstance(placement, pin.SE3):
        return placement
    arr = np.asarray(placement, dtype=float)
    if arr.shape != (4, 4) or not np.all(np.isfinite(arr)):
        raise VmpinError(f"placement must be a pin.SE3 or a finite 4x4 homogeneous matrix, got shape {arr.shape}")
    R = arr[:3, :3]
    if not np.allclose(R.T @ R, np.eye(3), atol=1e-9) or np.linalg.det(R) < 0:
        raise VmpinError("placement rotation is not a rotation matrix")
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
            raise VmpinError(f"vehicle mapping needs 'mass' and a 3x3 'inertia' ({exc})") from None
        body = _body_inertia(mass, com, inertia, name)
    elif isinstance(vehicle, pin.Inertia):
        name, body = "vehicle", vehicle
    else:
        raise VmpinError(f"vehicle must be a model source, a Robot, a pin.Inertia or a mapping, "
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
        raise VmpinError(f"vehicle '{name}': mass, com and inertia must be finite")
    if mass <= 0:
        raise VmpinError(f"vehicle '{name}': mass must be positive, got {mass}")
    if not np.allclose(inertia, inertia.T, rtol=1e-9, atol=0) or np.linalg.eigvalsh(inertia).min() <= 0:
        raise VmpinError(f"vehicle '{name}': inertia must be symmetric positive definite, "
                         f"got eigenvalues {np.linalg.eigvalsh((inertia + inertia.T) / 2).round(6).tolist()}")
    return pin.Inertia(mass, com, inertia)


def _fixed_base_model(arm) -> pin.Model:
    robot = arm if isinstance(arm, Robot) else load(arm, root="fixed")
    model = robot.model
    if robot.has_free_flyer:
        model = lock_joints(model, [1])
    return model
