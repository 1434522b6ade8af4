"""vmpin.mount on everyday pairs: a ROS-style vehicle (its hull is 'base_link') and the arms of
example-robot-data, whose names clash with the vehicle's or with each other."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin

ROV = Path(__file__).parent / "data" / "models" / "urdf_rov_base_link.urdf"
SHARED = Path(__file__).parent / "data" / "models" / "urdf_arm_shared_names.urdf"
ARMS = ["ur5", "panda", "kinova", "z1", "so100", "bravo7_no_ee"]


def mounted(arm, vehicle=ROV, **kw) -> tuple[vmpin.Robot, list[str]]:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = vmpin.mount(arm, vehicle, frame="arm_mount", **kw)
    return r, [str(w.message) for w in caught if issubclass(w.category, vmpin.NameConflictWarning)]


@pytest.mark.parametrize("arm", ARMS)
def test_every_example_robot_data_arm_mounts_and_checks(arm):
    r, _ = mounted(arm)
    alone = vmpin.load(arm, root="fixed")
    assert r.model.joints[1].shortname() == "JointModelFreeFlyer" and r.links[0] == "base_link"
    assert r.nv == 6 + alone.nv
    assert r.mass == pytest.approx(vmpin.load(ROV).mass + alone.mass)
    report = vmpin.check(r, samples=4, seed=0, refine=False)
    assert report.ok, str(report)


def test_a_clash_is_prefixed_said_and_mapped_back():
    r, said = mounted("ur5")
    assert said and "base_link -> ur5/base_link" in said[0]
    assert r.renamed == {"ur5/base_link": "base_link"}
    assert r.model.existFrame("ur5/base_link") and r.model.existFrame("base_link")
    vehicle_body = r.model.frames[r.model.getFrameId("base_link", pin.FrameType.BODY)]
    assert vehicle_body.parentJoint == 1                                  # the vehicle keeps its own name
    assert any("renamed" in note for note in r.notes)


def test_the_same_arm_twice_gets_a_second_prefix():
    once, _ = mounted("ur5")
    twice, said = mounted("ur5", once)
    assert "shoulder_pan_joint -> ur5_2/shoulder_pan_joint" in said[0]
    assert twice.nv == once.nv + 6 and twice.renamed["ur5_2/base_link"] == "base_link"
    assert twice.renamed["ur5/base_link"] == "base_link"


def test_an_arm_whose_joint_and_link_share_a_name():
    """example-robot-data's z1 and so100 do: Pinocchio's appendModel looked them up by name only."""
    r, said = mounted(SHARED)
    assert r.model.existJointName("gripper") and r.model.existFrame("gripper", pin.FrameType.BODY)
    assert said and "base_link -> urdf_arm_shared_names/base_link" in said[0]


def test_the_arm_hangs_on_the_named_frame():
    r, _ = mounted(SHARED, placement=pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.01])))
    rov = vmpin.load(ROV)
    arm = vmpin.load(SHARED, root="fixed")
    q = pin.neutral(r.model)
    d = r.model.createData()
    pin.framesForwardKinematics(r.model, d, q)
    dv = rov.model.createData()
    pin.framesForwardKinematics(rov.model, dv, pin.neutral(rov.model))
    expected = dv.oMf[rov.model.getFrameId("arm_mount")] * pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.01])) \
        * arm.model.jointPlacements[1]
    np.testing.assert_allclose(d.oMi[r.model.getJointId("joint1")].homogeneous, expected.homogeneous, atol=1e-12)
    with pytest.raises(vmpin.VmpinError, match="has no frame 'nowhere'; its frames: .*arm_mount"), \
            pytest.warns(vmpin.NameConflictWarning):
        vmpin.mount(SHARED, ROV, frame="nowhere")


def test_mimic_joints_and_rotor_inertias_survive_the_mount():
    r, _ = mounted("panda")
    assert r.nv == 6 + 8 and [m.joint for m in r.mimic.mimics] == ["panda_finger_joint2"]
    arm = vmpin.load("talos_arm", root="fixed")
    assert arm.model.armature.max() > 0
    talos, _ = mounted("talos_arm")
    for j in range(1, arm.model.njoints):
        name = arm.model.names[j]
        a, b = arm.model.joints[j], talos.model.joints[talos.model.getJointId(name)]
        assert talos.model.armature[b.idx_v] == arm.model.armature[a.idx_v]
