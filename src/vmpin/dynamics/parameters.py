"""Hydrodynamic parameters in ONE internal convention, whatever format they were read from.

The convention (``docs/hydrodynamics.md``):

- each record belongs to a URDF link and is expressed in that link's frame (Pinocchio's
  body frame of it; origin at the link origin, the Fossen "CO"), twists ``[linear; angular]``;
- every matrix is given as the physics has it, positive: the equations are
  ``M v_dot + C v + D(v_r) v_r + g(q) = tau`` with the fluid's forces on the left, so
  ``added_mass`` is the (symmetric, positive semidefinite) ``A`` of the fluid's kinetic energy
  ``1/2 nu_r^T A nu_r``, and ``D(nu) nu`` with positive damping takes power out;
- ``D(nu) = linear_damping + sum_k quadratic_damping[:, :, k] |nu_k| + sum_k signed_damping[:, :, k] nu_k``
  (uuv_simulator's diagonal quadratic damping is ``quadratic_damping[i, i, i]``; its forward-speed
  term is ``signed_damping[:, :, 0]``; gz-sim's ``xVabsR`` is ``quadratic_damping[0, 1, 5]``);
- ``volume`` (m^3) displaced, ``center_of_buoyancy`` (m) in the link frame; the buoyancy
  ``-rho V g`` (``g`` the model's gravity vector) acts there;
- the fluid density ``rho`` and a constant, irrotational ``current`` (a world-frame velocity,
  m/s) belong to the whole robot (:class:`Hydrodynamics`).

The readers (``readers/uuv_simulator.py``, ``readers/gz_sim.py``, ``readers/python_dict.py``) convert each format's signs and frames into
this once; :class:`LinkHydrodynamics` checks every record it is given (``validation.py``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from ..errors import InvalidHydrodynamics
from .validation import as_array, check_damping, checked_added_mass, damping_at, structurally_dissipative

#: uuv_simulator's (and Fossen's) body frame is x forward, y right, z down; URDF links are x
#: forward, y left, z up: a 6-vector maps by this diagonal, a 6 x 6 matrix ``X`` as ``T X T``.
FOSSEN_FLIP = np.array([1.0, -1.0, -1.0, 1.0, -1.0, -1.0])
#: Fluid density when a source gives none (sea water, uuv_simulator's default).
SEA_WATER = 1028.0


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=float)
    a.flags.writeable = False
    return a


@dataclass(frozen=True, eq=False)
class LinkHydrodynamics:
    """The hydrodynamic parameters of one link, in the internal convention (module docstring)."""

    link: str
    added_mass: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))
    linear_damping: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))
    quadratic_damping: np.ndarray = field(default_factory=lambda: np.zeros((6, 6, 6)))
    signed_damping: np.ndarray = field(default_factory=lambda: np.zeros((6, 6, 6)))
    volume: float = 0.0
    center_of_buoyancy: np.ndarray = field(default_factory=lambda: np.zeros(3))
    source: str = ""

    def __post_init__(self) -> None:
        where, link = self.source, self.link
        A = checked_added_mass(as_array(self.added_mass, (6, 6), "added mass", link, where), link, where)
        L = as_array(self.linear_damping, (6, 6), "linear damping", link, where)
        Q = as_array(self.quadratic_damping, (6, 6, 6), "quadratic damping", link, where)
        S = as_array(self.signed_damping, (6, 6, 6), "signed damping", link, where)
        volume = float(as_array(self.volume, (1,), "volume", link, where)[0])
        if volume < 0:
            raise InvalidHydrodynamics(f"volume of link '{link}' is negative: {volume:g} m^3", file=where or None,
                                       link=link, value=volume)
        cob = as_array(self.center_of_buoyancy, (3,), "center of buoyancy", link, where)
        check_damping(L, Q, S, link, where)
        for name, value in (("added_mass", A), ("linear_damping", L), ("quadratic_damping", Q),
                            ("signed_damping", S), ("center_of_buoyancy", cob)):
            object.__setattr__(self, name, _frozen(value))
        object.__setattr__(self, "volume", volume)

    def __repr__(self) -> str:
        return (f"<LinkHydrodynamics '{self.link}': added mass diag {np.round(np.diag(self.added_mass), 4).tolist()}, "
                f"V = {self.volume:.6g} m^3, CoB {np.round(self.center_of_buoyancy, 4).tolist()}>")

    def replace(self, **changes: Any) -> LinkHydrodynamics:
        """A checked copy with some fields changed."""
        return dataclasses.replace(self, **changes)

    def damping(self, nu: np.ndarray) -> np.ndarray:
        """``D(nu)`` (6 x 6) at the link's twist relative to the fluid, link frame."""
        return damping_at(self.linear_damping, self.quadratic_damping, self.signed_damping, np.asarray(nu, float))

    @property
    def has_added_mass(self) -> bool:
        return bool(np.any(self.added_mass))

    @property
    def has_damping(self) -> bool:
        return bool(np.any(self.linear_damping) or np.any(self.quadratic_damping) or np.any(self.signed_damping))

    @property
    def structurally_dissipative(self) -> bool:
        """Every damping term dissipates on its own (so ``D`` does at every twist)."""
        return structurally_dissipative(self.linear_damping, self.quadratic_damping, self.signed_damping)

    def terms(self) -> list[str]:
        """The terms this record carries, for reports."""
        out = []
        if self.has_added_mass:
            out.append("added mass")
        if np.any(self.linear_damping):
            out.append("linear damping")
        if np.any(self.quadratic_damping):
            out.append("quadratic damping")
        if np.any(self.signed_damping):
            out.append("signed damping")
        if self.volume > 0:
            out.append("buoyancy")
        return out

    def to_dict(self) -> dict[str, Any]:
        """The record as plain lists (``readers/python_dict.py`` reads it back)."""
        return {"added_mass": self.added_mass.tolist(), "linear_damping": self.linear_damping.tolist(),
                "quadratic_damping": self.quadratic_damping.tolist(), "signed_damping": self.signed_damping.tolist(),
                "volume": self.volume, "center_of_buoyancy": self.center_of_buoyancy.tolist()}


class Hydrodynamics:
    """Per-link records, the fluid density and the current of one robot (``robot.hydrodynamics``).

    Edit it through :meth:`set_link` / :meth:`update`, :attr:`fluid_density` and
    :attr:`current`; each edit is checked and bumps :attr:`revision`, which tells the
    formulations to rebuild their per-joint arrays. ``sources`` says what was read, from where.
    """

    def __init__(self, links: Mapping[str, LinkHydrodynamics] | Iterable[LinkHydrodynamics] = (), *,
                 fluid_density: float = SEA_WATER, current: object = (0.0, 0.0, 0.0),
                 sources: Iterable[str] = ()) -> None:
        records = list(links.values()) if isinstance(links, Mapping) else list(links)
        self._links: dict[str, LinkHydrodynamics] = {}
        for record in records:
            if not isinstance(record, LinkHydrodynamics):
                raise InvalidHydrodynamics(f"expected LinkHydrodynamics records, got {type(record).__name__}")
            if record.link in self._links:
                raise InvalidHydrodynamics(f"link '{record.link}' has hydrodynamic parameters twice",
                                           link=record.link)
            self._links[record.link] = record
        self.sources = list(sources)
        self.revision = 0
        self.fluid_density = fluid_density
        self.current = current

    # --- the robot-wide values ----------------------------------------------------------
    @property
    def fluid_density(self) -> float:
        """``rho`` (kg/m^3) of the buoyancy ``rho g V``."""
        return self._rho

    @fluid_density.setter
    def fluid_density(self, value: float) -> None:
        rho = float(as_array(value, (1,), "fluid density", "*", "")[0])
        if rho <= 0:
            raise InvalidHydrodynamics(f"fluid density must be positive, got {rho:g} kg/m^3", value=rho)
        self._rho = rho
        self.revision += 1

    @property
    def current(self) -> np.ndarray:
        """The constant, irrotational current: a world-frame velocity (m/s)."""
        return self._current

    @current.setter
    def current(self, value: object) -> None:
        self._current = _frozen(as_array(value, (3,), "current", "*", ""))
        self.revision += 1

    # --- the records ----------------------------------------------------------------------
    @property
    def links(self) -> Mapping[str, LinkHydrodynamics]:
        """Link name -> record (read-only; edit with :meth:`set_link` or :meth:`update`)."""
        return MappingProxyType(self._links)

    def __getitem__(self, link: str) -> LinkHydrodynamics:
        try:
            return self._links[link]
        except KeyError:
            raise InvalidHydrodynamics(f"no hydrodynamic parameters for link '{link}'; links with some: "
                                       f"{', '.join(self._links) or 'none'}", link=link) from None

    def __contains__(self, link: object) -> bool:
        return link in self._links

    def __iter__(self) -> Iterator[str]:
        return iter(self._links)

    def __len__(self) -> int:
        return len(self._links)

    def set_link(self, record: LinkHydrodynamics) -> None:
        """Add or replace the record of ``record.link``."""
        if not isinstance(record, LinkHydrodynamics):
            raise InvalidHydrodynamics(f"expected a LinkHydrodynamics record, got {type(record).__name__}")
        self._links[record.link] = record
        self.revision += 1

    def update(self, link: str, **changes: Any) -> LinkHydrodynamics:
        """Change some fields of ``link``'s record (a new one when it has none); returns it."""
        record = self._links.get(link) or LinkHydrodynamics(link, source="edited")
        new = record.replace(**changes)
        self.set_link(new)
        return new

    def remove(self, link: str) -> None:
        self[link]
        del self._links[link]
        self.revision += 1

    # --- reports ----------------------------------------------------------------------------
    @property
    def has_added_mass(self) -> bool:
        return any(r.has_added_mass for r in self._links.values())

    def describe(self) -> dict[str, Any]:
        """What was read, for reports: the sources and the terms of each link."""
        return {"sources": list(self.sources), "fluid_density": self.fluid_density, "current": self.current.tolist(),
                "links": {name: r.terms() for name, r in self._links.items()}}

    def summary(self) -> str:
        """One line: the links and their terms, the density and the current."""
        parts = [f"{name} ({', '.join(r.terms()) or 'nothing'})" for name, r in self._links.items()]
        current = "" if not np.any(self.current) else f", current {self.current.tolist()} m/s"
        return f"hydrodynamics of {len(parts)} links: {'; '.join(parts)}; rho = {self.fluid_density:g} kg/m^3{current}"

    def __repr__(self) -> str:
        return f"<Hydrodynamics: {self.summary()}>"

    def copy(self) -> Hydrodynamics:
        return Hydrodynamics(self._links, fluid_density=self.fluid_density, current=self.current,
                             sources=self.sources)
