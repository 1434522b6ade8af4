"""The Slotine-Li passivity-based tracking controller (Slotine and Li, IJRR 6(3), 1987),
from any formulation's M and C.

    v_r = v_d + Lambda e,   a_r = a_d + Lambda e_dot,   s = v - v_r,
    tau = M a_r + C(q, v) v_r + D v_r + g(q) - K s

``e`` is the error towards ``q_d`` on the manifold (``pin.difference`` for Pinocchio
coordinates, the coordinate difference for euler-zyx; ``coordinates.py``) with its exact
derivative, so ``a_r`` is exactly ``d/dt v_r``. The plant ``M v_dot + C v + D v + g = tau``
then gives ``M s_dot = -(C + D + K) s`` and, with ``V = 1/2 s^T M s``,

    V_dot = -s^T (K + D) s + 1/2 s^T (Mdot - 2C) s.

With a current ``v_c`` the plant holds in ``w = v - v_c`` (``M (v_dot - vc_dot) + C(q, w) w + D w
+ g = tau``, ``simulation/forward.py``) and the law is the same one written relative to the water,
``tau = M (a_r - vc_dot) + C(q, w) (v_r - v_c) + D (v_r - v_c) + g - K s``: the closed loop is
``M s_dot = -(C(q, w) + D + K) s`` and the formula holds with ``C(q, w)``. Without a current it is
the law above.

The proof of ``s -> 0`` needs the last term to vanish (Property 2: ``Mdot - 2C`` skew) and
``d1 |s|^2 <= 2V <= d2 |s|^2`` (Property 1). ``record`` gives ``V``, ``V_dot`` from this
formula with ``Mdot`` by central differences of M (``base.py``), ``skew_term`` (the last
term), ``tracking_error`` (``|pin.difference|`` of the Pinocchio configurations), ``s_norm``
and ``tau_norm``.

``torque`` is one compiled call (``compiled_law.py``: the screw motion, the error, the feedforward
as one recursion) on a dry robot in the body, newton-euler or pinocchio formulation tracking a
:class:`~.desired.ScrewMotion`; elsewhere the Python path below, which it is tested against.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import compiled_law
from .base import ModelTerms, gain
from .desired import Desired, ScrewMotion, in_formulation


class SlotineLi:
    """Slotine-Li tracking of ``desired`` (Pinocchio coordinates unless ``in_pinocchio=False``).

    ``Lambda`` (1/s) and ``K`` are gains (a number, a diagonal or a matrix); without ``K``,
    ``K = rate diag(M(q_d(0)))``: ``s`` decays at about ``rate`` 1/s in every coordinate
    whatever its units and inertia (a scalar K on a 400 kg vehicle with a 1 g wrist inertia
    is either too weak for the vehicle or too stiff for the step).
    """

    name = "slotine-li"

    def __init__(self, robot: Any, formulation: Any, desired: Desired, *, Lambda: Any = 1.0, K: Any = None,
                 rate: float = 5.0, in_pinocchio: bool = True) -> None:
        self.formulation = robot.formulation(formulation) if isinstance(formulation, str) else formulation
        f = self.formulation
        self.terms = ModelTerms(f, robot.model)
        self.desired = in_formulation(f, desired) if in_pinocchio else desired
        self.Lambda = gain(Lambda, f.nv, "Lambda")
        if K is None:                       # rate (1/s) in every coordinate: K = rate diag(M(q_d(0)))
            K = rate * np.diag(self.terms.inertia(self.desired(0.0)[0]))
        self.K = gain(K, f.nv, "K")
        self._robot = robot
        #: the screw motion the compiled law tracks (``compiled_law.py``), and that law's tables: None
        #: where the Python path answers (another desired motion or formulation, mimic joints, ...)
        self._screw = desired if isinstance(desired, ScrewMotion) and desired.reduction is None else None
        self._law = (compiled_law.law_tables(f, robot) if in_pinocchio and self._screw is not None
                     and self._screw.model is robot.model else None)
        self._no_theta = np.zeros(0)
        #: the model terms the compiled law is (a term replaced on ``terms`` afterwards: the Python path)
        self._built_terms = (self.terms.restoring, self.terms.damping)

    def _compiled(self, t: float, q: np.ndarray, v: np.ndarray, theta: np.ndarray) -> np.ndarray | None:
        """The torque from the compiled law (``compiled_law.slotine_li``) where it applies at this call
        (a dry robot, float arrays); None: the Python path answers."""
        law = self._law
        if law is None or self._robot.hydrodynamics is not None or q.__class__ is not np.ndarray \
                or v.__class__ is not np.ndarray or q.dtype != np.float64 or v.dtype != np.float64:
            return None
        screw, terms = self._screw, self.terms
        if screw.model is not law.model or (terms.restoring, terms.damping) != self._built_terms:
            return None
        tau = compiled_law.slotine_li(float(t), q, v, law.ints, law.buf, law.ci, screw.packed, self.Lambda, self.K,
                                      law.gravity, theta)
        return tau if tau.shape[0] else None

    def reference(self, t: float, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(v_r, a_r, q_d)`` at a state."""
        q_d, v_d, a_d = self.desired(t)
        e, e_dot = self.terms.space.error(q, v, q_d, v_d)
        return v_d + self.Lambda @ e, a_d + self.Lambda @ e_dot, q_d

    def feedforward(self, t: float, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``M a_r + C(q, v) v_r + D v_r + g``: what Pinocchio's passivity RNEA computes (with a
        current, the same relative to the water; module docstring)."""
        v_r, a_r, _ = self.reference(t, q, v)
        return self._feedforward(q, v, v_r, a_r)

    def torque(self, t: float, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        if self._law is not None:
            tau = self._compiled(t, q, v, self._no_theta)
            if tau is not None:
                return tau
        v_r, a_r, _ = self.reference(t, q, v)
        return self._feedforward(q, v, v_r, a_r) - self.K @ (v - v_r)

    def _feedforward(self, q: np.ndarray, v: np.ndarray, v_r: np.ndarray, a_r: np.ndarray) -> np.ndarray:
        terms = self.terms
        w, w_r, b_r = v, v_r, a_r
        water = terms.current(q, v)
        if water is not None:                            # relative to the water
            v_c, vc_dot = water
            w, w_r, b_r = v - v_c, v_r - v_c, a_r - vc_dot
        M, C = terms.inertia_and_coriolis(q, w)
        out = M @ b_r + C @ w_r + terms.gravity(q)
        D = terms.damping_matrix(q, v)
        if D is not None:
            out = out + D @ w_r
        return out

    def record(self, t: float, q: np.ndarray, v: np.ndarray) -> dict[str, float]:
        v_r, _, q_d = self.reference(t, q, v)
        terms = self.terms
        s = v - v_r
        water = terms.current(q, v)
        M, C = terms.inertia(q), terms.coriolis(q, v if water is None else v - water[0])
        skew = 0.5 * s @ (terms.inertia_rate(q, v) - 2 * C) @ s
        dissipation = s @ self.K @ s
        D = terms.damping_matrix(q, v)
        if D is not None:
            dissipation += s @ D @ s
        return {"V": 0.5 * s @ M @ s, "V_dot": -dissipation + skew, "skew_term": skew,
                "tracking_error": terms.physical_error(q, q_d), "s_norm": float(np.linalg.norm(s)),
                "tau_norm": float(np.linalg.norm(self.torque(t, q, v)))}
