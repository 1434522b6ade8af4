"""SDF models read by vmpin's SDF reader (``models/sdf_files.py``).

Reference: a URDF twin written by hand (``tests/data/sdf/sdf_rov_twin.urdf``: the same robot,
each pose worked out the URDF way), loaded by the URDF path: M, damping and restoring forces of
the two must agree at random states; and the refusals, each with its message.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import vmpin
from conftest import rel

DATA = Path(__file__).parent / "data" / "sdf"
ROV = DATA / "sdf_rov" / "model.sdf"
MODELS = DATA / "models"
#: The reader composes poses in double precision (1e-17 m of round-off on 0.1 m offsets) where the
#: twin writes the exact decimals: measured 1e-16 relative; 1e-12 catches any frame mistake.
TWIN_TOL = 1e-12


@pytest.fixture(scope="module")
def pair():
    return vmpin.load(ROV, package_dirs=[MODELS]), vmpin.load(DATA / "sdf_rov_twin.urdf")


def test_the_sdf_model_is_its_urdf_twin(pair):
    sdf, twin = pair
    assert list(sdf.model.names) == list(twin.model.names)
    assert sdf.name == "sdf_rov" and sdf.source == str(ROV)
    assert set(sdf.hydrodynamics.links) == {"hull", "upper"} and sdf.hydrodynamics.fluid_density == 1025
    f, g = sdf.formulation("body"), twin.formulation("body")
    rng = np.random.default_rng(0)
    for _ in range(4):
        q, v = g.random_state(rng)
        assert rel(f.inertia(q), g.inertia(q)) <= TWIN_TOL
        assert rel(f.damping(q, v), g.damping(q, v)) <= TWIN_TOL
        assert rel(f.restoring(q), g.restoring(q)) <= TWIN_TOL
        assert rel(f.coriolis(q, v), g.coriolis(q, v)) <= TWIN_TOL
    np.testing.assert_allclose(sdf.model.lowerPositionLimit, twin.model.lowerPositionLimit, rtol=0, atol=0)
    np.testing.assert_allclose(sdf.model.damping, twin.model.damping)


def test_the_include_resolves_from_the_resource_path(monkeypatch):
    monkeypatch.setenv("GZ_SIM_RESOURCE_PATH", str(MODELS))
    r = vmpin.load(ROV)
    assert "gripper::finger" in r.links


def _model(tmp_path, inner: str, name: str = "m.sdf") -> Path:
    path = tmp_path / name
    path.write_text(f'<sdf version="1.9"><model name="m"><link name="a"><inertial><mass>1</mass></inertial></link>'
                    f'{inner}</model></sdf>')
    return path


@pytest.mark.parametrize("inner, words", [
    ('<link name="b"/><joint name="j" type="gearbox"><parent>a</parent><child>b</child></joint>',
     "joint 'j' has type 'gearbox'"),
    ('<link name="b"/><joint name="j" type="screw"><parent>a</parent><child>b</child></joint>',
     "joint 'j' has type 'screw'"),
    ('<include><uri>model://nowhere</uri></include>', "no model 'nowhere' in package_dirs"),
    ('<link name="b"><pose relative_to="nothing">0 0 0 0 0 0</pose></link>', "frame 'nothing' is not in the model"),
    ('<link name="b"><pose>0 0 1</pose></link>', "link 'b' <pose>: 3 numbers, expected 6"),
])
def test_sdf_refusals_say_what_and_where(tmp_path, inner, words):
    path = _model(tmp_path, inner)
    with pytest.raises(vmpin.InvalidModel) as info:
        vmpin.load(path)
    assert words in str(info.value) and "m.sdf" in str(info.value) and "\n" not in str(info.value)


def test_a_world_file_says_one_model_is_read(tmp_path):
    path = tmp_path / "world.sdf"
    path.write_text('<sdf version="1.9"><world name="w"/></sdf>')
    with pytest.raises(vmpin.InvalidModel, match="one <model> is read; this one has a <world>"):
        vmpin.load(path)


def test_the_written_urdf_is_removed_when_the_process_ends():
    import subprocess
    import sys

    code = ("import vmpin, warnings; warnings.simplefilter('ignore'); "
            f"r = vmpin.load({str(ROV)!r}, package_dirs=[{str(MODELS)!r}]); print(r.path)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    written = Path(out.stdout.strip().splitlines()[-1])
    assert written.name.endswith(".urdf") and "vmpin-sdf-" in str(written)
    assert not written.exists() and not written.parent.exists()


def _ball_wrist_by_hand() -> "pin.Model":
    """ball_wrist/model.sdf built joint by joint in Pinocchio from the file's numbers: the shoulder
    frame is the arm link's pose, the ball joint's frame 0.02 m back along the wrist link's x (its
    pose is relative to its child), the finger hinge 0.1 m on from the wrist link."""
    import pinocchio as pin

    def inertia(m, c, ixx, iyy, izz, ixy=0.0):
        return pin.Inertia(m, np.array(c), np.array([[ixx, ixy, 0], [ixy, iyy, 0], [0, 0, izz]]))

    def pose(xyz, rpy=(0.0, 0.0, 0.0)):
        return pin.SE3(pin.rpy.rpyToMatrix(*rpy), np.array(xyz, dtype=float))

    model = pin.Model()
    root = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "root_joint")
    model.appendBodyToJoint(root, inertia(20, [0, 0, 0], 0.8, 1.5, 1.7), pin.SE3.Identity())
    shoulder = model.addJoint(root, pin.JointModelRY(), pose([0.4, 0, -0.1], (0, 0.3, 0)), "shoulder")
    model.appendBodyToJoint(shoulder, inertia(1.5, [0.15, 0, 0], 0.002, 0.012, 0.012), pin.SE3.Identity())
    ball = model.addJoint(shoulder, pin.JointModelSpherical(), pose([0.3, 0, 0], (0.2, 0, 0.1)) * pose([-0.02, 0, 0]),
                          "wrist_ball")
    model.appendBodyToJoint(ball, inertia(0.4, [0.06, 0.01, 0], 0.0006, 0.0009, 0.0011, 0.0001), pin.SE3.Identity())
    hinge = model.addJoint(ball, pin.JointModelRZ(), pose([0.12, 0, 0]), "finger_hinge")
    model.appendBodyToJoint(hinge, inertia(0.1, [0.03, 0, 0], 0.00002, 0.00005, 0.00005), pin.SE3.Identity())
    return model


def test_an_sdf_ball_joint_is_a_spherical_joint():
    import pinocchio as pin

    r = vmpin.load(DATA / "ball_wrist" / "model.sdf")
    kinds = [r.model.joints[j].shortname() for j in range(1, r.model.njoints)]
    assert kinds == ["JointModelFreeFlyer", "JointModelRY", "JointModelSpherical", "JointModelRZ"]
    assert any("ball joint 'wrist_ball'" in note for note in r.notes)
    ref = _ball_wrist_by_hand()
    data, ref_data = r.model.createData(), ref.createData()
    rng = np.random.default_rng(0)
    body = r.formulation("body")
    for _ in range(10):
        q, v = r.random_state(rng)
        M = pin.crba(ref, ref_data, q)
        assert rel(pin.crba(r.model, data, q), M) < 1e-13
        assert rel(body.inertia(q), M) < 1e-12
        assert rel(body.bias(q, v), pin.rnea(ref, ref_data, q, v, np.zeros(r.nv))
                   - pin.computeGeneralizedGravity(ref, ref_data, q)) < 1e-12
    report = vmpin.check(r, ["body", "euler-zyx"], samples=40)
    assert report.ok                                    # a ball joint is compact: body bounded, by proof
    assert report.formulations["body"].bounded.argument == "proof"
