"""Loading a model: source -> validated file -> Pinocchio model -> :class:`~vmpin.models.robot.Robot`.

``load`` accepts a URDF or MJCF path, a bundled model name (``urdf/``) or an
example-robot-data robot name; whatever the source's own root, joint 1 is a
``JointModelFreeFlyer``: the vehicle (the paper's ``i = b``). Files are validated
before Pinocchio's C++ parser sees them (``validate/``). One function per source
format builds the Pinocchio model:

* :func:`_urdf_model`: ``pin.buildModelFromUrdf`` (mimic joints stay independent joints;
  their constraints are read here, ``mimic.py``); rotor inertias (armature) from the SRDF
  where example-robot-data has them;
* :func:`_mjcf_model`: MuJoCo's compiler reads the file (``mujoco_tree.py``: the tree as
  MuJoCo has it, a body with several joints as a chain of simple joints); a model without a
  free joint of its own goes under a free-flyer (its world body becomes the vehicle,
  ``rebuild.with_free_flyer_root``); ``<equality><joint>`` couplings are mimic joints, closed
  loops are refused unless their joints are locked (``mujoco_equality.py``);
* :func:`_upstream_model`: example-robot-data loaders that change the model after parsing
  (their ``__init__``: ``talos_legs`` keeps only the legs) give their own model.

Joints the user locks (``lock=``, ``locking.py``) are removed, then massless joints warn,
raise or are locked (:func:`_check_inertia`). Pinocchio's
exceptions become :class:`~vmpin.errors.InvalidModel` with the parser's own reason.
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Iterable, Mapping
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field, replace

import mujoco
import numpy as np
import pinocchio as pin

from . import validate
from .ball_joints import ball_joint_names, with_ball_joints
from .composite import Split
from ..dynamics.readers import read as read_hydrodynamics
from ..dynamics.readers.registry import read_thrusters
from ..dynamics.thrusters import bind as bind_thrusters
from ..errors import InvalidModel, InvalidOption, ModelWarning, SingularInertia, SingularInertiaWarning
from .locking import Locks, apply_locks, describe, lock_values
from .mimic import MimicJoint, MimicMap, urdf_mimic_joints
from .mujoco_equality import Loop, read_equalities
from .mujoco_tree import body_name, compile_file, passive_notes, tree_model, vehicle_body
from .rebuild import lock_joints, with_free_flyer_root
from .robot import Robot
from .urdf_planar import orient_planar_joints, planar_axes
from .sources import ModelSource, resolve
from ..state import has_free_flyer_root
from ..structure import SINGULAR_TOL, diagonal_floors, scaled_min_eigenvalue

ROOTS = ("free-flyer", "fixed")
MASSLESS = ("warn", "error", "lock")
#: What Pinocchio's parsers raise on a file they refuse.
_PARSER_ERRORS = (RuntimeError, ValueError, IndexError, KeyError, TypeError)


@dataclass
class Built:
    """A parsed model and what building it did."""

    model: pin.Model
    notes: list[str] = field(default_factory=list)
    mimics: list[MimicJoint] = field(default_factory=list)
    splits: list[Split] = field(default_factory=list)
    geometry: object = None            #: (kind -> GeometryModel) when the source has its own
    home: dict[str, float] = field(default_factory=dict)     #: joint -> home value (MJCF ref) to lock at
    held: dict[str, float] = field(default_factory=dict)     #: joints the file itself holds at a value
    loops: list[Loop] = field(default_factory=list)          #: closed loops (MJCF connect/weld)
    compiled: object = None                                  #: MuJoCo's compiled model (MJCF)


def load(source: str | os.PathLike | Robot, *, root: str = "free-flyer", massless: str = "warn",
         hydrodynamics: object = True, thrusters: object = True, lock: Locks | None = None,
         package_dirs: Iterable[str | os.PathLike] = (), xacro_args: Mapping[str, str] | None = None) -> Robot:
    """Load ``source`` (URDF/MJCF path, bundled name, example-robot-data name).

    ``root="free-flyer"`` makes joint 1 a ``JointModelFreeFlyer`` (the vehicle);
    ``root="fixed"`` keeps the source's own root. When massless bodies leave a
    joint with no inertia behind it, M is singular: ``massless="warn"`` (default)
    loads it with a :class:`~vmpin.errors.SingularInertiaWarning` naming the joints (Property 1
    then fails, with d1 = 0), ``"error"`` raises :class:`~vmpin.errors.SingularInertia`,
    ``"lock"`` removes those joints (locked at their neutral position).

    ``hydrodynamics=True`` (default) reads the fluid's parameters when the file carries them
    (uuv_simulator or gz-sim ``<gazebo>`` blocks of a URDF; ``robot.hydrodynamics.sources`` says
    which were read), ``False`` loads a rigid body in vacuum, a dict gives them
    (``vmpin.dynamics.readers.python_dict``). ``thrusters=True`` (default) reads the file's
    thruster plugins (uuv_simulator, gz-sim): their joints are actuators, locked (a note says
    so), and ``robot.thrusters`` lists them; a list of dicts gives them
    (``vmpin.dynamics.readers.thruster_dict``). ``lock={"joint": value}`` removes joints at a value
    (``None``: the home position; ``locking.py``), e.g. the joints of a closed loop, so the rest
    can be checked. ``package_dirs`` are where ``package://pkg/`` and ``$(find pkg)`` look first;
    ``xacro_args`` the ``<xacro:arg>`` values of a ``.xacro`` file (``xacro_files.py``). A robot
    passed in is returned as it is.
    """
    if isinstance(source, Robot):
        return source
    if root not in ROOTS:
        raise InvalidOption(f"root must be one of {ROOTS}, got {root!r}")
    if massless not in MASSLESS:
        raise InvalidOption(f"massless must be one of {MASSLESS}, got {massless!r}")
    src = resolve(source, package_dirs, xacro_args)
    try:
        validate.validate_file(src.path, package_dirs=src.package_dirs)
    except InvalidModel as exc:
        if src.given is None:
            raise
        raise InvalidModel(str(exc).replace(str(src.path), f"{src.given} (as read into {src.path.name})", 1)) from None
    free_flyer = root == "free-flyer"
    if src.loader is not None:
        built = _upstream_model(src, free_flyer)
    elif src.format == "urdf":
        built = _urdf_model(src, free_flyer)
    else:
        built = _mjcf_model(src, free_flyer)
    specs, axes = read_thrusters(thrusters, src.path, src.format)
    built, thruster_note = _lock_thruster_joints(built, specs, src.label)
    locked_model, locked_mimics, lock_notes = _with_locks(built, lock or {}, src.label)
    lock_notes += _coupling_notes(locked_model, locked_mimics, src.label)
    model, mimics, found, locked = _inertia_findings(locked_model, src.label, massless, locked_mimics)
    geometry = built.geometry if built.geometry is not None and model is built.model else \
        (lambda kind: _build_geometry(model, src, kind))
    robot = Robot(model, name=src.name, source=src.label, path=src.path, package_dirs=src.package_dirs,
                  geometry=geometry, notes=list(src.notes) + built.notes + thruster_note + lock_notes,
                  mimic_joints=mimics,
                  split_joints=built.splits,
                  hydrodynamics=read_hydrodynamics(hydrodynamics, src.path, src.format, model))
    robot.massless_joints, robot.locked_joints = found, locked
    robot.thrusters = bind_thrusters(model, specs, axes, src.label)
    return robot


def _lock_thruster_joints(built: Built, specs: list, label: str) -> tuple[Built, list[str]]:
    """Lock the thrusters' joints (a propeller's spin is an actuator, not a degree of freedom)."""
    names = [s.joint for s in specs if s.joint is not None and built.model.existJointName(s.joint)]
    if not names:
        return built, []
    if built.mimics and any(m.joint in names or m.mimicked in names for m in built.mimics):
        raise InvalidModel("a thruster joint is coupled to another by a mimic constraint", file=label)
    model = lock_joints(built.model, [built.model.getJointId(n) for n in names])
    note = (f"thruster joint{'s' if len(names) > 1 else ''} {', '.join(names)} locked: "
            f"{'they are actuators' if len(names) > 1 else 'an actuator'}, not degrees of freedom (robot.thrusters)")
    return replace(built, model=model, geometry=None), [note]


# --- one function per source format ---------------------------------------------------------
def _urdf_model(src: ModelSource, free_flyer: bool) -> Built:
    path = str(src.path)
    with _parser(src):
        model = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer()) if free_flyer \
            else pin.buildModelFromUrdf(path)
    if src.srdf is not None and src.rotor_parameters:
        _load_armature(model, src)
    xml = _xml(src)
    model = with_ball_joints(model, ball_joint_names(xml))       # an SDF's ball joints (sdf_files.py)
    axes = planar_axes(xml)
    turned = orient_planar_joints(model, axes)
    notes = [f"planar joint '{n}' moves in the plane normal to its axis {np.round(axes[n], 6).tolist()} (Pinocchio's "
             "URDF parser reads every planar joint as the xy plane; urdf_planar.py)" for n in turned]
    return Built(model, notes, mimics=_urdf_mimics(src, model))


def _mjcf_model(src: ModelSource, free_flyer: bool) -> Built:
    """The tree of MuJoCo's compiled model (``mujoco_tree.py``), its couplings and loops."""
    mj = compile_file(str(src.path), src.label)
    tree = tree_model(mj, src.label, vehicle_body(mj) if free_flyer and not _free_root(mj) else 0)
    found = read_equalities(mj, tree, src.label)
    model, notes = tree.model, found.notes + passive_notes(mj, tree)
    if free_flyer and not has_free_flyer_root(model):
        model = with_free_flyer_root(model)
        if model.inertias[1].mass == 0 and model.njoints > 2:
            first = next((b for b in range(1, mj.nbody) if mj.body_parentid[b] == 0), 1)
            notes.append(f"the free-flyer vehicle carries the MJCF world body, which has no mass: the first "
                         f"body '{body_name(mj, first)}' moves on joints of its own, so M is singular; "
                         "root='fixed' keeps the model's own root joints")
    if tree.splits:
        notes.append(f"{len(tree.splits)} MJCF bod{'y' if len(tree.splits) == 1 else 'ies'} with several joints "
                     "modelled as chains of simple joints ("
                     + "; ".join(f"body '{s.body}': {', '.join(s.components)}" for s in tree.splits) + ")")
    MimicMap(model, found.couplings, src.label)            # refuses what it cannot model
    return Built(model, notes, found.couplings, tree.splits, home=tree.home, held=found.held, loops=found.loops,
                 compiled=mj)


def _free_root(mj) -> bool:
    """Whether the first joint of a compiled MJCF is a free joint of a top-level body."""
    return bool(mj.njnt) and int(mj.jnt_type[0]) == int(mujoco.mjtJoint.mjJNT_FREE) \
        and mj.body_parentid[mj.jnt_bodyid[0]] == 0


def _upstream_model(src: ModelSource, free_flyer: bool) -> Built:
    """The model of an example-robot-data loader whose ``__init__`` changes it after parsing."""
    import example_robot_data

    loader = getattr(example_robot_data.robots_loader, src.loader, None) or \
        next(cls for cls in example_robot_data.ROBOTS.values() if cls.__name__ == src.loader)
    with _parser(src), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            robot = loader(verbose=False).robot
        except (OSError, ImportError, AttributeError, AssertionError) as exc:
            raise InvalidModel(f"example-robot-data's {src.loader} failed: {parser_reason(exc)}",
                               file=str(src.path)) from None
    model, geometry = robot.model.copy(), {pin.GeometryType.VISUAL: robot.visual_model,
                                           pin.GeometryType.COLLISION: robot.collision_model}
    # Loaders that add joints without limits leave lowerVelocityLimit at +1.8e308 (talos_legs), which
    # pin.buildReducedModel refuses; velocity limits do not enter M or C.
    lower, upper = np.array(model.lowerVelocityLimit), np.array(model.upperVelocityLimit)
    model.lowerVelocityLimit = np.where(lower > upper, -upper, lower)
    if free_flyer and not has_free_flyer_root(model):
        model, geometry = with_free_flyer_root(model), None
    elif not free_flyer and has_free_flyer_root(model):
        model, geometry = lock_joints(model, [1]), None
    return Built(model, mimics=_urdf_mimics(src, model), geometry=None if geometry is None else geometry.get)


# --- shared steps ----------------------------------------------------------------------------
class _parser:
    """Turns a Pinocchio parser exception into :class:`InvalidModel` with the parser's reason."""

    def __init__(self, src: ModelSource) -> None:
        self.src = src

    def __enter__(self) -> None:
        return None

    def __exit__(self, kind, exc, tb) -> bool:
        if exc is None or not isinstance(exc, _PARSER_ERRORS):
            return False
        raise InvalidModel(f"Pinocchio's {self.src.format.upper()} parser refused it: {parser_reason(exc)}",
                           file=str(self.src.path)) from None


def parser_reason(exc: BaseException) -> str:
    """The reason line of a Pinocchio exception: the text after its ``message:`` line when it has
    one (C++ exceptions start with ``From file: ...``), else its first non-empty line."""
    lines = [line.strip() for line in str(exc).splitlines() if line.strip()]
    if not lines:
        return type(exc).__name__
    for k, line in enumerate(lines[:-1]):
        if line == "message:":
            return " ".join(lines[k + 1:])
    if lines[0].startswith("From file:"):
        return lines[-1]
    return lines[0]


def _urdf_mimics(src: ModelSource, model: pin.Model) -> list[MimicJoint]:
    """The URDF's mimic joints that ``model`` has (refused when they cannot be modelled)."""
    mimics = [m for m in urdf_mimic_joints(_xml(src)) if model.existJointName(m.joint)]
    MimicMap(model, mimics, src.label)
    return mimics


def _coupling_notes(model: pin.Model, mimics: list[MimicJoint], label: str) -> list[str]:
    """The note saying how coupled joints are modelled (none without couplings)."""
    if not mimics:
        return []
    coupled = MimicMap(model, mimics, label)            # refuses what it cannot model
    return [f"{len(mimics)} mimic joint(s) coupled, {'; '.join(coupled.describe())}: M and C of the "
            f"{model.nv - len(mimics)} independent coordinates, G^T M G and G^T C G (docs/models.md)"]


def _with_locks(built: Built, lock: Locks, label: str) -> tuple[pin.Model, list[MimicJoint], list[str]]:
    """The built model with the user's locks and the file's held joints applied; a closed loop
    with a joint left free is refused (``mujoco_equality.py``)."""
    values = lock_values(built.model, {**built.held, **dict(lock)}, built.mimics, built.home, label)
    for loop in built.loops:
        free = [j for j in loop.joints if j not in values]
        if free:
            raise InvalidModel(f"{loop.describe()} closes a kinematic loop, which vmpin's tree model would leave "
                               f"open (another system): lock the loop's joints to check the rest "
                               f"(lock={{...}}, --lock JOINT[=VALUE]): {', '.join(free)}", file=label)
    if not values:
        return built.model, built.mimics, []
    notes = [f"locked {describe(values)} (removed: what they carry is welded to their parent)"]
    notes += [f"{loop.describe()} holds: every joint of its loop is locked; at the locked values the loop is "
              f"{loop.gap(built.compiled, values):.3g} m from closed (MuJoCo's kinematics)" for loop in built.loops]
    mimics = [m for m in built.mimics if m.joint not in values and m.mimicked not in values]
    return apply_locks(built.model, values), mimics, notes


def _xml(src: ModelSource) -> ET.Element:
    """The file's XML (already validated: no DOCTYPE, well formed)."""
    return ET.parse(src.path).getroot()


def _check_inertia(model: pin.Model, label: str, massless: str,
                   mimics: list[MimicJoint] = ()) -> tuple[pin.Model, list[MimicJoint]]:
    """The massless-joint policy; with mimic joints M is judged on the independent coordinates."""
    model, mimics, _, _ = _inertia_findings(model, label, massless, mimics)
    return model, mimics


def _inertia_findings(model: pin.Model, label: str, massless: str, mimics: list[MimicJoint] = ()) \
        -> tuple[pin.Model, list[MimicJoint], list[str], list[str]]:
    """The model to use, its mimic joints, the joints with no inertia behind them (M singular:
    ``robot.massless_joints``) and those locked (``robot.locked_joints``)."""
    if not any(inertia.mass > 0 for inertia in model.inertias):
        raise SingularInertia(f"{label}: the robot has no mass at all (every link's mass is 0; joint "
                              f"'{model.names[1] if model.njoints > 1 else ''}' moves nothing): there are no "
                              "dynamics to check", joints=[model.names[j] for j in range(1, model.njoints)],
                              source=label)
    try:
        validate.check_model(model, label)
    except SingularInertia as exc:
        if mimics and _regular_when_coupled(model, mimics):
            return model, list(mimics), [], []
        if massless == "error":
            raise
        if massless == "warn":
            warnings.warn(str(exc), SingularInertiaWarning, stacklevel=3)
            return model, list(mimics), list(exc.joints), []
        locked = set(validate.singular_joints(model))
        names = {model.names[j] for j in locked}
        names |= {m.joint for m in mimics if m.mimicked in names}        # a mimic of a locked joint stays put
        reference = pin.neutral(model)
        for m in mimics:
            if m.joint in names and m.mimicked in names:
                reference[model.joints[model.getJointId(m.joint)].idx_q] = m.offset
        removed = [n for n in model.names[1:] if n in names]               # in the model's order
        if removed:
            model = lock_joints(model, [model.getJointId(n) for n in sorted(names)], reference)
            warnings.warn(f"{label}: locked joint{'s' if len(removed) > 1 else ''} "
                          f"{', '.join(repr(n) for n in removed)} at the neutral position (no inertia behind "
                          "them; massless='lock')", SingularInertiaWarning, stacklevel=3)
        mimics = [m for m in mimics if m.joint not in names and m.mimicked not in names]
        validate.check_model(model, label)              # what locking cannot fix is an error
        return model, list(mimics), [], removed
    return model, list(mimics), [], []


def _regular_when_coupled(model: pin.Model, mimics: list[MimicJoint], samples: int = 2) -> bool:
    """Whether ``G^T M G`` is regular at random configurations (a massless joint that mimics
    another leaves the coupled M regular), judged as the checker judges: Jacobi-scaled, against
    ``SINGULAR_TOL`` (``structure.py``)."""
    red = MimicMap(model, mimics).reduction()
    rng = np.random.default_rng(0)
    data = model.createData()
    for _ in range(samples):
        q = pin.integrate(model, pin.neutral(model), rng.normal(size=model.nv))
        q = red.expand_q(red.reduce_q(q))
        floors = np.square(red.G).T @ diagonal_floors(model)      # a column's round-off: its rows'
        if not scaled_min_eigenvalue(red.G.T @ pin.crba(model, data, q) @ red.G, floors) > SINGULAR_TOL:
            return False
    return True


def _load_armature(model: pin.Model, src: ModelSource) -> None:
    """Rotor inertias from the SRDF, as example-robot-data's loader does (talos: 0.1)."""
    try:
        pin.loadRotorParameters(model, str(src.srdf), False)
    except (RuntimeError, ValueError) as exc:
        warnings.warn(f"{src.srdf}: rotor parameters not loaded ({exc})", ModelWarning, stacklevel=3)
        return
    model.armature = np.multiply(model.rotorInertia.flat, np.square(model.rotorGearRatio.flat))


def _build_geometry(model: pin.Model, src: ModelSource, kind: pin.GeometryType) -> pin.GeometryModel:
    if src.format == "urdf":
        return pin.buildGeomFromUrdf(model, str(src.path), kind, package_dirs=list(src.package_dirs))
    return pin.buildGeomFromMJCF(model, str(src.path), kind)
