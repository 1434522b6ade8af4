"""An inverse-dynamics reference with the fluid: Pinocchio's RNEA plus each link's fluid wrench.

``torque(q, v, a)`` is ``tau`` of ``M v_dot + C v (+ D v_r + g) = tau`` computed without the
paper's ``P_i``/``W_i`` objects and without ``added_mass.py``: Pinocchio's ``forwardKinematics``
gives each joint's twist ``nu_j`` and spatial acceleration ``a_j`` (its frame), the fluid's
wrench on link j is Kirchhoff's

    f_j = -(A_j a_r,j + nu_r,j x* A_j nu_r,j) - D_j(nu_r,j) nu_r,j + buoyancy,
    nu_r,j = nu_j - nu_c,j,   a_r,j = a_j + nu_j x nu_c,j        (nu_c,j = [R_j^T v_c; 0])

(spatial algebra by ``pin.Motion``/``pin.Force``), and ``pin.rnea(..., fext)`` runs the recursion
with those external wrenches. ``vmpin.check`` judges every formulation's ``M a + C v``
against it (gravity, damping and current off), so a wrong ``C_A`` in a user's formulation is
caught even where its ``Mdot - 2C`` is skew.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from .environment import Environment


class Reference:
    """``tau`` of the full equations by Pinocchio's RNEA with the fluid's wrenches as ``fext``."""

    def __init__(self, environment: Environment, data: pin.Data | None = None) -> None:
        """``data``: a ``pin.Data`` of the environment's model to run in (the robot's own, so that
        a check holds one Data, whose size is cubic in nv; every call recomputes what it reads);
        default a new one. The model is this reference's own copy (it sets its gravity per call)."""
        self.env = environment
        self.model = pin.Model(environment.model)
        self.data = self.model.createData() if data is None else data

    def torque(self, q: np.ndarray, v: np.ndarray, a: np.ndarray, *, restoring: bool = False,
               damping: bool = False, current: bool = False) -> np.ndarray:
        """``tau`` at Pinocchio's ``(q, v, a)``; gravity and buoyancy with ``restoring``, the
        hydrodynamic damping with ``damping``, the environment's current with ``current``."""
        env, model, data = self.env, self.model, self.data
        model.gravity = env.model.gravity if restoring else pin.Motion.Zero()
        pin.forwardKinematics(model, data, q, v, a)
        v_c = env.current if current else np.zeros(3)
        fext = [pin.Force.Zero() for _ in range(model.njoints)]

        def relative(j: int) -> tuple[pin.Motion, pin.Motion]:
            nu, acc = data.v[j], data.a[j]
            nu_c = pin.Motion(data.oMi[j].rotation.T @ v_c, np.zeros(3))
            return nu - nu_c, acc + nu.cross(nu_c)

        for k, A in zip(env.added_links, env.added_mass):
            j = int(k) + 1
            nu_r, a_r = relative(j)
            h = pin.Force(A @ nu_r.vector)
            fext[j] -= pin.Force(A @ a_r.vector) + nu_r.cross(h)
        if damping:
            for body in env.damped:
                nu_r, _ = relative(body.joint)
                nu_b = nu_r.vector if body.X is None else body.X @ nu_r.vector
                f_b = body.record.damping(nu_b) @ nu_b
                fext[body.joint] -= pin.Force(f_b if body.X is None else body.X.T @ f_b)
        if restoring:
            g = np.asarray(env.model.gravity.linear)
            for b in env.restoring_terms.bodies:
                up = data.oMi[b.joint].rotation.T @ (-env.restoring_terms.rho * b.volume * g)
                fext[b.joint] += pin.Force(up, np.cross(b.center, up))
        return pin.rnea(model, data, q, v, a, fext).copy()
