"""Loading a model: source -> validated file -> Pinocchio model -> :class:`~vmpin.robot.Robot`.

``load`` accepts a URDF or MJCF path, a bundled model name (``urdf/``) or an
example-robot-data robot name; whatever the source's own root, joint 1 is a
``JointModelFreeFlyer``: the vehicle (the paper's ``i = b``). Files are validated
before Pinocchio's C++ parser sees them (``validate/``); rotor inertias (armature)
come from the SRDF where example-robot-data has them; massless joints warn, raise
or are locked (:func:`lock_joints`).
"""

from __future__ import annotations

import os
import warnings

import numpy as np
import pinocchio as pin

from . import validate
from .errors import InvalidModel, SingularInertia, SingularInertiaWarning, VmpinError
from .robot import Robot
from .sources import ModelSource, resolve
from .state import has_free_flyer_root

ROOTS = ("free-flyer", "fixed")
MASSLESS = ("warn", "error", "lock")


def load(source: str | os.PathLike | Robot, *, root: str = "free-flyer", massless: str = "warn") -> Robot:
    """Load ``source`` (URDF/MJCF path, bundled name, example-robot-data name).

    ``root="free-flyer"`` makes joint 1 a ``JointModelFreeFlyer`` (the vehicle);
    ``root="fixed"`` keeps the source's own root. When massless bodies leave a
    joint with no inertia behind it, M is singular: ``massless="warn"`` (default)
    loads it with a :class:`~vmpin.errors.SingularInertiaWarning` naming the joints (Property 1
    then fails, with d1 = 0), ``"error"`` raises :class:`~vmpin.errors.SingularInertia`,
    ``"lock"`` removes those joints (locked at their neutral position).
    """
    if isinstance(source, Robot):
        return source
    if root not in ROOTS:
        raise VmpinError(f"root must be one of {ROOTS}, got {root!r}")
    if massless not in MASSLESS:
        raise VmpinError(f"massless must be one of {MASSLESS}, got {massless!r}")
    src = resolve(source)
    validate.validate_file(src.path, package_dirs=src.package_dirs)
    model = _build_model(src, root)
    if src.srdf is not None and src.rotor_parameters:
        _load_armature(model, src)
    model, found, locked = _inertia_findings(model, src.label, massless)
    robot = Robot(model, name=src.name, source=src.label, path=src.path, package_dirs=src.package_dirs,
                  geometry=lambda kind: _build_geometry(model, src, kind))
    robot.massless_joints, robot.locked_joints = found, locked
    return robot


def _check_inertia(model: pin.Model, label: str, massless: str) -> pin.Model:
    """The model to use after the massless check (``mount`` calls this)."""
    return _inertia_findings(model, label, massless)[0]


def _inertia_findings(model: pin.Model, label: str, massless: str) -> tuple[pin.Model, list[str], list[str]]:
    """The model to use, the joints with no inertia behind them (M singular), and those locked."""
    if not any(inertia.mass > 0 for inertia in model.inertias):
        raise SingularInertia(f"{label}: the robot has no mass at all (every link's mass is 0; joint "
                              f"'{model.names[1] if model.njoints > 1 else ''}' moves nothing): there are no "
                              "dynamics to check", joints=[model.names[j] for j in range(1, model.njoints)],
                              source=label)
    try:
        validate.check_model(model, label)
    except SingularInertia as exc:
        if massless == "error":
            raise
        if massless == "warn":
            warnings.warn(str(exc), SingularInertiaWarning, stacklevel=3)
            return model, list(exc.joints), []
        joints = validate.singular_joints(model)
        locked = [model.names[j] for j in joints]
        if joints:
            model = lock_joints(model, joints)
            warnings.warn(f"{label}: locked joint{'s' if len(locked) > 1 else ''} "
                          f"{', '.join(repr(n) for n in locked)} at the neutral position (no inertia behind "
                          "them; massless='lock')", SingularInertiaWarning, stacklevel=3)
        validate.check_model(model, label)              # what locking cannot fix is an error
        return model, [], locked
    return model, [], []


def lock_joints(model: pin.Model, joints: list[int]) -> pin.Model:
    """``pin.buildReducedModel`` at the neutral configuration.

    Pinocchio looks frames up by name while reducing and refuses a joint named
    like a link ("Several frames match the filter"), which URDF allows
    (anymal_c, so100 ship such names): non-joint frames get a temporary prefix.
    """
    prefix = "vmpin\x1f"
    work = model.copy()
    for i, frame in enumerate(work.frames):
        if frame.type != pin.FrameType.JOINT:
            frame.name = prefix + frame.name
            work.frames[i] = frame
    reduced = pin.buildReducedModel(work, joints, pin.neutral(work))
    for i, frame in enumerate(reduced.frames):
        if frame.name.startswith(prefix):
            frame.name = frame.name[len(prefix):]
            reduced.frames[i] = frame
    return reduced


def _build_model(src: ModelSource, root: str) -> pin.Model:
    free_flyer = root == "free-flyer"
    try:
        if src.format == "urdf":
            if free_flyer:
                return pin.buildModelFromUrdf(str(src.path), pin.JointModelFreeFlyer())
            return pin.buildModelFromUrdf(str(src.path))
        model = pin.buildModelFromMJCF(str(src.path))
        if free_flyer and not has_free_flyer_root(model):
            model = pin.buildModelFromMJCF(str(src.path), pin.JointModelFreeFlyer())
        return model
    except (RuntimeError, ValueError, IndexError, KeyError) as exc:
        first_line = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise InvalidModel(f"Pinocchio's {src.format.upper()} parser refused it: {first_line}",
                           file=str(src.path)) from None


def _load_armature(model: pin.Model, src: ModelSource) -> None:
    """Rotor inertias from the SRDF, as example-robot-data's loader does (talos: 0.1)."""
    try:
        pin.loadRotorParameters(model, str(src.srdf), False)
    except (RuntimeError, ValueError) as exc:
        warnings.warn(f"{src.srdf}: rotor parameters not loaded ({exc})", stacklevel=3)
        return
    model.armature = np.multiply(model.rotorInertia.flat, np.square(model.rotorGearRatio.flat))


def _build_geometry(model: pin.Model, src: ModelSource, kind: pin.GeometryType) -> pin.GeometryModel:
    if src.format == "urdf":
        return pin.buildGeomFromUrdf(model, str(src.path), kind, package_dirs=list(src.package_dirs))
    return pin.buildGeomFromMJCF(model, str(src.path), kind)
