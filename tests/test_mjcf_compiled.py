"""MJCF read through MuJoCo's compiler: one file per feature in tests/data/mjcf/, couplings,
closed loops and locked joints.

Reference: MuJoCo's own ``mj_fullM`` and ``qfrc_bias`` of the same file
(``tests/mujoco_reference.py``), at random states; couplings by ``G`` written here from the
file's ``polycoef``; locked joints by MuJoCo's M at the locked values, their rows removed.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import rel
from mujoco_reference import MujocoReference, agreement, compile_mjcf

DATA = Path(__file__).parent / "data" / "mjcf"
#: Different recursions on the same compiled model: measured 1e-16..1e-15 (see test_mjcf.py).
MUJOCO_TOL = 1e-12
FEATURES = ["include", "frame", "replicate", "two_top_level_bodies", "mesh_inertia", "contype_zero_mass",
            "settotalmass", "inertiagrouprange", "eulerseq_axisangle", "limits", "gravity", "free_joint"]


@pytest.fixture(autouse=True)
def _quiet_mujoco(monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)                  # MuJoCo would write MUJOCO_LOG.TXT here


@pytest.mark.filterwarnings("ignore:.*settotalmass.*deprecated")
@pytest.mark.parametrize("name", FEATURES)
def test_each_feature_on_its_own_root_agrees_with_mujoco(name):
    path = DATA / f"{name}.xml"
    r = vmpin.load(path, root="fixed")
    m, tau = agreement(r, MujocoReference(compile_mjcf(path), r.model), states=4)
    assert m <= MUJOCO_TOL and tau <= MUJOCO_TOL, (m, tau)


@pytest.mark.filterwarnings("ignore:.*settotalmass.*deprecated")
@pytest.mark.parametrize("name", ["include", "replicate", "free_joint"])
def test_each_feature_under_a_free_flyer_agrees_with_mujoco(name):
    """The vehicle is the first body (MuJoCo: a free joint added to it), or the file's free joint."""
    path = DATA / f"{name}.xml"
    r = vmpin.load(path)
    own = name == "free_joint"
    m, tau = agreement(r, MujocoReference(compile_mjcf(path, free_root=not own), r.model), states=4)
    assert m <= MUJOCO_TOL and tau <= MUJOCO_TOL, (m, tau)


def test_masses_are_mujocos():
    """settotalmass rescales, mesh and contype=0 geoms weigh, group 4 geoms do not (inertiagrouprange)."""
    for name in ("settotalmass", "mesh_inertia", "contype_zero_mass", "inertiagrouprange"):
        with pytest.warns() if name == "settotalmass" else _nothing():
            r = vmpin.load(DATA / f"{name}.xml", root="fixed")
        mj = mujoco.MjModel.from_xml_path(str(DATA / f"{name}.xml"))
        assert r.mass == pytest.approx(float(mj.body_mass.sum()), rel=1e-14), name
    # independent of MuJoCo: the tetrahedron (0.3 x 0.2 x 0.1 legs) has volume 0.001 m^3
    assert vmpin.load(DATA / "mesh_inertia.xml", root="fixed").mass == pytest.approx(2000 * 0.001 + 1000 * 0.001)
    assert vmpin.load(DATA / "settotalmass.xml", root="fixed").mass == pytest.approx(5.0)


class _nothing:
    def __enter__(self):
        return None

    def __exit__(self, *exc):
        return False


def test_gravity_of_the_option_is_kept_and_acts_as_in_mujoco():
    """``<option gravity="1.5 0 0">``: the weights' generalized force is MuJoCo's qfrc_bias at rest."""
    path = DATA / "gravity.xml"
    r = vmpin.load(path, root="fixed")
    np.testing.assert_array_equal(r.model.gravity.linear, [1.5, 0, 0])
    mj = mujoco.MjModel.from_xml_path(str(path))
    d = mujoco.MjData(mj)
    rng = np.random.default_rng(1)
    for _ in range(3):
        q = rng.uniform(-2, 2, r.nv)
        d.qpos[:], d.qvel[:] = q, 0
        mujoco.mj_forward(mj, d)
        g = r.formulation("body").restoring(q)
        assert rel(g, d.qfrc_bias) <= MUJOCO_TOL


def test_limits_as_mujoco_decided_them():
    r = vmpin.load(DATA / "limits.xml", root="fixed")
    lo, hi, names = r.model.lowerPositionLimit, r.model.upperPositionLimit, list(r.model.names)
    spin, auto, slide = (r.model.joints[names.index(n)].idx_q for n in ("free_spin", "auto", "slide"))
    assert lo[spin] == -np.inf and hi[spin] == np.inf                   # limited="false": unlimited
    np.testing.assert_allclose([lo[auto], hi[auto]], np.radians([-45, 60]), rtol=1e-15)   # autolimits, degrees
    np.testing.assert_allclose([lo[slide], hi[slide]], [-0.1, 0.2], rtol=1e-15)
    np.testing.assert_allclose(r.model.armature, [0, 0.3, 0])
    np.testing.assert_allclose(r.model.damping, [0, 0, 2])


# --- couplings, loops and locks --------------------------------------------------------------
def test_a_linear_joint_equality_is_a_coupling_and_a_single_joint_one_is_held():
    """finger2 - ref2 = 0.003 + 2 (finger1 - ref1): finger2 = 2 finger1 + 0.003 + 0.02 - 2 * 0.01;
    thumb - 0 = 0.2: locked there. M_red = G^T M G with MuJoCo's M at the coupled state."""
    path = DATA / "joint_equality.xml"
    r = vmpin.load(path, root="fixed")
    (m,) = r.mimic.mimics
    assert (m.joint, m.mimicked, m.multiplier) == ("finger2", "finger1", 2.0)
    assert m.offset == pytest.approx(0.003, abs=1e-15)
    assert "thumb" not in list(r.model.names) and any("locked 'thumb' = 0.2" in n for n in r.notes)
    mj = mujoco.MjModel.from_xml_path(str(path))
    mj.opt.gravity[:] = 0
    d = mujoco.MjData(mj)
    f1, f2, th = (mj.joint(n).qposadr[0] for n in ("finger1", "finger2", "thumb"))
    G = np.zeros((3, 1))
    G[f1, 0], G[f2, 0] = 1.0, 2.0                       # thumb held: no column
    f = r.formulation("body")
    rng = np.random.default_rng(2)
    for _ in range(3):
        q, v = f.random_state(rng)
        (x,), (xdot,) = q, v
        d.qpos[[f1, f2, th]] = x, 2 * x + 0.003, 0.2
        d.qvel[:] = G @ [xdot]
        mujoco.mj_forward(mj, d)
        M = np.zeros((3, 3))
        mujoco.mj_fullM(mj, d, M)
        assert rel(f.inertia(q), G.T @ M @ G) <= MUJOCO_TOL
        assert rel(f.coriolis(q, v) @ v, G.T @ d.qfrc_bias) <= MUJOCO_TOL


def test_a_nonlinear_coupling_is_refused_naming_both_joints():
    with pytest.raises(vmpin.InvalidModel, match=r"couples joint 'j2' to joint 'j1' by a polynomial of degree 2"):
        vmpin.load(DATA / "joint_equality_nonlinear.xml")


def test_a_closed_loop_is_refused_naming_the_constraint_bodies_and_joints():
    with pytest.raises(vmpin.InvalidModel) as info:
        vmpin.load(DATA / "connect_loop.xml")
    message = str(info.value)
    assert "<equality><connect 'close'> between bodies 'coupler' and 'rocker' closes a kinematic loop" in message
    assert message.endswith("crank_joint, coupler_joint, rocker_joint") and "\n" not in message


def test_a_loop_with_some_joints_locked_names_the_rest():
    with pytest.raises(vmpin.InvalidModel, match=r"--lock JOINT\[=VALUE\]\): coupler_joint$"):
        vmpin.load(DATA / "connect_loop.xml", lock={"crank_joint": 0.3, "rocker_joint": None})


def test_a_locked_loop_loads_and_the_rest_is_mujocos_at_the_locked_values():
    """M of the free joint = MuJoCo's M at the locked values, the locked rows removed."""
    path = DATA / "connect_loop.xml"
    values = {"crank_joint": 0.3, "coupler_joint": None, "rocker_joint": -0.2}
    r = vmpin.load(path, root="fixed", lock=values)
    assert list(r.model.names)[1:] == ["tool_joint"]
    mj = mujoco.MjModel.from_xml_path(str(path))
    d = mujoco.MjData(mj)
    for q in (-1.0, 0.4, 2.5):
        for name, value in {**values, "coupler_joint": 0.0, "tool_joint": q}.items():
            d.qpos[mj.joint(name).qposadr[0]] = value
        mujoco.mj_forward(mj, d)
        M = np.zeros((mj.nv, mj.nv))
        mujoco.mj_fullM(mj, d, M)
        k = mj.joint("tool_joint").dofadr[0]
        assert rel(r.formulation("body").inertia(np.array([q])), M[[k]][:, [k]]) <= MUJOCO_TOL


def test_locking_a_urdf_joint_removes_its_row_and_column():
    """Reference: Pinocchio's crba of the unlocked model at the locked value, the row removed."""
    path = Path(__file__).parent / "data" / "models" / "urdf_gantry_arm.urdf"
    full = vmpin.load(path, root="fixed")
    name = full.model.names[2]
    r = vmpin.load(path, root="fixed", lock={name: 0.25})
    assert name not in list(r.model.names) and r.nv == full.nv - 1
    keep = [k for k in range(full.nv) if k != full.model.joints[2].idx_v]
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = pin.randomConfiguration(r.model, -np.ones(r.nq), np.ones(r.nq))
        q_full = np.insert(q, full.model.joints[2].idx_q, 0.25)
        M = pin.crba(full.model, full.model.createData(), q_full)
        M = np.triu(M) + np.triu(M, 1).T
        assert rel(r.formulation("body").inertia(q), M[np.ix_(keep, keep)]) <= 1e-13, rng


def test_bad_locks_say_what_is_wrong():
    with pytest.raises(vmpin.InvalidModel, match=r"lock: joint 'nope' is not in the model \(its joints: "):
        vmpin.load(DATA / "limits.xml", lock={"nope": 1.0})
    with pytest.raises(vmpin.InvalidModel, match=r"joint 's' is a JointModelSpherical with 4 coordinates"):
        vmpin.load(DATA / "free_joint.xml", lock={"s": 0.3})


def test_cli_lock_loads_the_loop_and_a_bad_lock_exits_2():
    path = str(DATA / "connect_loop.xml")
    run = [sys.executable, "-m", "vmpin", "check", path, "--samples", "2", "--no-refine", "--formulation", "body"]
    refused = subprocess.run(run, capture_output=True, text=True)
    assert refused.returncode == 2 and "closes a kinematic loop" in refused.stderr
    assert "Traceback" not in refused.stderr
    locked = subprocess.run(run + ["--lock", "crank_joint=0.3", "--lock", "coupler_joint", "--lock",
                                   "rocker_joint=-0.2"], capture_output=True, text=True)
    assert locked.returncode in (0, 1) and "locked 'crank_joint' = 0.3" in locked.stdout + locked.stderr
    bad = subprocess.run(run + ["--lock", "crank_joint=abc"], capture_output=True, text=True)
    assert bad.returncode == 2 and "'abc' is not a number" in bad.stderr and "Traceback" not in bad.stderr


def test_a_locked_loop_says_how_far_from_closed_it_is():
    """The four-bar at crank 0.3, rocker -0.2 (both about y): the connect's anchors are apart by
    |R_y(0.3) (0.3, 0, 0.2) - (0.3, 0, 0) - R_y(-0.2) (0, 0, 0.2)| (closed form); 0 at the home."""
    from vmpin.models.mujoco_equality import read_equalities
    from vmpin.models.mujoco_tree import tree_model

    mj = mujoco.MjModel.from_xml_path(str(DATA / "connect_loop.xml"))
    (loop,) = read_equalities(mj, tree_model(mj, "x"), "x").loops

    def R_y(a):
        return np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])

    expected = np.linalg.norm(R_y(0.3) @ [0.3, 0, 0.2] - np.array([0.3, 0, 0]) - R_y(-0.2) @ [0, 0, 0.2])
    values = {"crank_joint": 0.3, "coupler_joint": None, "rocker_joint": -0.2}
    assert loop.gap(mj, values) == pytest.approx(expected, rel=1e-12)
    assert loop.gap(mj, dict.fromkeys(values)) <= 1e-15
    r = vmpin.load(DATA / "connect_loop.xml", root="fixed", lock=values)
    assert any("m from closed (MuJoCo's kinematics)" in note for note in r.notes)
