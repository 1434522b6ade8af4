"""A vehicle-manipulator loaded into Pinocchio with a free-flyer base.

``load`` accepts a URDF or MJCF path, a bundled model name (``urdf/``) or an
example-robot-data robot name; whatever the source's own root, joint 1 is a
``JointModelFreeFlyer``: the vehicle (the paper's ``i = b``). ``mount`` puts an
arm on a vehicle body. Files are validated before Pinocchio's C++ parser sees
them (``validate/``); geometry (meshes) is loaded only when asked for.
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Callable, Mapping
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from . import validate
from .errors import InvalidModel, SingularInertia, UnknownFormulation, VmpinError
from .formulations import FORMULATIONS, Formulation
from .sources import ModelSource, resolve
from .state import StateSpace

ROOTS = ("free-flyer", "fixed")
MASSLESS = ("warn", "error", "lock")


class SingularInertiaWarning(UserWarning):
    """A loaded model's M is singular (massless bodies behind a joint); see ``load(massless=...)``."""


class Robot:
    """A Pinocchio model (joint 1 the vehicle) plus what vmpin knows of its source."""

    def __init__(self, model: pin.Model, *, name: str, source: str, path: Path | None = None,
                 package_dirs: tuple[str, ...] = (),
                 geometry: Callable[[pin.GeometryType], pin.GeometryModel | None] | None = None) -> None:
        self.model = model
        self.name = name
        self.source = source
        self.path = path
        self.package_dirs = list(package_dirs)
        self._geometry = geometry
        self._formulations: dict[str, Formulation] = {}

    def __repr__(self) -> str:
        return f"<Robot '{self.name}' nq={self.nq} nv={self.nv} links={len(self.links)} mass={self.mass:.4g} kg>"

    # --- model facts ------------------------------------------------------------------
    @property
    def nq(self) -> int:
        return self.model.nq

    @property
    def nv(self) -> int:
        return self.model.nv

    @cached_property
    def data(self) -> pin.Data:
        return self.model.createData()

    @cached_property
    def links(self) -> list[str]:
        """Body names carried by joints 1..njoints-1, in order (link 1 is the vehicle)."""
        first_body: dict[int, str] = {}
        for frame in self.model.frames:
            if frame.type == pin.FrameType.BODY and frame.parentJoint not in first_body:
                first_body[frame.parentJoint] = frame.name
        return [first_body.get(j, self.model.names[j]) for j in range(1, self.model.njoints)]

    @property
    def mass(self) -> float:
        return float(sum(inertia.mass for inertia in self.model.inertias))

    @property
    def has_free_flyer(self) -> bool:
        return self.model.njoints > 1 and self.model.joints[1].shortname() == "JointModelFreeFlyer"

    @cached_property
    def state_space(self) -> StateSpace:
        return StateSpace(self.model)

    def random_state(self, rng: np.random.Generator | int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """A Pinocchio state ``(q, v)``: see :meth:`StateSpace.random_configuration`."""
        rng = np.random.default_rng(rng)
        return self.state_space.random_configuration(rng), self.state_space.random_velocity(rng)

    # --- geometry (lazy) --------------------------------------------------------------
    @cached_property
    def visual_model(self) -> pin.GeometryModel | None:
        return self._load_geometry(pin.GeometryType.VISUAL)

    @cached_property
    def collision_model(self) -> pin.GeometryModel | None:
        return self._load_geometry(pin.GeometryType.COLLISION)

    def _load_geometry(self, kind: pin.GeometryType) -> pin.GeometryModel | None:
        if self._geometry is None:
            return None
        try:
            geom = self._geometry(kind)
        except (RuntimeError, ValueError, OSError) as exc:
            warnings.warn(f"{self.source}: no {kind.name.lower()} geometry ({exc})", stacklevel=3)
            return None
        return geom if geom is not None and geom.ngeoms > 0 else None

    # --- formulations -----------------------------------------------------------------
    def formulations(self) -> list[str]:
        """Names of the built-in formulations."""
        return list(FORMULATIONS)

    def formulation(self, name: str, **options: Any) -> Formulation:
        """The formulation ``name`` of this robot (one instance per name without options)."""
        cls = FORMULATIONS.get(name)
        if cls is None:
            raise UnknownFormulation(f"unknown formulation '{name}'; known: {', '.join(FORMULATIONS)}")
        if cls.name != "body" and cls.name not in ("pinocchio", "newton-euler") and not self.has_free_flyer:
            raise UnknownFormulation(f"formulation '{name}' needs a free-flyer base; {self.name} is fixed-base")
        if options:
            return cls(self, **options)
        if name not in self._formulations:
            self._formulations[name] = cls(self)
        return self._formulations[name]

    def view(self, **kwargs: Any):
        """Open the meshcat viewer on this robot (see :func:`vmpin.viewer.view`)."""
        from .viewer import view

        return view(self, **kwargs)


# --- loading --------------------------------------------------------------------------
def load(source: str | os.PathLike | Robot, *, root: str = "free-flyer", massless: str = "warn") -> Robot:
    """Load ``source`` (URDF/MJCF path, bundled name, example-robot-data name).

    ``root="free-flyer"`` makes joint 1 a ``JointModelFreeFlyer`` (the vehicle);
    ``root="fixed"`` keeps the source's own root. When massless bodies leave a
    joint with no inertia behind it, M is singular: ``massless="warn"`` (default)
    loads it with a :class:`SingularInertiaWarning` naming the joints (Property 1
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
    model = _check_inertia(model, src.label, massless)
    return Robot(model, name=src.name, source=src.label, path=src.path, package_dirs=src.package_dirs,
                 geometry=lambda kind: _build_geometry(model, src, kind))


def _check_inertia(model: pin.Model, label: str, massless: str) -> pin.Model:
    try:
        validate.check_model(model, label)
    except SingularInertia as exc:
        if massless == "error":
            raise
        if massless == "warn":
            warnings.warn(str(exc), SingularInertiaWarning, stacklevel=3)
            return model
        model = lock_joints(model, validate.singular_joints(model))
        validate.check_model(model, label)
    return model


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
        has_own = model.njoints > 1 and model.joints[1].shortname() == "JointModelFreeFlyer"
        if free_flyer and not has_own:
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


# --- mounting ---------------------------------------------------------------------------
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
    if not (model.njoints > 1 and model.joints[1].shortname() == "JointModelFreeFlyer"):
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
