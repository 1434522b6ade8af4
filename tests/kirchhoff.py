"""Textbook references for the hydrodynamic tests, written here from the books, not from vmpin.

- :func:`inverse_dynamics`: a recursive Newton-Euler (Featherstone, *Rigid Body Dynamics
  Algorithms*, 2008, Sec. 5.3) whose links carry 6x6 symmetric inertias: each link's force is
  Kirchhoff's equations of a body in an ideal fluid (Lamb, *Hydrodynamics*, Sec. 124; Fossen 2011,
  Sec. 6.3) for the rigid body plus its added mass, the latter in the velocity relative to a
  constant, irrotational current, plus damping, weight and buoyancy. Only the tree's placements
  (``data.liMi``, ``data.oMi``) and joint axes (``data.joints[i].S``) come from Pinocchio.
- :func:`m2c`: Fossen's added-mass Coriolis matrix (2011, Thm. 3.2 / eq. 6.43; Python Vehicle
  Simulator ``gnc.m2c``), symmetrizing M first.
- :func:`gvect`: Fossen's restoring forces ``g(eta)`` (2011, eq. 4.6), NED / FRD frames.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin


def skew3(x):
    return np.array([[0.0, -x[2], x[1]], [x[2], 0.0, -x[0]], [-x[1], x[0], 0.0]])


def motion_cross(nu):
    """``nu x`` for twists [v; w]."""
    v, w = nu[:3], nu[3:]
    out = np.zeros((6, 6))
    out[:3, :3], out[:3, 3:], out[3:, 3:] = skew3(w), skew3(v), skew3(w)
    return out


def force_cross(nu):
    """``nu x* = -(nu x)^T``."""
    return -motion_cross(nu).T


def adjoint(M: pin.SE3):
    """Twist in the parent frame -> twist in the child frame, for the child placement ``M`` in the parent."""
    R, p = M.rotation, M.translation
    out = np.zeros((6, 6))
    out[:3, :3], out[3:, 3:] = R.T, R.T
    out[:3, 3:] = -R.T @ skew3(p)
    return out


def rigid_inertia(inertia: pin.Inertia):
    m, c, Ic = inertia.mass, inertia.lever, inertia.inertia
    C = skew3(c)
    return np.block([[m * np.eye(3), -m * C], [m * C, Ic - m * C @ C]])


def inverse_dynamics(model, links, q, v, a, *, gravity=np.zeros(3), rho=0.0, current=np.zeros(3)):
    """``tau`` of the robot in water. ``links[j]``: the bodies in water on joint j, each
    ``(X, A, damping(nu) -> D, volume, centre of buoyancy)`` in the body's own frame, ``X`` the
    map of joint j's twist to the body's (its placement's inverse adjoint). Joints: free-flyer
    (body twist) and 1-DoF revolute."""
    data = model.createData()
    pin.forwardKinematics(model, data, q)
    n = model.njoints
    nu, acc, f = [np.zeros(6)] * n, [np.zeros(6)] * n, [np.zeros(6) for _ in range(n)]
    for j in range(1, n):
        joint = model.joints[j]
        assert joint.shortname() in ("JointModelFreeFlyer", "JointModelRX", "JointModelRY", "JointModelRZ")
        S = np.asarray(data.joints[j].S).reshape(6, -1)
        qd, qdd = v[joint.idx_v:joint.idx_v + joint.nv], a[joint.idx_v:joint.idx_v + joint.nv]
        X = adjoint(data.liMi[j])
        nu[j] = X @ nu[model.parents[j]] + S @ qd
        acc[j] = X @ acc[model.parents[j]] + S @ qdd + motion_cross(nu[j]) @ (S @ qd)
        R = data.oMi[j].rotation
        I = rigid_inertia(model.inertias[j])
        fj = I @ acc[j] + force_cross(nu[j]) @ I @ nu[j]
        weight = model.inertias[j].mass * (R.T @ gravity)
        fj -= np.concatenate([weight, np.cross(model.inertias[j].lever, weight)])
        for X, A, damping, volume, cob in links.get(j, []):
            nu_b, acc_b = X @ nu[j], X @ acc[j]                # a fixed offset: the body's twist and acceleration
            Rb = R @ X[3:, 3:].T                               # X's rotation block is R_jb^T
            nu_c = np.concatenate([Rb.T @ current, np.zeros(3)])
            nu_r = nu_b - nu_c
            a_r = acc_b - (-motion_cross(nu_b) @ nu_c)         # d/dt nu_c = -nu x nu_c (constant in the world)
            fb = A @ a_r + force_cross(nu_r) @ A @ nu_r + damping(nu_r) @ nu_r
            buoyancy = -rho * volume * (Rb.T @ gravity)
            fb -= np.concatenate([buoyancy, np.cross(cob, buoyancy)])
            fj += X.T @ fb
        f[j] = fj
    tau = np.zeros(model.nv)
    for j in range(n - 1, 0, -1):
        joint = model.joints[j]
        S = np.asarray(data.joints[j].S).reshape(6, -1)
        tau[joint.idx_v:joint.idx_v + joint.nv] = S.T @ f[j]
        if model.parents[j] > 0:
            f[model.parents[j]] = f[model.parents[j]] + adjoint(data.liMi[j]).T @ f[j]
    return tau


def m2c(M, nu):
    """Fossen's ``C(nu)`` of a 6x6 inertia ``M`` (symmetrized first)."""
    M = 0.5 * (M + M.T)
    M11, M12, M21, M22 = M[:3, :3], M[:3, 3:], M[3:, :3], M[3:, 3:]
    nu1, nu2 = nu[:3], nu[3:]
    a = M11 @ nu1 + M12 @ nu2
    b = M21 @ nu1 + M22 @ nu2
    return np.block([[np.zeros((3, 3)), -skew3(a)], [-skew3(a), -skew3(b)]])


def gvect(W, B, theta, phi, r_g, r_b):
    """Fossen's ``g(eta)``: weight W and buoyancy B (N), pitch theta, roll phi, CoG r_g and CoB r_b
    in the FRD body frame (NED world, z down)."""
    st, ct, sp, cp = np.sin(theta), np.cos(theta), np.sin(phi), np.cos(phi)
    xg, yg, zg = r_g
    xb, yb, zb = r_b
    return np.array([(W - B) * st, -(W - B) * ct * sp, -(W - B) * ct * cp,
                     -(yg * W - yb * B) * ct * cp + (zg * W - zb * B) * ct * sp,
                     (zg * W - zb * B) * st + (xg * W - xb * B) * ct * cp,
                     -(xg * W - xb * B) * ct * sp - (yg * W - yb * B) * st])
