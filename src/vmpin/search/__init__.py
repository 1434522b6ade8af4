"""The numerical search engine behind the Property 1 verdict (``checks/boundedness.py``) and the
certificates (``certification/``): below both, so neither climbs to the other.

- ``sampling.py``: the search box (joint limits, windows along unbounded coordinates) and the
  stratified states;
- ``spectrum.py``: the one place eigenvalues of M are computed (extremes of stacks);
- ``space.py``: configurations, tangent directions and M's eigenvalues there (gradients);
- ``descent.py``: the gradient and line searches for d1 and d2;
- ``minimize.py``: box-constrained derivative-free searches (compass, golden section);
- ``rank_loss.py``: the joint groups of links that are not positive definite, searched for rank loss;
- ``growth.py``: growth of M along unbounded coordinates (a fitted exponent);
- ``state_stack.py``: sampled states as stacks, checked once where they are made.
"""
