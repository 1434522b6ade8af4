"""Reader of gz-sim's Hydrodynamics and Buoyancy systems (plugin format ``gz-sim``).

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
(boxes, cylinders, spheres, measured by the model-file reader; meshes are skipped with a
warning).
"""

from __future__ import annotations

import warnings
import xml.etree.ElementTree as ET

import numpy as np

from ...errors import HydrodynamicsWarning, InvalidHydrodynamics
from ..parameters import LinkHydrodynamics
from .registry import CollisionShape, Found, ModelFacts, PluginFormat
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


def read_buoyancy(plugin: ET.Element, collisions: dict[str, list[CollisionShape]],
                  where: str) -> tuple[float, dict[str, tuple[float, np.ndarray]]]:
    """The Buoyancy system's density and each link's ``(volume, centre of volume)`` from its collisions."""
    if plugin.find("graded_buoyancy") is not None:
        raise InvalidHydrodynamics("gz-sim <graded_buoyancy> (buoyancy that depends on depth) is not supported; "
                                   "give <uniform_fluid_density>", file=where, element="<graded_buoyancy>")
    rho = number(plugin, "uniform_fluid_density", where, FRESH_WATER)
    if rho <= 0:
        raise InvalidHydrodynamics(f"<uniform_fluid_density> must be positive, got {rho:g}", file=where,
                                   element="<uniform_fluid_density>", value=rho)
    out, skipped = {}, []
    for name, shapes in collisions.items():
        measured = [shape for shape in shapes if shape.volume is not None]
        if len(measured) < len(shapes):
            skipped.append(name)
        total = float(sum(shape.volume for shape in measured))
        if total > 0:
            out[name] = (total, sum(shape.volume * shape.centre for shape in measured) / total)
    if skipped:
        warnings.warn(f"{where}: gz-sim Buoyancy: collision shapes of links {', '.join(sorted(set(skipped)))} are not "
                      "boxes, cylinders or spheres; vmpin gives them no volume", HydrodynamicsWarning, stacklevel=4)
    return rho, out


def read_plugins(plugins: list[ET.Element], facts: ModelFacts) -> Found:
    """Every gz-sim Hydrodynamics and Buoyancy plugin of a model file, one record per link
    (the link's Hydrodynamics parameters with the volume Buoyancy gives it)."""
    found = Found()
    parts: dict[str, dict[str, np.ndarray]] = {}
    for plugin in filter(is_gz_hydrodynamics, plugins):
        link, values, current = read_hydrodynamics(plugin, facts.where)
        if link in parts:
            raise InvalidHydrodynamics(f"two gz-sim Hydrodynamics plugins act on link '{link}'", file=facts.where,
                                       link=link)
        parts[link] = values
        found.currents.append(("default_current", current))
        found.sources.append(f"gz-sim Hydrodynamics: {link}")
    volumes: dict[str, tuple[float, np.ndarray]] = {}
    for plugin in filter(is_gz_buoyancy, plugins):
        rho, volumes = read_buoyancy(plugin, facts.collisions(), facts.where)
        found.densities.append(("gz-sim <uniform_fluid_density>", rho))
        found.sources.append(f"gz-sim Buoyancy (collision volumes): {', '.join(volumes) or 'no link'}")
    for link in sorted(set(parts) | set(volumes)):
        volume, centre = volumes.get(link, (0.0, np.zeros(3)))
        found.records.append(LinkHydrodynamics(link, **parts.get(link, {}), volume=volume, center_of_buoyancy=centre,
                                               source=f"{facts.where}: gz-sim, link '{link}'"))
    return found


PLUGIN_FORMAT = PluginFormat("gz-sim", lambda plugin: _kind(plugin) != "", read_plugins)
