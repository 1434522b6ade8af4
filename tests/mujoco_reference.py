"""MuJoCo as an independent reference for M and the bias of an MJCF file (test helper).

MuJoCo computes ``M`` (``mj_fullM``) and ``qfrc_bias`` (``C v``, gravity off) with its own
recursions from its own compiler's reading of the file, so agreement with a vmpin robot
checks Pinocchio's parser, vmpin's rebuilding of the model and the formulation at once.

Coordinates: MuJoCo's joints are matched to the robot's by name; a free joint's qpos is
``(p, w x y z)`` and its qvel ``(world linear, body angular)``, Pinocchio's free-flyer
``(p, x y z w)`` and ``(body linear, body angular)``; ball joints ``w x y z`` against
``x y z w``, velocities in the body frame in both. With ``v_mj = S v_pin`` (``S`` has ``R``
in the free joint's linear block), ``a_mj = S a_pin + Sdot v_pin`` where the linear block of
``Sdot v`` is ``R (omega x v_lin)``, and the generalized forces map as ``tau_pin = S^T tau_mj``.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pinocchio as pin

from conftest import rel


def compile_mjcf(path, *, free_root: bool = False) -> mujoco.MjModel:
    """The MJCF at ``path`` compiled by MuJoCo with gravity off; ``free_root`` adds a free joint
    to the first body of the world body (what vmpin's free-flyer vehicle is)."""
    spec = mujoco.MjSpec.from_file(str(path))
    if free_root:
        spec.worldbody.first_body().add_freejoint()
    model = spec.compile()
    model.opt.gravity[:] = 0.0
    return model


class MujocoReference:
    """``M`` and ``M a + C v`` of a MuJoCo model in a Pinocchio model's coordinates."""

    def __init__(self, mj: mujoco.MjModel, model: pin.Model) -> None:
        self.mj, self.model = mj, model
        self.data = mujoco.MjData(mj)
        if mj.nv != model.nv:
            raise ValueError(f"MuJoCo nv {mj.nv}, Pinocchio nv {model.nv}")
        free = [j for j in range(mj.njnt) if mj.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
        self.joints = []          # (pin joint id, mj joint id)
        for j in range(1, model.njoints):
            kind = model.joints[j].shortname()
            if kind == "JointModelFreeFlyer":
                mj_id = free.pop(0)
            else:
                mj_id = mujoco.mj_name2id(mj, mujoco.mjtObj.mjOBJ_JOINT, model.names[j])
                if mj_id < 0:
                    raise KeyError(f"joint '{model.names[j]}' is not in the MuJoCo model")
            self.joints.append((j, mj_id))

    def state(self, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """MuJoCo's (qpos, qvel) and the velocity map S of a Pinocchio (q, v)."""
        qpos, qvel, S = np.zeros(self.mj.nq), np.zeros(self.mj.nv), np.zeros((self.mj.nv, self.model.nv))
        for j, m in self.joints:
            joint = self.model.joints[j]
            iq, iv, nq, nv = joint.idx_q, joint.idx_v, joint.nq, joint.nv
            aq, av = self.mj.jnt_qposadr[m], self.mj.jnt_dofadr[m]
            kind = joint.shortname()
            S[av:av + nv, iv:iv + nv] = np.eye(nv)
            if kind == "JointModelFreeFlyer":
                R = pin.Quaternion(q[iq + 3:iq + 7]).toRotationMatrix()
                qpos[aq:aq + 3] = q[iq:iq + 3]
                qpos[aq + 3:aq + 7] = [q[iq + 6], q[iq + 3], q[iq + 4], q[iq + 5]]
                S[av:av + 3, iv:iv + 3] = R
            elif kind == "JointModelSpherical":
                qpos[aq:aq + 4] = [q[iq + 3], q[iq], q[iq + 1], q[iq + 2]]
            else:
                assert nq == nv == 1, kind
                qpos[aq] = q[iq]
        qvel[:] = S @ v
        return qpos, qvel, S

    def inertia_and_force(self, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(M, M a + C v)`` in the Pinocchio model's coordinates, from MuJoCo."""
        qpos, qvel, S = self.state(q, v)
        acc = S @ a
        for j, m in self.joints:
            joint = self.model.joints[j]
            if joint.shortname() == "JointModelFreeFlyer":
                iv, av = joint.idx_v, self.mj.jnt_dofadr[m]
                R = S[av:av + 3, iv:iv + 3]
                acc[av:av + 3] += R @ np.cross(v[iv + 3:iv + 6], v[iv:iv + 3])
        d = self.data
        d.qpos[:], d.qvel[:] = qpos, qvel
        mujoco.mj_forward(self.mj, d)
        M = np.zeros((self.mj.nv, self.mj.nv))
        mujoco.mj_fullM(self.mj, d, M)
        tau = M @ acc + d.qfrc_bias
        return S.T @ M @ S, S.T @ tau


def agreement(robot: vmpin.Robot, reference: MujocoReference, seed: int = 0, states: int = 5) -> tuple[float, float]:
    """max relative differences of M and of M a + C v (body formulation) against MuJoCo."""
    f = robot.formulation("body")
    rng = np.random.default_rng(seed)
    worst_m = worst_tau = 0.0
    for _ in range(states):
        q, v = f.random_state(rng)
        a = rng.normal(size=f.nv)
        M_ref, tau_ref = reference.inertia_and_force(q, v, a)
        M = f.inertia(q)
        worst_m = max(worst_m, rel(M, M_ref))
        worst_tau = max(worst_tau, rel(M @ a + f.coriolis(q, v) @ v, tau_ref))
    return worst_m, worst_tau
