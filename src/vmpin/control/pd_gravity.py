"""The PD-plus-gravity set-point regulator (Takegaki and Arimoto, 1981), with buoyancy when
the formulation's ``restoring`` has it (every built-in formulation's: the model's gravity and
the robot's buoyancy):

    tau = Kp e - Kd v + g(q),      e: the error towards q_d (tangent at q, formulation velocity)

With ``V = 1/2 v^T M v + 1/2 e^T Kp e`` and the plant ``M v_dot + C v + D v + g = tau``,

    V_dot = -v^T (Kd + D) v + 1/2 v^T (Mdot - 2C) v + e^T Kp (e_dot + v),

where the last term is zero in a vector space (``e_dot = -v``) and of order ``|e|^2 |v|`` on
SE(3). LaSalle's argument for ``q -> q_d`` needs the middle term to vanish. Textbooks cite
Property 2 for it, but it is taken at the velocity itself, and ``v^T C(q, v) v = v^T (C v)`` is
the same for every factorization with the right ``C v``: the term is zero by energy
conservation even for newton-euler's non-skew C (tests). Slotine-Li, whose term is taken at
``s != v``, is where Property 2 itself is needed.

With a current ``v_c`` (plant ``M (v_dot - vc_dot) + C(q, w) w + D w + g = tau``, ``w = v - v_c``)
the damping is ``-v^T D w`` and ``V_dot`` gains the current's work
``v^T (C(q, v) v - C(q, w) w + M vc_dot)``, which a set-point regulator does not cancel: ``V`` may
increase and the vehicle settles where the gains balance the drag.

``record`` gives ``V``, ``V_dot`` (this formula, ``Mdot`` by central differences),
``skew_term`` (the middle term), ``tracking_error`` (``|pin.difference|`` to the set-point),
``v_norm`` and ``tau_norm``. Without ``restoring`` the formulation is gravity-free and ``g = 0``.
``torque`` is one compiled call on a dry robot in the body, newton-euler or pinocchio formulation
(``compiled_law.py``: ``g`` as the feedforward's recursion at rest), else the Python path.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import compiled_law
from .base import ModelTerms, gain


class PDGravity:
    """Regulation to the Pinocchio configuration ``q_d`` (``in_pinocchio=False``: the formulation's).

    Without gains, ``Kp = rate^2 diag(M(q_d))`` and ``Kd = 2 rate diag(M(q_d))``: each coordinate
    alone would be critically damped at ``rate`` 1/s.
    """

    name = "pd-gravity"

    def __init__(self, robot: Any, formulation: Any, q_d: Any, *, Kp: Any = None, Kd: Any = None,
                 rate: float = 2.0, in_pinocchio: bool = True) -> None:
        self.formulation = robot.formulation(formulation) if isinstance(formulation, str) else formulation
        f = self.formulation
        self.terms = ModelTerms(f, robot.model)
        if in_pinocchio:
            q_d, _ = f.from_pinocchio(robot.state_space.check_q(q_d), None)
        self.q_d = np.array(q_d, dtype=float)
        scale = np.diag(self.terms.inertia(self.q_d))   # critically damped at ``rate`` per coordinate
        self.Kp = gain(rate * rate * scale if Kp is None else Kp, f.nv, "Kp")
        self.Kd = gain(2 * rate * scale if Kd is None else Kd, f.nv, "Kd")
        self._zero = np.zeros(f.nv)
        self._robot = robot
        #: the compiled law's tables (``compiled_law.py``), None where the Python path answers
        self._law = compiled_law.law_tables(f, robot)
        #: the model terms the compiled law is (a term replaced on ``terms`` afterwards: the Python path)
        self._built_restoring = self.terms.restoring

    def torque(self, t: float, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        law = self._law
        if law is not None and self._robot.hydrodynamics is None and q.__class__ is np.ndarray \
                and v.__class__ is np.ndarray and q.dtype == np.float64 and v.dtype == np.float64 \
                and self.q_d.shape == law.q_shape and self.terms.restoring is self._built_restoring:
            tau = compiled_law.pd_gravity(q, v, law.ints, law.buf, law.ci, self.q_d, self.Kp, self.Kd, law.gravity)
            if tau.shape[0]:
                return tau
        e = self.terms.space.position_error(q, self.q_d)
        return self.Kp @ e - self.Kd @ v + self.terms.gravity(q)

    def record(self, t: float, q: np.ndarray, v: np.ndarray) -> dict[str, float]:
        terms = self.terms
        e, e_dot = terms.space.error(q, v, self.q_d, self._zero)
        M, C = terms.inertia(q), terms.coriolis(q, v)
        skew = 0.5 * v @ (terms.inertia_rate(q, v) - 2 * C) @ v
        w, current_work = v, 0.0
        water = terms.current(q, v)
        if water is not None:
            v_c, vc_dot = water
            w = v - v_c
            current_work = v @ (C @ v - terms.coriolis(q, w) @ w + M @ vc_dot)
        dissipation = v @ self.Kd @ v
        D = terms.damping_matrix(q, v)
        if D is not None:
            dissipation += v @ D @ w
        return {"V": 0.5 * v @ M @ v + 0.5 * e @ self.Kp @ e,
                "V_dot": -dissipation + skew + current_work + e @ self.Kp @ (e_dot + v), "skew_term": skew,
                "tracking_error": terms.physical_error(q, self.q_d), "v_norm": float(np.linalg.norm(v)),
                "tau_norm": float(np.linalg.norm(self.torque(t, q, v)))}
