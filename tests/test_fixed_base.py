"""A model on its own fixed base (root="fixed"): no vehicle, coordinates named after their joints,
every joint searched, only the formulations that apply."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import vmpin
from vmpin.formulations.base import pinocchio_rigid_translations, pinocchio_unbounded_coordinates

MODELS = Path(__file__).parent / "data" / "models"
GANTRY = MODELS / "urdf_gantry_arm.urdf"


@pytest.fixture(scope="module")
def gantry() -> vmpin.Robot:
    return vmpin.load(GANTRY, root="fixed")


def test_only_the_formulations_that_apply(gantry):
    assert not gantry.has_free_flyer
    assert gantry.formulations() == ["body", "pinocchio", "newton-euler"]
    with pytest.raises(vmpin.UnknownFormulation, match="needs a free-flyer base.*these apply: body, pinocchio, "
                                                       "newton-euler") as info:
        gantry.formulation("euler-zyx")
    assert info.value.known == ["body", "pinocchio", "newton-euler"]


def test_every_joint_is_searched_and_none_is_a_vehicle(gantry):
    """Every link is positive definite: a proof (issue 10), whose reason names the rail as a root
    slide M does not depend on; the descents move the two other joints."""
    report = vmpin.check(gantry, samples=5, seed=0)
    assert report.ok, str(report)
    text = str(report)
    assert "vehicle" not in text
    for fr in report.formulations.values():
        assert fr.bounded.argument == "proof", fr.bounded.reason
        assert "M does not depend on the root slides 'rail'" in fr.bounded.reason
        assert "projected descent" in fr.bounded.found_by["d1"]
        assert fr.bounded.pose_dependence.get("tested") is False
        assert fr.bounded.growth == {}


def test_unbounded_joints_are_named_after_themselves(tmp_path):
    """A hinge then a slide without range: the slide's reach makes M unbounded (predicted and found)."""
    path = tmp_path / "telescope.xml"
    inertial = '<inertial pos="0 0 0.1" mass="1" diaginertia="0.01 0.012 0.008"/>'
    path.write_text(f"<mujoco><worldbody><body name='a'><joint name='turn' axis='0 0 1'/>{inertial}"
                    f"<body name='b' pos='0.2 0 0'><joint name='reach' type='slide' axis='1 0 0'/>{inertial}"
                    "</body></body></worldbody></mujoco>")
    r = vmpin.load(path, root="fixed")
    assert pinocchio_unbounded_coordinates(r.model) == {1: "joint 'reach' (prismatic, no limits)"}
    assert pinocchio_rigid_translations(r.model) == set()
    report = vmpin.check(r, samples=5, seed=0)
    assert report.ok, str(report)
    body = report.formulations["body"]
    assert not body.expected.bounded and not body.bounded.holds
    assert "unbounded along joint 'reach'" in body.bounded.reason


def test_root_slides_translate_the_whole_robot(tmp_path):
    """The planar runner on its own root: M does not depend on rootx, rootz (a rigid translation)."""
    r = vmpin.load(MODELS / "mjcf_planar_root.xml", root="fixed")
    unbounded = pinocchio_unbounded_coordinates(r.model)
    assert unbounded == {0: "joint 'rootx' (prismatic, no limits)", 1: "joint 'rootz' (prismatic, no limits)"}
    assert pinocchio_rigid_translations(r.model) == {0, 1}
    report = vmpin.check(r, samples=5, seed=0)
    assert report.ok, str(report)
    assert all(fr.expected.bounded and fr.bounded.holds for fr in report.formulations.values())
    f = r.formulation("body")
    q, _ = f.random_state(np.random.default_rng(0))
    moved = q.copy()
    moved[:2] += [300.0, -40.0]
    np.testing.assert_allclose(f.inertia(moved), f.inertia(q), rtol=0, atol=1e-12)


def test_a_free_flyer_root_is_still_the_vehicle():
    r = vmpin.load(MODELS / "urdf_mimic_elbow.urdf")
    assert pinocchio_rigid_translations(r.model) == {0, 1, 2}
    assert list(pinocchio_unbounded_coordinates(r.model).values()) == ["vehicle x", "vehicle y", "vehicle z"]
