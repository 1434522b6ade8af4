"""Models as users bring them from elsewhere: xacro, pybullet-era URDF quirks, URDF planar
joints with their axis, and arms mounted on wet hulls.

References: a hand-written URDF twin of the xacro file (Pinocchio's crba of it); the plane of a
planar joint from forward kinematics and the weight's generalized force (closed form: m g
along the plane when gravity lies in it, 0 when it is the normal); the mounted robot's M00 by
the closed form of a body at rest (total mass plus the hull's added mass along x).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import rel

DATA = Path(__file__).parent / "data"
XACRO = DATA / "xacro"
ARM_XACRO = XACRO / "vmpin_arm_description" / "urdf" / "arm.urdf.xacro"
LINK = '<link name="{0}"><inertial><mass value="{1}"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>' \
       '</inertial></link>'


def _crba(model: pin.Model, q: np.ndarray) -> np.ndarray:
    M = pin.crba(model, model.createData(), q)
    return np.triu(M) + np.triu(M, 1).T


# --- xacro -------------------------------------------------------------------------------------
def test_xacro_with_a_package_dir_and_an_arg_is_its_urdf_twin():
    r = vmpin.load(ARM_XACRO, package_dirs=[XACRO], xacro_args={"forearm": "0.8"})
    twin = vmpin.load(XACRO / "arm_twin.urdf")
    assert r.notes[0] == "expanded by xacro with forearm:=0.8" and r.source == str(ARM_XACRO)
    rng = np.random.default_rng(0)
    for _ in range(3):
        q = pin.randomConfiguration(twin.model, -np.ones(twin.nq), np.ones(twin.nq))
        # xacro evaluates m l^2 / 12 in Python; the twin writes it to 16 digits
        assert rel(_crba(r.model, q), _crba(twin.model, q)) <= 1e-14, rng


def test_xacro_default_arg_and_its_own_package_found_from_the_file():
    r = vmpin.load(ARM_XACRO)
    assert r.mass == pytest.approx(23.0)
    fore = r.model.inertias[r.model.getJointId("elbow")]
    assert fore.lever[0] == pytest.approx(0.25)              # default forearm 0.5: the CoM at l/2


def test_xacro_failures_say_xacro_the_file_and_what_is_missing(tmp_path):
    missing = tmp_path / "missing_pkg.xacro"
    missing.write_text('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                       '<xacro:include filename="$(find nowhere_pkg)/x.xacro"/></robot>')
    with pytest.raises(vmpin.InvalidModel, match=r"missing_pkg.xacro: xacro: \$\(find nowhere_pkg\): no package "
                                                 r"'nowhere_pkg'"):
        vmpin.load(missing)
    needs = tmp_path / "needs_arg.urdf.xacro"
    needs.write_text('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="$(arg who)"/></robot>')
    with pytest.raises(vmpin.InvalidModel, match=r"xacro could not expand it: \$\(arg who\) has no value: .*"
                                                 r"--xacro-arg who:=VALUE"):
        vmpin.load(needs)


def test_a_urdf_that_is_xacro_is_expanded_and_an_unexpanded_one_says_so(tmp_path):
    xacro_in = tmp_path / "xacro_in.urdf"
    xacro_in.write_text('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                        '<xacro:property name="m" value="2"/>' + LINK.format("a", "${m}") + "</robot>")
    r = vmpin.load(xacro_in)
    assert r.mass == pytest.approx(2.0) and "this .urdf file is xacro" in r.notes[0]
    plain = tmp_path / "unexpanded.urdf"
    plain.write_text('<robot name="r">\n' + LINK.format("a", "${m}") + "</robot>")
    with pytest.raises(vmpin.InvalidModel, match=r"this file needs xacro: an unexpanded xacro expression \$\{...\} at line 2"):
        vmpin.load(plain)


def test_cli_package_dir_and_xacro_arg(tmp_path):
    run = [sys.executable, "-m", "vmpin", "check", str(ARM_XACRO), "--package-dir", str(XACRO), "--xacro-arg",
           "forearm:=0.8", "--samples", "2", "--no-refine", "--formulation", "body"]
    out = subprocess.run(run, capture_output=True, text=True, cwd=tmp_path)
    assert out.returncode in (0, 1) and "expanded by xacro with forearm:=0.8" in out.stdout, out.stderr
    bad = subprocess.run(run[:5] + ["--xacro-arg", "forearm=0.8"], capture_output=True, text=True, cwd=tmp_path)
    assert bad.returncode == 2 and "give NAME:=VALUE" in bad.stderr and "Traceback" not in bad.stderr


# --- pybullet-era quirks -----------------------------------------------------------------------
def test_a_nul_byte_after_the_robot_and_blank_lines_before_xml_are_read_with_a_note(tmp_path):
    body = '<?xml version="1.0"?>\n<robot name="r">' + LINK.format("a", "2") + "</robot>\n"
    quirky = tmp_path / "quirky.urdf"
    quirky.write_bytes(b"\n\n" + body.encode() + b"\0")
    r = vmpin.load(quirky)
    assert r.mass == pytest.approx(2.0) and r.source == str(quirky)
    assert "NUL byte(s) after the end and the blank lines before <?xml" in r.notes[0]
    inside = tmp_path / "nul_inside.urdf"
    inside.write_bytes(body.replace("<link", "<\0link").encode())
    with pytest.raises(vmpin.InvalidModel, match="NUL bytes"):
        vmpin.load(inside)


# --- URDF planar axis ----------------------------------------------------------------------------
def _sled(tmp_path, axis: str) -> vmpin.Robot:
    path = tmp_path / f"sled_{axis.replace(' ', '')}.urdf"
    path.write_text('<robot name="sled">' + LINK.format("wall", "5") + LINK.format("sled", "2") +
                    f'<joint name="slide" type="planar"><parent link="wall"/><child link="sled"/>'
                    f'<origin xyz="0.1 0.2 0.3" rpy="0.1 0.2 0.3"/><axis xyz="{axis}"/></joint></robot>')
    return vmpin.load(path, root="fixed")


@pytest.mark.parametrize("axis", ["1 0 0", "0 1 1", "0 0 1"])
def test_a_planar_joint_moves_in_the_plane_normal_to_its_axis(tmp_path, axis):
    r = _sled(tmp_path, axis)
    model, data = r.model, r.model.createData()
    origin = pin.SE3(pin.rpy.rpyToMatrix(0.1, 0.2, 0.3), np.array([0.1, 0.2, 0.3]))
    normal = origin.rotation @ (np.array([float(x) for x in axis.split()]) / np.linalg.norm([float(x) for x in axis.split()]))
    rest = pin.neutral(model)
    pin.framesForwardKinematics(model, data, rest)
    sled = model.getFrameId("sled")
    assert np.allclose(data.oMf[sled].homogeneous, origin.homogeneous, atol=1e-15)       # q = 0: the URDF pose
    rng = np.random.default_rng(4)
    for _ in range(3):
        q = pin.integrate(model, rest, rng.normal(size=3))
        pin.framesForwardKinematics(model, data, q)
        pose = data.oMf[sled]
        assert abs(normal @ (pose.translation - origin.translation)) <= 1e-14        # stays in the plane
        assert np.allclose(pose.rotation @ origin.rotation.T @ normal, normal, atol=1e-14)   # turns about the normal
    g = r.formulation("body").restoring(np.array(pin.integrate(model, rest, rng.normal(size=3))))
    in_plane = 9.81 * 2 * np.linalg.norm(np.cross(normal, [0, 0, 1]))          # m g sin(angle to the vertical)
    assert np.linalg.norm(g[:2]) == pytest.approx(in_plane, rel=1e-12, abs=1e-12)


# --- mount keeps hydrodynamics --------------------------------------------------------------------
def test_mount_keeps_the_hulls_added_mass_and_its_buoyancy():
    hull = vmpin.load(DATA / "hydro" / "gz_rov_arm.urdf")
    arm = DATA / "models" / "mjcf_arm_no_freejoint.xml"
    r = vmpin.mount(arm, hull, pin.SE3(np.eye(3), np.array([0.0, 0.0, -0.3])))
    assert r.hydrodynamics is not None and set(r.hydrodynamics.links) == set(hull.hydrodynamics.links)
    assert r.hydrodynamics.fluid_density == hull.hydrodynamics.fluid_density
    q = pin.neutral(r.model)
    f = r.formulation("body")
    M = f.inertia(f.from_pinocchio(q, None)[0])
    # at rest with every link aligned with the hull, M00 = total mass + the hull's -xDotU (10 kg)
    assert M[0, 0] == pytest.approx(r.mass + 10.0, rel=1e-12)


def test_a_package_uri_in_a_xacro_include_resolves_from_the_package_dirs(tmp_path):
    path = tmp_path / "uses_package.urdf.xacro"
    path.write_text('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                    '<xacro:include filename="package://vmpin_arm_description/urdf/link.xacro"/>'
                    '<xacro:rod name="only" m="3" l="0.4"/></robot>')
    r = vmpin.load(path, package_dirs=[XACRO])
    assert r.mass == pytest.approx(3.0)
    assert r.model.inertias[1].inertia[1, 1] == pytest.approx(3 * 0.4 ** 2 / 12)        # m l^2 / 12 at the CoM
