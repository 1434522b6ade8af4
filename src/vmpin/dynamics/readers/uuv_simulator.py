"""Reader of uuv_simulator's ``<gazebo><plugin>`` blocks (``UnderwaterObjectPlugin``).

What the block holds (uuv_simulator's ``HydrodynamicModel.cc``, ``BuoyantObject.cc``; sample:
``rexrov.gazebo.xacro``): ``<fluid_density>`` (default 1028), then per ``<link name="...">``:
``<volume>``, ``<center_of_buoyancy>`` (link frame, Gazebo's x forward, y left, z up),
``<neutrally_buoyant>`` (``V = m / rho``), ``<box>``, and ``<hydrodynamic_model>`` with
``<type>`` fossen | sphere | cylinder | spheroid | box (``uuv_shapes.py``). The fossen tags:
``<added_mass>`` (36 values, row-major, positive), ``<linear_damping>``,
``<linear_damping_forward_speed>``, ``<quadratic_damping>`` (6 values for a diagonal or 36;
damping is given negative, Fossen's ``X_u < 0``; of 36 quadratic values only the diagonal is
used, as uuv_simulator does). The simulator computes, in Fossen's body frame (x forward, y
right, z down; ``nu_F = T nu`` with ``T = diag(1, -1, -1, 1, -1, -1)``),

    D_F(nu_F) = -s_d [(DLin + o_l I) + u (DLinFwd + o_f I) + diag(DNonLin_ii + o_n) |nu_F|],
    A_F = s_a (Ma + o_a I),     V = max(0, s_V (V + o_V)),

with the force ``-(A_F nu_dot + C_A(nu) nu + D_F nu)``. So, once, into vmpin's convention:
``A = T A_F T``, ``linear_damping = T (-s_d (DLin + o_l I)) T``, ``signed_damping[:, :, 0] =
T (-s_d (DLinFwd + o_f I)) T`` (the forward speed ``u`` is the same in both frames) and
``quadratic_damping[i, i, i] = -s_d (DNonLin_ii + o_n)``. The scaling and offset tags
(``scaling_added_mass``, ``offset_added_mass``, ``scaling_damping``, ``offset_linear_damping``,
``offset_lin_forward_speed_damping``, ``offset_nonlin_damping``, ``scaling_volume``,
``offset_volume``) are applied where found (the link or its ``<hydrodynamic_model>``); the
simulator itself sets them only through its ROS services, which a warning says.

uuv_simulator measures the velocity at the link origin but applies the force at the centre
of mass; vmpin applies it at the link origin (Kirchhoff's and Fossen's point, where the
parameters are given): the two agree when the centre of mass is at the origin (RexROV).
"""

from __future__ import annotations

import warnings
import xml.etree.ElementTree as ET
from collections.abc import Callable

import numpy as np

from ...errors import HydrodynamicsWarning, InvalidHydrodynamics
from ..parameters import FOSSEN_FLIP, SEA_WATER, LinkHydrodynamics
from .registry import Found, ModelFacts, PluginFormat
from .uuv_shapes import SHAPES, apply_shape
from .xml_values import flag, number, numbers

TYPES = ("fossen",) + SHAPES
SCALING_TAGS = ("scaling_added_mass", "offset_added_mass", "scaling_damping", "offset_linear_damping",
                "offset_lin_forward_speed_damping", "offset_nonlin_damping", "scaling_volume", "offset_volume")
_DEFAULTS = {tag: (1.0 if tag.startswith("scaling") else 0.0) for tag in SCALING_TAGS}


def is_uuv_plugin(plugin: ET.Element) -> bool:
    """A uuv_simulator underwater-object plugin: its file name says so, or a ``<link>`` child
    carries a ``<hydrodynamic_model>``."""
    return "underwater_object" in (plugin.get("filename") or "") or any(
        link.find("hydrodynamic_model") is not None for link in plugin.findall("link"))


def read_plugin(plugin: ET.Element, where: str, mass_of: Callable[[str], float]) -> tuple[list[LinkHydrodynamics], float]:
    """The records of one uuv_simulator plugin and its fluid density; ``mass_of(link)`` is the
    mass Gazebo gives the link (for ``<neutrally_buoyant>`` and the spheroid)."""
    rho = number(plugin, "fluid_density", where, SEA_WATER)
    if rho <= 0:
        raise InvalidHydrodynamics(f"<fluid_density> must be positive, got {rho:g}", file=where,
                                   element="<fluid_density>", value=rho)
    label = f"{where}: uuv_simulator plugin '{plugin.get('name', '')}'"
    records, scaled = [], []
    for link_el in plugin.findall("link"):
        name = link_el.get("name")
        if not name:
            raise InvalidHydrodynamics("a <link> of the uuv_simulator plugin has no name attribute", file=where,
                                       element="<link>")
        record, tags = _read_link(link_el, name, rho, where, label, mass_of)
        records.append(record)
        scaled += [f"{name}: {tag}" for tag in tags]
    if scaled:
        warnings.warn(f"{label}: applied {', '.join(scaled)}; uuv_simulator itself reads these only through its "
                      "ROS services (set_* of UnderwaterObjectROSPlugin), not from the file", HydrodynamicsWarning,
                      stacklevel=4)
    return records, rho


def read_plugins(plugins: list[ET.Element], facts: ModelFacts) -> Found:
    """Every uuv_simulator plugin of a model file: its links' records and fluid densities."""
    found = Found()
    for plugin in plugins:
        records, rho = read_plugin(plugin, facts.where, facts.mass_of)
        found.records += records
        found.densities.append(("uuv_simulator <fluid_density>", rho))
        found.sources.append(f"uuv_simulator plugin '{plugin.get('name', '')}': {', '.join(r.link for r in records)}")
        found.looked_up_by_name += [r.link for r in records]
    return found


PLUGIN_FORMAT = PluginFormat("uuv_simulator", is_uuv_plugin, read_plugins)


def _matrix(values: np.ndarray, tag: str, where: str, link: str, sizes: tuple[int, ...] = (6, 36)) -> np.ndarray:
    if values.size not in sizes:
        raise InvalidHydrodynamics(f"<{tag}> of link '{link}' needs {' or '.join(map(str, sizes))} values, "
                                   f"got {values.size}", file=where, element=f"<{tag}>", link=link, value=values.size)
    return np.diag(values) if values.size == 6 else values.reshape(6, 6)


def _read_link(link_el: ET.Element, name: str, rho: float, where: str, label: str,
               mass_of: Callable[[str], float]) -> tuple[LinkHydrodynamics, list[str]]:
    model = link_el.find("hydrodynamic_model")
    if model is None:
        raise InvalidHydrodynamics(f"link '{name}' of the uuv_simulator plugin has no <hydrodynamic_model>",
                                   file=where, element="<hydrodynamic_model>", link=name)
    kind = (model.findtext("type") or "").strip()
    if kind not in TYPES:
        raise InvalidHydrodynamics(f"link '{name}': unknown <type> {kind!r} of <hydrodynamic_model>; known: "
                                   f"{', '.join(TYPES)}", file=where, element="<type>", link=name, value=kind)

    def tag(t: str) -> float:
        for parent in (model, link_el):
            if parent.find(t) is not None:
                return number(parent, t, where, _DEFAULTS[t], name)
        return _DEFAULTS[t]

    found = [t for t in SCALING_TAGS if model.find(t) is not None or link_el.find(t) is not None]
    s = {t: tag(t) for t in SCALING_TAGS}

    def read(t: str, sizes: tuple[int, ...] = (6, 36)) -> np.ndarray:
        el = model.find(t)
        return np.zeros((6, 6)) if el is None else _matrix(numbers(el, where, name), t, where, name, sizes)

    Ma, DLin, DFwd, DNonLin = read("added_mass", (36,)), read("linear_damping"), \
        read("linear_damping_forward_speed"), read("quadratic_damping")
    off_diagonal = DNonLin - np.diag(np.diag(DNonLin))
    if np.any(off_diagonal):
        warnings.warn(f"{label}: link '{name}': uuv_simulator uses only the diagonal of <quadratic_damping>; the "
                      f"off-diagonal values (largest {np.abs(off_diagonal).max():.4g}) are ignored, here too",
                      HydrodynamicsWarning, stacklevel=5)
    DNonLin = np.diag(np.diag(DNonLin))
    mass = mass_of(name)
    if kind != "fossen":
        apply_shape(kind, model, link_el, Ma, DNonLin, rho, mass, where, name)
    I = np.eye(6)
    A_f = s["scaling_added_mass"] * (Ma + s["offset_added_mass"] * I)
    L_f = -s["scaling_damping"] * (DLin + s["offset_linear_damping"] * I)
    S_f = -s["scaling_damping"] * (DFwd + s["offset_lin_forward_speed_damping"] * I)
    Q_f = -s["scaling_damping"] * (np.diag(DNonLin) + s["offset_nonlin_damping"])
    T = np.diag(FOSSEN_FLIP)
    quadratic = np.zeros((6, 6, 6))
    quadratic[range(6), range(6), range(6)] = Q_f
    signed = np.zeros((6, 6, 6))
    signed[:, :, 0] = T @ S_f @ T
    volume = mass / rho if flag(link_el, "neutrally_buoyant", where, name) else number(link_el, "volume", where, 0.0, name)
    volume = max(0.0, s["scaling_volume"] * (volume + s["offset_volume"]))
    cob_el = link_el.find("center_of_buoyancy")
    cob = np.zeros(3) if cob_el is None else numbers(cob_el, where, name)
    if cob.size != 3:
        raise InvalidHydrodynamics(f"<center_of_buoyancy> of link '{name}' needs 3 values, got {cob.size}",
                                   file=where, element="<center_of_buoyancy>", link=name, value=cob.size)
    record = LinkHydrodynamics(name, added_mass=T @ A_f @ T, linear_damping=T @ L_f @ T, quadratic_damping=quadratic,
                               signed_damping=signed, volume=volume, center_of_buoyancy=cob,
                               source=f"{label}, link '{name}' ({kind})")
    return record, found
