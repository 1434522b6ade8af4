"""The one hook of :func:`vmpin.load` into a URDF's ``<gazebo>`` blocks: which plugins carry
hydrodynamic parameters, read by ``uuv.py`` (uuv_simulator) or ``gz.py`` (gz-sim), merged
into one :class:`~vmpin.dynamics.parameters.Hydrodynamics` for the model.

A link's mass for ``neutrally_buoyant`` is the one Gazebo gives it: Gazebo, like Pinocchio,
lumps links joined by fixed joints into their parent, so a joint's own link has the lumped
mass (``model.inertias[j]``); a link merged into another keeps its own URDF mass (Gazebo
would not find it by name at all: a warning says so).
"""

from __future__ import annotations

import warnings
import xml.etree.ElementTree as ET
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pinocchio as pin

from ...errors import HydrodynamicsWarning, InvalidHydrodynamics
from .gz_sim import is_gz_buoyancy, is_gz_hydrodynamics, read_buoyancy, read_hydrodynamics
from ..parameters import SEA_WATER, Hydrodynamics, LinkHydrodynamics
from .uuv_simulator import is_uuv_plugin, read_plugin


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


def read_urdf(path: Path, model: pin.Model) -> Hydrodynamics | None:
    """The hydrodynamic parameters of the URDF at ``path`` (already validated), or None when
    its ``<gazebo>`` blocks carry none."""
    where = str(path)
    root = ET.parse(path).getroot()
    plugins = [p for block in root.findall("gazebo") for p in block.findall("plugin")]
    uuv = [p for p in plugins if is_uuv_plugin(p)]
    gz_hydro = [p for p in plugins if is_gz_hydrodynamics(p)]
    gz_buoy = [p for p in plugins if is_gz_buoyancy(p)]
    if not (uuv or gz_hydro or gz_buoy):
        return None
    mass_of = link_masses(model, root)
    records: dict[str, LinkHydrodynamics] = {}
    sources, densities, currents = [], [], []
    for plugin in uuv:
        found, rho = read_plugin(plugin, where, mass_of)
        densities.append(("uuv_simulator <fluid_density>", rho))
        for record in found:
            _add(records, record, where)
        sources.append(f"uuv_simulator plugin '{plugin.get('name', '')}': {', '.join(r.link for r in found)}")
    parts: dict[str, dict[str, np.ndarray]] = {}
    for plugin in gz_hydro:
        link, values, current = read_hydrodynamics(plugin, where)
        if link in parts:
            raise InvalidHydrodynamics(f"two gz-sim Hydrodynamics plugins act on link '{link}'", file=where, link=link)
        parts[link] = values
        currents.append(current)
        sources.append(f"gz-sim Hydrodynamics: {link}")
    volumes: dict[str, tuple[float, np.ndarray]] = {}
    for plugin in gz_buoy:
        rho, volumes = read_buoyancy(plugin, root, where)
        densities.append(("gz-sim <uniform_fluid_density>", rho))
        sources.append(f"gz-sim Buoyancy (collision volumes): {', '.join(volumes) or 'no link'}")
    for link in sorted(set(parts) | set(volumes)):
        volume, centre = volumes.get(link, (0.0, np.zeros(3)))
        record = LinkHydrodynamics(link, **parts.get(link, {}), volume=volume, center_of_buoyancy=centre,
                                   source=f"{where}: gz-sim, link '{link}'")
        _add(records, record, where)
    rho = _one(densities, "fluid densities", where) if densities else SEA_WATER
    current = _one([("default_current", c) for c in currents], "currents", where) if currents else np.zeros(3)
    principal = principal_links(model)
    merged = [name for name in records if name not in principal and model.existFrame(name, pin.FrameType.BODY)]
    if merged and uuv:
        warnings.warn(f"{where}: links {', '.join(merged)} are merged into their parent through fixed joints; Gazebo "
                      "lumps them too and would not find them by name (unless told to keep fixed joints); vmpin "
                      "applies their parameters where they are", HydrodynamicsWarning, stacklevel=3)
    return Hydrodynamics(records, fluid_density=rho, current=current, sources=sources)


def _add(records: dict[str, LinkHydrodynamics], record: LinkHydrodynamics, where: str) -> None:
    if record.link in records:
        raise InvalidHydrodynamics(f"link '{record.link}' has hydrodynamic parameters in two plugins (they would "
                                   "count twice)", file=where, link=record.link)
    records[record.link] = record


def _one(values: list[tuple[str, object]], what: str, where: str):
    first = np.asarray(values[0][1], dtype=float)
    for label, value in values[1:]:
        if not np.array_equal(np.asarray(value, dtype=float), first):
            raise InvalidHydrodynamics(f"the plugins give different {what}: {values[0][0]} {first.tolist()} and "
                                       f"{label} {np.asarray(value).tolist()}", file=where)
    return first if first.ndim else float(first)
