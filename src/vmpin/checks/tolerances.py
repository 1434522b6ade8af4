"""The tolerances and steps every check is judged with, each with its reason.

All are relative: residuals are divided by the size of what they compare (see each
check's docstring), so they do not depend on the robot's mass or size.
"""

from __future__ import annotations

#: Consistency with analytic ``T``, ``Tdot`` (built-in formulations): round-off of a few
#: hundred 6x6 products is ~1e-14.
CONSISTENCY_TOL = 1e-9
#: Consistency with ``Tdot v`` by central differences (user formulations): O(h^2) ~ 1e-10.
CONSISTENCY_TOL_FD = 1e-6
#: Skew residual with ``Mdot`` by central differences of step ``FD_STEP``: truncation ~1e-10,
#: round-off ~1e-11.
SKEW_TOL = 1e-6
#: ``sigma_min / sigma_max`` below this is a singular M (cond > 1e10).
SINGULAR_TOL = 1e-10
#: ``lambda_max(1000 m) / lambda_max(0)`` above this (or ``lambda_min`` below its inverse):
#: unbounded growth along a coordinate.
GROWTH_FACTOR = 100.0
#: Step of the central differences along the motion (divided by ``max(1, |v|_inf)``).
FD_STEP = 1e-5
#: Dissipativity: ``v_r^T D v_r`` below ``-DISSIPATION_TOL`` times the gross power
#: ``sum_k |v_r,k (D v_r)_k|`` is energy created (the rest is round-off of a few 6 x 6 products).
DISSIPATION_TOL = 1e-10
#: Restoring: ``|g_k - dU/dq_k|`` over the gross ``sum_i |w_i dz_i/dq_k|`` (central differences of
#: step ``FD_STEP``: truncation ~1e-10, round-off of heights ~1e-10).
RESTORING_TOL = 1e-6
#: States of the restoring check (each costs 2 nv potential evaluations).
RESTORING_STATES = 8
