"""Simulation in any formulation's own coordinates: ``vmpin.simulate``.

One file per concept: ``coordinates`` (a formulation's configuration space: tangents,
exponential steps, differences), ``forward`` (``v_dot`` with a solve that refuses a singular
M), ``integrators`` (commutator-free RK4 on the manifold, semi-implicit Euler), ``run``
(:func:`simulate` and its guards), ``trajectory`` (:class:`Trajectory` and its JSON),
``reference`` (an independent run with Pinocchio's ``aba``), ``compiled_stepping`` (the RK4 loop
in numba, the twin of ``run``/``integrators``/``forward``) and ``compiled_run`` (which runs take it).

The package is ``simulation`` and the function ``simulate``: a package named like the function
that ``vmpin/__init__`` exports would be shadowed by it (``import vmpin.simulate.run as r``
would then bind the function).
"""

from __future__ import annotations

from .coordinates import Coordinates
from .forward import MAX_CONDITION, ForwardDynamics
from .integrators import INTEGRATORS
from .aba_reference import ReferenceRun, reference_run
from .run import STEP_TOLERANCE, simulate
from .trajectory import Trajectory

__all__ = ["INTEGRATORS", "MAX_CONDITION", "STEP_TOLERANCE", "Coordinates", "ForwardDynamics", "ReferenceRun",
           "Trajectory", "reference_run", "simulate"]
