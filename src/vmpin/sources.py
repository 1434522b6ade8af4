"""Where a model comes from: a file, a bundled model, or an example-robot-data name.

:func:`resolve` turns the user's ``source`` string into a :class:`ModelSource`
(file path, format, package directories for meshes, SRDF for rotor inertias)
without parsing the model itself.
"""

from __future__ import annotations

import difflib
import os
from dataclasses import dataclass, field
from pathlib import Path

from .errors import ModelNotFound

#: Bundled models live in the package's ``urdf/`` folder (``VMPIN_MODELS`` overrides).
BUNDLED_DIR = Path(os.environ.get("VMPIN_MODELS", Path(__file__).resolve().parent / "urdf"))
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


def _from_example_robot_data(name: str, loader: type) -> ModelSource:
    from example_robot_data import getModelPath

    rel = os.path.join(loader.path, loader.urdf_subpath, loader.urdf_filename)
    root = Path(getModelPath(rel))
    srdf = None
    if loader.srdf_filename:
        candidate = root / loader.path / loader.srdf_subpath / loader.srdf_filename
        srdf = candidate if candidate.is_file() else None
    return ModelSource(name, (root / rel).resolve(), "urdf", "example-robot-data",
                       package_dirs=(str((root / ".." / "..").resolve()), str(root)),
                       srdf=srdf, rotor_parameters=bool(loader.has_rotor_parameters))
