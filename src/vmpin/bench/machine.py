"""What the figures were measured on: CPU, cores, versions, the commit, the route, the load."""

from __future__ import annotations

import os
import platform
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin


def machine() -> dict[str, Any]:
    """What the figures were measured on."""
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=Path(__file__).resolve().parent,
                                capture_output=True, text=True, timeout=5).stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        commit = "unknown"
    from .. import __version__, kernels

    try:
        import numba
        numba_version = numba.__version__ if kernels.ENABLED else None
    except ImportError:
        numba_version = None
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(), "pin": pin.__version__,
            "numpy": np.__version__, "vmpin": __version__, "vmpin_commit": commit,
            "backend": kernels.backend(), "numba": numba_version,
            "load_average": [round(x, 2) for x in os.getloadavg()] if hasattr(os, "getloadavg") else None}
