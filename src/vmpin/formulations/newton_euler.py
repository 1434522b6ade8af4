"""Counter-example: the Newton-Euler factorization of C.

Same coordinates and the same ``C v`` as the paper's formulation, but
``C = sum_i P_i^T (I_i Pdot_i + (P_i v) x* I_i P_i)`` (Echeandia and Wensing's
option 1, body frame). Since ``-W(I nu) nu = nu x* I nu`` both give the same bias;
only the W-form makes ``Mdot - 2C`` skew (Property 2 fails here; ``docs/conventions.md``).
"""

from __future__ import annotations

import numpy as np

from ..dynamics import added_mass
from ..linksums import layout
from ..spatial import force_cross
from .base import Expected
from .body import BodyFormulation
from ..linksums import LinkState


class NewtonEulerFormulation(BodyFormulation):
    """Right ``C v``, wrong ``C``: kept as the counter-example to Property 2."""

    name = "newton-euler"
    section = "3.2, eq. 9-11"
    summary = "C = sum P^T (I Pdot + (P v) x* I P): right C v, not skew"
    expected = Expected(consistent=True, bounded=True, skew=False)
    shares_inertia_with = "body"     # only C differs: the same M

    #: World-frame ``B_i`` (vmpin.linksums): ``P^T (I Pdot + (nu x*) I P) = J^T oI dJ - J^T (oI (nu x) - (nu x*) oI) J``
    #: and ``(nu x*) oI = -(oI (nu x))^T``, so ``B_i = oI (nu x) + (oI (nu x))^T``.
    link_kind = layout.NEWTON_EULER
    #: The fluid's ``C_A`` in the same non-skew factorization: a counter-example stays one.
    added_mass_factorization = added_mass.NEWTON_EULER

    def _coriolis(self, links: LinkState) -> np.ndarray:
        I = self.link_inertias
        G = I @ links.Pdot + force_cross(links.twist) @ I @ links.P
        return np.einsum("nai,naj->ij", links.P, G) + self._added_coriolis(links)
