"""vmpin: boundedness and skew-symmetry of vehicle-manipulator dynamics, on Pinocchio.

From, Schjolberg, Gravdahl, Pettersen, Fossen, "On the boundedness property of
the inertia matrix and skew-symmetric property of the Coriolis matrix for
vehicle-manipulator systems", ASME J. Dyn. Sys., Meas., Control 134(4), 044501,
2012, doi:10.1115/1.4006077. Conventions and units: ``docs/conventions.md``.
"""

from __future__ import annotations

from .errors import (
    HydrodynamicsWarning,
    InvalidFormulation,
    InvalidHydrodynamics,
    InvalidModel,
    InvalidOption,
    InvalidState,
    MissingDependency,
    MissingMeshWarning,
    ModelNotFound,
    ModelWarning,
    NameConflictWarning,
    NonFiniteOutput,
    NonPhysicalInertiaWarning,
    ReferenceUnavailable,
    SingularConfiguration,
    SingularInertia,
    SingularInertiaWarning,
    StepTooLarge,
    UnknownFormulation,
    ViewerError,
    ViewerWarning,
    VmpinError,
    VmpinWarning,
)
from .formulations import FORMULATIONS, Expected, Formulation, FormulationProtocol, UserFormulation
from .models.robot import Robot
from .models.loading import load
from .models.mounting import mount
from .checks import Report, check
from .certification import Certificate, certify
from .simulation import Trajectory, simulate
from .allocation import Allocation, allocate
from . import conventions
from .identification.identify import identify

__version__ = "0.1.0"

__all__ = sorted([
    "Allocation",
    "allocate",
    "conventions",
    "identify",
    "ViewerWarning",
    "ModelWarning",
    "VmpinWarning",
    "NonFiniteOutput",
    "ReferenceUnavailable",
    "InvalidHydrodynamics",
    "HydrodynamicsWarning",
    "Certificate",
    "FORMULATIONS",
    "Expected",
    "Formulation",
    "FormulationProtocol",
    "InvalidFormulation",
    "InvalidModel",
    "InvalidOption",
    "InvalidState",
    "MissingDependency",
    "MissingMeshWarning",
    "ModelNotFound",
    "NameConflictWarning",
    "NonPhysicalInertiaWarning",
    "Report",
    "Robot",
    "SingularConfiguration",
    "SingularInertia",
    "SingularInertiaWarning",
    "StepTooLarge",
    "Trajectory",
    "UnknownFormulation",
    "UserFormulation",
    "ViewerError",
    "VmpinError",
    "__version__",
    "certify",
    "check",
    "load",
    "mount",
    "simulate",
])
