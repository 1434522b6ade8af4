"""A link's mass as Gazebo gives it, for the readers that need one (``neutrally_buoyant``,
a spheroid's added mass, a dict's ``neutrally_buoyant``).

Gazebo, like Pinocchio, lumps links joined by fixed joints into their parent, so a joint's own
link has the lumped mass (``model.inertias[j]``); a link merged into another keeps its own URDF
mass (read from the file when it is given).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Callable

import pinocchio as pin


def principal_links(model: pin.Model) -> dict[str, int]:
    """Each joint's own link (its first body frame) -> the joint."""
    out: dict[str, int] = {}
    for frame in model.frames:
        if frame.type == pin.FrameType.BODY and frame.parentJoint not in out.values():
            out[frame.name] = int(frame.parentJoint)
    return out


def link_masses(model: pin.Model, root: ET.Element | None = None) -> Callable[[str], float]:
    """``mass_of(link)``: the lumped mass of a joint's own link, a merged link's URDF mass, NaN if unknown."""
    principal = principal_links(model)
    own: dict[str, float] = {}
    if root is not None:
        for link in root.findall("link"):
            mass = link.find("inertial/mass")
            if mass is not None:
                own[link.get("name", "")] = float(mass.get("value", "nan"))

    def mass_of(link: str) -> float:
        if link in principal:
            return float(model.inertias[principal[link]].mass)
        return own.get(link, float("nan"))

    return mass_of
