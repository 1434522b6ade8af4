"""Linearity in the parameters (Property 3): the regressor of every built-in formulation.

- ``parameters.py``: a robot's inertial parameters, named (:func:`parameters_of`);
- ``fluid_parameters.py``: in water, the fluid's (added mass, damping, buoyancy), named;
- ``link_regressor.py``: the regressor as a sum over links of terms linear in each link's
  inertia (the paper's link sums ``M = sum P_i^T I_i P_i``, ``C = sum P_i^T (I_i Pdot_i - W_i P_i)``);
- ``fluid_regressor.py``: the fluid's columns of it;
- ``compiled_regressor.py``: the same in one compiled call (numba), the numpy route its twin;
- ``base_parameters.py``: the identifiable combinations (rank-revealing QR of stacked regressors);
- ``least_squares.py``: the least-squares estimate and each body's physical consistency;
- ``identify.py``: :func:`vmpin.identify` and simulated samples to feed it.
"""
