"""Numeric guards on states: shapes, NaN/inf, quaternions, the Euler singularity."""

from __future__ import annotations

import numpy as np
import pytest

import vmpin
from conftest import FORMULATIONS, robot
from vmpin.state import UNIT_TOLERANCE


@pytest.fixture(params=FORMULATIONS)
def f(request):
    return robot("falcon_bravo7_no_ee").formulation(request.param)


def test_wrong_shapes_name_the_shape(f):
    q, v = f.random_state(np.random.default_rng(0))
    with pytest.raises(vmpin.InvalidState, match=rf"shape \({f.nq},\), got shape \({f.nq + 1},\)"):
        f.inertia(np.append(q, 0.0))
    with pytest.raises(vmpin.InvalidState, match=r"shape \(12,\), got shape \(3, 4\)"):
        f.coriolis(q, v.reshape(3, 4))
    with pytest.raises(vmpin.InvalidState, match="vector of"):
        f.inertia("not a vector")


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_entries_name_the_index(f, bad):
    q, v = f.random_state(np.random.default_rng(0))
    q[2] = bad
    with pytest.raises(vmpin.InvalidState, match=r"q\[2\] is"):
        f.inertia(q)
    q, _ = f.random_state(np.random.default_rng(0))
    v[7] = bad
    with pytest.raises(vmpin.InvalidState, match=r"v\[7\] is"):
        f.coriolis(q, v)


def test_quaternion_within_tolerance_is_renormalized_beyond_it_refused():
    body = robot("falcon_bravo7_no_ee").formulation("body")
    q, v = body.random_state(np.random.default_rng(1))
    C = body.coriolis(q, v)
    q_close = q.copy()
    q_close[3:7] *= 1 + 0.5 * UNIT_TOLERANCE
    np.testing.assert_allclose(body.coriolis(q_close, v), C, rtol=0, atol=1e-12 * np.abs(C).max())
    q_far = q.copy()
    q_far[3:7] *= 1.0046                      # moves Pinocchio's C by 1.7 % (docs/conventions.md)
    with pytest.raises(vmpin.InvalidState, match=r"quaternion of joint 'root_joint' and has norm 1\.0046"):
        body.coriolis(q_far, v)


def test_continuous_joint_cos_sin_pair_is_checked():
    body = robot("falcon_bravo7_no_ee").formulation("body")   # joint1 is continuous (RUBZ)
    q, _ = body.random_state(np.random.default_rng(1))
    idx = body.model.joints[2].idx_q
    q[idx:idx + 2] = [2.0, 0.0]
    with pytest.raises(vmpin.InvalidState, match=r"\(cos, sin\) pair of joint 'joint1'"):
        body.inertia(q)


def test_euler_at_pitch_half_pi_returns_M_and_refuses_T_theta():
    f = robot("falcon_bravo7_no_ee").formulation("euler-zyx")
    q, v = f.random_state(np.random.default_rng(2))
    q[4] = np.pi / 2
    assert np.all(np.isfinite(f.inertia(q)))
    assert np.all(np.isfinite(f.coriolis(q, v)))
    with pytest.raises(vmpin.SingularConfiguration, match=r"pitch = 1\.5707963267948966"):
        f.T_theta(q)
    with pytest.raises(vmpin.SingularConfiguration, match="eq. 5"):
        f.J(q)
    q_pin, v_pin = f.to_pinocchio(q, v)               # always defined
    with pytest.raises(vmpin.SingularConfiguration):
        f.from_pinocchio(q_pin, v_pin)                 # needs T_Theta
    q[4] = np.pi / 2 - 1e-3
    T = f.J(q)[3:6, 3:6]
    np.testing.assert_allclose(T @ f.velocity_transform(q)[3:6, 3:6], np.eye(3), atol=1e-9)


def test_a_stack_of_configurations_is_checked_as_each_one_is():
    import vmpin
    from vmpin.errors import InvalidState

    r = vmpin.load("falcon_bravo7_no_ee")
    space, rng = r.state_space, np.random.default_rng(0)
    Q = np.array([r.random_state(rng)[0] for _ in range(12)])
    Q[3, 3:7] *= 1 + 1e-9                                  # round-off: renormalized, as check_q does
    assert np.array_equal(space.check_q_stack(Q), np.array([space.check_q(q) for q in Q]))
    Q[5, 3:7] *= 1.1                                        # not round-off: refused, naming the joint
    with pytest.raises(InvalidState, match="quaternion of joint"):
        space.check_q_stack(Q)
    Q[5] = np.nan
    with pytest.raises(InvalidState):
        space.check_q_stack(Q)


@pytest.mark.parametrize("name", ["falcon_bravo7_no_ee", "ball_wrist_rov", "talos"])
def test_integrate_stack_is_pinocchios_integrate(name):
    import pinocchio as pin

    from vmpin.state import integrate_stack

    r = vmpin.load(name)
    rng = np.random.default_rng(1)
    Q = np.array([r.random_state(rng)[0] for _ in range(40)])
    steps = rng.normal(size=(40, r.nv)) * np.r_[[1e-5] * 20, [0.7] * 20][:, None]   # FD steps and large ones
    moved = integrate_stack(r.model, Q, steps)
    ref = np.array([pin.integrate(r.model, q, d) for q, d in zip(Q, steps)])
    assert np.abs(moved - ref).max() < 1e-14


def test_integrate_stack_declines_joints_it_does_not_know():
    from vmpin.state import integrate_stack

    r = vmpin.load("planar_floating")
    assert integrate_stack(r.model, np.array([r.neutral()]), np.zeros((1, r.nv))) is None


@pytest.mark.parametrize("joint", ["joint1", "joint4", "joint6"])     # falcon's continuous joints
def test_euler_zyx_checks_every_arm_cos_sin_pair_of_its_own_q(joint):
    """euler-zyx's q is Pinocchio's with the quaternion replaced by three angles: every arm unit
    group sits one place earlier, and each is measured there (the quaternion of finite angles is
    unit by construction)."""
    f = robot("falcon_bravo7_no_ee").formulation("euler-zyx")
    q, _ = f.random_state(np.random.default_rng(2))
    i = f.model.joints[f.model.getJointId(joint)].idx_q - 1          # this q's index of the pair
    M = f.inertia(q)
    close = q.copy()
    close[i:i + 2] *= 1 + 0.5 * UNIT_TOLERANCE
    assert np.array_equal(f.check_q(close), close)                   # accepted as given
    np.testing.assert_allclose(f.inertia(close), M, rtol=0, atol=1e-5 * np.abs(M).max())
    far = q.copy()
    far[i:i + 2] *= 1.01
    for call in (f.check_q, f.inertia):
        with pytest.raises(vmpin.InvalidState, match=rf"\(cos, sin\) pair of joint '{joint}' and has norm 1\.01"):
            call(far)
    far[i:i + 2] = np.nan
    with pytest.raises(vmpin.InvalidState, match=rf"q\[{i}\] is"):
        f.inertia(far)
