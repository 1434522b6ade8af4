"""One file per parameterization of the dynamics; one protocol for all (``base.py``)."""

from __future__ import annotations

from .base import Expected, Formulation, FormulationProtocol
from .body import BodyFormulation
from .euler_zyx import EulerZYXFormulation
from .inertial import InertialFormulation
from .mixed import MixedFormulation
from .newton_euler import NewtonEulerFormulation
from .pinocchio_native import PinocchioFormulation

#: Built-in formulations by name, in the order reports list them.
FORMULATIONS: dict[str, type[Formulation]] = {
    cls.name: cls
    for cls in (BodyFormulation, PinocchioFormulation, NewtonEulerFormulation,
                EulerZYXFormulation, MixedFormulation, InertialFormulation)
}

__all__ = ["FORMULATIONS", "BodyFormulation", "EulerZYXFormulation", "Expected", "Formulation",
           "FormulationProtocol", "InertialFormulation", "MixedFormulation", "NewtonEulerFormulation",
           "PinocchioFormulation"]
