"""URDF checks: robot and names, links, inertials, materials, geometry, joints,
limits and the kinematic tree (one root, no cycle, every link reached)."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from pathlib import Path

import numpy as np

from vmpin.errors import MissingMeshWarning

from .inertia import _check_inertia
from .meshes import _resolve_mesh
from .messages import _name, _tag, _Where
from .numbers import _origin, _scalar, _vector

URDF_JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")
_AXIS_JOINTS = ("revolute", "continuous", "prismatic")
_LIMITED_JOINTS = ("revolute", "prismatic")


def _check_urdf(root: ET.Element, top: _Where, folder: Path,
                package_dirs: Sequence[Path], strict: bool) -> None:
    """Names, tree, numbers and inertias of a URDF; meshes looked up in ``folder``
    (relative paths) and ``package_dirs`` (``package://``)."""
    links = root.findall("link")
    joints = root.findall("joint")
    if root.get("name") is None:
        raise top.fail("<robot>", "robot has no name attribute (urdfdom refuses the file)")
    if not links:
        raise top.fail("<robot>", "no <link> element")
    link_names = _unique_names(links, "link", top)
    joint_names = _unique_names(joints, "joint", top)
    materials = root.findall("material")
    for material, name in zip(materials, _unique_names(materials, "material", top)):
        _materials([material], top.at(f"material {_name(name)}"))
    for link, name in zip(links, link_names):
        _check_link(link, top.at(f"link {_name(name)}"), folder, package_dirs, strict)
    edges = []
    link_set, joint_set = set(link_names), set(joint_names)
    for joint, name in zip(joints, joint_names):
        where = top.at(f"joint {_name(name)}")
        _check_joint_name(joint, name, where)
        edges.append(_check_joint(joint, where, link_set, joint_set))
    _check_tree(link_names, list(zip(joint_names, edges)), top)


def _unique_names(elems: list[ET.Element], kind: str, top: _Where) -> list[str]:
    """The elements' names; refuse a missing or repeated one."""
    names: list[str] = []
    seen: dict[str, int] = {}
    for i, elem in enumerate(elems):
        name = elem.get("name")
        where = top.at(f"{kind} #{i + 1}")
        if name is None or not name.strip():
            raise where.fail(_tag(elem), f"{kind} has no name")
        if name in seen:
            raise top.at(f"{kind} {_name(name)}").fail(
                "", f"duplicate {kind} name: defined as {kind} #{seen[name]} and #{i + 1}", name)
        seen[name] = i + 1
        names.append(name)
    return names


def _check_link(link: ET.Element, where: _Where, folder: Path,
                package_dirs: Sequence[Path], strict: bool) -> None:
    for inertial in link.findall("inertial"):
        _check_inertial(inertial, where, strict)
    for kind in ("visual", "collision"):
        for shape in link.findall(kind):
            prefix = f"<{kind}>"
            _origin(shape, where, prefix)
            _materials(shape.findall("material"), where, prefix)
            for geometry in shape.findall("geometry"):
                _check_geometry(geometry, where, prefix, folder, package_dirs)


def _check_inertial(inertial: ET.Element, where: _Where, strict: bool) -> None:
    prefix = "<inertial>"
    _origin(inertial, where, prefix)
    mass_el = inertial.find("mass")
    if mass_el is None:
        raise where.fail(prefix, "<inertial> has no <mass> (Pinocchio would drop it silently)")
    mass = _scalar(mass_el, "value", where, "mass", prefix, required=True)
    assert mass is not None
    if mass < 0:
        raise where.fail(prefix + _tag(mass_el, "value"), "mass must not be negative", mass)
    inertia_el = inertial.find("inertia")
    if inertia_el is None:
        raise where.fail(prefix, "<inertial> has no <inertia> (Pinocchio would drop it silently)")
    v = {k: _scalar(inertia_el, k, where, "inertia", prefix, required=True)
         for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
    inertia = np.array([[v["ixx"], v["ixy"], v["ixz"]],
                        [v["ixy"], v["iyy"], v["iyz"]],
                        [v["ixz"], v["iyz"], v["izz"]]], dtype=float)
    _check_inertia(inertia, where, prefix + "<inertia>", strict)


def _materials(materials: Iterable[ET.Element], where: _Where, prefix: str = "") -> None:
    for material in materials:
        for color in material.findall("color"):
            rgba = _vector(color, "rgba", 4, where, None, prefix + "<material>")
            if rgba is not None and not np.all((rgba >= 0) & (rgba <= 1)):
                raise where.fail(prefix + "<material>" + _tag(color, "rgba"),
                                 "colour components must lie in [0, 1]", rgba.tolist())


#: URDF geometry shapes and their required attributes (urdfdom drops the
#: whole <visual>/<collision> silently when one is missing).
_SHAPES = {"box": ("size",), "cylinder": ("radius", "length"), "capsule": ("radius", "length"),
           "sphere": ("radius",), "mesh": ("filename",)}


def _check_geometry(geometry: ET.Element, where: _Where, prefix: str, folder: Path,
                    package_dirs: Sequence[Path]) -> None:
    prefix += "<geometry>"
    shapes = [shape for shape in geometry if shape.tag in _SHAPES]
    if not shapes:
        raise where.fail(prefix, f"<geometry> has none of {', '.join(f'<{t}>' for t in _SHAPES)}")
    for shape in shapes:
        for attr in _SHAPES[shape.tag]:
            if shape.get(attr) is None:
                raise where.fail(prefix + _tag(shape), f"missing attribute {attr!r}")
        if shape.tag == "box":
            _vector(shape, "size", 3, where, "length", prefix)
        elif shape.tag in ("cylinder", "capsule", "sphere"):
            for attr in ("radius", "length"):
                _scalar(shape, attr, where, "length", prefix)
        elif shape.tag == "mesh":
            _vector(shape, "scale", 3, where, "scale", prefix)
            filename = shape.get("filename", "")
            if _resolve_mesh(filename, folder, package_dirs) is None:
                where.warn(prefix + _tag(shape, "filename"),
                           "mesh file not found (dynamics load without it)", MissingMeshWarning)


def _check_joint_name(joint: ET.Element, name: str, where: _Where) -> None:
    """Names Pinocchio gives its own joints. Measured on pin 4.1.0: a fixed joint
    named 'universe' silently moves its child's mass onto the universe (lost
    from M); a moving one, or a moving 'root_joint', duplicates a joint name."""
    if name == "universe" or (name == "root_joint" and joint.get("type") != "fixed"):
        raise where.fail(_tag(joint, "name"), f"joint name {_name(name)} is reserved by "
                         "Pinocchio (its universe and free-flyer root joints)", name)


def _check_joint(joint: ET.Element, where: _Where, links: set[str],
                 joint_names: set[str]) -> tuple[str, str]:
    """Check one joint; return its (parent, child) link names."""
    jtype = joint.get("type")
    if jtype is None:
        raise where.fail(_tag(joint), "joint has no type")
    if jtype not in URDF_JOINT_TYPES:
        raise where.fail(_tag(joint, "type"), f"unknown joint type {_name(jtype)} "
                         f"(valid: {', '.join(URDF_JOINT_TYPES)})", jtype)
    ends = []
    for end in ("parent", "child"):
        elem = joint.find(end)
        if elem is None or elem.get("link") is None:
            raise where.fail(f"<{end}>", f"joint has no <{end} link=...>")
        name = elem.get("link", "")
        if name not in links:
            raise where.fail(_tag(elem, "link"), f"{end} link {_name(name)} does not exist", name)
        ends.append(name)
    if ends[0] == ends[1]:
        raise where.fail("<child>", f"parent and child are the same link {_name(ends[0])}")
    _origin(joint, where, "")
    axis_el = joint.find("axis")
    if axis_el is not None:
        if jtype in _AXIS_JOINTS and axis_el.get("xyz") is None:
            raise where.fail(_tag(axis_el), "<axis> has no xyz (urdfdom then uses a zero axis "
                             "silently: M singular)")
        axis = _vector(axis_el, "xyz", 3, where, None)
        if jtype in _AXIS_JOINTS and axis is not None and not np.linalg.norm(axis) > 0:
            raise where.fail(_tag(axis_el, "xyz"), f"{jtype} joint axis is zero", axis.tolist())
    _check_limit(joint, jtype, where)
    for tag, attrs in (("safety_controller", ("soft_lower_limit", "soft_upper_limit",
                                              "k_position", "k_velocity")),
                       ("calibration", ("rising", "falling")),
                       ("mimic", ("multiplier", "offset"))):
        for elem in joint.findall(tag):
            for attr in attrs:
                _scalar(elem, attr, where)
    for dynamics in joint.findall("dynamics"):
        if dynamics.get("damping") is None and dynamics.get("friction") is None:
            raise where.fail(_tag(dynamics), "<dynamics> has neither damping nor friction "
                             "(urdfdom refuses the file)")
        for attr in ("damping", "friction"):
            value = _scalar(dynamics, attr, where)
            if value is not None and value < 0:
                raise where.fail(_tag(dynamics, attr), f"{attr} must not be negative", value)
    for mimic in joint.findall("mimic"):
        target = mimic.get("joint")
        if target is None or target not in joint_names:
            raise where.fail(_tag(mimic, "joint"), f"mimicked joint {_name(target)} does not exist",
                             target)
    return ends[0], ends[1]


def _check_limit(joint: ET.Element, jtype: str, where: _Where) -> None:
    limit = joint.find("limit")
    if limit is None:
        if jtype in _LIMITED_JOINTS:
            raise where.fail("", f"{jtype} joint has no <limit> (the URDF spec requires "
                             "one; Pinocchio refuses the file)")
        return
    # urdfdom requires effort and velocity on every <limit>, lower/upper default to 0.
    lower = _scalar(limit, "lower", where) or 0.0
    upper = _scalar(limit, "upper", where) or 0.0
    for attr in ("effort", "velocity"):
        value = _scalar(limit, attr, where, required=True)
        if value is not None and value < 0:  # Pinocchio: "min_effort > max_effort"
            raise where.fail(_tag(limit, attr), f"{attr} limit must not be negative", value)
    if jtype in _LIMITED_JOINTS and lower > upper:
        raise where.fail(_tag(limit, "lower"), f"lower limit {lower:g} > upper limit {upper:g}",
                         (lower, upper))


def _check_tree(links: list[str], edges: list[tuple[str, tuple[str, str]]],
                top: _Where) -> None:
    """One root, every link the child of at most one joint, every link reached."""
    parent_joint: dict[str, str] = {}
    children: dict[str, list[str]] = {name: [] for name in links}
    for jname, (parent, child) in edges:
        if child in parent_joint:
            raise top.at(f"link {_name(child)}").fail(
                "", f"link is the child of two joints, {_name(parent_joint[child])} "
                f"and {_name(jname)} (a URDF must be a tree)", child)
        parent_joint[child] = jname
        children[parent].append(child)
    roots = [name for name in links if name not in parent_joint]
    if not roots:
        raise top.fail("<robot>", "no root link: the joints form a cycle")
    if len(roots) > 1:
        shown = ", ".join(_name(r) for r in roots[:5]) + (", ..." if len(roots) > 5 else "")
        raise top.fail("<robot>", f"{len(roots)} root links ({shown}): connect them "
                       "with joints into one tree", roots)
    reached = {roots[0]}
    stack = [roots[0]]
    while stack:
        for child in children[stack.pop()]:
            if child not in reached:
                reached.add(child)
                stack.append(child)
    lost = [name for name in links if name not in reached]
    if lost:
        shown = ", ".join(_name(r) for r in lost[:5]) + (", ..." if len(lost) > 5 else "")
        raise top.fail("<robot>", f"links {shown} form a cycle not connected to root "
                       f"{_name(roots[0])}", lost)
