"""The registry of hydrodynamic formats: what ``vmpin.load(..., hydrodynamics=...)`` reads.

Two kinds of format, each declared by the one module that reads it (found here by scanning
this package, so a new format is one new file):

- a **plugin format** (``PLUGIN_FORMAT = PluginFormat(...)``): simulator plugin blocks that carry
  a vehicle's fluid parameters (uuv_simulator's underwater-object plugin, gz-sim's
  Hydrodynamics and Buoyancy systems). Its ``read`` gets the plugins that match it and the
  :class:`ModelFacts` of the file they sit in, and returns what it :class:`Found`;
- a **thruster format** (``THRUSTER_FORMAT = ThrusterFormat(...)``): a simulator's thruster
  plugin (uuv_simulator's, gz-sim's Thruster system), read into a
  :class:`~vmpin.dynamics.thrusters.ThrusterSpec`;
- a **model-file format** (``MODEL_FILE_FORMAT = ModelFileFormat(...)``): how to find those
  plugins in one kind of model file (a URDF's ``<gazebo>`` blocks), and the facts (link masses
  as Gazebo lumps them, collision volumes, joint axes) the plugin formats need.

:func:`read_plugins` merges what the plugin formats found into one
:class:`~vmpin.dynamics.parameters.Hydrodynamics`: a link given parameters twice, or two
different fluid densities or currents, is an :class:`~vmpin.errors.InvalidHydrodynamics`.
"""

from __future__ import annotations

import importlib
import pkgutil
import xml.etree.ElementTree as ET
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

import numpy as np
import pinocchio as pin

from ...errors import InvalidHydrodynamics, InvalidOption
from ..parameters import SEA_WATER, Hydrodynamics, LinkHydrodynamics
from ..thrusters import ThrusterSpec
from .lumped_masses import link_masses
from .python_dict import from_dict
from .thruster_dict import from_dicts


@dataclass(frozen=True)
class CollisionShape:
    """One collision shape of a link: its volume (None when vmpin cannot measure it, a mesh)
    and its centre in the link frame."""

    volume: float | None
    centre: np.ndarray


@dataclass(frozen=True)
class ModelFacts:
    """What a plugin reader may ask of the model file its plugins sit in."""

    #: The file, for messages.
    where: str
    #: A link's mass as the simulator gives it (NaN when unknown).
    mass_of: Callable[[str], float]
    #: Each link's collision shapes (computed on demand: only buoyancy needs them).
    collisions: Callable[[], dict[str, list[CollisionShape]]]


@dataclass
class Found:
    """What one plugin format read from its plugins."""

    records: list[LinkHydrodynamics] = field(default_factory=list)
    #: ``(label, density)`` per plugin that states one.
    densities: list[tuple[str, float]] = field(default_factory=list)
    #: ``(label, current)`` per plugin that states one (world frame, m/s).
    currents: list[tuple[str, np.ndarray]] = field(default_factory=list)
    #: One line per plugin, for :attr:`Hydrodynamics.sources`.
    sources: list[str] = field(default_factory=list)
    #: Links the simulator looks up by their own name (a link merged through a fixed joint is
    #: not found by it: the model-file reader warns).
    looked_up_by_name: list[str] = field(default_factory=list)


@dataclass(frozen=True)
class PluginFormat:
    """A simulator's plugin blocks: which ``<plugin>`` elements are its, and their reader."""

    name: str
    matches: Callable[[ET.Element], bool]
    read: Callable[[list[ET.Element], ModelFacts], Found]


@dataclass(frozen=True)
class ThrusterFormat:
    """A simulator's thruster plugin: which ``<plugin>`` elements are its, and their reader."""

    name: str
    matches: Callable[[ET.Element], bool]
    read: Callable[[ET.Element, str], ThrusterSpec]


@dataclass(frozen=True)
class ModelFileFormat:
    """A model file kind (``vmpin.load``'s format name) and its readers of the plugins in it:
    ``read`` the hydrodynamics; ``thrusters`` (optional) the thruster specs and the axes of the
    file's joints (in their own frames; a thruster joint's axis is lost once it is locked)."""

    name: str
    read: Callable[[Path, pin.Model], Hydrodynamics | None]
    thrusters: Callable[[Path], tuple[list[ThrusterSpec], dict[str, tuple[np.ndarray, str]]]] | None = None


@cache
def _declared() -> tuple[tuple[PluginFormat, ...], dict[str, ModelFileFormat], tuple[ThrusterFormat, ...]]:
    plugins, files, thrusters = [], {}, []
    for info in sorted(pkgutil.iter_modules(_package_path()), key=lambda m: m.name):
        module = importlib.import_module(f"{__package__}.{info.name}")
        if isinstance(getattr(module, "PLUGIN_FORMAT", None), PluginFormat):
            plugins.append(module.PLUGIN_FORMAT)
        if isinstance(getattr(module, "MODEL_FILE_FORMAT", None), ModelFileFormat):
            files[module.MODEL_FILE_FORMAT.name] = module.MODEL_FILE_FORMAT
        if isinstance(getattr(module, "THRUSTER_FORMAT", None), ThrusterFormat):
            thrusters.append(module.THRUSTER_FORMAT)
    return tuple(plugins), files, tuple(thrusters)


def _package_path() -> list[str]:
    return [str(Path(__file__).parent)]


def plugin_formats() -> tuple[PluginFormat, ...]:
    """Every plugin format this package declares, by module name."""
    return _declared()[0]


def model_file_formats() -> dict[str, ModelFileFormat]:
    """Every model-file format this package declares, by format name."""
    return _declared()[1]


def thruster_formats() -> tuple[ThrusterFormat, ...]:
    """Every thruster format this package declares, by module name."""
    return _declared()[2]


def read_thruster_plugins(plugins: list[ET.Element], where: str) -> list[ThrusterSpec]:
    """The thruster specs of the ``plugins`` that a thruster format claims, in file order."""
    out = []
    for plugin in plugins:
        fmt = next((f for f in thruster_formats() if f.matches(plugin)), None)
        if fmt is not None:
            out.append(fmt.read(plugin, where))
    return out


def read_plugins(plugins: list[ET.Element], facts: ModelFacts) -> tuple[Hydrodynamics, Found] | None:
    """The merged parameters of the ``plugins`` (None when no format claims any), and
    everything the formats found (for the model-file reader's own warnings)."""
    everything = Found()
    records: dict[str, LinkHydrodynamics] = {}
    claimed = False
    for fmt in plugin_formats():
        mine = [p for p in plugins if fmt.matches(p)]
        if not mine:
            continue
        claimed = True
        found = fmt.read(mine, facts)
        for record in found.records:
            if record.link in records:
                raise InvalidHydrodynamics(f"link '{record.link}' has hydrodynamic parameters in two plugins (they "
                                           "would count twice)", file=facts.where, link=record.link)
            records[record.link] = record
        everything.records += found.records
        everything.densities += found.densities
        everything.currents += found.currents
        everything.sources += found.sources
        everything.looked_up_by_name += found.looked_up_by_name
    if not claimed:
        return None
    rho = _agreed(everything.densities, "fluid densities", facts.where) if everything.densities else SEA_WATER
    current = _agreed(everything.currents, "currents", facts.where) if everything.currents else np.zeros(3)
    return Hydrodynamics(records, fluid_density=rho, current=current, sources=everything.sources), everything


def _agreed(values: list[tuple[str, object]], what: str, where: str):
    first = np.asarray(values[0][1], dtype=float)
    for label, value in values[1:]:
        if not np.array_equal(np.asarray(value, dtype=float), first):
            raise InvalidHydrodynamics(f"the plugins give different {what}: {values[0][0]} {first.tolist()} and "
                                       f"{label} {np.asarray(value).tolist()}", file=where)
    return first if first.ndim else float(first)


def read(option: object, path: Path, fmt: str, model: pin.Model) -> Hydrodynamics | None:
    """``True``: the file's own parameters (the plugin blocks of its format), None when it has
    none or its format carries none; ``False``/None: none; a dict (``python_dict.py``) or a
    :class:`Hydrodynamics`: those, whatever the file says."""
    if option is True:
        file_format = model_file_formats().get(fmt)
        return file_format.read(path, model) if file_format is not None else None
    if option is False or option is None:
        return None
    if isinstance(option, Hydrodynamics):
        return option.copy()
    if isinstance(option, Mapping):
        return from_dict(option, link_masses(model))
    raise InvalidOption(f"hydrodynamics must be True, False, a dict or a vmpin.dynamics.Hydrodynamics, got "
                        f"{type(option).__name__}")


def read_thrusters(option: object, path: Path, fmt: str) -> tuple[list[ThrusterSpec], dict[str, tuple[np.ndarray, str]]]:
    """``True``: the file's own thruster plugins (none when its format has no thrusters);
    ``False``/None: none; a list of dicts (``thruster_dict.py``): those. Returns the specs and
    the axis and parent link of each of the file's moving joints."""
    file_format = model_file_formats().get(fmt)
    found = file_format.thrusters(path) if file_format is not None and file_format.thrusters is not None \
        else ([], {})
    if option is True:
        return found
    if option is False or option is None:
        return [], {}
    if isinstance(option, (list, tuple)):
        return from_dicts(option), found[1]
    raise InvalidOption(f"thrusters must be True, False or a list of dicts, got {type(option).__name__}",
                        option="thrusters")
