"""Issue 25's wrong answers, each on a small model of its own, against references computed here from
Pinocchio (crba, rnea) or closed forms, never through the check under test."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from vmpin.models.robot import Robot

DATA = Path(__file__).parent / "data" / "soundness"
#: Singular: smallest eigenvalue of D^-1/2 M D^-1/2 at most this (vmpin's SINGULAR_TOL, docs/verdicts.md).
SINGULAR = 1e-10


def scaled_min(M: np.ndarray) -> float:
    """Smallest eigenvalue of the Jacobi-scaled M."""
    s = 1.0 / np.sqrt(np.diagonal(M))
    return float(np.linalg.eigvalsh(M * s[:, None] * s[None, :])[0])


def body_verdict(robot, samples: int = 24):
    return vmpin.check(robot, samples=samples, seed=0).formulations["body"].bounded


# --- Property 1 and the structural proof ------------------------------------------------------------
def lead_screw(limit: float | None) -> Robot:
    """A vehicle carrying a nut on a lead screw (HZ, pitch 0.01 m/rad) 0.3 m off its centre, every
    link inertia positive definite; the screw's angle unlimited (``limit`` None) or within +-limit."""
    model = pin.Model()
    j = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "vehicle")
    model.appendBodyToJoint(j, pin.Inertia(10.0, np.zeros(3), np.diag([1.0, 2.0, 3.0])), pin.SE3.Identity())
    bound = np.array([np.inf if limit is None else limit])
    j = model.addJoint(j, pin.JointModelHZ(0.01), pin.SE3(np.eye(3), np.array([0.3, 0.0, 0.0])), "screw",
                       np.ones(1), np.ones(1), -bound, bound)
    model.appendBodyToJoint(j, pin.Inertia(1.0, np.array([0.1, 0.0, 0.0]), 0.1 * np.eye(3)), pin.SE3.Identity())
    return Robot(model, name="lead_screw", source="test")


@pytest.mark.parametrize("limit", [None, 50.0])
def test_a_helical_joint_is_unbounded_unless_limited(limit):
    """The nut's travel 0.01 theta is a translation: the reference, crba at theta = 1e3 and 1e5 (the
    vehicle's angular rows see the nut's lever squared), grows like theta^2; within +-50 rad the
    screw is a compact joint and every link is a body: a proof."""
    r = lead_screw(limit)
    b = body_verdict(r)
    if limit is None:
        data, q = r.model.createData(), pin.neutral(r.model)
        sigma = []
        for theta in (1e3, 1e5):
            q[-1] = theta
            sigma.append(np.linalg.eigvalsh(pin.crba(r.model, data, q))[-1])
        assert sigma[1] / sigma[0] > 1e3                       # ~theta^2: 1e4 per two decades
        assert not b.holds and b.argument == "unbounded" and "screw" in b.reason
    else:
        assert b.holds and b.argument == "proof"


def test_a_joint_locked_by_equal_limits_is_searched_at_its_one_value():
    """locked_hip: point_mass_hip with the roll locked at 0.3 (lower = upper), where the lock at
    roll = -pi/2 cannot be reached. The reference: crba over a grid of pitch and yaw (the knee and
    the vehicle do not change the hip group's rank) at roll = 0.3 stays well above singular."""
    r = vmpin.load(DATA / "locked_hip.urdf")
    b = body_verdict(r)
    assert b.holds, b.reason
    (group,) = b.structure["groups"]
    assert not group["rank_loss"] and group["at"]["hip_roll"] == pytest.approx(0.3, abs=1e-12)
    model, data = r.model, r.model.createData()
    q = pin.neutral(model)
    q[model.joints[model.getJointId("hip_roll")].idx_q] = 0.3
    worst = np.inf
    for pitch in np.linspace(-1.5, 2.0, 15):
        for yaw in np.linspace(-1.4, 1.4, 15):
            q[model.joints[model.getJointId("hip_pitch")].idx_q] = pitch
            q[model.joints[model.getJointId("hip_yaw")].idx_q] = yaw
            worst = min(worst, scaled_min(pin.crba(model, data, q)))
    assert worst > 1e-4 and group["scaled_min"] > 1e-4


def zyx_wrist() -> Robot:
    """A vehicle with a body on a spherical ZYX joint 0.3 m off its centre, every link a body."""
    model = pin.Model()
    j = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "vehicle")
    model.appendBodyToJoint(j, pin.Inertia(10.0, np.zeros(3), np.diag([1.0, 2.0, 3.0])), pin.SE3.Identity())
    j = model.addJoint(j, pin.JointModelSphericalZYX(), pin.SE3(np.eye(3), np.array([0.3, 0.0, 0.0])), "wrist")
    model.appendBodyToJoint(j, pin.Inertia(1.0, np.array([0.0, 0.0, -0.2]), np.diag([0.02, 0.03, 0.01])),
                            pin.SE3.Identity())
    return Robot(model, name="zyx_wrist", source="test")


def test_a_spherical_zyx_joint_is_predicted_singular_at_its_middle_angle():
    """Its Euler-angle rates lose rank at a middle angle of +-pi/2, whatever the inertias: the
    prediction knows it, the verdict says where. Reference: crba at the reported configuration is
    singular, at a generic one regular. (C of this joint, Pinocchio #2053, is another matter.)"""
    from vmpin.checks.prediction import expected_for

    r = zyx_wrist()
    f = r.formulation("body")
    expected, why = expected_for(f, r)
    assert not expected.bounded and "wrist" in why
    b = body_verdict(r)
    assert not b.holds and b.argument == "singular" and "wrist" in b.reason
    (finding,) = [g for g in b.structure["groups"] if g["rank_loss"]]
    assert abs(abs(finding["at"]["wrist[1]"]) - np.pi / 2) < 1e-12
    model, data = r.model, r.model.createData()
    q = np.asarray(finding["q"])
    assert scaled_min(pin.crba(model, data, q)) < SINGULAR
    q[model.joints[2].idx_q + 1] = 0.4
    assert scaled_min(pin.crba(model, data, q)) > 1e-4


def test_a_row_without_inertia_is_judged_against_the_others_and_still_catches_an_error():
    """point_mass_wrist: point masses at the joints' origins, so turning the wrist moves nothing: its
    row of M and C is zero, the equation 0 = 0 computed as round-off. Pinocchio's own C (the
    pinocchio row) was failed on that round-off (per-row ratio ~1). Reference: Pinocchio's
    |C v - rnea| relative to |rnea| at the sampled states. A C wrong in that row (a user's, adding
    0.1 of the elbow's rate squared there) still fails."""
    with pytest.warns(vmpin.SingularInertiaWarning, match="wrist"):      # M is singular: Property 1 fails
        r = vmpin.load(DATA / "point_mass_wrist.urdf")
    wrist = r.model.joints[r.model.getJointId("wrist")].idx_v
    model, data = r.model, r.model.createData()
    rng = np.random.default_rng(5)
    for _ in range(8):
        q, v = r.random_configuration(rng), rng.normal(size=model.nv)
        assert abs(pin.crba(model, data, q)[wrist, wrist]) < 1e-15          # the row moves no inertia
        Cv = pin.computeCoriolisMatrix(model, data, q, v) @ v
        rnea = pin.rnea(model, data, q, v, np.zeros(model.nv)) - pin.computeGeneralizedGravity(model, data, q)
        assert np.linalg.norm(Cv - rnea) <= 1e-12 * np.linalg.norm(rnea)   # Pinocchio is right there
    report = vmpin.check(r, ["pinocchio", "body"], samples=24, seed=0)
    for name in ("pinocchio", "body"):
        checks = report.formulations[name].checks
        assert checks["consistency"].holds and checks["skew"].holds, name
    body = r.formulation("body")
    elbow = r.model.joints[r.model.getJointId("elbow")].idx_v

    def wrong_coriolis(q, v):
        C = body.coriolis(q, v).copy()
        C[wrist, elbow] += 0.1 * v[elbow]
        return C

    user = vmpin.UserFormulation(r, inertia=body.inertia, coriolis=wrong_coriolis, name="wrong-wrist-row")
    wrong = vmpin.check(r, [user], samples=24, seed=0).formulations["wrong-wrist-row"].checks
    assert not wrong["consistency"].holds and wrong["consistency"].worst_equation == wrist


def test_the_rank_search_states_its_cost_and_keeps_to_its_bound():
    """Each joint group costs at most GRID_BUDGET + REFINE_BUDGET evaluations of M, stated in the
    reason with the time; a compass search never exceeds its evaluations (a function whose minimum
    it approaches forever, |x - 1/3| on a box it cannot reach it in)."""
    from vmpin.search import rank_loss as rl
    from vmpin.search.minimize import compass_search

    calls = []

    def slope(x):
        calls.append(1)
        return float(np.sum(np.abs(x - np.array([1 / 3, np.pi / 7, np.e / 9]))))

    _, _, n = compass_search(slope, np.zeros(3), -np.ones(3), np.ones(3), np.full(3, 0.7), min_step=0.0,
                             max_evaluations=100)
    assert n == len(calls) <= 100
    r = vmpin.load(DATA / "locked_hip.urdf")
    (group,) = rl.analyse(r).groups
    assert group.coverage["evaluations"] <= rl.GRID_BUDGET + rl.REFINE_BUDGET == group.coverage["bound"]
    assert f"{group.coverage['evaluations']} evaluations of M" in group.describe()



def point_mass_chain(links: int, lo: float, hi: float) -> Robot:
    """A vehicle (a body) carrying a planar chain of ``links`` point masses (1 kg, each 0.3 m out
    along its link, every joint about z within [lo, hi]), then a gimbal z-x-z whose three point
    masses sit on the first z axis: every chain point moves with its own joint (0.3 m from its
    axis), so only the gimbal can lose rank, where its middle angle is 0 (the two z axes coincide:
    turning the first and the last z joints oppositely moves no mass: the first two gimbal masses
    sit on the axis, the last one's link does not turn) or pi."""
    model = pin.Model()
    j = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "vehicle")
    model.appendBodyToJoint(j, pin.Inertia(10.0, np.zeros(3), np.diag([1.0, 2.0, 3.0])), pin.SE3.Identity())

    def add(parent, joint, name, at, mass_at):
        j = model.addJoint(parent, joint, pin.SE3(np.eye(3), np.array(at)), name,
                           np.ones(1), np.ones(1), np.array([lo]), np.array([hi]))
        model.appendBodyToJoint(j, pin.Inertia(1.0, np.array(mass_at), np.zeros((3, 3))), pin.SE3.Identity())
        return j

    for k in range(links):
        j = add(j, pin.JointModelRZ(), f"j{k}", [0.3 if k else 0.0, 0.0, 0.0], [0.3, 0.0, 0.0])
    j = add(j, pin.JointModelRZ(), "gimbal_z1", [0.3, 0.0, 0.0], [0.0, 0.0, 0.05])
    j = add(j, pin.JointModelRX(), "gimbal_x", [0.0, 0.0, 0.1], [0.0, 0.0, 0.05])
    add(j, pin.JointModelRZ(), "gimbal_z2", [0.0, 0.0, 0.1], [0.2, 0.0, 0.1])
    return Robot(model, name=f"point_mass_chain_{links}", source="test")


def test_the_rank_search_of_many_internal_joints_keeps_to_its_budget():
    """Six point masses in a chain and a gimbal: 8 internal joints, a 3-level grid of 6561 points,
    beyond the 4096 of the budget. The search takes at most 4096 of them, every level of every
    joint in a third of the draws, and stays within GRID_BUDGET + REFINE_BUDGET (+ TAIL_BUDGET for
    its tails) evaluations of M (a quadruped of point masses spent 535,538 before); within [0.2, 2] the gimbal cannot align, and
    the reference (crba at the smallest value found) is regular, as the finding says."""
    from vmpin.search import rank_loss as rl

    axes = [np.array([-1.0, 0.5, 2.0])] * 8
    grid, full = rl.grid_points(axes)
    assert full == 3 ** 8 and len(grid) <= rl.GRID_BUDGET and len(np.unique(grid, axis=0)) == len(grid)
    for k in range(8):                                       # every level of every joint, about a third
        counts = np.array([np.sum(grid[:, k] == level) for level in axes[k]])
        assert counts.sum() == len(grid) and counts.min() > 0.25 * len(grid)
    r = point_mass_chain(6, 0.2, 2.0)
    (group,) = rl.analyse(r).groups
    assert len(group.internal) == 8 and group.coverage["full_grid"] == 3 ** 8
    assert group.coverage["grid_points"] <= rl.GRID_BUDGET
    assert group.coverage["evaluations"] <= group.coverage["bound"] == rl.GRID_BUDGET + rl.REFINE_BUDGET + rl.TAIL_BUDGET
    assert not group.rank_loss and "of the 6561 points of a 3-level grid" in group.describe()
    M = pin.crba(r.model, r.model.createData(), np.array(group.q))
    assert scaled_min(M) > SINGULAR


def test_the_rank_search_finds_a_gimbal_alignment_behind_six_point_masses():
    """The reference: crba with the gimbal's middle angle at 0 (inside [-1, 2], off the grid's
    levels) is singular. The search of the whole group's 8 internal joints settles on the straight
    chain (scaled lambda_min 8e-4) and misses it; the gimbal's tail (gimbal_z1 and below: 2
    internal coordinates), searched alone, finds it, and the body verdict says so."""
    from vmpin.search import rank_loss as rl

    r = point_mass_chain(6, -1.0, 2.0)
    q = pin.neutral(r.model)
    q[7:] = 0.7
    q[7 + 7] = 0.0                                            # gimbal_x
    assert scaled_min(pin.crba(r.model, r.model.createData(), q)) <= SINGULAR
    (group,) = rl.analyse(r).groups
    assert group.rank_loss and abs(group.at["gimbal_x"]) < 1e-4 and "tail of the group" in group.describe()
    assert scaled_min(pin.crba(r.model, r.model.createData(), np.array(group.q))) <= SINGULAR
    assert group.coverage["evaluations"] <= group.coverage["bound"] == rl.GRID_BUDGET + rl.REFINE_BUDGET + rl.TAIL_BUDGET
    assert not body_verdict(r).holds

# --- Hydrodynamics -------------------------------------------------------------------------------------
def _cone_damping(w: np.ndarray) -> np.ndarray:
    """Q_0 = 20 (I - 1.01 w w^T): nu^T D nu = |nu_0| 20 (|nu|^2 - 1.01 (w . nu)^2) is negative only
    within asin(sqrt(0.01 / 1.01)) = 0.1 rad of w (closed form)."""
    Q = np.zeros((6, 6, 6))
    Q[:, :, 0] = 20.0 * (np.eye(6) - 1.01 * np.outer(w, w))
    return Q


def _hull(Q: np.ndarray) -> dict:
    return {"links": {"hull": {"linear_damping": [5.0] * 6, "quadratic_damping": Q.tolist()}}}


def test_a_narrow_cone_of_negative_power_is_found_and_refused():
    """The cone around w (with a surge component, so w itself creates energy: power at w, closed
    form, |w_0| 20 (1 - 1.01) < 0) is found by the damping search and the file is refused."""
    from vmpin.dynamics.validation import cubic_coefficient, dissipation_search

    w = np.array([0.3, 0.5, -0.2, 0.6, 0.1, -0.5])
    w /= np.linalg.norm(w)
    Q = _cone_damping(w)
    assert cubic_coefficient(Q, np.zeros((6, 6, 6)), w[None])[0] == pytest.approx(-0.2 * abs(w[0]), rel=1e-12)
    b, e = dissipation_search(Q, np.zeros((6, 6, 6)))
    assert b < 0 and np.arccos(min(1.0, abs(e @ w))) < 0.1
    with pytest.raises(vmpin.errors.InvalidHydrodynamics, match="hull"):
        vmpin.load(DATA / "rov_arm4.urdf", hydrodynamics=_hull(Q))


def test_dissipativity_is_proven_only_by_the_structure():
    """PSD terms: "proven". A quadratic term that is not PSD, Q_0 = diag(1, -0.02, 1, 1, 1, 1), kept
    dissipative by Q_1 = 50 I (closed form for unit e: b(e) = |e_0| (1 - 1.02 e_1^2) + 50 |e_1|, whose
    first term is negative only for |e_1| > 0.99, where the second exceeds 49; also sampled on 200,000
    directions here): nothing is found, but no argument proves it: "not proven", with the coverage,
    never "holds"; not a failure either."""
    from vmpin.dynamics.validation import cubic_coefficient

    psd = np.zeros((6, 6, 6))
    psd[:, :, 0] = np.eye(6)
    Q = psd.copy()
    Q[1, 1, 0] = -0.02
    Q[:, :, 1] = 50.0 * np.eye(6)
    E = np.random.default_rng(7).normal(size=(200_000, 6))
    E /= np.linalg.norm(E, axis=1, keepdims=True)
    assert cubic_coefficient(Q, np.zeros((6, 6, 6)), E).min() >= 0          # the reference: it dissipates
    for terms, status in ((psd, "proven"), (Q, "not proven")):
        r = vmpin.load(DATA / "rov_arm4.urdf", hydrodynamics=_hull(terms))
        report = vmpin.check(r, ["body"], samples=8, seed=0, refine=False)
        d = report.formulations["body"].checks["dissipative"]
        assert d.status == status and d.holds == (status == "proven") and not d.refuted
        assert report.ok
        if status == "not proven":
            assert "not proven" in d.reason and "sampled directions" in d.reason
            assert "dissipative NOT PROVEN" in str(report)


# --- Users' equations -------------------------------------------------------------------------------------
def test_a_user_coriolis_wrong_only_at_higher_speed_fails_consistency():
    """A user's C equal to Pinocchio's while max |v| <= 6 and scaled by 1 + 0.1 (max |v| - 6) beyond
    (not linear in v; at unit configuration speed max |v| <= L = 1.66 here, so it passed). Reference:
    |C v - rnea(q, v, 0) + g| / |rnea - g| from Pinocchio is round-off at max |v| = 1 and 0.6 at 12
    (the factor 1.6 minus 1, closed form). The check's states reach 10 and 100 times the unit speed
    (a user's speeds over decades), and C(q, 10 v) != 10 C(q, v)."""
    r = vmpin.load(DATA / "rov_arm4.urdf", hydrodynamics=False)
    model, data = r.model, r.model.createData()

    def coriolis(q, v):
        C = pin.computeCoriolisMatrix(model, data, q, v)
        return C * (1.0 + 0.1 * max(0.0, float(np.abs(v).max()) - 6.0))

    def inertia(q):
        M = pin.crba(model, data, q)
        return np.triu(M) + np.triu(M, 1).T

    rng = np.random.default_rng(9)
    q, u = r.random_configuration(rng), rng.normal(size=model.nv)
    for speed, error in ((1.0, 0.0), (12.0, 0.6)):
        v = speed * u / np.abs(u).max()
        bias = pin.rnea(model, data, q, v, np.zeros(model.nv)) - pin.computeGeneralizedGravity(model, data, q)
        rel = np.linalg.norm(coriolis(q, v) @ v - bias) / np.linalg.norm(bias)
        assert rel == pytest.approx(error, abs=1e-9)
    user = vmpin.UserFormulation(r, inertia=inertia, coriolis=coriolis, name="fast-wrong")
    checks = vmpin.check(r, [user], samples=16, seed=0, refine=False).formulations["fast-wrong"].checks
    assert not checks["consistency"].holds and "speeds" in checks["consistency"].coverage
    right = vmpin.UserFormulation(r, inertia=inertia, coriolis=lambda q, v: pin.computeCoriolisMatrix(model, data, q, v),
                                  name="right")
    checks = vmpin.check(r, [right], samples=16, seed=0, refine=False).formulations["right"].checks
    assert checks["consistency"].holds and checks["skew"].holds


# --- Simulation and control ---------------------------------------------------------------------------
MIMIC = Path(__file__).parent / "data" / "models" / "urdf_mimic_elbow.urdf"


def _keeps_mimic(r, q_pins, v_pins) -> float:
    """Largest violation of the mimic constraints over a run's Pinocchio states."""
    return max(r.mimic.reduction().violation(q, v)[1] for q, v in zip(q_pins, v_pins))


@pytest.mark.parametrize("initial", ["random", "rest"])
def test_simulate_runs_a_mimic_robot_from_either_initial_state(initial, capsys):
    """urdf_mimic_elbow (elbow = 2 shoulder + 0.1): both initial states keep the constraint
    (they were refused as bad input: a random state ignoring it, a rest state of the unreduced size)."""
    import json

    from vmpin.cli import ExitCode, main

    code = main(["simulate", str(MIMIC), "--duration", "0.1", "--dt", "0.01", "--initial", initial, "--json"])
    assert code == ExitCode.OK
    doc = json.loads(capsys.readouterr().out)
    assert doc["steps"] == 10


def test_the_aba_reference_of_a_mimic_robot_is_the_constrained_system():
    """The reference integrates Lagrange's equations of the independent coordinates (Pinocchio's crba
    and nonLinearEffects with G): the run matches it; the unconstrained aba from the same state
    leaves the constraint (its elbow is not twice the shoulder), so the old comparison was no test."""
    from vmpin.simulation.aba_reference import reference_run
    from vmpin.simulation.compare import compare_with_reference

    r = vmpin.load(MIMIC, hydrodynamics=False)
    q_pin, v_pin = r.random_state(np.random.default_rng(4))
    f = r.formulation("body")
    q, v = f.from_pinocchio(q_pin, v_pin)
    run = vmpin.simulate(r, f, q, v, 0.2, 0.01)
    assert _keeps_mimic(r, run.q_pinocchio, run.v_pinocchio) < 1e-12
    comparison = compare_with_reference(r, run, f)
    assert comparison.holds and comparison.deviation < 1e-8
    ref = reference_run(r, q_pin, v_pin, 0.2, 0.01)
    assert _keeps_mimic(r, ref.q, ref.v) < 1e-12
    free = r.model.copy()                                      # the same model with no constraint
    data = free.createData()
    a = pin.aba(free, data, q_pin, v_pin, np.zeros(free.nv))
    red = r.mimic.reduction()
    assert red.violation(q_pin, a)[1] > 1e-3                    # aba's accelerations break it


@pytest.mark.parametrize("controller", ["pd", "slotine-li"])
def test_controllers_run_on_a_mimic_robot_and_keep_the_constraint(controller):
    """PD plus gravity holds a constrained configuration; Slotine-Li tracks a screw motion whose
    joints keep the constraint (G times the independent ones); the recorded V never increases."""
    from vmpin.control import PDGravity, SlotineLi, screw_motion
    from vmpin.control.lyapunov import decrease

    r = vmpin.load(MIMIC)
    f = r.formulation("body")
    q_pin, v_pin = r.random_state(np.random.default_rng(6))
    if controller == "pd":
        ctrl = PDGravity(r, f, q_pin, rate=2.0)
    else:
        desired = screw_motion(r)
        q_d, v_d, a_d = desired(0.7)
        assert r.mimic.reduction().violation(q_d, v_d)[1] < 1e-12
        assert r.mimic.reduction().violation(q_d, a_d)[1] < 1e-12
        ctrl = SlotineLi(r, f, desired, rate=5.0)
        q_d0, v_d0, _ = desired(0.0)                           # start near the desired motion
        G = r.mimic.reduction().G
        q_pin = pin.integrate(r.model, q_d0, 0.1 * (G @ G.T @ (v_pin / np.abs(v_pin).max())))
        v_pin = v_d0 + 0.2 * v_pin / np.abs(v_pin).max()
    q, v = f.from_pinocchio(q_pin, 0.2 * v_pin)
    run = vmpin.simulate(r, f, q, v, 1.0, 0.005, ctrl)
    assert _keeps_mimic(r, run.q_pinocchio, run.v_pinocchio) < 1e-10
    assert decrease(run).holds and np.all(np.diff(run.V) <= 1e-12 * np.abs(run.V[:-1]).max())


def test_euler_zyx_slotine_li_tracks_across_yaw_pi_and_v_is_judged_as_recorded():
    """The desired yaw 3 + 0.5 sin t crosses pi at t = 0.28 s; from_pinocchio wraps it to (-pi, pi],
    the plant's yaw runs on unwrapped: the error is taken modulo 2 pi. Reference: the body run of the
    same motion (Pinocchio coordinates, no angles to wrap): euler-zyx ends as close to the desired.
    The recorded V (not only the formula's V_dot) never increases; a record whose V leaps while its
    V_dot stays negative is judged "increases"."""
    from types import SimpleNamespace

    from vmpin.control import SlotineLi, screw_motion
    from vmpin.control.lyapunov import decrease

    r = vmpin.load(DATA / "rov_arm4.urdf", hydrodynamics=False)
    q_c = r.neutral()
    q_c[3:7] = pin.Quaternion(pin.rpy.rpyToMatrix(0.0, 0.0, 3.0)).coeffs()
    desired = screw_motion(r, q_c, base_twist=(0.0, 0.0, 0.0, 0.0, 0.0, 0.5), joint_amplitude=0.1)
    q_d0, v_d0, _ = desired(0.0)
    final = {}
    for name in ("body", "euler-zyx"):
        f = r.formulation(name)
        q, v = f.from_pinocchio(q_d0, v_d0 + 0.05)
        run = vmpin.simulate(r, f, q, v, 2.0, 0.005, SlotineLi(r, f, desired, rate=5.0))
        verdict = decrease(run)
        assert verdict.holds and verdict.recorded_increases == 0 and np.all(np.diff(run.V) < 0), name
        final[name] = run.records["tracking_error"][-1]
    assert final["euler-zyx"] == pytest.approx(final["body"], rel=0.05)
    t = np.arange(4.0)
    leap = SimpleNamespace(t=t, V=np.array([1.0, 0.5, 12.5, 12.0]),
                           records={"V_dot": -np.ones(4), "skew_term": np.zeros(4)})
    verdict = decrease(leap)
    assert not verdict.holds and verdict.increasing_steps == 0 and verdict.recorded_increases == 1
    assert verdict.max_V_rise == pytest.approx(12.0) and verdict.rise_time == 2.0


@pytest.mark.parametrize("ratio", [1e9, 1e10])
def test_huge_added_mass_on_a_light_link_keeps_property_2(ratio):
    """Issue 25: translational added mass 1e9-1e10 times a 0.1 kg link's mass beside a 1e5 kg hull.
    Property 2 holds exactly for every formulation but newton-euler; the first difference step left
    1.5e-6 to 1.8e-6 of round-off in euler-zyx's light rows (a false "fails"); the second step keeps
    it below the tolerance, and newton-euler's C still fails at both."""
    added = (np.diag([1.0, 1.0, 1.0, 0.0, 0.0, 0.0]) * 0.1 * ratio).tolist()
    r = vmpin.load(DATA / "heavy_rov_light_arm.urdf", hydrodynamics={"links": {"a3": {"added_mass": added}}})
    report = vmpin.check(r, samples=160, refine=False)
    for name, row in report.formulations.items():
        assert row.skew.holds == row.expected.skew, (name, row.skew.max_rel_residual)
    assert report.formulations["newton-euler"].skew.max_rel_residual > 0.1
