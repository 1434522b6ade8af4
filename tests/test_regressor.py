"""Property 3: ``Y(q, v, v_r, a_r) theta = M a_r + C(q, v) v_r + g(q)`` in every formulation.

References: the formulations' own M, C, g (verified elsewhere against RNEA, MuJoCo and Drake)
for ``v_r != v``; Pinocchio's ``computeJointTorqueRegressor`` (an RNEA-based regressor) for
``v_r = v`` in Pinocchio's coordinates; a second model with other masses (same geometry) for
"Y depends on the geometry only"; fresh states for the base parameters.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from vmpin.identification.identify import simulated_samples

MODELS = Path(__file__).parent / "data" / "models"
FORMULATIONS = ("body", "pinocchio", "newton-euler", "euler-zyx", "mixed", "inertial")


def _terms(f, q, v, v_r, a_r):
    return f.inertia(q) @ a_r + f.coriolis(q, v) @ v_r + f.restoring(q)


@pytest.fixture(scope="module")
def falcon():
    return vmpin.load("falcon_bravo7_no_ee", hydrodynamics=False)


@pytest.mark.parametrize("source", ["falcon_bravo7_no_ee", MODELS / "urdf_mimic_elbow.urdf"], ids=["falcon", "mimic"])
@pytest.mark.parametrize("name", FORMULATIONS)
def test_regressor_times_parameters_is_the_formulations_terms(source, name):
    robot = vmpin.load(source, hydrodynamics=False)
    f = robot.formulation(name)
    theta = robot.parameters().values
    rng = np.random.default_rng(11)
    for _ in range(4):
        q, v = f.random_state(rng)
        v_r, a_r = rng.normal(size=f.nv), rng.normal(size=f.nv)
        ref = _terms(f, q, v, v_r, a_r)
        # sums of ~100 products of O(1-100) terms: round-off ~1e-14 of the largest entry
        np.testing.assert_allclose(f.regressor(q, v, v_r, a_r) @ theta, ref, rtol=0, atol=1e-12 * np.abs(ref).max())


def test_equals_pinocchios_joint_torque_regressor_when_v_r_is_v(falcon):
    f = falcon.formulation("pinocchio")
    model, data = falcon.model, falcon.model.createData()
    rng = np.random.default_rng(2)
    for _ in range(4):
        q, v = falcon.random_state(rng)
        a = rng.normal(size=model.nv)
        reference = pin.computeJointTorqueRegressor(model, data, q, v, a)
        np.testing.assert_allclose(f.regressor(q, v, v, a), reference, rtol=0, atol=1e-12 * np.abs(reference).max())


def test_y_depends_on_the_geometry_only(falcon):
    """Another model with the same joints and other masses: the same Y, and its own terms."""
    other = vmpin.load("falcon_bravo7_no_ee", hydrodynamics=False)
    rng = np.random.default_rng(5)
    for j in range(1, other.model.njoints):
        inertia = other.model.inertias[j]
        other.model.inertias[j] = pin.Inertia(inertia.mass * rng.uniform(0.5, 2.0),
                                              inertia.lever + rng.uniform(-0.02, 0.02, 3),
                                              inertia.inertia * rng.uniform(0.5, 2.0))
    theta_other = other.parameters().values
    assert np.abs(theta_other - falcon.parameters().values).max() > 1e-3
    for name in ("body", "euler-zyx"):
        f, g = falcon.formulation(name), other.formulation(name)
        q, v = f.random_state(rng)
        v_r, a_r = rng.normal(size=f.nv), rng.normal(size=f.nv)
        Y = f.regressor(q, v, v_r, a_r)
        np.testing.assert_allclose(g.regressor(q, v, v_r, a_r), Y, rtol=0, atol=1e-13 * np.abs(Y).max())
        ref = _terms(g, q, v, v_r, a_r)
        np.testing.assert_allclose(Y @ theta_other, ref, rtol=0, atol=1e-12 * np.abs(ref).max())


def test_rotor_inertias_are_parameters_too(tmp_path):
    robot = vmpin.load(MODELS / "urdf_mimic_elbow.urdf", hydrodynamics=False)
    robot.model.armature[7:] = 0.05 * (1 + np.arange(robot.model.nv - 7))
    params = robot.parameters()
    assert params.names[-1].endswith(".armature") and params.of(params.names[-1]) == robot.model.armature[-1]
    f = robot.formulation("body")
    rng = np.random.default_rng(0)
    q, v = f.random_state(rng)
    v_r, a_r = rng.normal(size=f.nv), rng.normal(size=f.nv)
    ref = _terms(f, q, v, v_r, a_r)
    np.testing.assert_allclose(f.regressor(q, v, v_r, a_r) @ params.values, ref, atol=1e-12 * np.abs(ref).max())


@pytest.mark.parametrize("wet", [False, True], ids=["falcon dry", "bluerov2_heavy_arm4 wet"])
def test_base_parameters_explain_every_torque(falcon, wet):
    """beta = theta_b + K theta_d: Y_b beta = Y theta at fresh states (not those of the QR), and
    moving the dependent parameters anywhere while keeping beta changes no torque (in water with
    the fluid's parameters: added mass, damping, buoyancy)."""
    robot = vmpin.load("bluerov2_heavy_arm4") if wet else falcon
    base = robot.base_parameters("body", seed=0)
    params = robot.parameters()
    assert 0 < base.rank < len(params) and len(base.names) == base.rank
    f = robot.formulation("body")
    rng = np.random.default_rng(99)
    theta = params.values
    moved = theta.copy()
    moved[base.dependent] = rng.normal(size=base.dependent.size)
    moved[base.independent] = base.of(theta) - base.combination @ moved[base.dependent]
    np.testing.assert_allclose(base.of(moved), base.of(theta), rtol=1e-12, atol=1e-12)
    for _ in range(5):
        q, v = f.random_state(rng)
        a = rng.normal(size=f.nv)
        Y = f.regressor(q, v, v, a)
        tau = Y @ theta
        scale = np.abs(tau).max()
        np.testing.assert_allclose(base.regressor(Y) @ base.of(theta), tau, atol=1e-10 * scale)
        np.testing.assert_allclose(Y @ moved, tau, atol=1e-9 * scale)       # |moved| ~ 1: round-off of K


def test_base_parameters_do_not_depend_on_the_formulation(falcon):
    ranks = {name: falcon.base_parameters(name).rank for name in ("body", "euler-zyx", "pinocchio")}
    assert len(set(ranks.values())) == 1, ranks


def test_identification_recovers_the_base_parameters(falcon):
    base = falcon.base_parameters("body")
    truth = base.of(falcon.parameters().values)
    result = vmpin.identify(falcon, simulated_samples(falcon, "body", 80, seed=1))
    assert np.abs(result.beta - truth).max() <= 1e-8 * np.abs(truth).max()
    assert result.consistent and result.residual < 1e-10
    noisy = vmpin.identify(falcon, simulated_samples(falcon, "body", 300, noise=0.01, seed=2))
    assert noisy.residual > 1e-3                                  # the noise is seen, not fitted away


def test_refusals():
    dry = vmpin.load("bluerov2_heavy_arm4", hydrodynamics=False)
    with pytest.raises(vmpin.InvalidOption, match="same number of rows"):
        vmpin.identify(dry, (np.zeros((2, dry.model.nq)), np.zeros((1, dry.nv)), np.zeros((2, dry.nv)),
                             np.zeros((2, dry.nv))))
