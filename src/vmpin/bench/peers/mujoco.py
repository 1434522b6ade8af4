"""MuJoCo: ``mj_fullM`` after ``mj_kinematics``, ``mj_comPos`` and ``mj_makeM`` (no Coriolis
matrix: ``qfrc_bias`` after ``mj_rne`` is timed as its ``C v``)."""

from __future__ import annotations

import numpy as np

from ...models.robot import Robot
from ...state import base_rotation
from .common import joint_coordinates, urdf_text

MODULE = "mujoco"
PACKAGE = "mujoco"


def build(robot: Robot, pstates):
    import mujoco

    spec = mujoco.MjSpec.from_string(urdf_text(robot))
    root = spec.worldbody.first_body()
    root.add_freejoint()
    m = spec.compile()
    d = mujoco.MjData(m)
    if m.nv != robot.nv:
        raise ValueError(f"MuJoCo's model has nv {m.nv}, Pinocchio's {robot.nv}")
    names, angles = joint_coordinates(robot)
    qadr = np.array([m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)] for n in names], dtype=int)
    dadr = np.array([m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)] for n in names], dtype=int)
    make_m = getattr(mujoco, "mj_makeM", None) or mujoco.mj_crb
    full = np.zeros((m.nv, m.nv))
    # mj_fullM(m, dst, qM) before MuJoCo 3.4; mj_fullM(m, d, dst) since
    new_api = hasattr(d, "M") and not hasattr(d, "qM")
    fullM = (lambda: mujoco.mj_fullM(m, d, full)) if new_api else (lambda: mujoco.mj_fullM(m, full, d.qM))
    states = []
    for q, v in pstates:
        qpos, qvel = np.zeros(m.nq), np.zeros(m.nv)
        qpos[:3], qpos[3:7] = q[:3], [q[6], q[3], q[4], q[5]]       # MuJoCo quaternion is w x y z
        qpos[qadr] = angles(q)
        R = base_rotation(q)
        qvel[:3], qvel[3:6] = R @ v[:3], v[3:6]                       # world linear, body angular
        qvel[dadr] = v[6:]
        states.append((qpos, qvel))

    def inertia(s):
        d.qpos[:] = s[0]
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        make_m(m, d)
        fullM()
        return full

    def bias(s):
        d.qpos[:] = s[0]
        d.qvel[:] = s[1]
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        mujoco.mj_comVel(m, d)
        mujoco.mj_rne(m, d, 0, d.qfrc_bias)
        return d.qfrc_bias

    return {"inertia": (inertia, states, "MuJoCo mj_kinematics + mj_comPos + mj_makeM + mj_fullM"),
            "coriolis": (bias, states, "MuJoCo mj_rne bias C v + gravity (no Coriolis matrix)")}
