"""example-robot-data names load the robot the name means (the upstream loader's own model where
its __init__ changes it), or say what was loaded."""

from __future__ import annotations

import warnings

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import rel
from vmpin.models.sources import ERD_NAME_FIXES, example_robot_data_models, overrides_init


def upstream(name: str):
    import example_robot_data

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return example_robot_data.ROBOTS[name](verbose=False).robot


def test_talos_legs_is_the_upstream_loaders_model():
    """TalosLegsLoader keeps the free-flyer and the twelve leg joints of talos_reduced.urdf."""
    r = vmpin.load("talos_legs")
    ref = upstream("talos_legs").model
    assert r.nv == ref.nv == 18 and r.nq == ref.nq
    assert list(r.model.names) == list(ref.names)
    np.testing.assert_array_equal(r.model.armature, ref.armature)
    rng = np.random.default_rng(0)
    for _ in range(3):
        q, _ = r.random_state(rng)
        assert rel(r.formulation("body").inertia(q), pin.crba(ref, ref.createData(), q)) <= 1e-14
    assert any("TalosLegsLoader" in note for note in r.notes)
    assert vmpin.load("talos_legs", root="fixed").nv == 12


def test_every_loader_that_changes_its_model_is_run():
    names = [n for n, loader in example_robot_data_models().items() if overrides_init(loader)]
    assert "talos_legs" in names
    for name in names:
        r = vmpin.load(name)
        assert any("__init__" in note for note in r.notes), name
        ref = upstream(name).model
        mimics = r.mimic.count if r.mimic else 0
        assert r.model.nv == ref.nv + (0 if ref.joints[1].shortname() == "JointModelFreeFlyer" else 6), name
        assert r.nv == r.model.nv - mimics


def test_ur3_is_the_ur3_and_says_so():
    import example_robot_data

    assert example_robot_data.ROBOTS["ur3"].urdf_filename == "ur5_robot.urdf"    # upstream's own mapping
    r = vmpin.load("ur3")
    assert r.path.name == "ur3_robot.urdf" and ERD_NAME_FIXES["ur3"] == "UR3Loader"
    assert r.notes == ["example-robot-data maps 'ur3' to UR5Loader (ur5_robot.urdf); vmpin loads UR3Loader "
                       "(ur3_robot.urdf), the robot the name says"]
    assert r.mass < vmpin.load("ur5").mass
    report = vmpin.check(r, ["body"], samples=3, refine=False)
    assert "note: example-robot-data maps 'ur3'" in str(report)
    assert report.to_dict()["model"]["notes"] == r.notes
