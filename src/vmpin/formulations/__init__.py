"""One file per parameterization of the dynamics; one protocol for all (``base.py``).

Adding a formulation: one file here with a :class:`Formulation` subclass, and one entry
in :data:`FORMULATIONS` below. ``user.py`` wraps hand-derived functions
(:class:`UserFormulation`, not registered: it is built from the user's functions).
"""

from __future__ import annotations

from .base import Expected, Formulation, FormulationProtocol
from .body import BodyFormulation
from .euler_zyx import EulerZYXFormulation
from .inertial import InertialFormulation
from .mixed import MixedFormulation
from .newton_euler import NewtonEulerFormulation
from .pinocchio_native import PinocchioFormulation
from .user import UserFormulation

#: Built-in formulations by name, in the order reports list them.
FORMULATIONS: dict[str, type[Formulation]] = {
    cls.name: cls
    for cls in (BodyFormulation, PinocchioFormulation, NewtonEulerFormulation,
                EulerZYXFormulation, MixedFormulation, InertialFormulation)
}

__all__ = ["FORMULATIONS", "BodyFormulation", "EulerZYXFormulation", "Expected", "Formulation",
           "FormulationProtocol", "InertialFormulation", "MixedFormulation", "NewtonEulerFormulation",
           "PinocchioFormulation", "UserFormulation"]
