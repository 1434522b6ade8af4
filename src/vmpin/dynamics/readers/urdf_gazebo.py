"""Model-file format ``urdf``: the plugins of a URDF's ``<gazebo>`` blocks and the facts they need.

The plugin formats of this package (``uuv_simulator.py``, ``gz_sim.py``) read the plugins; this
file finds them and tells them two facts of the URDF:

- a link's mass for ``neutrally_buoyant``, the one Gazebo gives it: Gazebo, like Pinocchio,
  lumps links joined by fixed joints into their parent, so a joint's own link has the lumped
  mass (``model.inertias[j]``); a link merged into another keeps its own URDF mass (Gazebo
  would not find it by name at all: a warning says so);
- each link's collision shapes (box, cylinder, sphere; a mesh has no volume here), at their
  ``<origin>`` in the link frame, for gz-sim's Buoyancy.
"""

from __future__ import annotations

import math
import warnings
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin

from ...errors import HydrodynamicsWarning
from ..parameters import Hydrodynamics
from .lumped_masses import link_masses, principal_links
from ..thrusters import ThrusterSpec
from .registry import CollisionShape, ModelFacts, ModelFileFormat, read_plugins, read_thruster_plugins


def collision_shapes(root: ET.Element) -> dict[str, list[CollisionShape]]:
    """Each URDF link's ``<collision>`` shapes: volume (None for a mesh) and centre in the link frame."""
    out: dict[str, list[CollisionShape]] = {}
    for link in root.findall("link"):
        shapes = []
        for collision in link.findall("collision"):
            origin = collision.find("origin")
            xyz = (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()
            shapes.append(CollisionShape(_volume(collision.find("geometry")), np.array([float(x) for x in xyz])))
        if shapes:
            out[link.get("name", "")] = shapes
    return out


def _volume(geometry: ET.Element | None) -> float | None:
    if geometry is None:
        return None
    box, cylinder, sphere = geometry.find("box"), geometry.find("cylinder"), geometry.find("sphere")
    if box is not None:
        return float(np.prod([float(x) for x in box.get("size", "0 0 0").split()]))
    if cylinder is not None:
        return math.pi * float(cylinder.get("radius", 0)) ** 2 * float(cylinder.get("length", 0))
    if sphere is not None:
        return 4.0 / 3.0 * math.pi * float(sphere.get("radius", 0)) ** 3
    return None


def read_urdf(path: Path, model: pin.Model) -> Hydrodynamics | None:
    """The hydrodynamic parameters of the URDF at ``path`` (already validated), or None when
    its ``<gazebo>`` blocks carry none."""
    where = str(path)
    root = ET.parse(path).getroot()
    plugins = [p for block in root.findall("gazebo") for p in block.findall("plugin")]
    facts = ModelFacts(where, link_masses(model, root), lambda: collision_shapes(root))
    result = read_plugins(plugins, facts)
    if result is None:
        return None
    hydrodynamics, found = result
    principal = principal_links(model)
    merged = [name for name in found.looked_up_by_name
              if name not in principal and model.existFrame(name, pin.FrameType.BODY)]
    if merged:
        warnings.warn(f"{where}: links {', '.join(merged)} are merged into their parent through fixed joints; Gazebo "
                      "lumps them too and would not find them by name (unless told to keep fixed joints); vmpin "
                      "applies their parameters where they are", HydrodynamicsWarning, stacklevel=3)
    return hydrodynamics


def read_urdf_thrusters(path: Path) -> tuple[list[ThrusterSpec], dict[str, tuple[np.ndarray, str]]]:
    """The thruster plugins of the URDF's ``<gazebo>`` blocks, and each moving joint's axis
    (its ``<axis xyz>``, default x, in the joint's frame) and parent link."""
    root = ET.parse(path).getroot()
    plugins = [p for block in root.findall("gazebo") for p in block.findall("plugin")]
    axes = {}
    for joint in root.findall("joint"):
        if joint.get("type") in ("revolute", "continuous", "prismatic"):
            axis = joint.find("axis")
            xyz = axis.get("xyz", "1 0 0") if axis is not None else "1 0 0"
            parent = joint.find("parent")
            axes[joint.get("name", "")] = (np.array([float(x) for x in xyz.split()]),
                                           parent.get("link", "") if parent is not None else "")
    return read_thruster_plugins(plugins, str(path)), axes


MODEL_FILE_FORMAT = ModelFileFormat("urdf", read_urdf, read_urdf_thrusters)
