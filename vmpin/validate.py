"""Input checks for model files and built models, with one-line messages.

Two entry points, called by the loader (:mod:`vmpin.robot`):

* :func:`validate_file` runs on every URDF or MJCF path *before* Pinocchio's
  C++ parser sees it. It reads at most :data:`MAX_FILE_BYTES`, refuses
  DOCTYPE/ENTITY declarations on the raw bytes (entity-expansion attacks),
  parses the XML with :mod:`xml.etree.ElementTree` and checks the model
  element by element. Every refusal is an :class:`~vmpin.errors.InvalidModel`
  (or :class:`~vmpin.errors.ModelNotFound`) whose message names the file, the
  element and the offending value, e.g.
  ``uvms.urdf: link 'arm_2' <inertial><mass value="-3">: mass must not be negative``.
* :func:`check_model` runs on the built :class:`pinocchio.Model` and raises
  :class:`~vmpin.errors.SingularInertia` when massless bodies leave a joint
  with no inertia behind it.

Why not let the parser decide? Measured on pin 4.1.0 (urdfdom): an
``<inertial>`` it cannot read (``mass value=" 2 "``, ``"2kg"``, ``"inf"``, a
missing ``ixy``, a tab between vector components) is logged to stderr and then
silently dropped, so the link loads with mass 0; negative masses, indefinite
inertias, zero joint axes, ``lower > upper`` limits and links cut off by a
cycle load without a word. The number grammar below therefore mirrors
urdfdom's (no surrounding blanks, vector components separated by spaces only).

Thresholds (documented in :data:`LIMITS`) are deliberately far beyond any
real robot: they catch typos and overflow, not unusual designs. Physical
inertia follows Drake's test (principal moments non-negative and obeying the
triangle inequality) with a small relative tolerance; because several
example-robot-data robots ship inertias that break the triangle inequality
(pr2, anymal, hyq, ...), that one check warns by default and raises only with
``strict=True``. Zero masses and zero rotational inertias are allowed: they
are common and harmless unless they make M singular, which
:func:`check_model` detects.

yourdfpy (0.0.60) is not used to parse: measured here, it loads
``mass value=" 2 "`` as 2 kg where urdfdom drops the inertial, accepts a
negative mass, a cycle, two roots and ``<axis/>`` (``validate()`` True), and
raises bare ValueError/TypeError on others, so its verdict differs from the
parser that actually builds the model.
"""

from __future__ import annotations

import math
import os
import re
import warnings
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import NamedTuple

import numpy as np

from vmpin.errors import InvalidModel, ModelNotFound, SingularInertia

__all__ = [
    "LIMITS",
    "MAX_FILE_BYTES",
    "MissingMeshWarning",
    "NonPhysicalInertiaWarning",
    "check_model",
    "default_package_dirs",
    "singular_joints",
    "validate_file",
]

#: Files larger than this are refused before they are read (20 MiB; the
#: largest example-robot-data URDF, pr2, is 130 kB).
MAX_FILE_BYTES = 20 * 1024 * 1024

#: Largest accepted magnitude per kind of number (SI units).
LIMITS: dict[str, float] = {
    "length": 1e6,    # m: origins, geometry sizes (1000 km)
    "angle": 1e6,     # rad: rpy (float resolution there is still 1e-10 rad)
    "mass": 1e9,      # kg: a loaded supertanker is ~5e8 kg
    "inertia": 1e15,  # kg m^2: 1e9 kg at 1 km
    "scale": 1e6,     # mesh scale factors
}

#: Inertia tolerances: an eigenvalue may be as negative as
#: ``-(REL_TOL * largest + ABS_TOL)`` and the triangle inequality may fail by
#: as much before the inertia is called non-physical (ABS_TOL: 1 mg at 1 mm).
INERTIA_REL_TOL = 1e-6
INERTIA_ABS_TOL = 1e-12

#: Singularity threshold of :func:`check_model`: an eigenvalue of M (or of a
#: joint's diagonal block) at most this times the largest eigenvalue of M is
#: taken as zero.
SINGULAR_REL_TOL = 1e-12

URDF_JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")
_AXIS_JOINTS = ("revolute", "continuous", "prismatic")
_LIMITED_JOINTS = ("revolute", "prismatic")

_ENTITY_DECL = re.compile(rb"<!\s*(DOCTYPE|ENTITY)", re.IGNORECASE)
# urdfdom's grammar for a double: no blanks, no hex, no nan/inf.
_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?\Z")
_NON_FINITE = re.compile(r"[+-]?(?:nan|inf|infinity)\Z", re.IGNORECASE)


class MissingMeshWarning(UserWarning):
    """A mesh file named by the model does not exist (dynamics still load)."""


class NonPhysicalInertiaWarning(UserWarning):
    """An inertia breaks the triangle inequality (refused with ``strict=True``)."""


# --------------------------------------------------------------------------
# message helpers


def _show(text: object, width: int | None = 60) -> str:
    """``text`` on one line, control characters escaped, cut to ``width``."""
    s = str(text)
    if width is not None and len(s) > width:
        s = s[: width - 3] + "..."
    return "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii")
                   for c in s)


def _name(text: str | None) -> str:
    return f"'{_show(text)}'" if text is not None else "(unnamed)"


class _Where(NamedTuple):
    """Where a value sits: the file as given and its owner (``link 'arm_2'``).

    ``notes`` collects the warnings of one validation, shared by all places.
    """

    file: str
    owner: str
    notes: list[tuple[str, type[Warning]]]

    def at(self, owner: str) -> _Where:
        return self._replace(owner=owner)

    def warn(self, tags: str, message: str, category: type[Warning]) -> None:
        self.notes.append((f"{self.file}: {f'{self.owner} {tags}'.strip()}: {message}", category))

    def fail(self, tags: str | Callable[[], str], message: str,
             value: object = None) -> InvalidModel:
        """The error for ``tags`` (a string, or a callable building it only now)."""
        if callable(tags):
            tags = tags()
        element = f"{self.owner} {tags}".strip()
        return InvalidModel(message, file=self.file, element=element, value=value)


def _tag(elem: ET.Element, attr: str | None = None) -> str:
    """``<mass value="-3">`` for an attribute, ``<mass>`` for the element."""
    if attr is None:
        return f"<{elem.tag}>"
    return f'<{elem.tag} {attr}="{_show(elem.get(attr, ""), 40)}">'


# --------------------------------------------------------------------------
# numbers


def _number(token: str, where: _Where, tags: str | Callable[[], str], kind: str | None) -> float:
    """Parse one number as urdfdom does; refuse NaN, inf and absurd magnitudes."""
    if _NUMBER.match(token) is None:
        if _NON_FINITE.match(token):
            raise where.fail(tags, f"{_show(token)} is not a finite number", token)
        hint = " (unexpanded xacro?)" if "$" in token else ""
        raise where.fail(tags, f"{_show(token)!r} is not a number{hint}", token)
    x = float(token)
    if not math.isfinite(x):
        raise where.fail(tags, f"{_show(token)} overflows to inf", token)
    if kind is not None and abs(x) > LIMITS[kind]:
        raise where.fail(tags, f"|{x:g}| exceeds the {kind} limit {LIMITS[kind]:g}", x)
    return x


def _scalar(elem: ET.Element, attr: str, where: _Where, kind: str | None = None,
            prefix: str = "", required: bool = False) -> float | None:
    """The attribute ``attr`` of ``elem`` as a float, or None when absent."""
    text = elem.get(attr)

    def tags() -> str:
        return prefix + _tag(elem, attr)

    if text is None:
        if required:
            raise where.fail(prefix + _tag(elem), f"missing attribute {attr!r}")
        return None
    return _number(text, where, tags, kind)


def _vector(elem: ET.Element, attr: str, n: int | None, where: _Where,
            kind: str | None = None, prefix: str = "") -> np.ndarray | None:
    """A space-separated vector attribute (urdfdom splits on spaces only)."""
    text = elem.get(attr)
    if text is None:
        return None
    def tags() -> str:
        return prefix + _tag(elem, attr)

    if re.search(r"[\t\n\r]", text):
        raise where.fail(tags, "numbers must be separated by spaces only (urdfdom does not "
                         "split on tabs or newlines)", text)
    tokens = [t for t in text.split(" ") if t]
    if n is not None and len(tokens) != n:
        raise where.fail(tags, f"expected {n} numbers, got {len(tokens)}", text)
    return np.array([_number(t, where, tags, kind) for t in tokens])


def _origin(parent: ET.Element, where: _Where, prefix: str) -> None:
    """Check ``<origin xyz rpy>`` under ``parent``."""
    for origin in parent.findall("origin"):
        _vector(origin, "xyz", 3, where, "length", prefix)
        _vector(origin, "rpy", 3, where, "angle", prefix)


# --------------------------------------------------------------------------
# inertia


def _check_inertia(inertia: np.ndarray, where: _Where, tags: str, strict: bool) -> None:
    """Refuse an indefinite rotational inertia; warn (or raise) on the triangle rule."""
    moments = np.linalg.eigvalsh(inertia)
    tol = INERTIA_REL_TOL * float(np.max(np.abs(moments))) + INERTIA_ABS_TOL
    if moments[0] < -tol:
        raise where.fail(tags, "rotational inertia is not positive semi-definite "
                         f"(principal moments {_moments(moments)})", moments.tolist())
    low, mid, high = moments
    if low + mid < high - tol:
        message = (f"principal moments {_moments(moments)} break the triangle "
                   f"inequality ({low:.6g} + {mid:.6g} < {high:.6g}): no rigid body has them")
        if strict:
            raise where.fail(tags, message, moments.tolist())
        where.warn(tags, message, NonPhysicalInertiaWarning)


def _moments(moments: np.ndarray) -> str:
    return "[" + ", ".join(f"{m:.6g}" for m in moments) + "]"


# --------------------------------------------------------------------------
# reading


def _read(path: str | os.PathLike) -> tuple[str, Path, bytes]:
    """Return (name as given, path, bytes); refuse missing, odd or huge files."""
    p = Path(os.fspath(path))
    shown = _show(os.fspath(path), None)  # as given, on one line
    if not p.exists():
        raise ModelNotFound(f"{shown}: no such file")
    if not p.is_file():
        raise InvalidModel("not a regular file", file=shown)
    size = p.stat().st_size
    if size > MAX_FILE_BYTES:
        raise InvalidModel(f"file is {size / 2**20:.1f} MiB, larger than the "
                           f"{MAX_FILE_BYTES / 2**20:.0f} MiB limit", file=shown, value=size)
    with p.open("rb") as f:
        data = f.read(MAX_FILE_BYTES + 1)  # the file may grow after stat()
    if len(data) > MAX_FILE_BYTES:
        raise InvalidModel(f"file is larger than the {MAX_FILE_BYTES / 2**20:.0f} MiB limit",
                           file=shown)
    return shown, p, data


def _parse(shown: str, data: bytes) -> ET.Element:
    """Parse XML bytes after refusing empty, binary and DOCTYPE/ENTITY input."""
    if not data.strip():
        raise InvalidModel("file is empty", file=shown)
    if b"\x00" in data:
        raise InvalidModel("binary data (NUL bytes), not XML", file=shown)
    match = _ENTITY_DECL.search(data)
    if match:
        line = data.count(b"\n", 0, match.start()) + 1
        raise InvalidModel(f"<!{match.group(1).decode().upper()}> declarations are refused "
                           f"(entity expansion), line {line}", file=shown)
    try:
        root = ET.fromstring(_keep_attribute_whitespace(data))
    except ET.ParseError as err:
        raise InvalidModel(f"not well-formed XML: {_show(err, 120)}", file=shown) from None
    except (ValueError, LookupError, RecursionError) as err:  # e.g. encoding="foo"
        raise InvalidModel(f"not readable XML: {_show(err, 120)}", file=shown) from None
    _strip_default_namespace(root)
    return root


_START_TAG = re.compile(rb"<[A-Za-z_][^<>\"']*(?:(?:\"[^\"]*\"|'[^']*')[^<>\"']*)*>")
_DIRTY_VALUE = re.compile(rb"=\s*(?:\"[^\"]*[\t\r\n]|'[^']*[\t\r\n])")
_QUOTED = re.compile(rb"\"[^\"]*\"|'[^']*'")
_WHITESPACE = re.compile(rb"\r\n|[\r\n\t]")
_ATTR_WHITESPACE = {b"\r\n": b"&#10;", b"\n": b"&#10;", b"\r": b"&#13;", b"\t": b"&#9;"}


def _keep_attribute_whitespace(data: bytes) -> bytes:
    """Escape tabs and newlines inside attribute values.

    An XML parser turns them into spaces (attribute-value normalization), but
    urdfdom's tinyxml2 keeps them and then fails on ``xyz="0\t0 1"``, dropping
    the element silently. As character references they survive ElementTree,
    so the checks see what urdfdom sees.
    """
    if not _DIRTY_VALUE.search(data):  # fast path: no value holds a tab or newline
        return data

    def escape_whitespace(match: re.Match) -> bytes:
        return _WHITESPACE.sub(lambda c: _ATTR_WHITESPACE[c.group()], match.group())

    def escape_values(tag: re.Match) -> bytes:
        return _QUOTED.sub(escape_whitespace, tag.group())

    return _START_TAG.sub(escape_values, data)


def _strip_default_namespace(root: ET.Element) -> None:
    """``<robot xmlns="...">``: urdfdom ignores namespaces, so do the same."""
    if not root.tag.startswith("{"):
        return
    ns = root.tag[: root.tag.index("}") + 1]
    for elem in root.iter():
        if isinstance(elem.tag, str) and elem.tag.startswith(ns):
            elem.tag = elem.tag[len(ns):]


# --------------------------------------------------------------------------
# URDF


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


# --------------------------------------------------------------------------
# meshes


def default_package_dirs() -> list[Path]:
    """Folders that hold ``package://`` packages: ROS_PACKAGE_PATH and example-robot-data."""
    dirs = [Path(p) for p in os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep) if p]
    try:
        from example_robot_data import robots_loader
        model_dir = Path(robots_loader.EXAMPLE_ROBOT_DATA_MODEL_DIR)
        dirs.append(model_dir.parent.parent)  # share/, holding example-robot-data/robots
    except (ImportError, AttributeError):
        pass
    return dirs


def _resolve_mesh(filename: str, folder: Path, package_dirs: Sequence[Path]) -> Path | None:
    """The existing file a mesh URI names, or None."""
    if filename.startswith("package://"):
        rest = filename[len("package://"):].lstrip("/")
        package, _, relative = rest.partition("/")
        candidates = [d / rest for d in package_dirs]
        # a package folder among the URDF's ancestors (robot_description/urdf/x.urdf)
        candidates += [a / relative for a in (folder, *folder.parents) if a.name == package]
        candidates += [a / rest for a in folder.parents]
    elif filename.startswith("file://"):
        candidates = [Path(filename[len("file://"):])]
    elif "://" in filename:
        return None
    else:
        candidates = [folder / filename]
    return next((c for c in candidates if c.is_file()), None)


# --------------------------------------------------------------------------
# MJCF


def _check_mjcf(root: ET.Element, top: _Where, strict: bool) -> None:
    """XML-level MJCF checks: finite numbers, plausible magnitudes, masses, inertias.

    Each element is reported under its nearest named ancestor
    (``body 'hull' <inertial mass="-5">``).
    """
    kinds = {"pos": "length", "mass": "mass", "diaginertia": "inertia",
             "fullinertia": "inertia", "size": "length"}
    stack: list[tuple[ET.Element, str]] = [(root, "")]
    while stack:  # iterative: deeply nested input cannot exhaust the Python stack
        elem, owner = stack.pop()
        if elem.get("name") is not None:
            owner = f"{elem.tag} {_name(elem.get('name'))}"
        stack.extend((child, owner) for child in elem if isinstance(child.tag, str))
        where = top.at(owner)
        for attr, text in elem.attrib.items():
            tokens = text.split()
            bad = next((t for t in tokens if _NON_FINITE.match(t)), None)
            if bad is not None:
                raise where.fail(_tag(elem, attr), f"{_show(bad)} is not a finite number", bad)
            if attr in kinds and tokens and all(_NUMBER.match(t) for t in tokens):
                for t in tokens:
                    _number(t, where, _tag(elem, attr), kinds[attr])
        if elem.tag in ("inertial", "geom", "body"):
            for attr in ("mass", "density"):
                text = elem.get(attr)
                if text is not None and _NUMBER.match(text) and float(text) < 0:
                    raise where.fail(_tag(elem, attr), f"{attr} must not be negative", float(text))
        if elem.tag == "inertial":
            _check_mjcf_inertia(elem, where, strict)


def _check_mjcf_inertia(inertial: ET.Element, where: _Where, strict: bool) -> None:
    diag = _vector(inertial, "diaginertia", 3, where, "inertia") \
        if inertial.get("diaginertia") is not None else None
    full = _vector(inertial, "fullinertia", 6, where, "inertia") \
        if inertial.get("fullinertia") is not None else None
    if diag is not None:
        _check_inertia(np.diag(diag), where, _tag(inertial, "diaginertia"), strict)
    if full is not None:
        ixx, iyy, izz, ixy, ixz, iyz = full
        matrix = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        _check_inertia(matrix, where, _tag(inertial, "fullinertia"), strict)


# --------------------------------------------------------------------------
# public API


def validate_file(path: str | os.PathLike, *, package_dirs: Iterable[str | os.PathLike] = (),
                  strict: bool = False) -> None:
    """Check a URDF or MJCF file before a parser sees it.

    The format follows the root element (``<robot>``: URDF, ``<mujoco>``:
    MJCF); a ``.urdf`` file must be URDF and a ``.mjcf`` file MJCF.
    ``package_dirs`` are searched for ``package://`` meshes before
    :func:`default_package_dirs`. With ``strict``, inertias that break the
    triangle inequality raise instead of warning.

    Raises:
        ModelNotFound: the file does not exist.
        InvalidModel: anything else wrong, with file, element and value.
    Warns:
        MissingMeshWarning: a mesh file cannot be found.
        NonPhysicalInertiaWarning: triangle inequality broken (not ``strict``).
    """
    shown, p, data = _read(path)
    root = _parse(shown, data)
    suffix = p.suffix.lower()
    expected = {".urdf": ("robot",), ".mjcf": ("mujoco",)}.get(suffix, ("robot", "mujoco"))
    if root.tag not in expected:
        wanted = " or ".join(f"<{t}>" for t in expected)
        raise InvalidModel(f"root element is <{_show(root.tag, 40)}>, expected {wanted}",
                           file=shown, value=root.tag)
    top = _Where(shown, "", [])
    if root.tag == "robot":
        dirs = [Path(d) for d in package_dirs] + default_package_dirs()
        _check_urdf(root, top, p.resolve().parent, dirs, strict)
    else:
        _check_mjcf(root, top, strict)
    for message, category in top.notes:
        warnings.warn(message, category, stacklevel=2)


def check_model(model, source: str, *, samples: int = 2, seed: int = 0) -> None:
    """Raise if the joint-space inertia matrix of a built model is singular.

    M is computed with :func:`pinocchio.crba` at ``samples`` generic
    configurations (see :func:`_sample_configurations`). Joints are named when
    their own diagonal block of M, which is ``S^T Ycrb S`` (the joint's motion
    subspace against the composite inertia of the subtree it moves), is
    singular; otherwise the joints spanning the null space of M are named.
    Only a singularity present at every sample is reported, so an unlucky
    configuration cannot trigger it.

    Raises:
        SingularInertia: M is singular, naming the joint(s) and DoF indices.
        InvalidModel: M has NaN/inf or a clearly negative eigenvalue.
    """
    findings = [_singularity(model, m, source) for m in _mass_matrices(model, samples, seed)]
    if findings and all(f is not None for f in findings):
        raise findings[0]


def singular_joints(model, *, samples: int = 2, seed: int = 0) -> list[int]:
    """Joints whose diagonal block of M is singular at every sample.

    These are the joints with no inertia behind them (e.g. a gripper finger
    whose link has no ``<inertial>``). A loader may lock them with
    :func:`pinocchio.buildReducedModel` to get a regular M. The vehicle (a
    free-flyer attached to the universe) is never listed: locking it would
    leave no free-floating robot, so a massless vehicle stays an error of
    :func:`check_model`.
    """
    found: set[int] | None = None
    for mass_matrix in _mass_matrices(model, samples, seed):
        here = set(_singular_blocks(model, mass_matrix))
        found = here if found is None else found & here
    return sorted(j for j in found or () if not _is_vehicle(model, j))


def _is_vehicle(model, joint: int) -> bool:
    return model.parents[joint] == 0 and model.joints[joint].shortname() == "JointModelFreeFlyer"


def _mass_matrices(model, samples: int, seed: int) -> list[np.ndarray]:
    """M at generic configurations: base pose and joints drawn from a seeded
    normal distribution, mapped onto the manifold with :func:`pinocchio.integrate`
    (``randomConfiguration`` would give inf for a free-flyer's translation)."""
    import pinocchio as pin

    rng = np.random.default_rng(seed)
    data = model.createData()
    matrices = []
    for _ in range(max(1, samples)):
        q = pin.integrate(model, pin.neutral(model), rng.standard_normal(model.nv))
        matrices.append(np.array(pin.crba(model, data, q)))
    return matrices


def _singular_blocks(model, mass_matrix: np.ndarray) -> dict[int, tuple[int, float]]:
    """joint id -> (DoF index of the null direction, block eigenvalue) for singular blocks."""
    largest = float(np.max(np.abs(np.linalg.eigvalsh(mass_matrix)))) if mass_matrix.size else 0.0
    tol = SINGULAR_REL_TOL * largest
    found = {}
    for j in range(1, model.njoints):
        iv, nv = model.idx_vs[j], model.nvs[j]
        if nv == 0:
            continue
        w, u = np.linalg.eigh(mass_matrix[iv:iv + nv, iv:iv + nv])
        if w[0] <= tol:
            found[j] = (iv + int(np.argmax(np.abs(u[:, 0]))), float(w[0]))
    return found


def _singularity(model, mass_matrix: np.ndarray, source: str) -> Exception | None:
    """The error M deserves at one configuration, or None if it is regular."""
    if mass_matrix.size == 0:
        return None
    if not np.all(np.isfinite(mass_matrix)):
        return InvalidModel("inertia matrix M has NaN or inf entries", file=source)
    eigenvalues, vectors = np.linalg.eigh(mass_matrix)
    largest = float(eigenvalues[-1])
    if largest <= 0:
        return SingularInertia(f"{source}: the robot has no mass and no inertia at all "
                               f"(largest eigenvalue of M {largest:.3g}): joint "
                               f"{_name(model.names[1])} has no inertia behind it")
    if eigenvalues[0] < -1e-9 * largest:
        return InvalidModel(f"inertia matrix M is not positive definite (eigenvalue "
                            f"{eigenvalues[0]:.3g}, joints {_joints(model, vectors[:, 0])})",
                            file=source)
    blocks = _singular_blocks(model, mass_matrix)
    if blocks:
        named = [f"{_name(model.names[j])} (DoF {dof})" for j, (dof, _) in sorted(blocks.items())]
        names = ", ".join(named[:8]) + (f" and {len(named) - 8} more" if len(named) > 8 else "")
        they = "it" if len(blocks) == 1 else "them"
        return SingularInertia(
            f"{source}: joint{'s' if len(blocks) > 1 else ''} {names}: no inertia behind "
            f"{they}, the bodies moved are massless along the joint's motion "
            f"(block eigenvalue {min(w for _, w in blocks.values()):.3g}, largest eigenvalue "
            f"of M {largest:.3g}); M is singular")
    if eigenvalues[0] <= SINGULAR_REL_TOL * largest:
        return SingularInertia(
            f"{source}: inertia matrix M is singular (eigenvalue {eigenvalues[0]:.3g}, "
            f"largest {largest:.3g}): joints {_joints(model, vectors[:, 0])} move together "
            f"with no inertia (massless bodies between them)")
    return None


def _joints(model, vector: np.ndarray) -> str:
    """Name the joints carrying a null vector's weight, with their DoF indices."""
    weight = np.abs(vector) / max(float(np.max(np.abs(vector))), 1e-300)
    parts = []
    for j in range(1, model.njoints):
        iv, nv = model.idx_vs[j], model.nvs[j]
        dofs = [d for d in range(iv, iv + nv) if weight[d] > 0.1]
        if dofs:
            parts.append(f"{_name(model.names[j])} (DoF {', '.join(map(str, dofs))})")
    return " and ".join(parts) if parts else "(none)"
