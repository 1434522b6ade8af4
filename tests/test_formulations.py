"""Every formulation x robot x seeded state against independent references.

References: Pinocchio's RNEA (gravity off) mapped into the formulation's
coordinates, Pinocchio's kinetic energy, finite differences on the manifold
(``pin.integrate``). Tolerances are relative to the norms involved: 1e-9 for
identities that hold to round-off (the matrices are products of a few dozen
6x6 blocks, so round-off is ~1e-14 relative), 1e-6 for central differences
with step 1e-5 (truncation ~h^2 |d^3 M| ~ 1e-10 relative, round-off ~1e-11/h).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from conftest import FORMULATIONS, ROBOTS, SEEDS, gravity_free, rel, robot

FD_STEP = 1e-5


@pytest.fixture(params=FORMULATIONS)
def formulation_name(request) -> str:
    return request.param


def states(f, seed: int, count: int = 2):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        q, v = f.random_state(rng)
        yield q, v, rng.normal(size=f.nv)


@pytest.mark.parametrize("seed", SEEDS)
def test_inertia_symmetric_positive_definite(robot_name, formulation_name, seed):
    f = robot(robot_name).formulation(formulation_name)
    for q, _, _ in states(f, seed):
        M = f.inertia(q)
        assert M.shape == (f.nv, f.nv)
        assert np.abs(M - M.T).max() <= 1e-12 * np.abs(M).max()
        assert np.linalg.eigvalsh(M).min() > 0


@pytest.mark.parametrize("seed", SEEDS)
def test_dynamics_match_rnea(robot_name, formulation_name, seed):
    """M a + C v == T^T rnea(q_pin, T v, T a + Tdot v): the equations of motion, not only C v."""
    f = robot(robot_name).formulation(formulation_name)
    model, data = gravity_free(robot_name)
    for q, v, a in states(f, seed):
        q_pin, v_pin = f.to_pinocchio(q, v)
        T = f.velocity_transform(q)
        np.testing.assert_allclose(T @ v, v_pin, rtol=0, atol=1e-12 * (1 + np.abs(v_pin).max()))
        a_pin = T @ a + f.velocity_transform_dot(q, v) @ v
        tau_ref = T.T @ pin.rnea(model, data, q_pin, v_pin, a_pin)
        lhs = f.inertia(q) @ a + f.coriolis(q, v) @ v
        assert rel(lhs, tau_ref) <= 1e-9
        assert rel(f.bias(q, v), T.T @ pin.rnea(model, data, q_pin, v_pin, f.velocity_transform_dot(q, v) @ v)) <= 1e-9


@pytest.mark.parametrize("seed", SEEDS)
def test_inertia_and_coriolis_in_one_call_match_rnea(robot_name, formulation_name, seed):
    """The one-call M and C (one compiled call for the link-sum formulations): the equations of motion
    against RNEA as above, and the very numbers of inertia() and coriolis() (the same kernels)."""
    f = robot(robot_name).formulation(formulation_name)
    model, data = gravity_free(robot_name)
    for q, v, a in states(f, seed):
        M, C = f.inertia_and_coriolis(q, v)
        q_pin, v_pin = f.to_pinocchio(q, v)
        T = f.velocity_transform(q)
        a_pin = T @ a + f.velocity_transform_dot(q, v) @ v
        assert rel(M @ a + C @ v, T.T @ pin.rnea(model, data, q_pin, v_pin, a_pin)) <= 1e-9
        np.testing.assert_array_equal(M, f.inertia(q))
        np.testing.assert_array_equal(C, f.coriolis(q, v))


@pytest.mark.parametrize("seed", SEEDS)
def test_kinetic_energy_is_the_same_in_every_formulation(robot_name, seed):
    r = robot(robot_name)
    q_pin, v_pin = r.random_state(seed)
    reference = pin.computeKineticEnergy(r.model, r.model.createData(), q_pin, v_pin)
    for name in FORMULATIONS:
        f = r.formulation(name)
        q, v = f.from_pinocchio(q_pin, v_pin)
        assert 0.5 * v @ f.inertia(q) @ v == pytest.approx(reference, rel=1e-10), name


@pytest.mark.parametrize("seed", SEEDS[:2])
def test_inertia_dot_matches_finite_differences(robot_name, formulation_name, seed):
    """The analytic Mdot against central differences of M along the motion.

    In Pinocchio coordinates the motion is ``pin.integrate(q, t * v_pin)``; for
    euler-zyx the base coordinates move as ``q + t v`` (``Formulation.integrate``).
    """
    f = robot(robot_name).formulation(formulation_name)
    for q, v, _ in states(f, seed, count=1):
        plus, minus = f.integrate(q, v, FD_STEP), f.integrate(q, v, -FD_STEP)
        fd = (f.inertia(plus) - f.inertia(minus)) / (2 * FD_STEP)
        assert rel(f.inertia_dot(q, v), fd) <= 1e-6


@pytest.mark.parametrize("name", ROBOTS)
def test_velocity_transform_dot_matches_finite_differences(name):
    r = robot(name)
    for fname in ("mixed", "inertial", "euler-zyx"):
        f = r.formulation(fname)
        q, v = f.random_state(np.random.default_rng(3))
        plus, minus = f.integrate(q, v, FD_STEP), f.integrate(q, v, -FD_STEP)
        fd = (f.velocity_transform(plus) - f.velocity_transform(minus)) / (2 * FD_STEP)
        assert rel(f.velocity_transform_dot(q, v), fd) <= 1e-6, fname


@pytest.mark.parametrize("name", ROBOTS)
def test_round_trip_through_pinocchio_coordinates(name):
    r = robot(name)
    q_pin, v_pin = r.random_state(5)
    for fname in FORMULATIONS:
        f = r.formulation(fname)
        q, v = f.from_pinocchio(q_pin, v_pin)
        q2, v2 = f.to_pinocchio(q, v)
        assert np.linalg.norm(pin.difference(r.model, q_pin, q2)) <= 1e-12
        np.testing.assert_allclose(v2, v_pin, atol=1e-12 * (1 + np.abs(v_pin).max()))


def test_euler_integrate_moves_the_base_with_coordinate_rates():
    """Independent of Formulation.integrate: finite differences of the Pinocchio pose."""
    r = robot("falcon_bravo7_no_ee")
    f = r.formulation("euler-zyx")
    q, v = f.random_state(np.random.default_rng(4))
    h = 1e-6
    q_plus = f.to_pinocchio(np.concatenate([q[:6] + h * v[:6], q[6:]]), v)[0]
    q_minus = f.to_pinocchio(np.concatenate([q[:6] - h * v[:6], q[6:]]), v)[0]
    v_fd = pin.difference(r.model, q_minus, q_plus) / (2 * h)
    v_pin = f.to_pinocchio(q, v)[1]
    np.testing.assert_allclose(v_fd[:6], v_pin[:6], rtol=0, atol=1e-6 * np.abs(v_pin).max())
