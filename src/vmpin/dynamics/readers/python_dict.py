"""Hydrodynamic parameters from a Python dict (``vmpin.load(..., hydrodynamics={...})``).

    {"fluid_density": 1028.0,                 # kg/m^3, optional (sea water)
     "current": [0.2, 0.0, 0.0],              # world frame, m/s, optional
     "frame": "link",                         # or "fossen": values in Fossen's x fwd, y right, z down
     "links": {"base_link": {"added_mass": [...],          # 6 (diagonal), 36 or 6 x 6
                             "linear_damping": [...],      # 6, 36 or 6 x 6
                             "quadratic_damping": [...],   # 6: D_ii += Q_i |nu_i|; 6 x 6: D_ij += Q_ij |nu_j|;
                                                           # 6 x 6 x 6: D_ij += Q_ijk |nu_k|
                             "signed_damping": [...],      # 6 x 6 x 6: D_ij += S_ijk nu_k (rare)
                             "volume": 0.0134,             # m^3, or "neutrally_buoyant": True (V = m / rho)
                             "center_of_buoyancy": [0, 0, 0.01]}}}   # m, link frame

Every value is in vmpin's convention (``parameters.py``): added mass and damping positive,
the force ``-(A nu_dot + C_A nu + D nu)``. With ``"frame": "fossen"`` the matrices are turned by
``T = diag(1, -1, -1, 1, -1, -1)`` and the centre of buoyancy by ``diag(1, -1, -1)``, the way
parameters tabulated in Fossen's body frame (x forward, y right, z down) reach a URDF link.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from ...errors import InvalidHydrodynamics
from ..parameters import FOSSEN_FLIP, SEA_WATER, Hydrodynamics, LinkHydrodynamics
from ..validation import as_array

TOP_KEYS = ("fluid_density", "current", "frame", "links")
LINK_KEYS = ("added_mass", "linear_damping", "quadratic_damping", "signed_damping", "volume", "center_of_buoyancy",
             "neutrally_buoyant")
FRAMES = ("link", "fossen")


def _unknown(keys: object, known: tuple[str, ...], where: str) -> None:
    extra = [k for k in keys if k not in known]
    if extra:
        raise InvalidHydrodynamics(f"{where}: unknown key {extra[0]!r}; known: {', '.join(known)}", value=extra[0])


def _matrix(value: object, what: str, link: str) -> np.ndarray:
    arr = np.asarray(value, dtype=object)
    if arr.size == 6:
        return np.diag(as_array(value, (6,), what, link, "hydrodynamics dict"))
    return as_array(value, (6, 6), what, link, "hydrodynamics dict")


def _quadratic(value: object, link: str) -> np.ndarray:
    size = np.asarray(value, dtype=object).size
    out = np.zeros((6, 6, 6))
    if size == 6:
        out[range(6), range(6), range(6)] = as_array(value, (6,), "quadratic damping", link, "hydrodynamics dict")
    elif size == 36:
        Q = as_array(value, (6, 6), "quadratic damping", link, "hydrodynamics dict")
        for j in range(6):
            out[:, j, j] = Q[:, j]
    else:
        out = as_array(value, (6, 6, 6), "quadratic damping", link, "hydrodynamics dict")
    return out


def from_dict(spec: Mapping[str, Any], mass_of: Callable[[str], float] | None = None) -> Hydrodynamics:
    """A :class:`Hydrodynamics` from ``spec`` (module docstring); ``mass_of(link)`` gives the mass
    for ``neutrally_buoyant``."""
    if not isinstance(spec, Mapping):
        raise InvalidHydrodynamics(f"hydrodynamics must be a dict, got {type(spec).__name__}")
    _unknown(spec, TOP_KEYS, "hydrodynamics dict")
    frame = spec.get("frame", "link")
    if frame not in FRAMES:
        raise InvalidHydrodynamics(f"hydrodynamics dict: frame must be one of {FRAMES}, got {frame!r}", value=frame)
    rho = float(as_array(spec.get("fluid_density", SEA_WATER), (1,), "fluid density", "*", "hydrodynamics dict")[0])
    links = spec.get("links", {})
    if not isinstance(links, Mapping):
        raise InvalidHydrodynamics(f"hydrodynamics dict: links must be a dict of link name -> parameters, got "
                                   f"{type(links).__name__}")
    flip = FOSSEN_FLIP if frame == "fossen" else np.ones(6)
    T = np.diag(flip)
    records = []
    for name, values in links.items():
        if not isinstance(values, Mapping):
            raise InvalidHydrodynamics(f"hydrodynamics dict: link '{name}' needs a dict, got {type(values).__name__}",
                                       link=name)
        _unknown(values, LINK_KEYS, f"hydrodynamics dict, link '{name}'")
        A = _matrix(values.get("added_mass", np.zeros(6)), "added mass", name)
        L = _matrix(values.get("linear_damping", np.zeros(6)), "linear damping", name)
        Q = _quadratic(values.get("quadratic_damping", np.zeros(6)), name)
        S = as_array(values.get("signed_damping", np.zeros((6, 6, 6))), (6, 6, 6), "signed damping", name,
                     "hydrodynamics dict")
        Q = np.einsum("i,ijk,j->ijk", flip, Q, flip)
        S = np.einsum("i,ijk,j,k->ijk", flip, S, flip, flip)
        if values.get("neutrally_buoyant"):
            if "volume" in values:
                raise InvalidHydrodynamics(f"hydrodynamics dict, link '{name}': give volume or neutrally_buoyant, "
                                           "not both", link=name)
            mass = mass_of(name) if mass_of is not None else float("nan")
            if not np.isfinite(mass):
                raise InvalidHydrodynamics(f"hydrodynamics dict, link '{name}': neutrally_buoyant needs the link's "
                                           "mass, which the model does not give", link=name)
            volume = mass / rho
        else:
            volume = values.get("volume", 0.0)
        cob = as_array(values.get("center_of_buoyancy", np.zeros(3)), (3,), "center of buoyancy", name,
                       "hydrodynamics dict") * flip[:3]
        records.append(LinkHydrodynamics(name, added_mass=T @ A @ T, linear_damping=T @ L @ T, quadratic_damping=Q,
                                         signed_damping=S, volume=volume, center_of_buoyancy=cob,
                                         source=f"hydrodynamics dict ({frame} frame), link '{name}'"))
    return Hydrodynamics(records, fluid_density=rho, current=spec.get("current", (0.0, 0.0, 0.0)),
                         sources=[f"hydrodynamics dict ({frame} frame): {', '.join(links) or 'no links'}"])
