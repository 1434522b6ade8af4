"""MJCF features that Pinocchio's MJCF parser (pin 4.1) leaves out or reads differently
from MuJoCo: refused before parsing, each with its reason.

Each was measured against MuJoCo's own compiler (``mj_fullM`` and ``qfrc_bias`` of the
same file, ``tests/test_mjcf.py::test_refused_features_do_differ_in_pinocchio``); the
parser gives no word for any of them:

* ``<include>``: not read ("no body found"); ``<replicate>``: not read;
* ``<frame>``: the bodies inside it are dropped;
* bodies of ``<worldbody>`` after the first: dropped (only those with joints matter);
* ``<equality>``: closed loops and coupled joints are not part of the tree model;
* ``<flexcomp>``, ``<flex>``, ``<composite>``, ``<skin>``: deformable, not rigid bodies;
* a mesh geom's mass and inertia (the body gets 1 kg and a unit inertia) and the mass of
  geoms with ``contype="0" conaffinity="0"`` (taken as visual only) when a body's inertia
  comes from its geoms;
* ``<compiler settotalmass>``, ``inertiagrouprange``, tendon ``armature``: ignored;
* ``eulerseq`` with upper-case (intrinsic) axes and ``axisangle`` with a non-unit axis:
  read as a different rotation; several orientations on one element (MuJoCo refuses them,
  Pinocchio takes one).

Height fields, ``shellinertia`` and ``pos`` with ``fromto`` are refused by the parser
itself; its message is passed on (``loading.py``).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from .messages import _name, _show, _tag, _Where

_NOT_READ = {
    "include": "Pinocchio's MJCF parser does not read <include> (inline the included file)",
    "replicate": "Pinocchio's MJCF parser does not read <replicate> (write the copies out)",
    "frame": "Pinocchio's MJCF parser drops the bodies inside <frame> (move them into the parent body)",
    "flexcomp": "deformable bodies (<flexcomp>) are not rigid bodies: there is no M(q) of them",
    "flex": "deformable bodies (<flex>) are not rigid bodies: there is no M(q) of them",
    "composite": "<composite> builds deformable or particle bodies that Pinocchio's MJCF parser does not read",
    "skin": "<skin> belongs to deformable bodies that Pinocchio's MJCF parser does not read",
}
_EQUALITY = ("an equality constraint (closed loop or coupled joints) is not part of the kinematic tree: "
             "Pinocchio's MJCF parser leaves it out, so the check would see another system")
_GEOM_DEFAULTS = {"type": "sphere", "contype": "1", "conaffinity": "1", "density": "1000"}
_ORIENTATIONS = ("quat", "axisangle", "euler", "xyaxes", "zaxis")
#: Largest | |axis| - 1 | of an ``axisangle`` read the same by Pinocchio and MuJoCo.
AXIS_TOLERANCE = 1e-9


def _check_mjcf_features(root: ET.Element, top: _Where) -> None:
    """Refuse what Pinocchio's MJCF parser would read differently from MuJoCo (module docstring)."""
    for elem in root.iter():
        if elem.tag in _NOT_READ:
            raise top.fail(_tag(elem), _NOT_READ[elem.tag])
    for equality in root.iter("equality"):
        for constraint in equality:
            if isinstance(constraint.tag, str):
                raise top.at(f"equality {_name(constraint.get('name'))}").fail(_tag(constraint), _EQUALITY)
    compiler = _compiler(root)
    _check_compiler(compiler, root, top)
    for tendon in root.iter("tendon"):
        for t in tendon:
            if isinstance(t.tag, str) and _positive(t.get("armature")):
                raise top.at(f"tendon {_name(t.get('name'))}").fail(
                    _tag(t, "armature"), "tendon armature adds inertia that Pinocchio's MJCF parser leaves out")
    for elem in root.iter():
        given = [a for a in _ORIENTATIONS if elem.get(a) is not None]
        if len(given) > 1:
            owner = f"{elem.tag} {_name(elem.get('name'))}" if elem.get("name") is not None else ""
            raise top.at(owner).fail(_tag(elem), f"several orientations ({', '.join(given)}) on one element: "
                                                 "MuJoCo refuses that, Pinocchio's MJCF parser takes one of them")
        if elem.get("axisangle") is not None:
            _check_axisangle(elem, top)
    for world in root.iter("worldbody"):
        _check_top_bodies(world, top)
    _check_geom_inertia(root, compiler, top)


def _compiler(root: ET.Element) -> dict[str, str]:
    out: dict[str, str] = {}
    for c in root.iter("compiler"):
        out.update(c.attrib)
    return out


def _check_compiler(compiler: dict[str, str], root: ET.Element, top: _Where) -> None:
    where = top.at("compiler")
    if _positive(compiler.get("settotalmass")):
        raise where.fail(f'<compiler settotalmass="{_show(compiler["settotalmass"], 20)}">',
                         "Pinocchio's MJCF parser ignores settotalmass (MuJoCo rescales every mass)")
    grouprange = compiler.get("inertiagrouprange")
    if grouprange is not None and grouprange.split() != ["0", "5"]:
        raise where.fail(f'<compiler inertiagrouprange="{_show(grouprange, 20)}">',
                         "Pinocchio's MJCF parser ignores inertiagrouprange (every geom gives mass)")
    seq = compiler.get("eulerseq", "xyz")
    if seq != seq.lower() and any(e.get("euler") is not None for e in root.iter()):
        raise where.fail(f'<compiler eulerseq="{_show(seq, 20)}">',
                         "Pinocchio's MJCF parser reads upper-case (intrinsic) Euler sequences as "
                         "another rotation; write the angles for a lower-case sequence or as quat")


def _check_axisangle(elem: ET.Element, top: _Where) -> None:
    try:
        values = [float(x) for x in elem.get("axisangle", "").split()]
    except ValueError:
        return                        # the number checks of mjcf.py name it
    if len(values) == 4 and abs(np.linalg.norm(values[:3]) - 1.0) > AXIS_TOLERANCE:
        owner = f"{elem.tag} {_name(elem.get('name'))}" if elem.get("name") is not None else ""
        raise top.at(owner).fail(_tag(elem, "axisangle"),
                                 f"axis has norm {np.linalg.norm(values[:3]):.6g}: Pinocchio's MJCF parser "
                                 "does not normalize it (MuJoCo does); give a unit axis")


def _has_joint(body: ET.Element) -> bool:
    return any(e.tag in ("joint", "freejoint") for e in body.iter())


def _check_top_bodies(world: ET.Element, top: _Where) -> None:
    bodies = world.findall("body")
    for body in bodies[1:]:
        if _has_joint(body):
            raise top.at(f"body {_name(body.get('name'))}").fail(
                "<body>", f"Pinocchio's MJCF parser reads only the first body of <worldbody> "
                          f"({_name(bodies[0].get('name'))}); this one has joints and would be dropped: "
                          "keep one robot per file")


def _positive(text: str | None) -> bool:
    try:
        return text is not None and float(text) > 0
    except ValueError:
        return False


# --- mass from geoms --------------------------------------------------------------------
class _Defaults:
    """MJCF ``<default>`` classes: an element's attribute from the element, else its class
    chain (``class``, else the nearest ``childclass``, else ``main``), else MuJoCo's default."""

    def __init__(self, root: ET.Element) -> None:
        self.parent: dict[str, str | None] = {}
        self.attrs: dict[tuple[str, str], dict[str, str]] = {}
        for default in root.findall("default"):
            self._read(default, None)

    def _read(self, default: ET.Element, parent: str | None) -> None:
        name = default.get("class", "main" if parent is None else None)
        if name is None:
            return
        self.parent[name] = parent
        for child in default:
            if child.tag == "default":
                self._read(child, name)
            elif isinstance(child.tag, str):
                self.attrs[(name, child.tag)] = dict(child.attrib)

    def get(self, elem: ET.Element, cls: str, attr: str) -> str | None:
        if attr in elem.attrib:
            return elem.attrib[attr]
        name: str | None = elem.get("class", cls)
        while name is not None:
            found = self.attrs.get((name, elem.tag), {})
            if attr in found:
                return found[attr]
            name = self.parent.get(name)
        return None


def _check_geom_inertia(root: ET.Element, compiler: dict[str, str], top: _Where) -> None:
    defaults = _Defaults(root)
    from_geoms = compiler.get("inertiafromgeom", "auto")
    for world in root.iter("worldbody"):
        stack = [(body, body.get("childclass", "main")) for body in world.findall("body")]
        while stack:
            body, cls = stack.pop()
            stack.extend((child, child.get("childclass", cls)) for child in body.findall("body"))
            if from_geoms == "false" or (from_geoms == "auto" and body.find("inertial") is not None):
                continue
            for geom in body.findall("geom"):
                _check_geom(geom, defaults, cls, top.at(f"body {_name(body.get('name'))}"))


def _check_geom(geom: ET.Element, defaults: _Defaults, cls: str, where: _Where) -> None:
    def attr(name: str) -> str:
        value = defaults.get(geom, cls, name)
        return _GEOM_DEFAULTS.get(name, "") if value is None else value

    mass = defaults.get(geom, cls, "mass")
    contributes = _positive(mass) if mass is not None else _positive(attr("density"))
    if not contributes:
        return
    if attr("type") == "mesh":
        raise where.fail(_tag(geom), "this body's inertia would come from a mesh geom, which Pinocchio's MJCF "
                                     "parser does not compute (it puts 1 kg and a unit inertia): "
                                     "give the body an <inertial>")
    if attr("contype").strip() == "0" and attr("conaffinity").strip() == "0":
        raise where.fail(_tag(geom), "a geom with contype=\"0\" conaffinity=\"0\" has mass in MuJoCo but "
                                     "Pinocchio's MJCF parser takes it as visual and leaves its mass out: "
                                     "give the body an <inertial> or the geom density=\"0\"")
