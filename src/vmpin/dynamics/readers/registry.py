"""What ``vmpin.load(..., hydrodynamics=...)`` means: the one call ``loading.py`` makes."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import pinocchio as pin

from ...errors import VmpinError
from .python_dict import from_dict
from .urdf_gazebo import link_masses, read_urdf
from ..parameters import Hydrodynamics


def hydrodynamics_for(option: object, path: Path, fmt: str, model: pin.Model) -> Hydrodynamics | None:
    """``True``: the file's own parameters (uuv_simulator or gz-sim ``<gazebo>`` blocks of a URDF),
    None when it has none; ``False``: none; a dict (``dicts.py``) or a :class:`Hydrodynamics`:
    those, whatever the file says."""
    if option is True:
        return read_urdf(path, model) if fmt == "urdf" else None
    if option is False or option is None:
        return None
    if isinstance(option, Hydrodynamics):
        return option.copy()
    if isinstance(option, Mapping):
        return from_dict(option, link_masses(model))
    raise VmpinError(f"hydrodynamics must be True, False, a dict or a vmpin.dynamics.Hydrodynamics, got "
                     f"{type(option).__name__}")
