"""Where a model comes from: a file, a bundled model, or an example-robot-data name.

:func:`resolve` turns the user's ``source`` string into a :class:`ModelSource`
(file path, format, package directories for meshes, SRDF for rotor inertias)
without parsing the model itself.

An example-robot-data name means the robot its loader builds: a loader whose ``__init__``
changes the model after parsing (``talos_legs`` keeps only the legs of the talos URDF)
is named in ``loader`` for :mod:`vmpin.models.loading` to run, and a name that
``example_robot_data.ROBOTS`` maps to another robot's loader (``ur3`` to the UR5's) is
resolved to the loader of the robot named (:data:`ERD_NAME_FIXES`), with a note.
"""

from __future__ import annotations

import difflib
import os
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import InvalidModel, ModelNotFound

#: Bundled models live in the package's ``urdf/`` folder (``VMPIN_MODELS`` overrides).
BUNDLED_DIR = Path(os.environ.get("VMPIN_MODELS", Path(__file__).resolve().parent.parent / "urdf"))
_MODEL_SUFFIXES = {".urdf": "urdf", ".xml": "mjcf", ".mjcf": "mjcf"}


@dataclass(frozen=True)
class ModelSource:
    """A resolved model: what to parse and how."""

    name: str
    path: Path
    format: str                                   #: "urdf" or "mjcf"
    origin: str                                   #: "file", "bundled" or "example-robot-data"
    package_dirs: tuple[str, ...] = field(default=())
    srdf: Path | None = None                      #: for rotor inertias (armature)
    rotor_parameters: bool = False
    loader: str | None = None                     #: example-robot-data loader class to run (its __init__)
    notes: tuple[str, ...] = ()                   #: what the name resolved to, when it needs saying

    @property
    def label(self) -> str:
        return f"{self.origin}:{self.name}" if self.origin != "file" else str(self.path)


def bundled_models() -> dict[str, Path]:
    """Bundled model names -> files."""
    if not BUNDLED_DIR.is_dir():
        return {}
    return {p.stem: p for p in sorted(BUNDLED_DIR.iterdir()) if p.suffix in _MODEL_SUFFIXES}


def example_robot_data_models() -> dict[str, type]:
    """example-robot-data names whose loader describes a URDF (SDF loaders are left out)."""
    import example_robot_data

    return {name: loader for name, loader in example_robot_data.ROBOTS.items()
            if getattr(loader, "urdf_filename", "")}


def resolve(source: str | os.PathLike) -> ModelSource:
    """Find ``source``: an existing file first, then a bundled name, then example-robot-data."""
    text = os.fspath(source)
    path = Path(text).expanduser()
    if path.is_file():
        return ModelSource(path.stem, path.resolve(), _format_of(path), "file",
                           package_dirs=(str(path.resolve().parent),))
    bundled = bundled_models()
    if text in bundled:
        p = bundled[text]
        return ModelSource(text, p, _format_of(p), "bundled", package_dirs=(str(p.parent),))
    erd = example_robot_data_models()
    if text in erd:
        return _from_example_robot_data(text, erd[text])
    if path.is_dir():
        inside = sorted(p.name for p in path.iterdir() if p.suffix.lower() in _MODEL_SUFFIXES)[:5]
        hint = f" (it holds {', '.join(inside)})" if inside else ""
        raise InvalidModel(f"is a directory, not a model file{hint}: give a URDF or MJCF file", file=text)
    if path.suffix in _MODEL_SUFFIXES or os.sep in text:
        raise ModelNotFound(f"{text}: no such file")
    names = sorted(bundled) + sorted(erd)
    close = difflib.get_close_matches(text, names, n=3)
    hint = f"did you mean {', '.join(close)}? " if close else ""
    raise ModelNotFound(f"'{text}' is not a file, a bundled model or an example-robot-data robot; "
                        f"{hint}`vmpin models` lists the {len(names)} known names")


def _format_of(path: Path) -> str:
    """``.urdf`` and ``.mjcf`` by suffix; ``.xml`` and anything else by the root element."""
    fmt = _MODEL_SUFFIXES.get(path.suffix.lower())
    if fmt is None or path.suffix.lower() == ".xml":
        with path.open("rb") as fh:
            head = fh.read(4096)
        fmt = "urdf" if b"<robot" in head and b"<mujoco" not in head else "mjcf"
    return fmt


#: example-robot-data names that ``ROBOTS`` maps to another robot's loader -> the loader of the
#: robot the name says (example-robot-data 4.x maps "ur3" to UR5Loader, ur5_robot.urdf).
ERD_NAME_FIXES = {"ur3": "UR3Loader"}


def overrides_init(loader: type) -> bool:
    """Whether an example-robot-data loader changes the model in its own ``__init__``."""
    from example_robot_data.utils import RobotLoader

    return any("__init__" in vars(cls) for cls in loader.__mro__ if issubclass(cls, RobotLoader)
               and cls is not RobotLoader)


def _from_example_robot_data(name: str, loader: type) -> ModelSource:
    from example_robot_data import getModelPath, robots_loader

    notes = []
    wanted = ERD_NAME_FIXES.get(name)
    if wanted and loader.__name__ != wanted and hasattr(robots_loader, wanted):
        fixed = getattr(robots_loader, wanted)
        notes.append(f"example-robot-data maps '{name}' to {loader.__name__} ({loader.urdf_filename}); "
                     f"vmpin loads {wanted} ({fixed.urdf_filename}), the robot the name says")
        loader = fixed
    upstream = overrides_init(loader)
    if upstream:
        notes.append(f"built by example-robot-data's {loader.__name__}, whose __init__ changes the model "
                     f"parsed from {loader.urdf_filename}")
    rel = os.path.join(loader.path, loader.urdf_subpath, loader.urdf_filename)
    root = Path(getModelPath(rel))
    srdf = None
    if loader.srdf_filename:
        candidate = root / loader.path / loader.srdf_subpath / loader.srdf_filename
        srdf = candidate if candidate.is_file() else None
    return ModelSource(name, (root / rel).resolve(), "urdf", "example-robot-data",
                       package_dirs=(str((root / ".." / "..").resolve()), str(root)),
                       srdf=srdf, rotor_parameters=bool(loader.has_rotor_parameters),
                       loader=loader.__name__ if upstream else None, notes=tuple(notes))
