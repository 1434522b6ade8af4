"""SDF models (``model.sdf``, ``.sdf``; SDF 1.4-1.11) read into the URDF that says the same.

No SDF parser on the package index fits (the ``sdformat`` package there is from 2019), so this
small reader, on the standard library's XML, resolves SDF's frames and writes a URDF that the
URDF path then loads (validation, Pinocchio's parser, the ``<gazebo>`` hydrodynamics readers).
The frame rules (SDF 1.7+ "pose frame semantics"; the older versions are the special case
without ``relative_to``), as ``docs/models.md`` states them:

* ``<pose>`` is ``x y z roll pitch yaw`` (rotation ``Rz(yaw) Ry(pitch) Rx(roll)``, as URDF's
  ``rpy``), radians unless ``degrees="true"``, or ``x y z qx qy qz qw`` with
  ``rotation_format="quat_xyzw"``; it is relative to the frame ``relative_to`` names, else:
  a link's to the model frame, a joint's to its child link, a ``<frame>``'s to its
  ``attached_to`` (else the model), a nested ``<model>``'s or ``<include>``'s to the model frame,
  an inertial's, collision's or visual's to its link;
* a joint's ``<axis><xyz>`` is in the joint frame, or in the frame ``expressed_in`` names
  (``__model__``: the model frame; SDF 1.4-1.6 ``<use_parent_model_frame>true``: the model frame);
* a nested ``<model>`` or an ``<include>`` of ``model://NAME`` (``package_dirs``, then
  ``GZ_SIM_RESOURCE_PATH``, ``IGN_GAZEBO_RESOURCE_PATH``, ``GAZEBO_MODEL_PATH``: ``DIR/NAME/model.sdf``)
  adds its links, joints and frames scoped ``NAME::``; names in it resolve in its scope first.

URDF puts the child link's frame at the joint frame, so each link's inertial, collisions and
visuals are written relative to the frame of the joint that carries it (the link frame for the
root link). Joint types: ``revolute``, ``continuous``, ``prismatic``, ``fixed`` as in URDF;
``universal`` as two revolute joints (``axis``, then ``axis2``) with a massless link between,
which is the same mechanism; ``ball`` as a URDF ``floating`` joint marked ``vmpin_ball`` that
the loader makes a spherical joint (``ball_joints.py``: URDF has no ball joint). The model's
``<plugin>`` elements (gz-sim ``Hydrodynamics``, ``Buoyancy``, thrusters...) go into one
``<gazebo>`` block, where the URDF readers find them; collision boxes, cylinders and spheres
are written as URDF shapes, so the Buoyancy reader finds their volumes.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pinocchio as pin

from .scratch import scratch_folder
from ..errors import InvalidModel

RESOURCE_PATHS = ("GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH", "GAZEBO_MODEL_PATH")
MODEL_FRAME = "__model__"


@dataclass
class _Entity:
    kind: str                    #: "link", "joint", "frame", "model"
    name: str                    #: scoped name
    scope: str                   #: the scope prefix it was defined in ("" or "a::")
    element: ET.Element
    pose: pin.SE3
    relative_to: str | None
    attached_to: str | None = None


@dataclass
class _Model:
    entities: dict[str, _Entity] = field(default_factory=dict)
    plugins: list[ET.Element] = field(default_factory=list)
    static: bool = False


def _fail(message: str, path: Path) -> InvalidModel:
    return InvalidModel(message, file=str(path))


def parse_pose(element: ET.Element | None, where: str, path: Path) -> tuple[pin.SE3, str | None]:
    """A ``<pose>`` element's transform and its ``relative_to`` (module docstring)."""
    if element is None:
        return pin.SE3.Identity(), None
    try:
        values = [float(x) for x in (element.text or "").split()] or [0.0] * 6
    except ValueError:
        raise _fail(f"{where} <pose>: '{(element.text or '').strip()}' is not numbers", path) from None
    if not np.all(np.isfinite(values)):
        raise _fail(f"{where} <pose>: not finite", path)
    quat = element.get("rotation_format", "euler_rpy") == "quat_xyzw"
    if len(values) != (7 if quat else 6):
        raise _fail(f"{where} <pose>: {len(values)} numbers, expected {7 if quat else 6}", path)
    if quat:
        R = pin.Quaternion(np.array(values[3:])).normalized().toRotationMatrix()
    else:
        angles = np.radians(values[3:]) if element.get("degrees", "false") == "true" else np.array(values[3:])
        R = pin.rpy.rpyToMatrix(*angles)
    return pin.SE3(R, np.array(values[:3])), element.get("relative_to") or None


def find_model_uri(uri: str, package_dirs: Iterable[str], path: Path) -> Path:
    """The ``model.sdf`` of a ``model://NAME[/...]`` or relative ``<include><uri>``."""
    if uri.startswith("model://"):
        rest = uri[len("model://"):]
        dirs = [Path(d) for d in package_dirs] + [Path(d) for var in RESOURCE_PATHS
                                                   for d in os.environ.get(var, "").split(os.pathsep) if d]
        for d in dirs:
            for candidate in (d / rest, d / rest / "model.sdf"):
                if candidate.is_file():
                    return candidate
                if candidate.is_dir() and (candidate / "model.sdf").is_file():
                    return candidate / "model.sdf"
        raise _fail(f"<include><uri>{uri}</uri>: no model '{rest}' in package_dirs / --package-dir or "
                    f"{', '.join(RESOURCE_PATHS)}", path)
    candidate = (path.parent / uri).resolve()
    if candidate.is_dir():
        candidate = candidate / "model.sdf"
    if not candidate.is_file():
        raise _fail(f"<include><uri>{uri}</uri>: no such file {candidate}", path)
    return candidate


def _read_model(model: ET.Element, scope: str, out: _Model, path: Path, package_dirs: list[str],
                depth: int = 0) -> None:
    if depth > 16:
        raise _fail("nested <model>/<include> deeper than 16 levels (an include cycle?)", path)
    out.static = out.static or (model.findtext("static", "false").strip() == "true" and not scope)
    for child in model:
        tag = child.tag
        if tag in ("link", "joint", "frame"):
            name = child.get("name")
            if not name:
                raise _fail(f"a <{tag}> without a name in model '{model.get('name', '')}'", path)
            pose, rel = parse_pose(child.find("pose"), f"{tag} '{scope}{name}'", path)
            if scope + name in out.entities:
                raise _fail(f"two elements named '{scope}{name}'", path)
            out.entities[scope + name] = _Entity(tag, scope + name, scope, child, pose, rel, child.get("attached_to"))
        elif tag == "model":
            _nested(child, child, scope, out, path, package_dirs, depth)
        elif tag == "include":
            uri = (child.findtext("uri") or "").strip()
            included = find_model_uri(uri, package_dirs, path)
            inner = _sdf_root(included).find("model")
            if inner is None:
                raise _fail(f"<include><uri>{uri}</uri>: {included} has no <model>", path)
            _nested(child, inner, scope, out, included, package_dirs, depth)
        elif tag == "plugin":
            out.plugins.append(child)


def _nested(holder: ET.Element, model: ET.Element, scope: str, out: _Model, path: Path, package_dirs: list[str],
            depth: int) -> None:
    """A nested model (``holder`` is the ``<model>`` or the ``<include>`` that names and places it)."""
    name = holder.findtext("name") if holder.tag == "include" else None
    name = (name or model.get("name") or "").strip()
    if not name:
        raise _fail("a nested <model> without a name", path)
    pose, rel = parse_pose(holder.find("pose"), f"model '{scope}{name}'", path)
    out.entities[scope + name] = _Entity("model", scope + name, scope, holder, pose, rel)
    _read_model(model, f"{scope}{name}::", out, path, package_dirs, depth + 1)


def _sdf_root(path: Path) -> ET.Element:
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise _fail(f"not well-formed XML: {exc}", path) from None
    if root.tag != "sdf":
        raise _fail(f"root element is <{root.tag}>, expected <sdf>", path)
    return root


class _Frames:
    """Poses of every entity in the top model's frame."""

    def __init__(self, model: _Model, path: Path) -> None:
        self.model, self.path, self._done, self._busy = model, path, {}, set()

    def lookup(self, name: str, scope: str) -> str:
        """The scoped entity ``name`` means inside ``scope`` (``__model__``: the scope's model)."""
        if name in (MODEL_FRAME, ""):
            return scope.removesuffix("::") or MODEL_FRAME
        while True:
            if scope + name in self.model.entities:
                return scope + name
            if not scope:
                break
            scope = scope[:-2].rpartition("::")[0] + "::" if "::" in scope[:-2] else ""
        if name == "world":
            return "world"
        raise _fail(f"frame '{name}' is not in the model", self.path)

    def pose(self, name: str) -> pin.SE3:
        if name in (MODEL_FRAME, "world"):
            return pin.SE3.Identity()
        if name in self._done:
            return self._done[name]
        if name in self._busy:
            raise _fail(f"the poses of '{name}' and the frames it is relative to form a cycle", self.path)
        self._busy.add(name)
        e = self.model.entities[name]
        if e.relative_to is not None:
            base = self.lookup(e.relative_to, e.scope)
        elif e.kind == "joint":
            base = self.lookup((e.element.findtext("child") or "").strip(), e.scope)
        elif e.kind == "frame" and e.attached_to:
            base = self.lookup(e.attached_to, e.scope)
        else:
            base = e.scope.removesuffix("::") or MODEL_FRAME
        self._done[name] = self.pose(base) * e.pose
        self._busy.discard(name)
        return self._done[name]


def to_urdf(path: Path, package_dirs: Iterable[str] = ()) -> tuple[Path, list[str]]:
    """The URDF of the SDF model at ``path`` in a temporary file, and notes on what was done."""
    root = _sdf_root(path)
    models = root.findall("model")
    if len(models) != 1:
        found = "a <world>" if root.find("world") is not None else f"{len(models)} <model> elements"
        raise _fail(f"an SDF file with one <model> is read; this one has {found}", path)
    model = _Model()
    _read_model(models[0], "", model, path, list(package_dirs))
    frames = _Frames(model, path)
    links = {n: e for n, e in model.entities.items() if e.kind == "link"}
    joints = {n: e for n, e in model.entities.items() if e.kind == "joint"}
    if not links:
        raise _fail(f"model '{models[0].get('name', '')}' has no <link>", path)
    robot = ET.Element("robot", name=models[0].get("name", path.stem))
    carrier = {name: frames.pose(name) for name in links}          # the frame URDF gives each link
    notes = []
    out_joints = []
    for name, e in joints.items():
        kind = e.element.get("type", "")
        parent = frames.lookup((e.element.findtext("parent") or "").strip(), e.scope)
        child = frames.lookup((e.element.findtext("child") or "").strip(), e.scope)
        if child not in links:
            raise _fail(f"joint '{name}': child '{child}' is not a link", path)
        if parent == "world" and "world" not in carrier:
            ET.SubElement(robot, "link", name="world")            # a fixed base: the world as URDF writes it
            carrier["world"] = pin.SE3.Identity()
        X_joint = frames.pose(name)
        carrier[child] = X_joint
        out_joints.append((name, e, kind, parent, child, X_joint))
    for name, e in links.items():
        robot.append(_urdf_link(name, e, frames, carrier[name], path))
    for name, e, kind, parent, child, X_joint in out_joints:
        origin = carrier[parent].actInv(X_joint)
        for element in _urdf_joint(name, e, kind, parent, child, origin, frames, X_joint, path, notes):
            robot.append(element)
    if model.plugins:
        gazebo = ET.SubElement(robot, "gazebo")
        gazebo.extend(model.plugins)
    if model.static:
        notes.append("the model is <static>: a free-flyer root still makes it a vehicle (root='fixed' keeps it fixed)")
    out = scratch_folder("vmpin-sdf-") / f"{path.stem}.urdf"
    ET.indent(robot)
    out.write_text('<?xml version="1.0"?>\n' + ET.tostring(robot, encoding="unicode") + "\n", encoding="utf-8")
    return out, notes


def _origin(X: pin.SE3) -> ET.Element:
    rpy = pin.rpy.matrixToRpy(X.rotation)
    return ET.Element("origin", xyz=" ".join(repr(float(v)) for v in X.translation),
                      rpy=" ".join(repr(float(v)) for v in rpy))


def _urdf_link(name: str, e: _Entity, frames: _Frames, X_frame: pin.SE3, path: Path) -> ET.Element:
    """The URDF ``<link>``: inertial, collisions and visuals relative to the frame URDF gives it."""
    link = ET.Element("link", name=name)
    X_link = frames.pose(name)
    inertial = e.element.find("inertial")
    if inertial is not None:
        pose, rel = parse_pose(inertial.find("pose"), f"link '{name}' <inertial>", path)
        X = (frames.pose(frames.lookup(rel, e.scope)) if rel else X_link) * pose
        out = ET.SubElement(link, "inertial")
        out.append(_origin(X_frame.actInv(X)))
        ET.SubElement(out, "mass", value=(inertial.findtext("mass") or "1").strip())
        moments = inertial.find("inertia")
        defaults = {"ixx": "1", "iyy": "1", "izz": "1", "ixy": "0", "ixz": "0", "iyz": "0"}
        ET.SubElement(out, "inertia", {k: ((moments.findtext(k) if moments is not None else None) or d).strip()
                                       for k, d in defaults.items()})
    for tag in ("collision", "visual"):
        for shape in e.element.findall(tag):
            geometry = _urdf_geometry(shape.find("geometry"))
            if geometry is None:
                continue
            pose, rel = parse_pose(shape.find("pose"), f"link '{name}' <{tag}>", path)
            X = (frames.pose(frames.lookup(rel, e.scope)) if rel else X_link) * pose
            out = ET.SubElement(link, tag)
            out.append(_origin(X_frame.actInv(X)))
            out.append(geometry)
    return link


def _urdf_geometry(geometry: ET.Element | None) -> ET.Element | None:
    if geometry is None:
        return None
    out = ET.Element("geometry")
    box, cylinder, sphere, mesh = (geometry.find(t) for t in ("box", "cylinder", "sphere", "mesh"))
    if box is not None:
        ET.SubElement(out, "box", size=(box.findtext("size") or "1 1 1").strip())
    elif cylinder is not None:
        ET.SubElement(out, "cylinder", radius=(cylinder.findtext("radius") or "1").strip(),
                      length=(cylinder.findtext("length") or "1").strip())
    elif sphere is not None:
        ET.SubElement(out, "sphere", radius=(sphere.findtext("radius") or "1").strip())
    elif mesh is not None:
        attrs = {"filename": (mesh.findtext("uri") or "").strip()}
        if mesh.findtext("scale"):
            attrs["scale"] = mesh.findtext("scale").strip()
        ET.SubElement(out, "mesh", attrs)
    else:
        return None
    return out


def _axis(e: _Entity, tag: str, frames: _Frames, X_joint: pin.SE3, path: Path) -> tuple[np.ndarray, ET.Element | None]:
    """A joint's ``<axis>``/``<axis2>`` unit vector in the joint frame, and its element."""
    axis = e.element.find(tag)
    if axis is None:
        return np.array([0.0, 0.0, 1.0]), None
    xyz = axis.find("xyz")
    try:
        v = np.array([float(x) for x in ((xyz.text if xyz is not None else None) or "0 0 1").split()])
    except ValueError:
        raise _fail(f"joint '{e.name}' <{tag}><xyz>: not numbers", path) from None
    if v.shape != (3,) or not np.all(np.isfinite(v)) or np.linalg.norm(v) == 0:
        raise _fail(f"joint '{e.name}' <{tag}><xyz>: give a non-zero vector of 3 numbers", path)
    frame = xyz.get("expressed_in") if xyz is not None else None
    if frame is None and (axis.findtext("use_parent_model_frame") or "").strip() == "true":
        frame = MODEL_FRAME
    if frame is not None:
        v = X_joint.rotation.T @ frames.pose(frames.lookup(frame, e.scope)).rotation @ v
    return v / np.linalg.norm(v), axis


def _urdf_joint(name: str, e: _Entity, kind: str, parent: str, child: str, origin: pin.SE3, frames: _Frames,
                X_joint: pin.SE3, path: Path, notes: list[str]) -> list[ET.Element]:
    if kind in ("revolute", "continuous", "prismatic", "fixed"):
        return [_simple_joint(name, kind, parent, child, origin, *_axis(e, "axis", frames, X_joint, path))]
    if kind == "universal":
        middle = f"{name}::cross"
        a1, el1 = _axis(e, "axis", frames, X_joint, path)
        a2, el2 = _axis(e, "axis2", frames, X_joint, path)
        notes.append(f"universal joint '{name}': two revolute joints '{name}' ({a1.round(6).tolist()}) and "
                     f"'{name}_2' ({a2.round(6).tolist()}) with a massless link '{middle}' between them")
        return [ET.Element("link", name=middle),
                _simple_joint(name, "revolute", parent, middle, origin, a1, el1),
                _simple_joint(f"{name}_2", "revolute", middle, child, pin.SE3.Identity(), a2, el2)]
    if kind == "ball":                      # a spherical joint after parsing (ball_joints.py)
        joint = ET.Element("joint", name=name, type="floating", vmpin_ball="true")
        joint.append(_origin(origin))
        ET.SubElement(joint, "parent", link=parent)
        ET.SubElement(joint, "child", link=child)
        notes.append(f"ball joint '{name}': a spherical joint (a unit quaternion, the angular velocity)")
        return [joint]
    raise _fail(f"joint '{name}' has type '{kind}'; SDF joints read: revolute, continuous, prismatic, fixed, "
                "universal, ball", path)


def _simple_joint(name: str, kind: str, parent: str, child: str, origin: pin.SE3, axis: np.ndarray,
                  axis_element: ET.Element | None) -> ET.Element:
    joint = ET.Element("joint", name=name, type=kind)
    joint.append(_origin(origin))
    ET.SubElement(joint, "parent", link=parent)
    ET.SubElement(joint, "child", link=child)
    if kind == "fixed":
        return joint
    ET.SubElement(joint, "axis", xyz=" ".join(repr(float(v)) for v in axis))
    limit = axis_element.find("limit") if axis_element is not None else None
    dynamics = axis_element.find("dynamics") if axis_element is not None else None
    lower = (limit.findtext("lower") if limit is not None else None)
    upper = (limit.findtext("upper") if limit is not None else None)
    effort = (limit.findtext("effort") if limit is not None else None) or "1e6"
    velocity = (limit.findtext("velocity") if limit is not None else None) or "1e6"
    if kind == "revolute" and (lower is None or upper is None or float(lower) <= -1e16 or float(upper) >= 1e16):
        joint.set("type", "continuous")                # SDF's default limits are +-1e16: unlimited
    elif kind != "continuous":
        ET.SubElement(joint, "limit", lower=(lower or "-1e16").strip(), upper=(upper or "1e16").strip(),
                      effort=_positive(effort), velocity=_positive(velocity))
    if joint.get("type") == "continuous":
        ET.SubElement(joint, "limit", effort=_positive(effort), velocity=_positive(velocity))
    if dynamics is not None:
        ET.SubElement(joint, "dynamics", damping=(dynamics.findtext("damping") or "0").strip(),
                      friction=(dynamics.findtext("friction") or "0").strip())
    return joint


def _positive(text: str) -> str:
    """SDF writes -1 for "no effort/velocity limit"; URDF wants a non-negative number."""
    return text.strip() if float(text) >= 0 else "1e6"
