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

from collections.abc import Iterable, Mapping

from .scratch import scratch_folder
from ..errors import InvalidModel, ModelNotFound
from .validate.limits import MAX_FILE_BYTES
from .sdf_files import to_urdf
from .xacro_files import expand, needs_xacro, unexpanded_expression_line

#: Bundled models live in the package's ``urdf/`` folder (``VMPIN_MODELS`` overrides).
BUNDLED_DIR = Path(os.environ.get("VMPIN_MODELS", Path(__file__).resolve().parent.parent / "urdf"))
_MODEL_SUFFIXES = {".urdf": "urdf", ".xml": "mjcf", ".mjcf": "mjcf", ".xacro": "xacro", ".sdf": "sdf"}


@dataclass(frozen=True)
class ModelSource:
    """A resolved model: what to parse and how."""

    name: str
    path: Path
    format: str                                   #: "urdf" or "mjcf" (a xacro file is expanded to "urdf")
    origin: str                                   #: "file", "bundled" or "example-robot-data"
    package_dirs: tuple[str, ...] = field(default=())
    srdf: Path | None = None                      #: for rotor inertias (armature)
    rotor_parameters: bool = False
    loader: str | None = None                     #: example-robot-data loader class to run (its __init__)
    notes: tuple[str, ...] = ()                   #: what the name resolved to, when it needs saying
    given: Path | None = None                     #: the user's file when ``path`` was made from it (xacro)

    @property
    def label(self) -> str:
        return f"{self.origin}:{self.name}" if self.origin != "file" else str(self.given or self.path)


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


def resolve(source: str | os.PathLike, package_dirs: Iterable[str | os.PathLike] = (),
            xacro_args: Mapping[str, str] | None = None) -> ModelSource:
    """Find ``source``: an existing file first, then a bundled name, then example-robot-data.
    ``package_dirs`` are where ``package://pkg/`` and xacro's ``$(find pkg)`` look first (a
    package directory, or one holding packages); ``xacro_args`` the ``<xacro:arg>`` values."""
    text = os.fspath(source)
    path = Path(text).expanduser()
    if path.is_file():
        return _from_file(path.resolve(), tuple(str(Path(d).expanduser().resolve()) for d in package_dirs),
                          xacro_args)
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


def _from_file(path: Path, package_dirs: tuple[str, ...], xacro_args: Mapping[str, str] | None) -> ModelSource:
    """A file, expanded by xacro when it is a xacro file (``xacro_files.py``)."""
    fmt = _format_of(path)
    # Pinocchio resolves package://pkg/ as <dir>/pkg/: a package directory's parent is such a dir
    dirs = (str(path.parent),) + tuple(dict.fromkeys(d for p in package_dirs for d in (p, str(Path(p).parent))))
    with path.open("rb") as fh:
        data = fh.read(MAX_FILE_BYTES)
    if fmt == "xacro" or (fmt == "urdf" and needs_xacro(data)):
        expanded, warned = expand(path, package_dirs, xacro_args)
        args = f" with {', '.join(f'{k}:={v}' for k, v in xacro_args.items())}" if xacro_args else ""
        note = f"expanded by xacro{args}" + ("" if fmt == "xacro" else " (this .urdf file is xacro)")
        return ModelSource(path.name.removesuffix(".xacro").removesuffix(".urdf"), expanded, "urdf", "file",
                           package_dirs=dirs, notes=(note, *warned), given=path)
    if fmt == "sdf":
        urdf, notes = to_urdf(path, package_dirs)
        return ModelSource(path.parent.name if path.name == "model.sdf" else path.stem, urdf, "urdf", "file",
                           package_dirs=dirs, given=path,
                           notes=(f"SDF read into a URDF (sdf_files.py): {urdf.name}", *notes))
    cleaned, quirks = _without_quirks(data)
    if quirks:
        copy = scratch_folder("vmpin-urdf-") / path.name
        copy.write_bytes(cleaned)
        return ModelSource(path.stem, copy, fmt, "file", package_dirs=dirs, given=path,
                           notes=(f"read without {' and '.join(quirks)}, as pybullet and ROS read it",))
    line = unexpanded_expression_line(data) if fmt == "urdf" else None
    if line is not None:
        raise InvalidModel(f"this file needs xacro: an unexpanded xacro expression ${{...}} at line {line} (run xacro, "
                           "or load the .xacro file it came from)", file=str(path))
    return ModelSource(path.stem, path, fmt, "file", package_dirs=dirs)


def _without_quirks(data: bytes) -> tuple[bytes, list[str]]:
    """A file's bytes without what pybullet-era files carry around the XML: NUL bytes after the
    root's end tag, blank lines before ``<?xml``; and what was removed."""
    quirks, text = [], data
    stripped = text.rstrip(b"\0")
    if len(stripped) < len(text) and b"\0" not in stripped:
        quirks.append(f"the {len(text) - len(stripped)} NUL byte(s) after the end")
        text = stripped
    if text[:1].isspace() and text.lstrip().startswith(b"<?xml"):
        quirks.append("the blank lines before <?xml")
        text = text.lstrip()
    return text, quirks


def _format_of(path: Path) -> str:
    """``.urdf`` and ``.mjcf`` by suffix; ``.xml`` and anything else by the root element."""
    fmt = _MODEL_SUFFIXES.get(path.suffix.lower())
    if fmt is None or path.suffix.lower() == ".xml":
        with path.open("rb") as fh:
            head = fh.read(4096)
        fmt = "sdf" if b"<sdf" in head else "urdf" if b"<robot" in head and b"<mujoco" not in head else "mjcf"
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
