"""uuv_simulator's geometric hydrodynamic models: ``<type>`` sphere, cylinder, spheroid, box.

Each sets entries of the Fossen-frame added mass ``Ma`` (positive) and of the diagonal
quadratic damping ``DNonLin`` (negative, uuv_simulator's sign) on top of what the ``fossen``
tags gave, exactly as ``HydrodynamicModel.cc`` (uuv_simulator, commit bfb40cb1) computes them;
what looks wrong there is reproduced and flagged with a :class:`~vmpin.errors.HydrodynamicsWarning`
(``docs/hydrodynamics.md``), because vmpin judges the equations the simulator runs:

- sphere, radius r: ``Ma_ii = 2/3 rho pi r^3`` (i = surge, sway, heave: half the displaced
  mass), drag ``-1/2 rho Cd pi r^2`` with ``Cd = 0.5``;
- cylinder, radius r, length L, axis i | j | k: across the axis ``rho pi r^2 L`` (the
  displaced mass), along it ``rho pi r^2`` (kg/m: no length factor, flagged), rotation across
  it ``rho pi r^2 L^3 / 12``; drag along ``-1/2 Cd_c rho pi r^2``, across ``-1/2 Cd_l rho r L``
  (area r L where the projected area is 2 r L: flagged), ``Cd`` from tables of ``L / 2r``;
- spheroid, radius b, length a: Fossen's prolate-spheroid coefficients written with the
  link's mass (not the displaced fluid's) and a beta_0 whose parenthesis differs from
  Fossen's ``1/e^2 - (1 - e^2)/(2 e^3) ln((1+e)/(1-e))`` (flagged; uuv_simulator calls it
  "still in development"); a negative entry is refused;
- box, length x width x height: uuv_simulator computes a drag ``-1/2 Cd rho (area)`` but writes
  it where nothing reads it (``quadDampCoef`` after ``DNonLin`` was built), so the simulator
  runs with no drag from it: vmpin neither (flagged).

A missing radius or length comes from the link's ``<box>`` (``width`` along x, ``length``
along y, ``height`` along z, as uuv_simulator builds its bounding box), smallest side for a
radius, longest for a length.
"""

from __future__ import annotations

import math
import warnings
import xml.etree.ElementTree as ET

import numpy as np

from ...errors import HydrodynamicsWarning, InvalidHydrodynamics
from .xml_values import number

SHAPES = ("sphere", "cylinder", "spheroid", "box")


def _box(link_el: ET.Element, where: str, link: str) -> np.ndarray | None:
    """uuv_simulator's bounding box extents (x, y, z) from the link's ``<box>``, or None."""
    box = link_el.find("box")
    if box is None:
        return None
    dims = [number(box, tag, where, math.nan, link) for tag in ("width", "length", "height")]
    return None if any(math.isnan(d) for d in dims) else np.array(dims)


def _size(model: ET.Element, link_el: ET.Element, tag: str, pick, where: str, link: str) -> float:
    value = number(model, tag, where, math.nan, link)
    if math.isnan(value):
        box = _box(link_el, where, link)
        if box is None:
            raise InvalidHydrodynamics(f"<type> {model.findtext('type', '').strip()} of link '{link}' needs <{tag}> "
                                       "(or a <box> to take it from)", file=where, element=f"<{tag}>", link=link)
        value = float(pick(box))
    if value <= 0:
        raise InvalidHydrodynamics(f"<{tag}> of link '{link}' must be positive, got {value:g}", file=where,
                                   element=f"<{tag}>", link=link, value=value)
    return value


def _flag(where: str, link: str, message: str) -> None:
    warnings.warn(f"{where}: link '{link}': {message}", HydrodynamicsWarning, stacklevel=5)


def apply_shape(kind: str, model: ET.Element, link_el: ET.Element, Ma: np.ndarray, DNonLin: np.ndarray,
                rho: float, mass: float, where: str, link: str) -> None:
    """Set the entries of ``Ma`` and ``DNonLin`` (Fossen frame, uuv signs) that shape ``kind`` sets."""
    if kind == "sphere":
        r = _size(model, link_el, "radius", np.min, where, link)
        for i in range(3):
            Ma[i, i] = 2.0 / 3.0 * rho * math.pi * r ** 3
            DNonLin[i, i] = -0.5 * rho * 0.5 * math.pi * r ** 2
    elif kind == "cylinder":
        _cylinder(model, link_el, Ma, DNonLin, rho, where, link)
    elif kind == "spheroid":
        _spheroid(model, link_el, Ma, mass, where, link)
    elif kind == "box":
        for tag in ("length", "width", "height"):
            _size(model, link_el, tag, np.max, where, link)
        _flag(where, link, "uuv_simulator's <type>box</type> computes a quadratic drag but never applies it "
              "(HMBox writes quadDampCoef after DNonLin is built); vmpin follows the simulator: no drag from it")


def _cylinder(model: ET.Element, link_el: ET.Element, Ma: np.ndarray, DNonLin: np.ndarray, rho: float,
              where: str, link: str) -> None:
    r = _size(model, link_el, "radius", np.min, where, link)
    L = _size(model, link_el, "length", np.max, where, link)
    axis = (model.findtext("axis") or "").strip()
    if not axis:
        box = _box(link_el, where, link)
        if box is None:
            raise InvalidHydrodynamics(f"<type>cylinder</type> of link '{link}' needs <axis> (i, j or k) or a <box>",
                                       file=where, element="<axis>", link=link)
        axis = "ijk"[int(np.argmax(box))]
    if axis not in ("i", "j", "k"):
        raise InvalidHydrodynamics(f"<axis> of link '{link}' must be i, j or k, got {axis!r}", file=where,
                                   element="<axis>", link=link, value=axis)
    ratio = L / (2.0 * r)
    cd_circ = 0.91 if ratio <= 1 else 0.85 if ratio <= 2 else 0.87 if ratio <= 4 else 0.99
    cd_length = 0.63 if ratio <= 1 else 0.68 if ratio <= 2 else 0.74 if ratio <= 5 else 0.82 if ratio <= 10 else 0.98
    if ratio > 7:
        _flag(where, link, f"length / diameter = {ratio:.3g} > 7: uuv_simulator leaves the axial drag "
              "coefficient unset there; vmpin uses its last table value 0.99")
    along, across = {"i": (0, (1, 2)), "j": (1, (0, 2)), "k": (2, (0, 1))}[axis]
    Ma[along, along] = rho * math.pi * r ** 2
    DNonLin[along, along] = -0.5 * cd_circ * math.pi * r ** 2 * rho
    for i in across:
        Ma[i, i] = rho * math.pi * r ** 2 * L
        Ma[3 + i, 3 + i] = rho * math.pi * r ** 2 * L ** 3 / 12.0
        DNonLin[i, i] = -0.5 * cd_length * r * L * rho
    _flag(where, link, f"uuv_simulator's cylinder gives the axial added mass rho pi r^2 = {Ma[along, along]:.4g} "
          f"(kg/m: its units lack a length; a slender cylinder's is about 0) and the cross-flow drag the area r L "
          f"(the projected area is 2 r L); vmpin uses the simulator's values")


def _spheroid(model: ET.Element, link_el: ET.Element, Ma: np.ndarray, mass: float, where: str, link: str) -> None:
    b = _size(model, link_el, "radius", np.min, where, link)
    a = _size(model, link_el, "length", np.max, where, link)
    if b >= a:
        raise InvalidHydrodynamics(f"<type>spheroid</type> of link '{link}' needs radius < length, got {b:g} >= {a:g}",
                                   file=where, link=link, value=(b, a))
    e = math.sqrt(1.0 - (b / a) ** 2)
    ln = math.log((1.0 + e) / (1.0 - e))
    alpha = 2.0 * (1.0 - e ** 2) / e ** 3 * (0.5 * ln - e)
    beta = 1.0 / e ** 2 - (1.0 - e ** 2 / (2.0 * e ** 3)) * ln               # as uuv_simulator writes it
    beta_fossen = 1.0 / e ** 2 - (1.0 - e ** 2) / (2.0 * e ** 3) * ln
    Ma[0, 0] = mass * alpha / (2.0 - alpha)
    Ma[1, 1] = Ma[2, 2] = mass * beta / (2.0 - beta)
    Ma[3, 3] = 0.0
    minus, plus = b ** 2 - a ** 2, b ** 2 + a ** 2
    Ma[4, 4] = Ma[5, 5] = -0.2 * mass * minus ** 2 * (alpha - beta) / (2.0 * minus - plus * (alpha - beta))
    _flag(where, link, f"uuv_simulator's spheroid uses the link's mass {mass:.4g} kg (Fossen: the displaced fluid's) "
          f"and beta_0 = {beta:.4g} (Fossen's formula gives {beta_fossen:.4g}); vmpin uses the simulator's values")
    bad = [i for i in range(6) if Ma[i, i] < 0]
    if bad:
        raise InvalidHydrodynamics(f"uuv_simulator's spheroid formulas give link '{link}' the negative added mass "
                                   f"Ma[{bad[0]},{bad[0]}] = {Ma[bad[0], bad[0]]:.4g} (beta_0 = {beta:.4g}; Fossen's "
                                   f"formula gives {beta_fossen:.4g})", file=where, link=link,
                                   value=float(Ma[bad[0], bad[0]]))
