"""A formulation of a robot with mimic joints: any formulation, reduced to the independent
coordinates by the constant map ``G`` (``models/mimic.py``).

With ``q = expand(q_red)`` (the mimic coordinates set from the joints they mimic) and
``v = G v_red``:

    M_red = G^T M(q) G,   C_red = G^T C(q, G v_red) G,   Mdot_red = G^T Mdot(q, G v_red) G

and the velocity map to Pinocchio is the wrapped one's times ``G``, so the consistency
check's ``tau_ref = T^T rnea(...)`` becomes ``G^T T^T rnea(...)``: the reduced dynamics'
reference. The joint coordinates of every built-in formulation are Pinocchio's, at the
end of ``q`` and ``v``; the reduction drops the mimic joints' entries there.
"""

from __future__ import annotations

import numpy as np

from ..state import as_vector
from .base import Formulation


class MimicReduced(Formulation):
    """``inner`` (a built-in formulation of the unconstrained model) on the independent coordinates."""

    def __init__(self, inner: Formulation) -> None:
        super().__init__(inner.robot)
        self.inner = inner
        self.reduction = inner.robot.mimic.reduction(inner.nq, inner.nv)
        self.G = self.reduction.G
        self.name, self.section, self.summary = inner.name, inner.section, inner.summary
        self.expected = inner.expected
        self.exact_with_current = inner.exact_with_current
        #: Congruent by G to the wrapped one's M: the class of M is the wrapped formulation's.
        self.shares_inertia_with = inner.shares_inertia_with
        if hasattr(inner, "singular_configurations"):
            self.singular_configurations = self._singular_configurations

    @classmethod
    def applies_to(cls, robot) -> bool:
        return True

    @property
    def nq(self) -> int:
        return self.reduction.nq

    @property
    def nv(self) -> int:
        return self.reduction.nv

    # --- coordinates -----------------------------------------------------------------
    def full_q(self, q: object) -> np.ndarray:
        """The wrapped formulation's (checked) q of an independent q."""
        return self.inner.check_q(self.reduction.expand_q(as_vector(q, self.nq, "q")))

    def full_v(self, v: object) -> np.ndarray:
        return self.G @ as_vector(v, self.nv, "v")

    def check_q(self, q: object) -> np.ndarray:
        return self.reduction.reduce_q(self.full_q(q))

    def check_v(self, v: object, what: str = "v") -> np.ndarray:
        return as_vector(v, self.nv, what)

    def random_state(self, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        q, v = self.inner.random_state(rng)
        return self.reduction.reduce_q(q), self.reduction.reduce_v(v)

    def to_pinocchio(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self.inner.to_pinocchio(self.full_q(q), self.full_v(v))

    def configurations_from_pinocchio(self, qs_pin: np.ndarray) -> np.ndarray:
        return np.array([self.from_pinocchio(q, None)[0] for q in qs_pin]).reshape(len(qs_pin), self.nq)

    def from_pinocchio(self, q: np.ndarray, v: np.ndarray | None) -> tuple[np.ndarray, np.ndarray | None]:
        self.robot.mimic.check_state(self.space.check_q(q), None if v is None else self.space.check_v(v))
        q_f, v_f = self.inner.from_pinocchio(q, v)
        return self.reduction.reduce_q(q_f), None if v_f is None else self.reduction.reduce_v(v_f)

    def integrate(self, q: np.ndarray, v: np.ndarray, dt: float) -> np.ndarray:
        """Along ``G v`` the full motion keeps the (linear) constraint."""
        return self.reduction.reduce_q(self.inner.integrate(self.full_q(q), self.full_v(v), dt))

    def velocity_transform(self, q: np.ndarray) -> np.ndarray:
        """``T(q) G``: independent velocity -> Pinocchio velocity of the full model."""
        return self.inner.velocity_transform(self.full_q(q)) @ self.G

    def velocity_transform_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.inner.velocity_transform_dot(self.full_q(q), self.full_v(v)) @ self.G

    def unbounded_coordinates(self) -> dict[int, str]:
        column = {int(i): c for c, i in enumerate(self.reduction.keep_v)}
        return {column[k]: name for k, name in self.inner.unbounded_coordinates().items() if k in column}

    def rigid_translation_coordinates(self) -> set[int]:
        column = {int(i): c for c, i in enumerate(self.reduction.keep_v)}
        return {column[k] for k in self.inner.rigid_translation_coordinates() if k in column}

    def _singular_configurations(self, q: np.ndarray) -> list[tuple[str, np.ndarray]]:
        return [(label, self.reduction.reduce_q(qs)) for label, qs
                in self.inner.singular_configurations(self.full_q(q))]

    # --- dynamics --------------------------------------------------------------------
    def inertia(self, q: np.ndarray) -> np.ndarray:
        M = self.G.T @ self.inner.inertia(self.full_q(q)) @ self.G
        return 0.5 * (M + M.T)

    def coriolis(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.G.T @ self.inner.coriolis(self.full_q(q), self.full_v(v)) @ self.G

    def inertia_dot(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.G.T @ self.inner.inertia_dot(self.full_q(q), self.full_v(v)) @ self.G

    # restoring(q) and damping(q, v) come from Formulation through ``T G``: ``G^T T^T g``, ``G^T T^T D T G``.
    def current_velocity(self, q: np.ndarray) -> np.ndarray:
        """The wrapped formulation's ``v_c`` without the mimic entries (a current moves only the
        vehicle's coordinates, never a mimic joint's)."""
        return self.reduction.reduce_v(self.inner.current_velocity(self.full_q(q)))

    def current_acceleration(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.reduction.reduce_v(self.inner.current_acceleration(self.full_q(q), self.full_v(v)))
