"""Certified Property 1 constants (issue 28): rigorous bounds of d1 and d2, one concept per file.

- ``certificate.py``: :func:`certify` (``vmpin.certify``) and :class:`Certificate` (what is certified, what refused);
- ``branch_and_bound.py``: the search over the joint box;
- ``enclosure.py``: M over a box of joint coordinates (composite-rigid-body recursion on forms);
- ``taylor.py``: the second-order Taylor forms with rigorous remainders the enclosure computes with;
- ``eigen_bounds.py``: a box's enclosure of M turned into eigenvalue bounds (vertices, Weyl,
  Ostrowski, Gershgorin).
"""

from __future__ import annotations

from .certificate import Certificate, certify

__all__ = ["Certificate", "certify"]
