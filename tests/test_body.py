"""The paper's per-link objects (eq. 6, 7, 13, 19) against Pinocchio and finite differences."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from conftest import ROBOTS, rel, robot


@pytest.fixture(params=ROBOTS)
def body(request):
    return robot(request.param).formulation("body")


def test_fast_link_kinematics_equal_pinocchio_local_jacobians(body):
    """The bulk route (world Jacobians, one Ad per link) equals Pinocchio's per-link LOCAL getters."""
    for seed in range(3):
        q, v = body.random_state(np.random.default_rng(seed))
        fast = body.kinematics.compute(q, v)
        ref = body.kinematics.compute_reference(q, v)
        scale = np.abs(ref.P).max()
        assert np.abs(fast.P - ref.P).max() <= 1e-12 * scale
        assert np.abs(fast.Pdot - ref.Pdot).max() <= 1e-12 * (np.abs(ref.Pdot).max() + scale)


def test_Pdot_matches_finite_differences_on_the_manifold(body):
    q, v = body.random_state(np.random.default_rng(7))
    h = 1e-6
    fd = (body.P(pin.integrate(body.model, q, h * v)) - body.P(pin.integrate(body.model, q, -h * v))) / (2 * h)
    assert rel(body.Pdot(q, v), fd) <= 1e-6


def test_P_maps_velocity_to_link_twists(body):
    """P_i v is the LOCAL twist of link i as Pinocchio's forward kinematics computes it."""
    q, v = body.random_state(np.random.default_rng(8))
    data = body.model.createData()
    pin.forwardKinematics(body.model, data, q, v)
    twists = body.P(q) @ v
    for k, i in enumerate(body.kinematics.links):
        np.testing.assert_allclose(twists[k], data.v[i].vector, atol=1e-12 * (1 + np.abs(twists).max()))


def test_inertia_is_the_sum_over_links_and_crba(body):
    """eq. (6) summed over links (plus armature) equals Pinocchio's CRBA."""
    for seed in range(3):
        q, _ = body.random_state(np.random.default_rng(seed))
        assert rel(body.inertia_from_links(q), body.inertia(q)) <= 1e-12


def test_W_is_skew_and_built_from_momenta(body):
    q, v = body.random_state(np.random.default_rng(9))
    W = body.W(q, v)
    assert W.shape == (len(body.kinematics.links), 6, 6)
    assert np.abs(W + np.swapaxes(W, 1, 2)).max() == 0.0
    h = body.momenta(q, v)
    # -W(h) nu == nu x* h, with Pinocchio's own force cross product
    for k, nu in enumerate(body.P(q) @ v):
        expected = pin.Motion(nu).cross(pin.Force(h[k])).vector
        np.testing.assert_allclose(-W[k] @ nu, expected, atol=1e-10 * (1 + np.abs(expected).max()))


def test_skew_identity_of_eq_20(body):
    """Mdot - 2C = 2 sum P^T W P + sum (Pdot^T I P - P^T I Pdot) (eq. 20 with the term it drops)."""
    q, v = body.random_state(np.random.default_rng(10))
    P, Pd, W, I = body.P(q), body.Pdot(q, v), body.W(q, v), body.link_inertias
    rhs = 2 * np.einsum("nai,nab,nbj->ij", P, W, P) + np.einsum("nai,nab,nbj->ij", Pd, I, P) \
        - np.einsum("nai,nab,nbj->ij", P, I, Pd)
    N = body.inertia_dot(q, v) - 2 * body.coriolis(q, v)
    assert rel(N, rhs) <= 1e-10
    assert np.abs(N + N.T).max() <= 1e-10 * np.abs(N).max()


def test_paper_objects_shapes(body):
    n = body.model.njoints - 1
    q, v = body.random_state(np.random.default_rng(0))
    assert body.P(q).shape == (n, 6, body.nv)
    assert body.Pdot(q, v).shape == (n, 6, body.nv)
    assert body.link_inertias.shape == (n, 6, 6)
