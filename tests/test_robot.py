"""Loading and mounting: every source kind ends with joint 1 a free-flyer."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import rel, robot
from vmpin.models.sources import bundled_models


@pytest.mark.filterwarnings("ignore::vmpin.SingularInertiaWarning")
@pytest.mark.parametrize("source", ["falcon_bravo7_no_ee", "bluevolta_bravo7_gripper", "hextilt", "b1_z1",
                                    "ur5", "uvms_rov_arm6", "ball_wrist_rov", "planar_floating"])
def test_every_source_gets_a_free_flyer_vehicle(source):
    r = vmpin.load(source)
    assert r.model.joints[1].shortname() == "JointModelFreeFlyer"
    assert sum(j.shortname() == "JointModelFreeFlyer" for j in r.model.joints) == \
        (2 if source == "planar_floating" else 1)
    assert len(r.links) == r.model.njoints - 1
    assert r.nq == r.model.nq and r.nv == r.model.nv


def test_fixed_base_arm_becomes_free_floating():
    arm = vmpin.load("ur5")
    assert arm.nv == 6 + 6
    assert arm.links[0] == "world"          # ur5's URDF root is a 'world' link fixed to base_link


def test_load_a_path_and_report_the_source(tmp_path):
    path = bundled_models()["uvms_rov_arm6"]
    r = vmpin.load(path)
    assert r.path == path.resolve() and r.source == str(path.resolve())
    assert vmpin.load("uvms_rov_arm6").source == "bundled:uvms_rov_arm6"
    assert robot("talos").source == "example-robot-data:talos"


def test_talos_keeps_its_rotor_armature():
    """Rotor inertias from the SRDF, as example-robot-data's own loader sets them."""
    import example_robot_data

    reference = example_robot_data.load("talos").model.armature
    np.testing.assert_array_equal(robot("talos").model.armature, reference)
    assert reference.max() == pytest.approx(0.1)


def test_massless_fingers_warn_error_or_lock():
    """bluevolta_bravo7_gripper's finger links have no inertia: M is singular."""
    with pytest.warns(vmpin.SingularInertiaWarning, match="bravo_finger1_joint"):
        r = vmpin.load("bluevolta_bravo7_gripper")
    eig = np.linalg.eigvalsh(r.formulation("body").inertia(pin.neutral(r.model)))
    assert eig.min() <= 1e-12 * eig.max()          # relative: round-off of an eigenvalue is ~n eps sigma_max
    with pytest.raises(vmpin.SingularInertia, match="bravo_finger1_joint"):
        vmpin.load("bluevolta_bravo7_gripper", massless="error")
    locked = vmpin.load("bluevolta_bravo7_gripper", massless="lock")
    assert locked.nv == r.nv - 2
    assert np.linalg.eigvalsh(locked.formulation("body").inertia(pin.neutral(locked.model))).min() > 0


def test_links_are_the_bodies_carried_by_each_joint():
    r = robot("falcon_bravo7_no_ee")
    assert r.links[0] == "falcon"
    assert r.links[1:] == ["link2", "link3", "link4", "link5", "link6", "link7"]


def test_unknown_name_suggests_close_ones():
    with pytest.raises(vmpin.ModelNotFound, match="did you mean falcon_bravo7_no_ee"):
        vmpin.load("falcon_bravo7_noee")
    with pytest.raises(vmpin.ModelNotFound, match="no such file"):
        vmpin.load("missing/robot.urdf")


def test_unknown_formulation_lists_known():
    with pytest.raises(vmpin.UnknownFormulation, match="known: body, pinocchio"):
        robot("borinot").formulation("lagrange")


def test_formulations_listed_in_order():
    assert robot("borinot").formulations() == ["body", "pinocchio", "newton-euler", "euler-zyx", "mixed",
                                                "inertial"]


def test_geometry_is_loaded_lazily_when_present():
    r = vmpin.load("borinot")
    assert "visual_model" not in r.__dict__
    assert r.visual_model is not None and r.visual_model.ngeoms > 0


# --- mount -------------------------------------------------------------------------------
def test_mount_arm_on_a_plain_vehicle_body():
    vehicle = {"mass": 250.0, "inertia": np.diag([40.0, 60.0, 70.0]), "com": [0.0, 0.0, 0.05], "name": "rov"}
    placement = pin.SE3(pin.rpy.rpyToMatrix(np.pi, 0, 0), np.array([0.4, 0.0, -0.2]))
    r = vmpin.mount("bravo7_no_ee", vehicle, placement)
    arm = vmpin.load("bravo7_no_ee", root="fixed")
    assert r.nv == 6 + arm.nv
    assert r.mass == pytest.approx(250.0 + arm.mass)   # arm.mass includes its fixed base link
    assert r.links[0] == "rov"
    # Independent reference: the composite rigid-body inertia of the whole system at the
    # neutral arm pose, as seen from the vehicle frame, from Pinocchio's own ccrba.
    q = pin.neutral(r.model)
    M = r.formulation("body").inertia(q)
    data = r.model.createData()
    pin.ccrba(r.model, data, q, np.zeros(r.nv))
    com_total = pin.centerOfMass(r.model, data, q)
    assert M[0, 0] == pytest.approx(r.mass)
    np.testing.assert_allclose(M[:3, 3:6] / r.mass, -pin.skew(com_total), atol=1e-9)


def test_mount_on_a_loaded_vehicle_and_a_free_flyer_arm():
    r = vmpin.mount("ur5", "uvms_rov_arm6", pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.8])))
    assert r.nv == robot("uvms_rov_arm6").nv + 6
    assert r.model.joints[1].shortname() == "JointModelFreeFlyer"


@pytest.mark.parametrize("vehicle, match", [
    ({"mass": -1.0, "inertia": np.eye(3)}, "mass must be positive"),
    ({"mass": 1.0, "inertia": np.diag([1.0, -1.0, 1.0])}, "positive definite"),
    ({"mass": 1.0}, "needs 'mass' and a 3x3 'inertia'"),
    (42, "vehicle must be"),
])
def test_mount_refuses_bad_vehicles(vehicle, match):
    with pytest.raises(vmpin.VmpinError, match=match):
        vmpin.mount("bravo7_no_ee", vehicle)


def test_mount_refuses_a_non_rotation():
    with pytest.raises(vmpin.VmpinError, match="rotation"):
        vmpin.mount("bravo7_no_ee", {"mass": 1.0, "inertia": np.eye(3)}, np.diag([2.0, 1.0, 1.0, 1.0]))


def test_mounted_dynamics_match_rnea():
    r = vmpin.mount("bravo7_no_ee", {"mass": 100.0, "inertia": np.diag([5.0, 6.0, 7.0])})
    model = r.model.copy()
    model.gravity.setZero()
    for name in r.formulations():
        f = r.formulation(name)
        q, v = f.random_state(np.random.default_rng(0))
        a = np.random.default_rng(1).normal(size=f.nv)
        q_pin, v_pin = f.to_pinocchio(q, v)
        T = f.velocity_transform(q)
        tau = T.T @ pin.rnea(model, model.createData(), q_pin, v_pin, T @ a + f.velocity_transform_dot(q, v) @ v)
        assert rel(f.inertia(q) @ a + f.coriolis(q, v) @ v, tau) <= 1e-9


def test_urdf_saved_as_xml_goes_to_the_urdf_parser(tmp_path):
    path = tmp_path / "rov.xml"
    path.write_text(bundled_models()["uvms_rov_arm6"].read_text())
    assert vmpin.load(path).nv == robot("uvms_rov_arm6").nv
