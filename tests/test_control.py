"""The Slotine-Li controller and the PD-plus-gravity regulator, built from each formulation's
M and C, in closed loop with ``vmpin.simulate``.

What their proofs claim is checked on numbers the runs compute: ``V = 1/2 s^T M s`` and its
derivative, measured by differences along the run and from the proof's formula
``-s^T K s + 1/2 s^T (Mdot - 2C) s``; the skew term (round-off with Property 2, not without
it); the tracking error. ``M a_r + C(q, v) v_r`` of the pinocchio formulation is cross-checked
against Pinocchio's RNEA.
"""

from __future__ import annotations

import copy

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import robot, weightless
from formulation_doubles import Damped, damping_matrix
from vmpin.control import PDGravity, SlotineLi, screw_motion
from vmpin.control.lyapunov import decrease
from vmpin.simulation import simulate
from vmpin.state import base_rpy, with_base_rpy


def simpson(y: np.ndarray, h: float) -> float:
    n = len(y) - (len(y) - 1) % 2                       # an even number of intervals
    y = y[:n]
    return float(h / 3 * (y[0] + y[-1] + 4 * y[1:-1:2].sum() + 2 * y[2:-1:2].sum())), n


def tracking_run(formulation, *, rate=5.0, Lambda=1.0, omega=1.0, duration=4.0, dt=0.005, desired=None,
                 **options):
    """Slotine-Li on falcon_bravo7_no_ee tracking a screw motion (the vehicle surging, heaving,
    pitching, rolling and yawing, every joint on a sinusoid), from a seeded perturbed start."""
    r = robot("falcon_bravo7_no_ee")
    if desired is None:
        desired = screw_motion(r, omega=omega, joint_omega=1.5 * omega, base_twist=(0.2, 0, 0.1, 0.1, 0.3, 0.2))
    q_d0, v_d0, _ = desired(0.0)
    rng = np.random.default_rng(1)
    q0 = pin.integrate(r.model, q_d0, 0.1 * rng.normal(size=r.nv))
    v0 = v_d0 + 0.2 * rng.normal(size=r.nv)
    f = r.formulation(formulation) if isinstance(formulation, str) else formulation
    q, v = f.from_pinocchio(q0, v0)
    controller = SlotineLi(r, f, desired, Lambda=Lambda, rate=rate)
    return simulate(r, f, q, v, duration, dt, controller, **options)


# --- Property 2 holds: body and pinocchio -----------------------------------------------------
@pytest.mark.parametrize("formulation", ["body", "pinocchio"])
def test_slotine_li_with_a_skew_c_converges_and_v_never_increases(formulation):
    tr = tracking_run(formulation)
    verdict = decrease(tr)
    assert verdict.holds and verdict.increasing_steps == 0
    assert np.all(np.diff(tr.V) < 0)                                 # measured, not the formula
    # Round-off: Mdot by central differences leaves ~1e-11 (measured 1.0e-11 body, 6.4e-12 pinocchio)
    # beside a dissipation s^T K s of up to 40.
    assert verdict.max_skew_term < 1e-8 * verdict.scale
    # Tracking converges (Lambda = 1/s): measured 0.218 -> 0.0217 (body), 0.0094 (pinocchio) in 4 s.
    assert tr.tracking_error[-1] < 0.15 * tr.tracking_error[0]
    assert tr.V[-1] < 1e-6 * tr.V[0]


def test_v_dot_formula_equals_the_measured_derivative():
    """``V(T) - V(0) = integral of the formula's V_dot`` to the integrator's order: the residual
    falls by about 16 when dt halves (measured 16.2), so it is integration error and the identity
    ``M s_dot = -(C + K) s`` behind the formula is exact; pointwise, the central differences of
    the recorded V agree to O(dt^2) (measured 2e-3 of max |V_dot| at dt = 5 ms)."""
    residuals = []
    for dt in (0.005, 0.0025):
        tr = tracking_run("body", duration=1.0, dt=dt)
        V_dot = tr.records["V_dot"]
        integral, n = simpson(V_dot, dt)
        residuals.append(abs(tr.V[n - 1] - tr.V[0] - integral) / simpson(np.abs(V_dot), dt)[0])
        pointwise = np.abs(tr.V_dot_measured()[1:-1] - V_dot[1:-1]).max() / np.abs(V_dot).max()
        assert pointwise < 1e-2
    assert residuals[0] < 1e-4 and 10 < residuals[0] / residuals[1] < 22, residuals


# --- Property 2 fails: newton-euler ---------------------------------------------------------
def test_newton_euler_c_makes_v_increase_and_degrades_tracking():
    """The documented case (docs/control.md): gains rate 2/s, Lambda 1/s, a screw motion at
    3 rad/s, 5 s at dt = 4 ms. Same plant dynamics (newton-euler's C v is body's), same gains;
    only the C in ``C(q, v) v_r`` differs. Measured: body's skew term 3.6e-11, V decreasing at
    every step, tracking error 0.025 rad at 5 s; newton-euler's skew term up to 4.6, V increasing
    at 360 of 1250 steps, tracking error 1.63 (the light wrist, 8.7e-4 kg m^2, is driven off)."""
    body = tracking_run("body", rate=2.0, omega=3.0, duration=5.0, dt=0.004)
    ne = tracking_run("newton-euler", rate=2.0, omega=3.0, duration=5.0, dt=0.004)
    assert decrease(body).holds and np.all(np.diff(body.V) < 0)
    verdict = decrease(ne)
    assert not verdict.holds and verdict.max_V_dot > 0.1
    assert np.count_nonzero(np.diff(ne.V) > 0) > 100                 # measured along the run
    assert np.abs(ne.skew_term).max() > 1e9 * np.abs(body.skew_term).max()
    assert ne.tracking_error[-1] > 10 * body.tracking_error[-1]


# --- Property 1 fails: euler-zyx near pitch +-pi/2 ------------------------------------------
def near_singular_desired():
    """The vehicle pitching about 1.2 rad by 0.36 rad (up to 1.53 rad, 2.3 degrees from pi/2),
    rolling and yawing a little, the joints on sinusoids."""
    r = robot("falcon_bravo7_no_ee")
    q_c = with_base_rpy(pin.neutral(r.model), 0.0, 1.2, 0.0)
    return screw_motion(r, q_c, omega=1.0, base_twist=(0.1, 0, 0, 0.05, 0.36, 0.05), joint_amplitude=0.2,
                        joint_omega=1.0)


def test_euler_zyx_near_the_singularity_stiffens_the_loop_until_no_step_is_small_enough():
    """The same law and gain rule in Euler-angle coordinates: ``M' = T^T M T`` loses rank as pitch
    -> pi/2, the closed loop ``M' s_dot = -(C' + K) s`` gets a mode of rate ~ K / sigma_min(M'),
    and the scaled condition of M' grows like 1/cos^2(pitch). Measured: dt = 1 ms stops at
    t = 0.32 s, pitch 1.41 rad, scaled condition 460 -> 1890; dt = 2 ms stops at the first step,
    and without the guard diverges (non-finite force at t = 0.224 s); body tracks the same motion
    through pitch 1.53 rad at dt = 2 ms."""
    desired = near_singular_desired()
    stops = {}
    for dt in (0.002, 0.001):
        with pytest.raises(vmpin.StepTooLarge) as caught:
            tracking_run("euler-zyx", desired=desired, dt=dt)
        stops[dt] = caught.value
    fine = stops[0.001].trajectory
    assert stops[0.002].time < stops[0.001].time < 1.0
    with pytest.raises(vmpin.StepTooLarge, match="diverged"):        # no guard: the loop blows up
        tracking_run("euler-zyx", desired=desired, dt=0.002, step_tolerance=np.inf)
    assert base_rpy(fine.q_pinocchio[-1])[1] > 1.35
    assert fine.scaled_cond[-1] > 3 * fine.scaled_cond[0]
    body = tracking_run("body", desired=desired, dt=0.002, duration=4.0)
    pitch = np.array([base_rpy(q)[1] for q in body.q_pinocchio])
    assert pitch.max() > 1.5 and decrease(body).holds
    assert body.tracking_error[-1] < 0.25 * body.tracking_error[0]


# --- PD plus gravity ------------------------------------------------------------------------
@pytest.mark.parametrize("damped", [False, True])
def test_pd_gravity_regulates_with_gravity_and_damping(damped):
    r = robot("falcon_bravo7_no_ee")
    q_d = with_base_rpy(pin.neutral(r.model), 0.1, -0.2, 0.3)
    rng = np.random.default_rng(2)
    q0 = pin.integrate(r.model, q_d, 0.2 * rng.normal(size=r.nv))
    v0 = 0.2 * rng.normal(size=r.nv)
    f = Damped(r, damping_matrix(r, q0)) if damped else r.formulation("body")   # g: the built-in restoring
    tr = simulate(r, f, q0, v0, 6.0, 0.004, PDGravity(r, f, q_d, rate=2.0))
    verdict = decrease(tr)
    assert verdict.holds and np.all(np.diff(tr.V) <= 1e-12 * tr.V[0])
    assert verdict.max_skew_term < 1e-8 * verdict.scale
    # Kp = 4 diag(M), Kd = 4 diag(M): measured error 0.725 -> 0.0196 (undamped), 0.0122 (damped) in 6 s
    assert tr.tracking_error[-1] < 0.05 * tr.tracking_error[0]
    # without the gravity term the same gains leave the arm sagging (measured 4.8)
    plain = PDGravity(r, f, q_d, rate=2.0)
    plain.terms.restoring = None
    sagging = simulate(r, f, q0, v0, 6.0, 0.004, plain)
    assert sagging.tracking_error[-1] > 10 * tr.tracking_error[-1]


def test_pd_needs_only_the_energy_identity_so_newton_euler_passes():
    """PD's term is ``1/2 v^T (Mdot - 2C) v`` at the velocity itself, and ``v^T C(q, v) v = v^T b(v)``
    is the same for every factorization with the right ``C v``: it vanishes by energy
    conservation, skew or not. So PD plus gravity is indifferent to newton-euler's C (measured
    skew term 1.35e-8 for both, central-difference round-off beside a V_dot of 3.6e3), unlike
    Slotine-Li, whose term is taken at ``s != v``."""
    r = robot("falcon_bravo7_no_ee")
    q_d = pin.neutral(r.model)
    rng = np.random.default_rng(2)
    q0 = pin.integrate(r.model, q_d, 0.2 * rng.normal(size=r.nv))
    v0 = 2.0 * rng.normal(size=r.nv)
    for name in ("body", "newton-euler"):
        tr = simulate(r, name, q0, v0, 1.0, 0.005, PDGravity(r, name, q_d, rate=1.0))
        verdict = decrease(tr)
        assert verdict.holds and verdict.max_skew_term < 1e-8 * verdict.scale, name


# --- in water, with a current ----------------------------------------------------------------
def rov_in_a_current(current: bool = True):
    """bluerov2_heavy_arm4 with its own hydrodynamics (added mass, damping, weight and buoyancy) and
    the hydrodynamic tests' current (0.3, -0.2, 0.1) m/s, or still water."""
    from test_hydro_dynamics import CURRENT

    r = vmpin.load("bluerov2_heavy_arm4")
    r.hydrodynamics.current = CURRENT if current else np.zeros(3)
    return r


def integral_gap(tr, dt) -> float:
    """``|V(T) - V(0) - integral of the formula's V_dot|`` over the integral of ``|V_dot|``."""
    V_dot = tr.records["V_dot"]
    integral, n = simpson(V_dot, dt)
    return abs(tr.V[n - 1] - tr.V[0] - integral) / simpson(np.abs(V_dot), dt)[0]


@pytest.mark.parametrize("formulation", ["body", "euler-zyx"])
def test_slotine_li_in_a_current_keeps_its_closed_loop(formulation):
    """With a current the plant holds relative to the water and the law is written relative to it
    (``M (a_r - vc_dot) + C(q, w) (v_r - v_c) + D (v_r - v_c) + g - K s``, ``w = v - v_c``): the closed
    loop is still ``M s_dot = -(C(q, w) + D + K) s``. Checked on the run: V never increases, and
    ``V(T) - V(0)`` equals the integral of the formula's V_dot (measured gap 3e-7 of the integral of
    |V_dot| at dt = 5 ms, both formulations), so the formula describes the loop that ran."""
    r = rov_in_a_current()
    desired = screw_motion(r, omega=1.5, joint_omega=2.0, base_twist=(0.3, 0, 0.2, 0.1, 0.2, 0.3))
    q_d0, v_d0, _ = desired(0.0)
    rng = np.random.default_rng(3)
    q0 = pin.integrate(r.model, q_d0, 0.1 * rng.normal(size=r.nv))
    v0 = v_d0 + 0.2 * rng.normal(size=r.nv)
    f = r.formulation(formulation)
    tr = simulate(r, f, *f.from_pinocchio(q0, v0), 2.0, 0.005, SlotineLi(r, f, desired, rate=2.0))
    verdict = decrease(tr)
    assert verdict.holds and np.all(np.diff(tr.V) < 0)
    assert verdict.max_skew_term < 1e-8 * verdict.scale
    assert integral_gap(tr, 0.005) < 1e-5
    assert tr.tracking_error[-1] < 0.5 * tr.tracking_error[0]       # measured 0.52 -> 0.20 (body), 0.19


def test_pd_in_a_current_records_the_currents_work():
    """A set-point regulator does not cancel the current: V_dot gains the current's work
    ``v^T (C(q, v) v - C(q, w) w + M vc_dot)`` and the damping acts on ``w``. The recorded formula is
    what the run does (integral gap measured 6.9e-7 at dt = 5 ms; without the current's work, computed
    here from the states, 1.6e-2), and the vehicle settles off the set-point (error 0.61 -> 0.31 in 3 s;
    in still water the same regulator reaches 0.086 and V never increases)."""
    from vmpin.state import with_base_rpy as rpy

    runs = {}
    for current in (True, False):
        r = rov_in_a_current(current)
        q_set = rpy(pin.neutral(r.model), 0.1, -0.2, 0.3)
        rng = np.random.default_rng(4)
        q0 = pin.integrate(r.model, q_set, 0.2 * rng.normal(size=r.nv))
        v0 = 0.2 * rng.normal(size=r.nv)
        runs[current] = simulate(r, "body", q0, v0, 3.0, 0.005, PDGravity(r, "body", q_set, rate=2.0))
    moving, still = runs[True], runs[False]
    assert integral_gap(moving, 0.005) < 1e-5 and integral_gap(still, 0.005) < 1e-5
    f = rov_in_a_current().formulation("body")
    work = []
    for q, v in zip(moving.q, moving.v):
        w = v - f.current_velocity(q)
        work.append(v @ (f.coriolis(q, v) @ v - f.coriolis(q, w) @ w + f.inertia(q) @ f.current_acceleration(q, v)))
    without = copy.copy(moving)
    without.records = {**moving.records, "V_dot": moving.records["V_dot"] - np.array(work)}
    assert integral_gap(without, 0.005) > 1e3 * integral_gap(moving, 0.005)
    assert decrease(still).holds and still.tracking_error[-1] < 0.2 * still.tracking_error[0]
    assert moving.tracking_error[-1] > 2 * still.tracking_error[-1]


# --- a user's formulation -------------------------------------------------------------------
def test_slotine_li_from_a_user_formulation():
    r = robot("falcon_bravo7_no_ee")
    body = r.formulation("body")
    user = vmpin.UserFormulation(r, inertia=body.inertia, coriolis=body.coriolis, name="hand-derived")
    tr = tracking_run(user)
    assert tr.controller == "slotine-li" and tr.formulation == "hand-derived"
    assert decrease(tr).holds and tr.tracking_error[-1] < 0.15 * tr.tracking_error[0]
    assert np.abs(tr.skew_term).max() < 1e-8 * decrease(tr).scale


# --- the passivity RNEA ---------------------------------------------------------------------
def joint_brackets(model: pin.Model, v: np.ndarray, w: np.ndarray) -> np.ndarray:
    """``beta(v, w)``: per joint, the Lie bracket of its two velocities (se(3) for a free-flyer,
    so(3) for a spherical joint, se(2) for a planar one; 0 for 1-DoF joints)."""
    beta = np.zeros(model.nv)
    for j in range(1, model.njoints):
        kind, i = model.joints[j].shortname(), model.joints[j].idx_v
        if kind == "JointModelFreeFlyer":
            beta[i:i + 6] = pin.Motion(v[i:i + 6]).cross(pin.Motion(w[i:i + 6])).vector
        elif kind == "JointModelSpherical":
            beta[i:i + 3] = np.cross(v[i:i + 3], w[i:i + 3])
        elif kind == "JointModelPlanar":
            a, b = (pin.Motion(np.array([x[i], x[i + 1], 0, 0, 0, x[i + 2]])) for x in (v, w))
            c = a.cross(b).vector
            beta[i:i + 3] = c[0], c[1], c[5]
        else:
            assert model.joints[j].nv == 1, kind
    return beta


def passivity_reference(model, data, q, v, v_r, a_r):
    """``M a_r + C(q, v) v_r + g(q)`` with Pinocchio's C and the model's gravity ``g`` (zero when
    ``model.gravity`` is), from ``rnea`` and ``crba`` only.

    ``b(v) = rnea(q, v, 0) = C(q, v) v + g`` is quadratic in v plus a constant, so the polarization
    identity gives the symmetric part (g cancels in the difference):
    ``1/4 (b(v + w) - b(v - w)) = 1/2 (C(q, v) w + C(q, w) v)``; for
    velocities that are derivatives of coordinates that is all of the (Christoffel) C. With a
    joint whose velocity is a twist, the antisymmetric part is not zero. Pinocchio's C is, in the
    world frame, ``sum_i J_i^T (I_i Jdot_i(v) w + B(I_i, nu_i) J_i w)`` with
    ``B(I, nu) = 1/2 ((nu x*) I + (I nu) xbar* - I (nu x))`` (Echeandia and Wensing's option 3),
    for which ``B(nu) w' - B(w') nu = -I (nu x w')``. Each joint's world-frame motion subspace
    moves with its child, ``Sdot_k = nu_k x S_k``, so ``Jdot_i(v) w - Jdot_i(w) v = nu_i(v) x nu_i(w)
    + sum_{j <= i} (S_j v_j) x (S_j w_j)``: the pairs of different joints cancel, each joint's own
    pair is left, and ``(S_j v_j) x (S_j w_j) = S_j beta_j(v, w)``, the bracket of the joint's Lie
    algebra (``joint_brackets``). Hence ``C(q, v) w - C(q, w) v = sum_i J_i^T I_i J_i beta = M beta``
    (no armature on multi-DoF joints here) and
    ``C(q, v) w = 1/4 (b(v + w) - b(v - w)) + 1/2 M beta(v, w)``; ``M a_r + g = rnea(q, 0, a_r)``.
    """
    zero = np.zeros(model.nv)
    M = pin.crba(model, data, q).copy()
    polarized = 0.25 * (pin.rnea(model, data, q, v + v_r, zero) - pin.rnea(model, data, q, v - v_r, zero))
    return pin.rnea(model, data, q, zero, a_r).copy() + polarized + 0.5 * M @ joint_brackets(model, v, v_r)


@pytest.mark.parametrize("name,root,gravity", [
    ("falcon_bravo7_no_ee", "free-flyer", True), ("talos", "free-flyer", True), ("ball_wrist_rov", "free-flyer", True),
    ("planar_floating", "free-flyer", True), ("falcon_bravo7_no_ee", "fixed", True),
    ("falcon_bravo7_no_ee", "free-flyer", False), ("falcon_bravo7_no_ee", "fixed", False)])
def test_feedforward_equals_the_passivity_rnea(name, root, gravity):
    """Pinocchio 4.1.0 has no ``passivityRNEA`` (an open upstream pull request adds it); the
    reference is then ``rnea`` with the polarization identity (``passivity_reference``). Both sides
    have the model's gravity: the feedforward through the formulation's ``restoring``, the
    reference through ``rnea``; or both have none (``model.gravity.setZero()``)."""
    if root == "fixed":
        r = vmpin.load(name, root="fixed", hydrodynamics=False)
        if not gravity:
            r.model.gravity.setZero()
    else:
        r = robot(name) if gravity else weightless(name)
    model = r.model.copy()                  # the reference's own model, with the robot's gravity
    data = model.createData()
    f = r.formulation("pinocchio")
    rng = np.random.default_rng(0)
    if r.has_free_flyer:
        desired = screw_motion(r, base_twist=(0.3, -0.2, 0.1, 0.4, 0.3, -0.5), joint_amplitude=0.5)
    else:
        from vmpin.control import ScrewMotion

        desired = ScrewMotion(model, pin.neutral(model), np.zeros(0), 1.0, 0.5 * np.ones(r.nv),
                              1.5 * np.ones(r.nv), rng.uniform(0, 6, r.nv))
    controller = SlotineLi(r, f, desired, Lambda=2.0, rate=3.0)
    for k in range(5):
        q, v = r.random_state(rng)
        t = 0.3 * k
        v_r, a_r, _ = controller.reference(t, q, v)
        ours = controller.feedforward(t, q, v)
        if hasattr(pin, "passivityRNEA"):
            theirs = pin.passivityRNEA(model, data, q, v, v_r, a_r)
        else:
            theirs = passivity_reference(model, data, q, v, v_r, a_r)
        assert np.linalg.norm(ours - theirs) <= 1e-11 * np.linalg.norm(theirs), (name, k)
        # the weights are a sizeable part of what is compared (or absent with gravity off)
        weights = np.linalg.norm(pin.computeGeneralizedGravity(model, data, q))
        assert weights > 0.05 * np.linalg.norm(theirs) if gravity else weights == 0.0


def test_polarization_alone_misses_the_quasi_velocity_term():
    """Without ``1/2 M beta`` the polarization identity is wrong on a free-flyer (the trap of
    polarization-based Coriolis matrices with quasi-velocities)."""
    r = robot("falcon_bravo7_no_ee")
    model = r.model.copy()
    model.gravity.setZero()
    data = model.createData()
    q, v = r.random_state(0)
    w = np.random.default_rng(1).normal(size=r.nv)
    zero = np.zeros(r.nv)
    C_w = pin.computeCoriolisMatrix(model, data, q, v) @ w
    polarized = 0.25 * (pin.rnea(model, data, q, v + w, zero) - pin.rnea(model, data, q, v - w, zero))
    assert np.linalg.norm(C_w - polarized) > 0.1 * np.linalg.norm(C_w)


# --- gains ------------------------------------------------------------------------------------
@pytest.mark.parametrize("K,match", [(-1.0, "positive definite"), (np.ones(3), "must be a number"),
                                     (np.array([[1.0, 2.0]] * 12 + [[0.0, 0.0]]), "must be a number")])
def test_bad_gains_are_refused(K, match):
    r = robot("falcon_bravo7_no_ee")
    with pytest.raises(vmpin.VmpinError, match=match):
        SlotineLi(r, "body", screw_motion(r), K=K)
