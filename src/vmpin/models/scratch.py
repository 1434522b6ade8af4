"""Folders for the files vmpin writes while it loads a model (an SDF or xacro file read into a
URDF, a URDF with its quirks mended), removed when the process ends.

The written URDF stays on disk while the process runs: Pinocchio reads it, and the robot's
geometry is loaded from it later, on first use (``Robot.visual_model``).
"""

from __future__ import annotations

import atexit
import shutil
import tempfile
from pathlib import Path

_FOLDERS: list[Path] = []


def scratch_folder(prefix: str) -> Path:
    """A new temporary folder, removed at the end of the process."""
    folder = Path(tempfile.mkdtemp(prefix=prefix))
    if not _FOLDERS:
        atexit.register(_remove_all)
    _FOLDERS.append(folder)
    return folder


def _remove_all() -> None:
    for folder in _FOLDERS:
        shutil.rmtree(folder, ignore_errors=True)
