"""Reader of gz-sim's Hydrodynamics and Buoyancy systems in a URDF ``<gazebo>`` block.

Hydrodynamics (gz-sim ``src/systems/hydrodynamics/``): one ``<plugin>`` per link,
``<link_name>``, SNAME-named derivatives (force/moment letter ``x y z k m n``, velocity
letters ``U V W P Q R``): added mass ``xDotU`` ... ``nDotR`` ("Fossen sign convention, values
should be negative"), linear damping ``xU`` ... ``nR``, quadratic ``xUabsU`` ... (the force
``x`` from ``U |U|``; cross terms like ``xRabsQ``), signed quadratic ``xUU`` ...; ``default_current``
(world frame, m/s), ``disable_added_mass``, ``disable_coriolis``. The system works in the link
frame (x forward, y left, z up: vmpin's frame, no flip) at the link origin, and applies

    f = -(A nu_r_dot + C_A(nu_r) nu_r + D(nu_r) nu_r),   A = -Ma_gz,
    D(nu)_ij = -xU_ij - sum_k xUabs_ijk |nu_k| - sum_k xUU_ijk nu_k

So, once: ``A = -Ma_gz``, ``linear_damping = -xU``, ``quadratic_damping = -xUabs``,
``signed_damping = -xUU``. Its Coriolis matrix uses only the diagonal of ``Ma_gz``, and until
gz-sim PR #3456 (April 2026) had two wrong entries; vmpin's ``C_A`` is Kirchhoff's of the
full (symmetrized) ``A`` (a warning says when off-diagonal added mass is given).

Buoyancy (gz-sim ``src/systems/buoyancy/``, a world system): ``<uniform_fluid_density>``
(default 1000); each link's volume and centre of volume come from its collision shapes
(boxes, cylinders, spheres here; meshes are skipped with a warning).
"""

from __future__ import annotations

import math
import warnings
import xml.etree.ElementTree as ET

import numpy as np

from ...errors import HydrodynamicsWarning, InvalidHydrodynamics
from .xml_values import flag, number, numbers

MOMENTS, VELOCITIES = "xyzkmn", "UVWPQR"
#: gz-sim's Buoyancy default density (fresh water).
FRESH_WATER = 1000.0


def _kind(plugin: ET.Element) -> str:
    text = f"{plugin.get('filename', '')} {plugin.get('name', '')}".lower()
    return "hydrodynamics" if "hydrodynamics" in text else "buoyancy" if "buoyancy" in text else ""


def is_gz_hydrodynamics(plugin: ET.Element) -> bool:
    return _kind(plugin) == "hydrodynamics"


def is_gz_buoyancy(plugin: ET.Element) -> bool:
    return _kind(plugin) == "buoyancy"


def read_hydrodynamics(plugin: ET.Element, where: str) -> tuple[str, dict[str, np.ndarray], np.ndarray]:
    """``(link, {added_mass, linear_damping, quadratic_damping, signed_damping}, current)`` of one
    Hydrodynamics plugin, in vmpin's convention."""
    link = (plugin.findtext("link_name") or "").strip()
    if not link:
        raise InvalidHydrodynamics("the gz-sim Hydrodynamics plugin has no <link_name>", file=where,
                                   element="<link_name>")
    Ma, L = np.zeros((6, 6)), np.zeros((6, 6))
    QA, QS = np.zeros((6, 6, 6)), np.zeros((6, 6, 6))
    for i, m in enumerate(MOMENTS):
        for j, u in enumerate(VELOCITIES):
            Ma[i, j] = number(plugin, f"{m}Dot{u}", where, 0.0, link)
            L[i, j] = number(plugin, f"{m}{u}", where, 0.0, link)
            for k, w in enumerate(VELOCITIES):
                QA[i, j, k] = number(plugin, f"{m}{u}abs{w}", where, 0.0, link)
                QS[i, j, k] = number(plugin, f"{m}{u}{w}", where, 0.0, link)
    label = f"{where}: gz-sim Hydrodynamics of link '{link}'"
    if np.any(np.diag(Ma) > 0):
        i = int(np.argmax(np.diag(Ma)))
        warnings.warn(f"{label}: {MOMENTS[i]}Dot{VELOCITIES[i]} = {Ma[i, i]:g} is positive; gz-sim's convention is "
                      "negative (X_udot < 0), so this is a negative added mass", HydrodynamicsWarning, stacklevel=4)
    off = Ma - np.diag(np.diag(Ma))
    if np.any(off):
        warnings.warn(f"{label}: off-diagonal added mass (largest |{off.flat[np.argmax(np.abs(off))]:g}|): gz-sim's "
                      "Coriolis term uses only the diagonal; vmpin's C_A uses the whole matrix (Kirchhoff)",
                      HydrodynamicsWarning, stacklevel=4)
    if flag(plugin, "disable_added_mass", where, link):
        Ma[:] = 0.0
    elif flag(plugin, "disable_coriolis", where, link) and np.any(Ma):
        warnings.warn(f"{label}: disable_coriolis: gz-sim then applies the added-mass force without its Coriolis "
                      "term, which is no fluid's force; vmpin keeps C_A", HydrodynamicsWarning, stacklevel=4)
    current_el = plugin.find("default_current")
    current = np.zeros(3) if current_el is None else numbers(current_el, where, link)
    if current.size != 3:
        raise InvalidHydrodynamics(f"<default_current> needs 3 values, got {current.size}", file=where,
                                   element="<default_current>", link=link, value=current.size)
    return link, {"added_mass": -Ma, "linear_damping": -L, "quadratic_damping": -QA, "signed_damping": -QS}, current


def read_buoyancy(plugin: ET.Element, robot: ET.Element, where: str) -> tuple[float, dict[str, tuple[float, np.ndarray]]]:
    """The Buoyancy system's density and each link's ``(volume, centre of volume)`` from its collisions."""
    if plugin.find("graded_buoyancy") is not None:
        raise InvalidHydrodynamics("gz-sim <graded_buoyancy> (buoyancy that depends on depth) is not supported; "
                                   "give <uniform_fluid_density>", file=where, element="<graded_buoyancy>")
    rho = number(plugin, "uniform_fluid_density", where, FRESH_WATER)
    if rho <= 0:
        raise InvalidHydrodynamics(f"<uniform_fluid_density> must be positive, got {rho:g}", file=where,
                                   element="<uniform_fluid_density>", value=rho)
    out, skipped = {}, []
    for link in robot.findall("link"):
        name = link.get("name", "")
        volumes, centres = [], []
        for collision in link.findall("collision"):
            volume = _volume(collision.find("geometry"))
            if volume is None:
                skipped.append(name)
                continue
            origin = collision.find("origin")
            xyz = np.array([float(x) for x in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()])
            volumes.append(volume)
            centres.append(xyz)
        if volumes and sum(volumes) > 0:
            total = float(sum(volumes))
            out[name] = (total, sum(v * c for v, c in zip(volumes, centres)) / total)
    if skipped:
        warnings.warn(f"{where}: gz-sim Buoyancy: collision shapes of links {', '.join(sorted(set(skipped)))} are not "
                      "boxes, cylinders or spheres; vmpin gives them no volume", HydrodynamicsWarning, stacklevel=4)
    return rho, out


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
