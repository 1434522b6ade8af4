"""The tolerances and steps every check is judged with, each with its reason.

All are relative and unit-free: residuals are judged per equation against that
equation's own terms (consistency) or on the Jacobi-scaled matrices (skew,
singularity), so they depend neither on the units (m or mm) nor on mass ratios (a
1e5 kg vehicle does not hide a 0.1 kg link). See docs/verdicts.md.
"""

from __future__ import annotations

from ..search.growth import GROWTH_EXPONENT  # the growth search's own threshold, handed on
from ..structure import LIMITLESS_RANGE, SINGULAR_TOL

#: Consistency with analytic ``T``, ``Tdot`` (built-in formulations), per equation:
#: ``|r_k| / (sum_j |M_kj a_j| + sum_j |C_kj v_j| + |tau_k|)``; the round-off of the sums
#: behind each term is ~1e-14 of the terms.
CONSISTENCY_TOL = 1e-9
#: Consistency with ``Tdot v`` by central differences (user formulations): O(h^2) ~ 1e-10
#: of the terms, plus round-off / h ~ 1e-11.
CONSISTENCY_TOL_FD = 1e-6
#: Skew residual, row by row on the Jacobi-scaled matrices, with ``Mdot`` by central
#: differences of step ``FD_STEP``: truncation ~1e-10, round-off ~1e-11.
SKEW_TOL = 1e-6
#: Step of the central differences along the motion; the sampled motion moves the
#: configuration at unit speed (rad/s and robot lengths/s, ``search/sampling.py``).
FD_STEP = 1e-5
#: Round-off of a central difference of M, relative to |M| and times the step, with a
#: margin: measured up to ~600 eps on a 1e-9 kg link (each entry of M sums the round-off of
#: its subtree), so 1e4 eps. skew.py judges a row against at least FD_NOISE |M| / (h SKEW_TOL).
FD_NOISE = 1e4 * 2.220446049250313e-16
#: Two formulations that declare the same singular values (``shares_inertia_with``) must
#: agree to this, relative to sigma_max, at the states where that is verified.
SHARED_SPECTRUM_TOL = 1e-9
#: Dissipativity: ``v_r^T D v_r`` below ``-DISSIPATION_TOL`` times the gross power
#: ``sum_k |v_r,k (D v_r)_k|`` is energy created (the rest is round-off of a few 6 x 6 products).
DISSIPATION_TOL = 1e-10
#: Restoring: ``|g_k - dU/dq_k|`` over the gross ``sum_i |w_i dz_i/dq_k|`` (central differences of
#: step ``FD_STEP``: truncation ~1e-10, round-off of heights ~1e-10).
RESTORING_TOL = 1e-6
#: States of the restoring check (each costs 2 nv potential evaluations).
RESTORING_STATES = 8

__all__ = ["CONSISTENCY_TOL", "CONSISTENCY_TOL_FD", "DISSIPATION_TOL", "FD_NOISE", "FD_STEP", "GROWTH_EXPONENT",
           "LIMITLESS_RANGE", "RESTORING_STATES", "RESTORING_TOL", "SHARED_SPECTRUM_TOL", "SINGULAR_TOL", "SKEW_TOL"]
