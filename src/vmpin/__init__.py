"""vmpin: boundedness and skew-symmetry of vehicle-manipulator dynamics, on Pinocchio.

From, Schjolberg, Gravdahl, Pettersen, Fossen, "On the boundedness property of
the inertia matrix and skew-symmetric property of the Coriolis matrix for
vehicle-manipulator systems", ASME JDSMC 134(4), 2012.
"""

from __future__ import annotations

from .errors import (
    InvalidFormulation,
    InvalidModel,
    InvalidState,
    ModelNotFound,
    SingularConfiguration,
    SingularInertia,
    UnknownFormulation,
    VmpinError,
    ViewerError,
)
from .formulations import FORMULATIONS, Expected, Formulation, FormulationProtocol
from .robot import Robot, load, mount
from .check import Report, check
from .user import UserFormulation

__version__ = "0.1.0"

__all__ = sorted([
    "FORMULATIONS",
    "Expected",
    "Formulation",
    "FormulationProtocol",
    "InvalidFormulation",
    "InvalidModel",
    "InvalidState",
    "ModelNotFound",
    "Report",
    "Robot",
    "SingularConfiguration",
    "SingularInertia",
    "UnknownFormulation",
    "UserFormulation",
    "ViewerError",
    "VmpinError",
    "__version__",
    "check",
    "load",
    "mount",
])
