"""The paper's formulation (Sec. 3.2/3.3): quasi-velocities and the ``W``-form of C.

Coordinates are Pinocchio's: ``q = [x y z, quaternion x y z w, joints]`` and
``v = [nu_b^b; qdot]`` (base twist in the base frame). With ``h_i = I_i P_i v``:

    M    = sum_i P_i^T I_i P_i  (+ Pinocchio's armature diagonal)      eq. (6), (19)
    C    = sum_i P_i^T (I_i Pdot_i - W(h_i) P_i)                       eq. (7) corrected, (13)
    Mdot = sum_i Pdot_i^T I_i P_i + P_i^T I_i Pdot_i

so ``Mdot - 2C = 2 sum_i P_i^T W(h_i) P_i + sum_i (Pdot_i^T I_i P_i - P_i^T I_i Pdot_i)``,
skew-symmetric (eq. 20 with the term it drops). The paper prints
``Pdot_i^T I_i P_i`` in eq. (7); only ``P_i^T I_i Pdot_i`` (as in eq. 20) is the
dynamics (math.md; ``docs/errata.md``). M does not depend on the base pose, so
Property 1 holds.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..kernels import layout
from ..spatial import momentum_skew
from .base import Expected, Formulation
from .links import LinkKinematics, LinkState


class BodyFormulation(Formulation):
    """``M``, ``C`` from the paper's ``P_i`` and ``W_i`` (eq. 6, 7, 13, 19).

    ``route`` picks how the link sums are computed (``links.py``: ``"auto"``, ``"compiled"``,
    ``"pinocchio"``, ``"numpy"``); ``inertias`` (n, 6, 6) replaces the rigid links' inertias
    (joint frames), e.g. ``I_i + A_i`` with a fluid's added mass.
    """

    name = "body"
    section = "3.2-3.3"
    summary = "paper's quasi-velocities, C = sum P^T (I Pdot - W(h) P)"
    expected = Expected(consistent=True, bounded=True, skew=True)

    def __init__(self, robot, *, route: str = "auto", inertias: np.ndarray | None = None) -> None:
        super().__init__(robot)
        self.armature = np.array(self.model.armature, dtype=float).copy()
        self.kinematics = LinkKinematics(self.model, inertias, armature=self.armature, data=self.data,
                                         space=self.space, route=route)

    # --- the paper's objects, in link order -------------------------------------------
    @property
    def link_inertias(self) -> np.ndarray:
        """``I_i`` (nlinks, 6, 6), inertia of link i in its joint frame (what the sums use)."""
        return self.kinematics.inertias

    def P(self, q: np.ndarray) -> np.ndarray:
        """``P_i(q)`` (nlinks, 6, nv), eq. (19)."""
        return self.kinematics.compute(self.check_q(q)).P

    def Pdot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``d/dt P_i`` (nlinks, 6, nv) along ``v``."""
        return self.kinematics.compute(self.check_q(q), self.check_v(v)).Pdot

    def W(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``W(h_i)`` (nlinks, 6, 6), eq. (13), skew-symmetric; ``h_i = I_i P_i v``."""
        links = self.kinematics.compute(self.check_q(q), self.check_v(v))
        return momentum_skew(self._momenta(links))

    def momenta(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``h_i = I_i P_i v`` (nlinks, 6): linear and angular momentum of each link, body frame."""
        return self._momenta(self.kinematics.compute(self.check_q(q), self.check_v(v)))

    def _momenta(self, links: LinkState) -> np.ndarray:
        return np.einsum("nab,nb->na", self.link_inertias, links.twist)

    # --- dynamics ---------------------------------------------------------------------
    def inertia(self, q: np.ndarray) -> np.ndarray:
        """eq. (6), ``sum P_i^T I_i P_i + armature``, as composite sums over links (what
        Pinocchio's CRBA computes for rigid links: tests compare both, and
        :meth:`inertia_from_links`). The state is checked in the same call."""
        return self.kinematics.inertia(q)

    def inertia_stack(self, qs) -> np.ndarray:
        """:meth:`inertia` at each configuration of ``qs``, (k, nv, nv), in one compiled call."""
        return self.kinematics.inertia_stack(qs)

    def inertia_from_links(self, q: np.ndarray) -> np.ndarray:
        """eq. (6) summed explicitly over links."""
        P = self.P(q)
        return np.einsum("nai,nab,nbj->ij", P, self.link_inertias, P) + np.diag(self.armature)

    def coriolis(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.kinematics.sums(q, v, self.link_kind)

    def inertia_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        A = self.kinematics.sums(q, v, layout.MDOT_HALF)
        return A + A.T

    # Unchecked variants take Pinocchio states that were already validated.
    def inertia_unchecked(self, q: np.ndarray) -> np.ndarray:
        return self.kinematics.inertia(q)

    def coriolis_unchecked(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.coriolis_in(q, v)

    def inertia_dot_unchecked(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.inertia_dot_in(q, v)

    # --- world-frame link sums (links.py), optionally after a velocity change -------------
    #: ``B_i`` of ``C = sum_i J_i^T (oI_i dJ_i - B_i J_i)`` in the world frame (link_sums.py):
    #: ``P_i^T I_i Pdot_i = J_i^T oI_i (dJ_i - (nu_i x) J_i)`` and ``X_i^T W(h_i) X_i = W(X_i^T h_i)``,
    #: so eq. (7) is ``B_i = oI_i (nu_i x) + W(oI_i nu_i)`` (``layout.BODY``).
    link_kind = layout.BODY

    def coriolis_in(self, q: np.ndarray, v: np.ndarray | None, T: np.ndarray | None = None) -> np.ndarray:
        """C at a Pinocchio state; with ``T`` (``[T_b, d/dt T_b]``) the C of ``v_body = T v'``:
        ``T^T (C T + M Tdot)`` (``velocity_change.py``), from the same sums with ``J' = J T``."""
        return self.kinematics.sums(q, v, self.link_kind, T=T)

    def inertia_in(self, q: np.ndarray, T: np.ndarray | None = None) -> np.ndarray:
        """M at a Pinocchio configuration; with ``T`` the ``T^T M T`` of a velocity change."""
        return self.kinematics.inertia(q, T)

    def inertia_dot_in(self, q: np.ndarray, v: np.ndarray, T: np.ndarray | None = None) -> np.ndarray:
        """Mdot ``= A + A^T`` with ``A = sum P_i^T I_i Pdot_i = sum J_i^T oI_i (dJ_i - (nu_i x) J_i)``
        (with ``T``: the Mdot of ``T^T M T``)."""
        A = self.kinematics.sums(q, v, layout.MDOT_HALF, T=T)
        return A + A.T

    def _coriolis(self, links: LinkState) -> np.ndarray:
        """eq. (7) from the per-link objects (the straightforward route)."""
        I = self.link_inertias
        G = I @ links.Pdot - momentum_skew(self._momenta(links)) @ links.P
        return np.einsum("nai,naj->ij", links.P, G)
