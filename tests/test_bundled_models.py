"""Checks of the bundled models in src/vmpin/urdf/ (see src/vmpin/urdf/README.md for where their numbers come from).

Every expected number below is hard-coded from the model's joint list, never parsed from
the README: if a model file changes its joints or masses, these tests must fail until the
README and this file are updated together.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

URDF_DIR = Path(__file__).resolve().parents[1] / "src" / "vmpin" / "urdf"
MJCF_PATH = URDF_DIR / "ball_wrist_rov.xml"

FF = "JointModelFreeFlyer"

# name -> (nq, nv, total mass [kg], Pinocchio joint types from joint 1 on).
# nq/nv count the free-flyer root that vmpin adds (nq 7, nv 6) plus the chain:
# revolute joints with limits load as JointModelRX/RY/RZ (nq 1, nv 1), URDF `planar` as
# JointModelPlanar (nq 4 = x, y, cos, sin; nv 3), URDF `floating` as JointModelFreeFlyer
# (nq 7, nv 6). Fixed joints add nothing: Pinocchio merges their child link into the parent.
URDF_MODELS = {
    # free-flyer + 6 revolute: nq 7 + 6 = 13, nv 6 + 6 = 12; mass 1862.87 (RexROV) + 12 + 63
    "uvms_rov_arm6.urdf": (13, 12, 1937.87, [FF, "JointModelRZ", "JointModelRY", "JointModelRY",
                                             "JointModelRX", "JointModelRY", "JointModelRX"]),
    # free-flyer + 4 revolute: nq 7 + 4 = 11, nv 6 + 4 = 10; mass 13.5 + 0.1 + 0.25 + 0.3 + 0.25 + 0.25
    "bluerov2_heavy_arm4.urdf": (11, 10, 14.65, [FF, "JointModelRZ", "JointModelRY", "JointModelRY",
                                                 "JointModelRX"]),
    # free-flyer + 7 revolute: nq 7 + 7 = 14, nv 6 + 7 = 13; mass 800 + 2 * 20 + 10 + 80
    "space_robot_arm7.urdf": (14, 13, 930.0, [FF, "JointModelRZ", "JointModelRY", "JointModelRZ",
                                              "JointModelRY", "JointModelRZ", "JointModelRY",
                                              "JointModelRZ"]),
    # free-flyer + 3 revolute: nq 7 + 3 = 10, nv 6 + 3 = 9; mass 1.2 + 4 * 0.075 + 0.05 + 0.75
    "aerial_arm3.urdf": (10, 9, 2.3, [FF, "JointModelRZ", "JointModelRY", "JointModelRY"]),
    # free-flyer + planar + 2 revolute + floating + revolute:
    # nq 7 + 4 + 1 + 1 + 7 + 1 = 21, nv 6 + 3 + 1 + 1 + 6 + 1 = 18; mass 40 + 4 + 2 + 1.5 + 1 + 0.3
    "planar_floating.urdf": (21, 18, 48.8, [FF, "JointModelPlanar", "JointModelRY", "JointModelRY",
                                            FF, "JointModelRX"]),
}

# MJCF: <freejoint/> (nq 7, nv 6) + 3 hinges (1, 1) + ball (nq 4, nv 3); gripper is welded.
MJCF_NQ, MJCF_NV, MJCF_MASS = 14, 12, 12.2

N_RANDOM = 5
BIG = 1e10  # anything beyond this is treated as "no limit" (URDF free-flyer: +-1.8e308)


# ---------------------------------------------------------------- helpers


def assert_physical_inertia(mass: float, inertia: np.ndarray, what: str) -> None:
    """Positive mass; symmetric positive-definite rotational inertia at the CoM whose
    principal moments satisfy the triangle inequality (I1 + I2 >= I3 for every ordering)."""
    assert mass > 0.0, f"{what}: mass {mass} <= 0"
    inertia = np.asarray(inertia, dtype=float)
    scale = max(np.abs(inertia).max(), 1e-300)
    assert np.allclose(inertia, inertia.T, atol=1e-12 * scale, rtol=0), f"{what}: not symmetric"
    eig = np.linalg.eigvalsh(inertia)
    assert eig.min() > 0.0, f"{what}: principal moments {eig} not all positive"
    tol = 1e-9 * eig.max()
    for k in range(3):
        others = eig.sum() - eig[k]
        assert others >= eig[k] - tol, f"{what}: triangle inequality fails, moments {eig}"


def urdf_inertials(path: Path) -> list[tuple[str, float, np.ndarray]]:
    """(link name, mass, 3x3 inertia in the inertial frame) for every link, via xml.etree."""
    out = []
    for link in ET.parse(path).getroot().iter("link"):
        inertial = link.find("inertial")
        if inertial is None:
            continue
        mass = float(inertial.find("mass").get("value"))
        a = {k: float(v) for k, v in inertial.find("inertia").attrib.items()}
        inertia = np.array([[a["ixx"], a["ixy"], a["ixz"]],
                            [a["ixy"], a["iyy"], a["iyz"]],
                            [a["ixz"], a["iyz"], a["izz"]]])
        out.append((link.get("name"), mass, inertia))
    return out


def mjcf_inertials(path: Path) -> list[tuple[str, float, np.ndarray]]:
    """(body name, mass, 3x3 inertia in the inertial frame) for every MJCF body."""
    out = []
    for body in ET.parse(path).getroot().iter("body"):
        inertial = body.find("inertial")
        assert inertial is not None, f"body {body.get('name')} has no explicit <inertial>"
        mass = float(inertial.get("mass"))
        if inertial.get("diaginertia") is not None:
            inertia = np.diag([float(x) for x in inertial.get("diaginertia").split()])
        else:
            xx, yy, zz, xy, xz, yz = (float(x) for x in inertial.get("fullinertia").split())
            inertia = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
        out.append((body.get("name"), mass, inertia))
    return out


def random_configuration(model: pin.Model, rng: np.random.Generator) -> np.ndarray:
    """Random valid q: own base pose (translation, unit quaternion), joints from
    pin.randomConfiguration with every unbounded limit replaced by +-2."""
    lower = model.lowerPositionLimit.copy()
    upper = model.upperPositionLimit.copy()
    lower[~np.isfinite(lower) | (np.abs(lower) > BIG)] = -2.0
    upper[~np.isfinite(upper) | (np.abs(upper) > BIG)] = 2.0
    pin.seed(int(rng.integers(1, 2**31 - 1)))
    q = pin.randomConfiguration(model, lower, upper)
    assert model.joints[1].shortname() == FF
    w, x, y, z = rng.normal(size=4)
    quat = pin.Quaternion(w, x, y, z)
    quat.normalize()
    q[0:3] = rng.uniform(-20.0, 20.0, size=3)
    q[3:7] = quat.coeffs()  # x y z w
    assert np.all(np.isfinite(q))
    assert pin.isNormalized(model, q)
    return q


def assert_spd(M: np.ndarray, what: str) -> None:
    scale = np.abs(M).max()
    assert np.allclose(M, M.T, atol=1e-12 * scale, rtol=0), f"{what}: M not symmetric"
    eig = np.linalg.eigvalsh(M)
    assert eig.min() > 0.0, f"{what}: M not positive definite, eigenvalues {eig}"
    np.linalg.cholesky(M)


# ---------------------------------------------------------------- URDF models


@pytest.fixture(params=sorted(URDF_MODELS), ids=lambda n: n.removesuffix(".urdf"))
def urdf_model(request):
    name = request.param
    path = URDF_DIR / name
    assert path.is_file(), f"missing bundled model {path}"
    model = pin.buildModelFromUrdf(str(path), pin.JointModelFreeFlyer())
    return name, path, model


def test_urdf_loads_with_free_flyer_root(urdf_model):
    name, _, model = urdf_model
    nq, nv, _, joint_types = URDF_MODELS[name]
    assert model.joints[1].shortname() == FF
    assert model.parents[1] == 0
    assert (model.nq, model.nv) == (nq, nv)
    assert [model.joints[i].shortname() for i in range(1, model.njoints)] == joint_types


def test_urdf_total_mass_matches_xml(urdf_model):
    name, path, model = urdf_model
    xml_mass = sum(m for _, m, _ in urdf_inertials(path))
    pin_mass = sum(model.inertias[i].mass for i in range(1, model.njoints))
    assert pin_mass == pytest.approx(xml_mass, rel=1e-12)
    assert pin.computeTotalMass(model) == pytest.approx(xml_mass, rel=1e-12)
    assert xml_mass == pytest.approx(URDF_MODELS[name][2], rel=1e-12)


def test_urdf_every_link_has_physical_inertia(urdf_model):
    name, path, model = urdf_model
    root = ET.parse(path).getroot()
    inertials = urdf_inertials(path)
    # every link carries mass, so fixed-joint merging can never leave a massless body
    assert len(inertials) == len(root.findall("link"))
    for link, mass, inertia in inertials:
        assert_physical_inertia(mass, inertia, f"{name}:{link}")
    # and after Pinocchio merged fixed links (and for rotated inertial frames)
    for i in range(1, model.njoints):
        Y = model.inertias[i]
        assert_physical_inertia(Y.mass, Y.inertia, f"{name}: body of joint {model.names[i]}")


def test_urdf_visuals_are_coloured_primitives(urdf_model):
    name, path, _ = urdf_model
    root = ET.parse(path).getroot()
    colours = {m.get("name") for m in root.findall("material") if m.find("color") is not None}
    for link in root.findall("link"):             # the robot's links, not a <gazebo> plugin's
        visuals = link.findall("visual")
        assert visuals, f"{name}:{link.get('name')} has no <visual>"
        for vis in visuals:
            shapes = [child.tag for child in vis.find("geometry")]
            assert shapes and set(shapes) <= {"box", "cylinder", "sphere"}, (name, shapes)
            assert vis.find("material").get("name") in colours
    assert root.find(".//mesh") is None


def test_urdf_parses_with_yourdfpy(urdf_model):
    yourdfpy = pytest.importorskip("yourdfpy")
    _, path, _ = urdf_model
    robot = yourdfpy.URDF.load(str(path), load_meshes=False, build_scene_graph=False)
    assert robot.validate()


def test_urdf_crba_is_spd_at_random_configurations(urdf_model):
    name, _, model = urdf_model
    data = model.createData()
    rng = np.random.default_rng(20120401)
    for _ in range(N_RANDOM):
        q = random_configuration(model, rng)
        M = pin.crba(model, data, q).copy()
        assert_spd(M, name)
        # body formulation: M does not depend on the base pose (paper, Property 1)
        q2 = q.copy()
        q2[:7] = random_configuration(model, rng)[:7]
        M2 = pin.crba(model, data, q2)
        assert np.allclose(M, M2, atol=1e-9 * np.abs(M).max(), rtol=0)


def test_planar_floating_has_non_euclidean_joints_inside_the_chain():
    model = pin.buildModelFromUrdf(str(URDF_DIR / "planar_floating.urdf"), pin.JointModelFreeFlyer())
    kinds = {model.names[i]: model.joints[i].shortname() for i in range(1, model.njoints)}
    assert kinds["deck_planar"] == "JointModelPlanar"
    assert kinds["tool_float"] == FF
    planar = model.getJointId("deck_planar")
    inner = model.getJointId("tool_float")
    assert 1 < planar < inner  # both strictly inside the chain, after the root free-flyer
    assert (model.joints[planar].nq, model.joints[planar].nv) == (4, 3)
    assert (model.joints[inner].nq, model.joints[inner].nv) == (7, 6)
    assert model.parents[planar] == 1
    assert model.parents[inner] != 0


# ---------------------------------------------------------------- MJCF model


@pytest.fixture(scope="module")
def mjcf_models():
    mujoco = pytest.importorskip("mujoco")
    assert MJCF_PATH.is_file(), f"missing bundled model {MJCF_PATH}"
    model = pin.buildModelFromMJCF(str(MJCF_PATH))
    mjm = mujoco.MjModel.from_xml_path(str(MJCF_PATH))
    return mujoco, model, mjm


def test_mjcf_loads_in_pinocchio_and_mujoco(mjcf_models):
    _, model, mjm = mjcf_models
    assert model.joints[1].shortname() == FF
    assert model.parents[1] == 0
    assert model.jointPlacements[1].isIdentity()
    spherical = [i for i in range(1, model.njoints)
                 if model.joints[i].shortname() == "JointModelSpherical"]
    assert len(spherical) == 1 and spherical[0] > 1
    assert (model.joints[spherical[0]].nq, model.joints[spherical[0]].nv) == (4, 3)
    assert (model.nq, model.nv) == (MJCF_NQ, MJCF_NV)
    assert (mjm.nq, mjm.nv) == (MJCF_NQ, MJCF_NV)


def test_mjcf_masses_and_inertias(mjcf_models):
    _, model, mjm = mjcf_models
    inertials = mjcf_inertials(MJCF_PATH)
    for body, mass, inertia in inertials:
        assert_physical_inertia(mass, inertia, f"ball_wrist_rov:{body}")
    for i in range(1, model.njoints):
        Y = model.inertias[i]
        assert_physical_inertia(Y.mass, Y.inertia, f"ball_wrist_rov: body of {model.names[i]}")
    xml_mass = sum(m for _, m, _ in inertials)
    assert xml_mass == pytest.approx(MJCF_MASS, rel=1e-12)
    assert pin.computeTotalMass(model) == pytest.approx(xml_mass, rel=1e-12)
    assert float(np.sum(mjm.body_mass)) == pytest.approx(xml_mass, rel=1e-12)


def _mj_qpos(mujoco, model, mjm, q):
    """Pinocchio q -> MuJoCo qpos (quaternions x y z w -> w x y z), matched by joint name;
    also checks that both order the velocity coordinates identically."""
    qpos = np.zeros(mjm.nq)
    for j in range(1, model.njoints):
        jid = mujoco.mj_name2id(mjm, mujoco.mjtObj.mjOBJ_JOINT, model.names[j])
        assert jid >= 0, model.names[j]
        assert mjm.jnt_dofadr[jid] == model.joints[j].idx_v
        a, iq, kind = mjm.jnt_qposadr[jid], model.joints[j].idx_q, model.joints[j].shortname()
        if kind == FF:
            qpos[a:a + 3] = q[iq:iq + 3]
            qpos[a + 3] = q[iq + 6]
            qpos[a + 4:a + 7] = q[iq + 3:iq + 6]
        elif kind == "JointModelSpherical":
            qpos[a] = q[iq + 3]
            qpos[a + 1:a + 4] = q[iq:iq + 3]
        else:
            assert model.joints[j].nq == 1, kind
            qpos[a] = q[iq]
    return qpos


def _mj_mass_matrix(mujoco, mjm, qpos):
    d = mujoco.MjData(mjm)
    d.qpos[:] = qpos
    mujoco.mj_forward(mjm, d)
    M = np.zeros((mjm.nv, mjm.nv))
    mujoco.mj_fullM(mjm, d, M)
    return M


def test_mjcf_crba_matches_mujoco_at_neutral(mjcf_models):
    # At the neutral pose the base is at the origin with identity orientation, where MuJoCo's
    # free-joint velocity [world linear; body angular] equals Pinocchio's body twist.
    mujoco, model, mjm = mjcf_models
    q0 = pin.neutral(model)
    np.testing.assert_allclose(_mj_qpos(mujoco, model, mjm, q0), mjm.qpos0, atol=0)
    M_pin = pin.crba(model, model.createData(), q0)
    M_mj = _mj_mass_matrix(mujoco, mjm, mjm.qpos0)
    assert_spd(M_pin, "ball_wrist_rov neutral")
    np.testing.assert_allclose(M_pin, M_mj, atol=1e-12 * np.abs(M_mj).max(), rtol=0)


def test_mjcf_crba_matches_mujoco_at_random_configurations(mjcf_models):
    # Away from identity orientation: v_pin = T v_mj with T = blockdiag(R^T, I), R the base
    # rotation, so M_mj = T^T M_pin T.
    mujoco, model, mjm = mjcf_models
    data = model.createData()
    rng = np.random.default_rng(7)
    for _ in range(N_RANDOM):
        q = random_configuration(model, rng)
        M_pin = pin.crba(model, data, q).copy()
        assert_spd(M_pin, "ball_wrist_rov")
        T = np.eye(model.nv)
        T[:3, :3] = pin.Quaternion(q[3:7]).matrix().T
        M_mj = _mj_mass_matrix(mujoco, mjm, _mj_qpos(mujoco, model, mjm, q))
        np.testing.assert_allclose(T.T @ M_pin @ T, M_mj, atol=1e-10 * np.abs(M_mj).max(), rtol=0)
