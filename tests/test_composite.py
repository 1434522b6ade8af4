"""Bodies with several joints (Pinocchio's JointModelComposite), split into simple joints.

References: Pinocchio's RNEA and CRBA (right for composite joints) on the model as parsed and on
the split model, MuJoCo on the original MJCF, and forward kinematics of the composite model for
the placements.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import rel
from mujoco_reference import MujocoReference, agreement, compile_mjcf
from test_mjcf import MUJOCO_TOL
from vmpin.models.composite import split_composite_joints

MODELS = Path(__file__).parent / "data" / "models"
HUMANOID = MODELS / "mjcf_humanoid_hinges.xml"
#: |M a + C v - rnea| / |rnea| of an exact C: round-off of a few hundred 6x6 products (~1e-15).
RNEA_TOL = 1e-9
#: |N + N^T| / (|Mdot| + 2|C|) with Mdot by central differences (step 1e-5): truncation ~1e-10.
SKEW_TOL = 1e-6


@pytest.fixture(scope="module")
def humanoid() -> vmpin.Robot:
    return vmpin.load(HUMANOID)


@pytest.fixture(scope="module")
def parsed() -> pin.Model:
    """The model as Pinocchio's MJCF parser gives it: four composite joints."""
    return pin.buildModelFromMJCF(str(HUMANOID))


def test_composites_become_chains_named_after_the_mjcf_joints(humanoid, parsed):
    assert sum(j.shortname() == "JointModelComposite" for j in parsed.joints) == 4
    assert not any(j.shortname() == "JointModelComposite" for j in humanoid.model.joints)
    names = list(humanoid.model.names)
    for hinges in (["left_hip_x", "left_hip_z", "left_hip_y"], ["right_shoulder1", "right_shoulder2"]):
        ids = [names.index(n) for n in hinges]
        assert [humanoid.model.parents[i] for i in ids[1:]] == ids[:-1]         # a chain, in MJCF order
        assert all(humanoid.model.inertias[i].mass == 0 for i in ids[:-1])       # massless between them
    assert (humanoid.nq, humanoid.nv) == (parsed.nq, parsed.nv)
    assert [s.body for s in humanoid.split_joints] == ["left_thigh", "right_thigh", "left_upper_arm",
                                                       "right_upper_arm"]
    assert any("several joints modelled as chains of simple joints" in note for note in humanoid.notes)


def test_split_keeps_every_body_where_the_composite_put_it(humanoid, parsed):
    """Same q layout: every body frame's placement equals the parsed model's, at random q."""
    rng = np.random.default_rng(3)
    d0, d1 = parsed.createData(), humanoid.model.createData()
    bodies = [f.name for f in parsed.frames if f.type == pin.FrameType.BODY]
    for _ in range(5):
        q = pin.integrate(parsed, pin.neutral(parsed), rng.uniform(-3, 3, parsed.nv))
        pin.framesForwardKinematics(parsed, d0, q)
        pin.framesForwardKinematics(humanoid.model, d1, q)
        for name in bodies:
            a = d0.oMf[parsed.getFrameId(name, pin.FrameType.BODY)]
            b = d1.oMf[humanoid.model.getFrameId(name, pin.FrameType.BODY)]
            np.testing.assert_allclose(b.homogeneous, a.homogeneous, atol=1e-12)
        np.testing.assert_allclose(pin.crba(humanoid.model, d1, q), pin.crba(parsed, d0, q), rtol=0, atol=1e-12)


def test_body_formulation_matches_rnea_of_the_parsed_model(humanoid, parsed):
    """M a + C v of the split model against Pinocchio's RNEA on the composite model as parsed
    (RNEA is right for composite joints) and on the split model."""
    model = parsed.copy()
    model.gravity.setZero()
    data = model.createData()
    split = humanoid.model.copy()
    split.gravity.setZero()
    sdata = split.createData()
    f = humanoid.formulation("body")
    rng = np.random.default_rng(0)
    for _ in range(10):
        q, v = f.random_state(rng)
        a = rng.normal(size=f.nv)
        lhs = f.inertia(q) @ a + f.coriolis(q, v) @ v
        assert rel(lhs, pin.rnea(model, data, q, v, a)) <= RNEA_TOL
        assert rel(lhs, pin.rnea(split, sdata, q, v, a)) <= RNEA_TOL


def test_body_formulation_matches_mujoco(humanoid):
    m, tau = agreement(humanoid, MujocoReference(compile_mjcf(HUMANOID), humanoid.model), seed=1, states=8)
    assert m <= MUJOCO_TOL and tau <= MUJOCO_TOL


def test_pinocchio_coriolis_on_the_parsed_composites_is_wrong(parsed):
    """Why the split: upstream issue #2053, measured on this model (the note's claim)."""
    model = parsed.copy()
    model.gravity.setZero()
    data = model.createData()
    rng = np.random.default_rng(0)
    q = pin.integrate(model, pin.neutral(model), rng.uniform(-1, 1, model.nv))
    v = rng.normal(size=model.nv)
    bias = pin.rnea(model, data, q, v, np.zeros(model.nv))
    assert rel(pin.computeCoriolisMatrix(model, data, q, v) @ v, bias) > 1e-3


def test_check_on_a_humanoid_is_as_predicted(humanoid):
    """Consistent to 1e-9 and skew to round-off for every formulation that the theory says is;
    the pinocchio row is Pinocchio's calls on the split model."""
    report = vmpin.check(humanoid, samples=10, seed=0, refine=False)
    assert report.ok, str(report)
    for name in ("body", "pinocchio", "mixed", "euler-zyx", "inertial"):
        fr = report.formulations[name]
        assert fr.consistency.max_rel_error <= RNEA_TOL
        assert fr.skew.max_rel_residual <= SKEW_TOL
    assert "note:" in str(report) and "chains of simple joints" in str(report)


def test_split_of_slides_and_hinges_in_one_body():
    """The planar root: two slides then a hinge; every velocity-map column survives."""
    parsed = pin.buildModelFromMJCF(str(MODELS / "mjcf_planar_root.xml"))
    split, splits = split_composite_joints(parsed)
    assert splits[0].kinds == ("JointModelPX", "JointModelPZ", "JointModelRY")
    rng = np.random.default_rng(1)
    for _ in range(3):
        q = pin.integrate(parsed, pin.neutral(parsed), rng.normal(size=parsed.nv))
        J0 = pin.computeJointJacobians(parsed, parsed.createData(), q)
        J1 = pin.computeJointJacobians(split, split.createData(), q)
        np.testing.assert_allclose(J1, J0, atol=1e-12)


def test_a_robot_built_from_a_composite_model_is_split_too(parsed):
    """vmpin.Robot(model) of a model built by hand: the formulations see simple joints."""
    r = vmpin.Robot(parsed.copy(), name="by hand", source="test")
    assert not any(j.shortname() == "JointModelComposite" for j in r.model.joints)
    assert r.model.names[3] == "left_thighJoint_0" and any("#2053" in note for note in r.notes)
    report = vmpin.check(r, ["body", "pinocchio"], samples=5, seed=0, refine=False)
    assert report.ok, str(report)


def test_body_formulation_on_the_parsed_composites_is_wrong(parsed):
    """What the split repairs: the body formulation built on Pinocchio's dJ of the composite joints
    misses RNEA (docs/models.md gives the figure)."""
    from types import SimpleNamespace

    from vmpin.dynamics import Environment
    from vmpin.formulations.body import BodyFormulation
    from vmpin.state import StateSpace

    f = BodyFormulation(SimpleNamespace(model=parsed, state_space=StateSpace(parsed), name="parsed",
                                        environment=Environment(parsed, None)))
    model = parsed.copy()
    model.gravity.setZero()
    data = model.createData()
    rng = np.random.default_rng(0)
    worst = 0.0
    for _ in range(5):
        q, v = f.random_state(rng)
        a = rng.normal(size=f.nv)
        worst = max(worst, rel(f.inertia(q) @ a + f.coriolis(q, v) @ v, pin.rnea(model, data, q, v, a)))
    assert worst > 1e-2
