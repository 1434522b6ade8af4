"""Simulation through the Euler-angle singularity: the body run passes smoothly, the
euler-zyx run stops with a clear error, and nothing it returns is wrong.

Two vehicles: ``loop_rov`` (tests/data/simulation), symmetric about its x-z plane, so a
pitching loop stays planar and the ZYX pitch passes exactly through +pi/2; and
falcon_bravo7_no_ee, whose arm breaks the symmetry, so the pitch passes near +pi/2 and the
Euler-angle rates spike (roll and yaw flip by about pi in a few hundredths of a second).
Every run is compared with the aba reference (RKMK4), tolerance from halving the step.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import weightless
from vmpin.simulation import reference_run, simulate
from vmpin.simulation.compare import deviation
from vmpin.state import with_base_rpy

#: For an error ratio r an error is 15 r / (16 (r - 1)) times its step-halving estimate: within 3 %
#: for the ratios 12 to 20 measured in this suite; twice the estimates leave room for the errors'
#: directions and for runs not yet asymptotic.
TOLERANCE_FACTOR = 2.0
LOOP_ROV = str(Path(__file__).parent / "data" / "simulation" / "loop_rov.urdf")


def loop_start(r: vmpin.Robot, pitch: float, rate: float) -> tuple[np.ndarray, np.ndarray]:
    q = with_base_rpy(pin.neutral(r.model), 0.0, pitch, 0.0)
    v = np.zeros(r.nv)
    v[4] = rate                                   # body angular velocity about y: a pitching loop
    return q, v


def accuracy(r, q0, v0, duration, h, formulation=None):
    """(run, deviation from the aba reference, the two runs' error estimates summed)."""
    ref = reference_run(r, q0, v0, duration, h)
    ref_half = reference_run(r, q0, v0, duration, h / 2)
    estimate = deviation(r.model, ref.q, ref.v, ref_half.q[::2], ref_half.v[::2]) * 16 / 15
    if formulation is None:
        return ref, estimate
    f = r.formulation(formulation)
    qf, vf = f.from_pinocchio(q0, v0)
    tr = simulate(r, f, qf, vf, duration, h)
    half = simulate(r, f, qf, vf, duration, h / 2)
    estimate += deviation(r.model, tr.q_pinocchio, tr.v_pinocchio, half.q_pinocchio[::2],
                          half.v_pinocchio[::2]) * 16 / 15
    return tr, deviation(r.model, tr.q_pinocchio, tr.v_pinocchio, ref.q, ref.v), estimate


def crossing_time(r: vmpin.Robot, q0, v0) -> float:
    """When the loop's rotation angle about y reaches pi/2, from a fine aba reference run
    (planar motion: R = Ry(theta), theta = atan2(R02, R00), interpolated with theta_dot = v[4])."""
    ref = reference_run(r, q0, v0, 3.0, 1e-3)
    theta = np.unwrap([np.arctan2(pin.Quaternion(q[3:7]).matrix()[0, 2], pin.Quaternion(q[3:7]).matrix()[0, 0])
                       for q in ref.q])
    k = int(np.argmax(theta > np.pi / 2))
    assert k > 0, "the loop does not reach pi/2 within 3 s"
    return float(ref.t[k - 1] + (np.pi / 2 - theta[k - 1]) / ref.v[k - 1, 4])


def test_loop_is_planar_and_its_pitch_reaches_pi_over_2():
    r = weightless(LOOP_ROV)
    q0, v0 = loop_start(r, 1.0, 1.0)
    ref = reference_run(r, q0, v0, 1.0, 0.01)
    assert np.max(np.abs(ref.v[:, [3, 5]])) < 1e-12               # no roll or yaw rate: stays planar
    assert 0.5 < crossing_time(r, q0, v0) < 0.7                    # pi/2 - 1 rad at about 1 rad/s


def test_euler_zyx_stops_with_singular_configuration_on_the_singular_set():
    r = weightless(LOOP_ROV)
    q0, v0 = loop_start(r, 1.0, 1.0)
    t_star = crossing_time(r, q0, v0)
    K = 100
    h = t_star / K                     # step K lands on pitch = pi/2 (to the reference's accuracy)
    f = r.formulation("euler-zyx")
    qf, vf = f.from_pinocchio(q0, v0)
    sigma_start = np.linalg.svd(f.inertia(qf), compute_uv=False)[-1]
    with pytest.raises(vmpin.SingularConfiguration) as caught:
        simulate(r, f, qf, vf, 2 * t_star, h)
    exc = caught.value
    assert abs(exc.time - t_star) <= h / 2 + 1e-12
    assert abs(exc.q[4] - np.pi / 2) < 1e-6 and exc.state[1] is exc.v
    assert exc.sigma_min < 1e-9 * sigma_start and not exc.condition <= 1e8
    assert "singular" in str(exc) and f"{exc.time:.6g}" in str(exc)
    # Nothing returned before is wrong: the steps up to the stop equal the reference.
    partial = exc.trajectory
    assert len(partial) == K and partial.stopped == str(exc)
    ref, estimate = accuracy(r, q0, v0, partial.t[-1], h)
    found = deviation(r.model, partial.q_pinocchio, partial.v_pinocchio, ref.q, ref.v)
    assert found <= TOLERANCE_FACTOR * estimate + 1e-12, (found, estimate)


def test_body_passes_the_same_loop_smoothly_and_matches_the_reference():
    r = weightless(LOOP_ROV)
    q0, v0 = loop_start(r, 1.0, 1.0)
    h = crossing_time(r, q0, v0) / 100
    tr, found, estimate = accuracy(r, q0, v0, 200 * h, h, "body")
    assert np.max(tr.scaled_cond) / np.min(tr.scaled_cond) < 1.5      # body's M ignores the pitch
    assert found <= TOLERANCE_FACTOR * estimate + 1e-12 and estimate < 1e-8, (found, estimate)


def test_euler_zyx_off_the_grid_passes_the_planar_loop_and_matches_the_reference():
    """When no stage lands near pitch = pi/2, the planar loop's Euler angles are smooth (roll and
    yaw rates stay 0) and the euler-zyx run is as accurate as body's."""
    r = weightless(LOOP_ROV)
    q0, v0 = loop_start(r, 1.0, 1.0)
    tr, found, estimate = accuracy(r, q0, v0, 1.2, 0.01, "euler-zyx")
    assert tr.q[:, 4].max() > np.pi / 2 + 0.3                      # it did pass the singular pitch
    assert found <= TOLERANCE_FACTOR * estimate + 1e-12 and estimate < 1e-6, (found, estimate)


# --- a near miss: falcon_bravo7_no_ee --------------------------------------------------------
def falcon_tumble():
    r = weightless("falcon_bravo7_no_ee")
    q0 = with_base_rpy(pin.neutral(r.model), 0.0, 1.2, 0.0)
    v0 = np.zeros(r.nv)
    v0[4] = 2.0
    return r, q0, v0


def test_near_miss_spikes_the_euler_rates():
    # Measured (under gravity, as without it: the attitude of a dry free-floating robot does not feel
    # uniform gravity): pitch peaks at 1.550 rad, |v| of euler-zyx 2 -> 126 rad/s at t = 0.19 s, roll
    # and yaw end near 3.06 and 2.84 rad.
    r, q0, v0 = falcon_tumble()
    tr = simulate(r, "euler-zyx", *r.formulation("euler-zyx").from_pinocchio(q0, v0), 0.6, 0.001)
    assert 1.5 < tr.q[:, 4].max() < np.pi / 2
    assert np.max(np.linalg.norm(tr.v, axis=1)) > 10 * np.linalg.norm(tr.v[0])
    assert abs(tr.q[-1, 3]) > 2.5 and abs(tr.q[-1, 5]) > 2.5


def test_near_miss_at_a_coarse_step_stops_with_step_too_large():
    r, q0, v0 = falcon_tumble()
    f = r.formulation("euler-zyx")
    qf, vf = f.from_pinocchio(q0, v0)
    with pytest.raises(vmpin.StepTooLarge) as caught:
        simulate(r, f, qf, vf, 0.6, 0.01)
    exc = caught.value
    assert 0.1 < exc.time < 0.25 and exc.error > exc.tolerance          # at the spike (measured t = 0.17 s)
    assert len(exc.trajectory) == round(exc.time / 0.01) + 1
    # The guard is what keeps wrong numbers out: without it the run ends far from the reference
    # (measured 0.26; 0.22 with gravity off), whose own error estimate is 3.3e-6.
    wrong = simulate(r, f, qf, vf, 0.6, 0.01, step_tolerance=np.inf)
    ref, estimate = accuracy(r, q0, v0, 0.6, 0.01)
    assert estimate < 1e-4
    assert deviation(r.model, wrong.q_pinocchio, wrong.v_pinocchio, ref.q, ref.v) > 1e-2
    # body at the same step passes and is right
    tr, found, estimate = accuracy(r, q0, v0, 0.6, 0.01, "body")
    assert found <= TOLERANCE_FACTOR * estimate + 1e-12 and estimate < 1e-4


def test_near_miss_at_a_fine_step_is_right():
    r, q0, v0 = falcon_tumble()
    tr, found, estimate = accuracy(r, q0, v0, 0.6, 0.001, "euler-zyx")
    assert found <= TOLERANCE_FACTOR * estimate + 1e-12, (found, estimate)
    assert tr.step_error.max() < 1e-3
