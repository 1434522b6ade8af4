"""``vmpin.simulate`` against references it does not share code with: Pinocchio's ``aba``
integrated by Runge-Kutta-Munthe-Kaas on the manifold (``vmpin.simulation.aba_reference``), a
fine run of the same, the energy of a free system (``test_simulate_forces.py``: the energy
under gravity, the balance of a damped run, the fluid).

``vmpin.simulate`` runs the robot's full equations, gravity included (``model.gravity``); the
order and energy tests are about a free system and use ``weightless`` robots (a separate load
with ``model.gravity.setZero()``), the reference tests run both.

Tolerances come from the runs' own accuracy: a fourth-order run's error is estimated by
halving its step (``|x(h) - x(h/2)| 16/15``); ratios of errors are held to bands around the
order's 2^p that the measurements here support (given with each test).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import robot, weightless
from vmpin.simulation import Trajectory, reference_run, simulate
from vmpin.simulation.compare import deviation
from vmpin.state import base_rpy, with_base_rpy

DATA = Path(__file__).parent / "data" / "simulation"
LOOP_ROV = str(DATA / "loop_rov.urdf")
SIM_ROBOTS = ["falcon_bravo7_no_ee", "space_robot_arm7", "ball_wrist_rov", "planar_floating", LOOP_ROV,
              str(DATA / "tumbling_sat.urdf")]


def start(r: vmpin.Robot, seed: int, speed: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """A seeded Pinocchio state, the base at the origin with roll, pitch, yaw 0.3, -0.2, 0.5 rad
    (away from the Euler singularity, which ``test_simulate_singularity.py`` is about)."""
    rng = np.random.default_rng(seed)
    q = with_base_rpy(r.state_space.random_configuration(rng), 0.3, -0.2, 0.5)
    q[:3] = 0.0
    return q, speed * rng.normal(size=r.nv)


def max_abs_pitch(tr: Trajectory) -> float:
    return max(abs(base_rpy(q)[1]) for q in tr.q_pinocchio)


def run_in(r: vmpin.Robot, name: str, q_pin, v_pin, duration, dt, **kw) -> Trajectory:
    f = r.formulation(name)
    q, v = f.from_pinocchio(q_pin, v_pin)
    return simulate(r, f, q, v, duration, dt, **kw)


def final_error(r: vmpin.Robot, q_a, v_a, q_b, v_b) -> float:
    return float(np.linalg.norm(pin.difference(r.model, q_a, q_b)) + np.linalg.norm(v_a - v_b))


# --- order of the integrators -------------------------------------------------------------
def test_rk4_is_fourth_order_on_the_manifold():
    # Truth: the reference at h = 1/1600 s (its own error ~3e-12, far below the smallest error
    # here, 2e-7). Measured ratios when h halves (0.04 -> 0.02 -> 0.01 s): 16.06, 16.02 (body),
    # 16.15, 16.07 (euler-zyx), 16.04, 16.00 (mixed).
    r = weightless("falcon_bravo7_no_ee")
    q0, v0 = start(r, 0)
    truth = reference_run(r, q0, v0, 1.0, 1 / 1600)
    assert max(abs(base_rpy(q)[1]) for q in truth.q) < 1.0          # far from pitch = +-pi/2
    for name in ("body", "euler-zyx", "mixed"):
        errors = []
        for h in (0.04, 0.02, 0.01):
            tr = run_in(r, name, q0, v0, 1.0, h, step_tolerance=1.0)
            errors.append(final_error(r, truth.q[-1], truth.v[-1], tr.q_pinocchio[-1], tr.v_pinocchio[-1]))
        ratios = np.array(errors[:-1]) / np.array(errors[1:])
        assert errors[-1] > 1e4 * 3e-12, (name, errors)            # the signal is above the truth's error
        assert np.all((12 < ratios) & (ratios < 20)), (name, errors, ratios)


def test_semi_implicit_euler_is_first_order():
    # Measured ratios 2.004, 2.002 for h = 4, 2, 1 ms.
    r = weightless("falcon_bravo7_no_ee")
    q0, v0 = start(r, 0)
    truth = reference_run(r, q0, v0, 0.5, 1 / 1600)
    errors = []
    for h in (0.004, 0.002, 0.001):
        tr = run_in(r, "body", q0, v0, 0.5, h, integrator="semi-implicit-euler", step_tolerance=1.0)
        errors.append(final_error(r, truth.q[-1], truth.v[-1], tr.q_pinocchio[-1], tr.v_pinocchio[-1]))
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((1.7 < ratios) & (ratios < 2.4)), (errors, ratios)


def test_classical_rk4_with_one_integrate_is_only_second_order():
    """Why ``rk4`` composes two exponentials: averaging the four stages' twists into one
    ``pin.integrate`` (written here) drops their commutators; the error then falls by about
    4 when h halves (measured 4.26, 4.06), not 16."""
    r = weightless("falcon_bravo7_no_ee")
    model = r.model.copy()
    data = model.createData()
    q0, v0 = start(r, 0)
    truth = reference_run(r, q0, v0, 1.0, 1 / 1600)

    def naive(q, v, h, n):
        f = lambda q, v: pin.aba(model, data, q, v, np.zeros(model.nv)).copy()  # noqa: E731
        for _ in range(n):
            a1 = f(q, v)
            a2 = f(pin.integrate(model, q, h / 2 * v), v + h / 2 * a1)
            v2 = v + h / 2 * a1
            a3 = f(pin.integrate(model, q, h / 2 * v2), v + h / 2 * a2)
            v3 = v + h / 2 * a2
            v4 = v + h * a3
            a4 = f(pin.integrate(model, q, h * v3), v4)
            q = pin.integrate(model, q, h / 6 * (v + 2 * v2 + 2 * v3 + v4))
            v = v + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
        return q, v

    errors = [final_error(r, truth.q[-1], truth.v[-1], *naive(q0, v0, 1.0 / n, n)) for n in (25, 50, 100)]
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((3 < ratios) & (ratios < 6)), (errors, ratios)


# --- energy ------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["falcon_bravo7_no_ee", "space_robot_arm7"])
@pytest.mark.parametrize("formulation", ["body", "euler-zyx", "mixed", "newton-euler"])
def test_energy_of_a_free_system_is_kept_to_the_integrators_order(name, formulation):
    # Largest |E(t) - E(0)| / E(0) over 1 s. Measured ratios for h = 0.02 -> 0.01 s: 15.6 to 17.8 with
    # rk4; 1.98 to 2.01 with semi-implicit Euler (h = 2 -> 1 ms), both robots, the four formulations.
    r = weightless(name)
    q0, v0 = start(r, 0)
    for integrator, steps, band in (("rk4", (0.02, 0.01), (10, 22)),
                                    ("semi-implicit-euler", (0.002, 0.001), (1.6, 2.6))):
        drifts = []
        for h in steps:
            tr = run_in(r, formulation, q0, v0, 1.0, h, integrator=integrator, step_tolerance=1.0)
            E = tr.kinetic_energy
            drifts.append(np.max(np.abs(E - E[0])) / E[0])
        assert drifts[1] > 1e-12, drifts                               # above round-off (1e-14 here)
        assert band[0] < drifts[0] / drifts[1] < band[1], (integrator, drifts)


# --- every formulation equals the aba reference --------------------------------------------
def sim_robot(name: str, gravity: bool) -> vmpin.Robot:
    if gravity:
        return vmpin.load(name) if name.endswith(".urdf") else robot(name)
    return weightless(name)


@pytest.mark.parametrize("gravity", [True, False], ids=["gravity", "free"])
@pytest.mark.parametrize("name", SIM_ROBOTS)
def test_every_formulation_follows_the_aba_reference(name, gravity):
    """Both runs under the model's gravity (``simulate`` through every formulation's ``restoring``,
    ``aba`` through ``model.gravity``), or both without."""
    r = sim_robot(name, gravity)
    assert bool(np.any(r.model.gravity.linear)) == gravity
    q0, v0 = start(r, 4, 0.5)
    duration, h = 0.5, 0.005
    ref = reference_run(r, q0, v0, duration, h)
    ref_half = reference_run(r, q0, v0, duration, h / 2)
    ref_error = deviation(r.model, ref.q, ref.v, ref_half.q[::2], ref_half.v[::2]) * 16 / 15
    for formulation in r.formulations():
        tr = run_in(r, formulation, q0, v0, duration, h)
        half = run_in(r, formulation, q0, v0, duration, h / 2)
        own_error = deviation(r.model, tr.q_pinocchio, tr.v_pinocchio, half.q_pinocchio[::2],
                              half.v_pinocchio[::2]) * 16 / 15
        found = deviation(r.model, tr.q_pinocchio, tr.v_pinocchio, ref.q, ref.v)
        # both errors are far below the motion (|v| ~ 1): the check can fail
        assert own_error + ref_error < 1e-4, (formulation, own_error, ref_error)
        # for an error ratio r the error is 15 r / (16 (r - 1)) times its halving estimate: within
        # 3 % for the ratios 12..20 measured here; twice the estimates leave room for directions
        assert found <= 2 * (own_error + ref_error) + 1e-12, (formulation, found, own_error, ref_error)


def test_a_wrong_bias_is_far_outside_the_reference_tolerance():
    """The comparison above can fail: body's C scaled by 1.01 (a 1 % error in C v) deviates by
    far more than the tolerance."""
    r = weightless("falcon_bravo7_no_ee")
    body = r.formulation("body")
    wrong = vmpin.UserFormulation(r, inertia=body.inertia, coriolis=lambda q, v: 1.01 * body.coriolis(q, v),
                                  name="wrong")
    q0, v0 = start(r, 4)
    ref = reference_run(r, q0, v0, 0.5, 0.01)
    ref_half = reference_run(r, q0, v0, 0.5, 0.005)
    tolerance = 2 * deviation(r.model, ref.q, ref.v, ref_half.q[::2], ref_half.v[::2])
    tr = simulate(r, wrong, q0, v0, 0.5, 0.01)
    assert deviation(r.model, tr.q_pinocchio, tr.v_pinocchio, ref.q, ref.v) > 1e3 * tolerance


def test_a_user_formulation_simulates_like_the_builtin_it_wraps():
    r = weightless("falcon_bravo7_no_ee")
    body = r.formulation("body")
    user = vmpin.UserFormulation(r, inertia=body.inertia, coriolis=body.coriolis, name="mine")
    q0, v0 = start(r, 1)
    a, b = simulate(r, user, q0, v0, 0.2, 0.01), simulate(r, body, q0, v0, 0.2, 0.01)
    assert a.formulation == "mine"
    np.testing.assert_allclose(a.v, b.v, rtol=0, atol=1e-12 * np.abs(b.v).max())


def test_quaternions_and_circle_pairs_stay_unit():
    r = weightless("falcon_bravo7_no_ee")                     # joint1, joint4, joint6 are (cos, sin) pairs
    q0, v0 = start(r, 2, 2.0)
    for name in ("body", "euler-zyx"):
        tr = run_in(r, name, q0, v0, 3.0, 0.002)
        q = tr.q_pinocchio
        groups = [q[:, 3:7]] + [q[:, r.model.joints[j].idx_q:r.model.joints[j].idx_q + 2]
                                for j in range(2, r.model.njoints) if r.model.joints[j].nq == 2]
        worst = max(np.max(np.abs(np.linalg.norm(g, axis=1) - 1)) for g in groups)
        assert worst < 1e-14, (name, worst)


def test_recorded_sigma_min_and_cond_are_those_of_M():
    r = weightless("falcon_bravo7_no_ee")
    f = r.formulation("euler-zyx")
    tr = run_in(r, "euler-zyx", *start(r, 5), 0.1, 0.01)
    for k in (0, 5, 10):
        s = np.linalg.svd(f.inertia(tr.q[k]), compute_uv=False)
        assert math.isclose(tr.sigma_min[k], s[-1], rel_tol=1e-9)
        assert math.isclose(tr.cond[k], s[0] / s[-1], rel_tol=1e-9)
