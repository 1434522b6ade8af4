"""Finding the mesh files a model names (``package://``, ``file://``, relative).

A missing mesh only warns: the dynamics load without it.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path


def default_package_dirs() -> list[Path]:
    """Folders that hold ``package://`` packages: ROS_PACKAGE_PATH and example-robot-data."""
    dirs = [Path(p) for p in os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep) if p]
    try:
        from example_robot_data import robots_loader
        model_dir = Path(robots_loader.EXAMPLE_ROBOT_DATA_MODEL_DIR)
        dirs.append(model_dir.parent.parent)  # share/, holding example-robot-data/robots
    except (ImportError, AttributeError):
        pass
    return dirs


def _resolve_mesh(filename: str, folder: Path, package_dirs: Sequence[Path]) -> Path | None:
    """The existing file a mesh URI names, or None."""
    if filename.startswith("package://"):
        rest = filename[len("package://"):].lstrip("/")
        package, _, relative = rest.partition("/")
        candidates = [d / rest for d in package_dirs]
        # a package folder among the URDF's ancestors (robot_description/urdf/x.urdf)
        candidates += [a / relative for a in (folder, *folder.parents) if a.name == package]
        candidates += [a / rest for a in folder.parents]
    elif filename.startswith("file://"):
        candidates = [Path(filename[len("file://"):])]
    elif "://" in filename:
        return None
    else:
        candidates = [folder / filename]
    return next((c for c in candidates if c.is_file()), None)
