"""The paper's formulation (Sec. 3.2/3.3): quasi-velocities and the ``W``-form of C.

Coordinates are Pinocchio's: ``q = [x y z, quaternion x y z w, joints]`` and
``v = [nu_b^b; qdot]`` (base twist in the base frame). With ``h_i = I_i P_i v``:

    M    = sum_i P_i^T I_i P_i  (+ Pinocchio's armature diagonal)      eq. (6), (19)
    C    = sum_i P_i^T (I_i Pdot_i - W(h_i) P_i)                       eq. (7) corrected, (13)
    Mdot = sum_i Pdot_i^T I_i P_i + P_i^T I_i Pdot_i

so ``Mdot - 2C = 2 sum_i P_i^T W(h_i) P_i + sum_i (Pdot_i^T I_i P_i - P_i^T I_i Pdot_i)``,
skew-symmetric (eq. 20 with the term it drops). The paper prints
``Pdot_i^T I_i P_i`` in eq. (7); only ``P_i^T I_i Pdot_i`` (as in eq. 20) is the
dynamics (``docs/errata.md``). M does not depend on the base pose, so
Property 1 holds.

With a fluid (``robot.environment``, ``vmpin.dynamics``) each link's inertia becomes
``I_i + A_i``: the same sums with ``A_i`` add ``M_A``, ``C_A`` (in :attr:`added_mass_factorization`)
and ``Mdot_A`` (``dynamics/added_mass.py``). The hot paths pass ``I_i + A_i`` to the link sums
(:meth:`BodyFormulation.link_sums`: one compiled call, for every formulation built on this one,
``velocity_change.py`` with its ``T``); the per-link routes add the fluid's own sums, and
``pinocchio_native.py`` adds ``C_A`` to Pinocchio's C.
"""

from __future__ import annotations

import numpy as np

from ..kernels.residuals import add_transpose
from ..dynamics import added_mass
from ..linksums import layout
from ..spatial import momentum_skew
from .base import Expected, Formulation
from ..linksums import LinkKinematics, LinkState


#: The factorization of C_A that each kind of link sum gives with I_i + A_i (``added_mass.py``).
_FACTORIZATION_OF = {layout.BODY: added_mass.SKEW, layout.NEWTON_EULER: added_mass.NEWTON_EULER}


class BodyFormulation(Formulation):
    """``M``, ``C`` from the paper's ``P_i`` and ``W_i`` (eq. 6, 7, 13, 19).

    ``route`` picks how the link sums are computed (``entry_points.py``: ``"auto"``, ``"compiled"``,
    ``"pinocchio"``, ``"numpy"``); ``inertias`` (n, 6, 6) replaces the rigid links' inertias
    (joint frames), e.g. ``I_i + A_i`` with a fluid's added mass.
    """

    name = "body"
    section = "3.2-3.3"
    summary = "paper's quasi-velocities, C = sum P^T (I Pdot - W(h) P)"
    expected = Expected(consistent=True, bounded=True, skew=True)
    #: How ``C_A`` is factorized (``vmpin.dynamics.added_mass``): the paper's skew W-form.
    added_mass_factorization = added_mass.SKEW

    def __init__(self, robot, *, route: str = "auto", inertias: np.ndarray | None = None) -> None:
        super().__init__(robot)
        self.armature = np.array(self.model.armature, dtype=float).copy()
        self.kinematics = LinkKinematics(self.model, inertias, armature=self.armature, data=self.data,
                                         space=self.space, route=route)
        #: the dry robot's M, C and both (``kinematics.fast``: linksums/routes.py), read without an attribute lookup
        fast = self.kinematics.fast
        self._fast_inertia, self._fast_sums, self._fast_dynamics = fast.inertia, fast.sums, fast.dynamics
        #: M and C are this class's link sums (a subclass that replaces either, as the pinocchio row
        #: does, answers inertia_and_coriolis with its own two calls)
        self._own_sums = (type(self).inertia is BodyFormulation.inertia
                          and type(self).coriolis is BodyFormulation.coriolis)
        self._wet: tuple | None = None          # (environment, its I_i + A_i link sums): link_sums()
        if _FACTORIZATION_OF[self.link_kind] != self.added_mass_factorization:
            raise TypeError(f"{type(self).__name__}: link_kind and added_mass_factorization disagree")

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
        :meth:`inertia_from_links`), with a fluid's ``M_A`` (:meth:`link_sums`). The state is
        checked in the same call."""
        if getattr(self.robot, "in_fluid", True) is False:      # dry: the shortest path (linksums/routes.py)
            M = self._fast_inertia(q)
            return M if M is not None else self.kinematics.inertia(q)   # refused: checked there
        return self.link_sums().inertia(q)

    def inertia_stack(self, qs) -> np.ndarray:
        """:meth:`inertia` at each configuration of ``qs``, (k, nv, nv), in one compiled call."""
        return self.link_sums().inertia_batch(qs)

    def inertia_difference_stack(self, qa, qb, denominators) -> np.ndarray:
        """:meth:`inertia_stack` at ``qa`` less at ``qb``, over ``denominators``, in one compiled call."""
        return self.link_sums().inertia_difference_batch(qa, qb, denominators)

    def coriolis_stack(self, qs, vs) -> np.ndarray:
        """:meth:`coriolis` at each state, in one compiled call when C is this class's link sum."""
        if self._own_sums:
            return self.link_sums().sums_batch(qs, vs, self.link_kind)
        return super().coriolis_stack(qs, vs)

    def inertia_dot_stack(self, qs, vs) -> np.ndarray:
        """:meth:`inertia_dot` (``A + A^T``, eq. 20's sums) at each state, in one compiled call."""
        A = self.link_sums().sums_batch(qs, vs, layout.MDOT_HALF)
        return add_transpose(A)

    def inertia_from_links(self, q: np.ndarray) -> np.ndarray:
        """eq. (6) summed explicitly over links (the fluid's ``M_A`` from its own per-link sum)."""
        links = self.kinematics.compute(self.check_q(q))
        P = links.P
        M = np.einsum("nai,nab,nbj->ij", P, self.link_inertias, P) + np.diag(self.armature)
        env = self._fluid()
        return M if env is None else M + env.added_inertia(links)

    def coriolis(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        if getattr(self.robot, "in_fluid", True) is False:      # as in inertia
            C = self._fast_sums(q, v, self.link_kind)
            return C if C is not None else self.kinematics.sums(q, v, self.link_kind)
        return self.link_sums().sums(q, v, self.link_kind)

    def inertia_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.inertia_dot_in(q, v)

    def inertia_and_coriolis(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(M, C)`` in one compiled call (``LinkKinematics.inertia_and_sums``) when this class's M
        and C are the link sums; else :meth:`inertia` and :meth:`coriolis`."""
        if self._own_sums:
            if getattr(self.robot, "in_fluid", True) is False:  # as in inertia
                both = self._fast_dynamics(q, v, self.link_kind)
                return both if both is not None else self.kinematics.inertia_and_sums(q, v, self.link_kind)
            return self.link_sums().inertia_and_sums(q, v, self.link_kind)
        return self.inertia(q), self.coriolis(q, v)

    # Unchecked variants take Pinocchio states that were already validated.
    def inertia_unchecked(self, q: np.ndarray) -> np.ndarray:
        return self.inertia_in(q)

    def coriolis_unchecked(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.coriolis_in(q, v)

    # --- world-frame link sums (vmpin.linksums), optionally after a velocity change -------------
    #: ``B_i`` of ``C = sum_i J_i^T (oI_i dJ_i - B_i J_i)`` in the world frame (linksums/numpy_twin.py):
    #: ``P_i^T I_i Pdot_i = J_i^T oI_i (dJ_i - (nu_i x) J_i)`` and ``X_i^T W(h_i) X_i = W(X_i^T h_i)``,
    #: so eq. (7) is ``B_i = oI_i (nu_i x) + W(oI_i nu_i)`` (``layout.BODY``).
    link_kind = layout.BODY

    def coriolis_in(self, q: np.ndarray, v: np.ndarray, T: np.ndarray | None = None) -> np.ndarray:
        """C at a Pinocchio state; with ``T`` (``[T_b, d/dt T_b]``) the C of ``v_body = T v'``:
        ``T^T (C T + M Tdot)`` (``velocity_change.py``), from the same sums with ``J' = J T``
        (a fluid's ``C_A`` in them: :meth:`link_sums`)."""
        return self.link_sums().sums(q, v, self.link_kind, T=T)

    def inertia_in(self, q: np.ndarray, T: np.ndarray | None = None) -> np.ndarray:
        """M at a Pinocchio configuration; with ``T`` the ``T^T M T`` of a velocity change."""
        return self.link_sums().inertia(q, T)

    def inertia_dot_in(self, q: np.ndarray, v: np.ndarray, T: np.ndarray | None = None) -> np.ndarray:
        """Mdot ``= A + A^T`` with ``A = sum P_i^T I_i Pdot_i = sum J_i^T oI_i (dJ_i - (nu_i x) J_i)``
        (with ``T``: the Mdot of ``T^T M T``), a fluid's ``Mdot_A`` in it."""
        A = self.link_sums().sums(q, v, layout.MDOT_HALF, T=T)
        return A + A.T

    def link_sums(self) -> LinkKinematics:
        """The link sums of the robot as it is now: :attr:`kinematics` (its link inertias ``I_i``) in
        vacuum; in a fluid with added mass one with ``I_i + A_i`` (made once per environment:
        ``robot.environment`` is rebuilt after every edit), so that M, C and Mdot hold ``M_A``,
        ``C_A``, ``Mdot_A`` in the same compiled call. M and C are linear in the link inertias, and
        :attr:`link_kind` is the factorization :attr:`added_mass_factorization` names
        (``added_mass.py``): ``C_A`` is the one of this formulation. The straightforward routes
        (:meth:`inertia_from_links`, ``_coriolis``) keep the fluid's own sums, as a cross-check."""
        if getattr(self.robot, "in_fluid", True) is False:
            return self.kinematics
        env = self._fluid()
        if env is None:
            return self.kinematics
        if self._wet is None or self._wet[0] is not env:
            I = np.array(self.kinematics.inertias)
            I[env.added_links] += env.added_mass
            self._wet = (env, LinkKinematics(self.model, I, armature=self.armature, data=self.data,
                                             space=self.space, route=self.kinematics.route))
        return self._wet[1]

    def _coriolis(self, links: LinkState) -> np.ndarray:
        """eq. (7) from the per-link objects (the straightforward route)."""
        I = self.link_inertias
        G = I @ links.Pdot - momentum_skew(self._momenta(links)) @ links.P
        return np.einsum("nai,naj->ij", links.P, G) + self._added_coriolis(links)

    # --- the fluid's added mass (robot.environment) ------------------------------------------
    def _fluid(self):
        """The robot's environment when it has added mass, else None (a robot without
        hydrodynamics is answered without building its environment)."""
        if getattr(self.robot, "hydrodynamics", False) is None:
            return None
        env = self.robot.environment
        return env if env.has_added_mass else None

    def _added_coriolis(self, links: LinkState) -> np.ndarray | float:
        env = self._fluid()
        return 0.0 if env is None else env.added_coriolis(links, self.added_mass_factorization)

