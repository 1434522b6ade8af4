"""Controllers whose stability proofs use Property 1 and Property 2, for ``vmpin.simulate``.

``base`` (the :class:`Controller` protocol, gains, the model terms, ``Mdot`` by central
differences), ``desired`` (desired motions in Pinocchio's coordinates, mapped into a
formulation's), ``slotine_li`` (:class:`SlotineLi`), ``pd_gravity`` (:class:`PDGravity`),
``thruster_actuation`` (:class:`ThrusterActuation`: a controller's vehicle force through the thrusters),
``adaptive_slotine_li`` (:class:`AdaptiveSlotineLi`: Slotine-Li with the parameters adapted, Property 3).
"""

from __future__ import annotations

from .adaptive_slotine_li import AdaptiveSlotineLi, wrong_parameters
from .base import Controller, ModelTerms, gain
from .desired import ScrewMotion, SetPoint, in_formulation, screw_motion
from .pd_gravity import PDGravity
from .slotine_li import SlotineLi
from .thruster_actuation import ThrusterActuation

__all__ = ["AdaptiveSlotineLi", "Controller", "ModelTerms", "PDGravity", "ScrewMotion", "SetPoint", "SlotineLi",
           "ThrusterActuation", "gain", "in_formulation", "screw_motion", "wrong_parameters"]
