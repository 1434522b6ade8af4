"""Cross-checks against references outside vmpin's own algebra: the physical
meaning of each velocity, MuJoCo's mass matrix, Fossen's rigid-body C, and
Pinocchio's composite Euler-angle joint."""

from __future__ import annotations

import re
import textwrap

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import rel, robot


# --- what each formulation's velocity means physically -------------------------------
@pytest.mark.parametrize("name", ["falcon_bravo7_no_ee", "uvms_rov_arm6"])
def test_base_velocities_mean_what_the_names_say(name):
    r = robot(name)
    q_pin, v_pin = r.random_state(11)
    data = r.model.createData()
    pin.forwardKinematics(r.model, data, q_pin, v_pin)
    world_aligned = pin.getVelocity(r.model, data, 1, pin.LOCAL_WORLD_ALIGNED).vector  # [pdot; omega_world]
    spatial = pin.getVelocity(r.model, data, 1, pin.WORLD).vector                     # [v_O; omega_world]
    tol = 1e-12 * np.abs(v_pin).max()
    _, v_mixed = r.formulation("mixed").from_pinocchio(q_pin, v_pin)
    np.testing.assert_allclose(v_mixed[:6], world_aligned, atol=tol)
    _, v_inertial = r.formulation("inertial").from_pinocchio(q_pin, v_pin)
    np.testing.assert_allclose(v_inertial[:6], spatial, atol=tol)
    q_e, v_e = r.formulation("euler-zyx").from_pinocchio(q_pin, v_pin)
    np.testing.assert_allclose(v_e[:3], world_aligned[:3], atol=tol)
    np.testing.assert_allclose(pin.rpy.rpyToMatrix(*q_e[3:6]), data.oMi[1].rotation, atol=1e-12)
    assert np.all(v_e[6:] == v_pin[6:])


# --- MuJoCo ---------------------------------------------------------------------------
mujoco = pytest.importorskip("mujoco", reason="the dev extra installs mujoco")


def mujoco_model_of(r: vmpin.Robot):
    """MuJoCo's own parse of the same file; URDFs get a free joint on the root body."""
    if r.path.suffix == ".xml":
        return mujoco.MjModel.from_xml_path(str(r.path))
    text = r.path.read_text()
    text = re.sub(r"<(visual|collision)\b.*?</\1>", "", text, flags=re.S)   # no mesh files needed
    spec = mujoco.MjSpec.from_string(text)
    spec.compiler.fusestatic = False
    spec.worldbody.first_body().add_freejoint()
    return spec.compile()


# planar_floating has a free joint inside the chain, which MuJoCo cannot represent;
# anymal_kinova's base inertia has two zero principal moments, which MuJoCo refuses.
MUJOCO_ROBOTS = ["falcon_bravo7_no_ee", "borinot", "talos", "uvms_rov_arm6", "space_robot_arm7",
                 "aerial_arm3", "ball_wrist_rov"]


@pytest.mark.parametrize("name", MUJOCO_ROBOTS)
def test_body_inertia_equals_mujoco_full_mass_matrix(name):
    """MuJoCo's free joint velocity is [pdot (world); omega (body)]: v_mj = blockdiag(R, I) v_body.
    Joints are matched by name; Pinocchio's armature (SRDF rotor inertias) is not in the URDF."""
    r = robot(name)
    mj = mujoco_model_of(r)
    mjd = mujoco.MjData(mj)
    body = r.formulation("body")
    order = [0, 1, 2, 3, 4, 5]
    for jid in range(2, r.model.njoints):
        joint = r.model.joints[jid]
        start = mj.jnt_dofadr[mujoco.mj_name2id(mj, mujoco.mjtObj.mjOBJ_JOINT, r.model.names[jid])]
        order += list(range(start, start + joint.nv))
    for seed in range(3):
        q_pin, _ = r.random_state(seed)
        qpos = np.zeros(mj.nq)
        qpos[:3], qpos[3:7] = q_pin[:3], np.roll(q_pin[3:7], 1)          # MuJoCo quaternion is w x y z
        for jid in range(2, r.model.njoints):
            joint = r.model.joints[jid]
            adr = mj.jnt_qposadr[mujoco.mj_name2id(mj, mujoco.mjtObj.mjOBJ_JOINT, r.model.names[jid])]
            qj = q_pin[joint.idx_q:joint.idx_q + joint.nq]
            if joint.shortname().startswith("JointModelRUB"):
                qj = [np.arctan2(qj[1], qj[0])]
            elif joint.shortname() == "JointModelSpherical":
                qj = np.roll(qj, 1)
            qpos[adr:adr + len(qj)] = qj
        mjd.qpos[:] = qpos
        mujoco.mj_forward(mj, mjd)
        M_mj = np.zeros((mj.nv, mj.nv))
        mujoco.mj_fullM(mj, mjd, M_mj)
        S = np.eye(r.nv)
        S[:3, :3] = pin.XYZQUATToSE3(q_pin[:7]).rotation
        M_expected = S.T @ M_mj[np.ix_(order, order)] @ S + np.diag(r.model.armature)
        assert rel(body.inertia(q_pin), M_expected) <= 1e-9


# --- Fossen's closed form for one rigid body ---------------------------------------------
def fossen_m2c(M: np.ndarray, nu: np.ndarray) -> np.ndarray:
    """Fossen (2011), rigid-body Coriolis matrix from a 6x6 inertia, written from the book."""
    def S(x):
        return np.array([[0, -x[2], x[1]], [x[2], 0, -x[0]], [-x[1], x[0], 0]])
    M = 0.5 * (M + M.T)
    a = M[:3, :3] @ nu[:3] + M[:3, 3:] @ nu[3:]
    b = M[3:, :3] @ nu[:3] + M[3:, 3:] @ nu[3:]
    return np.block([[np.zeros((3, 3)), -S(a)], [-S(a), -S(b)]])


def test_free_rigid_body_coriolis_equals_fossen(tmp_path):
    urdf = tmp_path / "brick.urdf"
    urdf.write_text(textwrap.dedent("""\
        <robot name="brick"><link name="brick"><inertial>
          <origin xyz="0.1 -0.2 0.05" rpy="0.3 -0.2 0.7"/><mass value="12.5"/>
          <inertia ixx="1.2" ixy="0.0" ixz="0.0" iyy="2.1" iyz="0.0" izz="2.9"/>
        </inertial></link></robot>"""))
    r = vmpin.load(urdf)
    body = r.formulation("body")
    for seed in range(3):
        q, v = body.random_state(np.random.default_rng(seed))
        M = body.inertia(q)
        assert rel(body.coriolis(q, v), fossen_m2c(M, v)) <= 1e-12


# --- Pinocchio's composite Euler-angle root ------------------------------------------------
def composite_euler_model(path) -> pin.Model:
    root = pin.JointModelComposite()
    root.addJoint(pin.JointModelTranslation())
    root.addJoint(pin.JointModelSphericalZYX())
    return pin.buildModelFromUrdf(str(path), root)


@pytest.mark.parametrize("name", ["falcon_bravo7_no_ee", "borinot", "uvms_rov_arm6", "anymal_kinova"])
def test_euler_inertia_equals_crba_of_composite_root(name):
    """Composite(Translation, SphericalZYX): q = [p, yaw, pitch, roll, joints], v = [pdot, rates
    in (yaw, pitch, roll) order, qdot]; its CRBA (not its Coriolis, docs/conventions.md) is an independent M."""
    r = robot(name)
    comp = composite_euler_model(r.path)
    data = comp.createData()
    f = r.formulation("euler-zyx")
    perm = np.arange(r.nv)
    perm[3:6] = [5, 4, 3]                                     # composite v = v_euler[perm]
    for seed in range(3):
        q, _ = f.random_state(np.random.default_rng(seed))
        q_comp = np.concatenate([q[:3], q[3:6][::-1], q[6:]])
        M_comp = pin.crba(comp, data, q_comp)
        M_expected = M_comp[np.ix_(perm, perm)] + np.diag(r.model.armature)
        assert rel(f.inertia(q), M_expected) <= 1e-10


def test_euler_inertia_is_singular_at_pitch_half_pi_and_exact_near_it():
    r = robot("falcon_bravo7_no_ee")
    f = r.formulation("euler-zyx")
    q, _ = f.random_state(np.random.default_rng(0))
    comp = composite_euler_model(r.path)
    for pitch in (np.pi / 2, -np.pi / 2, np.pi / 2 - 1e-7):
        q[4] = pitch
        M = f.inertia(q)
        q_comp = np.concatenate([q[:3], q[3:6][::-1], q[6:]])
        perm = np.arange(r.nv)
        perm[3:6] = [5, 4, 3]
        assert rel(M, pin.crba(comp, comp.createData(), q_comp)[np.ix_(perm, perm)]) <= 1e-10
        s = np.linalg.svd(M, compute_uv=False)
        if abs(abs(pitch) - np.pi / 2) < 1e-12:
            assert s[-1] <= 1e-12 * s[0]
        else:
            assert s[-1] <= 1e-10 * s[0]     # sigma_min ~ cos(pitch)^2 ~ 1e-14 relative
    body = r.formulation("body")
    q_pin, _ = f.to_pinocchio(q, np.zeros(f.nv))
    s_body = np.linalg.svd(body.inertia(q_pin), compute_uv=False)
    assert s_body[-1] >= 1e-6 * s_body[0]
