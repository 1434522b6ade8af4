"""vmpin.certify (issue 28): certified bounds of d1 = inf lambda_min(M) and d2 = sup lambda_max(M).

The promise is ``d1_lower <= inf lambda_min <= d1_upper`` and ``d2_lower <= sup lambda_max <= d2_upper``.
It is tested against an independent reference, Pinocchio's M (``crba`` plus the fluid's added mass,
``structure.pinocchio_inertia``) and LAPACK's eigenvalues of it: dense stratified sampling of the
joint box plus local polishing (scipy's bounded L-BFGS-B from the best samples) must never find a
``lambda_min`` below ``d1_lower`` nor a ``lambda_max`` above ``d2_upper``; a certificate whose bounds
are shrunk by a factor must be caught by that same search (mutation); the enclosure itself must
contain Pinocchio's M over boxes (and a shrunk remainder must not); singular models never get ``d1_lower > 0``; metres and millimetres
give the same unit-free constants.
"""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import minimize

import vmpin
from vmpin import certify
from vmpin.certification.taylor import SINCOS_ERROR
from vmpin.certification.enclosure import InertiaEnclosure
from vmpin.search.sampling import latin_hypercube
from vmpin.errors import InvalidOption
from vmpin.structure import pinocchio_inertia

DATA = Path(__file__).parent / "data"
CERT = DATA / "certify"
EPS = np.finfo(float).eps
#: Pinocchio's M and LAPACK's eigenvalues of it carry their own round-off: a few hundred ulps of
#: |M| (crba's sums over at most a dozen links, eigvalsh backward stable). A reference value may
#: pass a bound by that much without the bound being wrong.
REFERENCE_ROUNDOFF = 256 * EPS


def _reference(robot, enclosure):
    inertia = pinocchio_inertia(robot)
    G = robot.mimic.reduction().G if robot.mimic is not None else None

    def eig(x: np.ndarray) -> np.ndarray:
        M = inertia(enclosure.configuration(np.asarray(x, dtype=float)))
        if G is not None:
            M = G.T @ M @ G
        return np.linalg.eigvalsh(M)

    return eig


def search_extremes(robot, samples: int = 1500, polish: int = 6, seed: int = 3):
    """(min lambda_min, max lambda_max, scale) found by stratified samples of the box plus bounded
    local descents from the best ``polish`` samples: an estimate from above of the infimum and
    from below of the supremum, by Pinocchio's M (the reference), never the enclosure."""
    enclosure = InertiaEnclosure(robot)
    eig = _reference(robot, enclosure)
    lo, hi = enclosure.lo, enclosure.hi
    X = lo + (hi - lo) * latin_hypercube(np.random.default_rng(seed), samples, len(lo))
    lam = np.array([eig(x)[[0, -1]] for x in X])
    lowest, highest = float(lam[:, 0].min()), float(lam[:, 1].max())
    bounds = list(zip(lo, hi))
    for i in np.argsort(lam[:, 0])[:polish]:
        r = minimize(lambda x: eig(x)[0], X[i], method="L-BFGS-B", bounds=bounds)
        lowest = min(lowest, float(eig(np.clip(r.x, lo, hi))[0]))
    for i in np.argsort(-lam[:, 1])[:polish]:
        r = minimize(lambda x: -eig(x)[-1], X[i], method="L-BFGS-B", bounds=bounds)
        highest = max(highest, float(eig(np.clip(r.x, lo, hi))[-1]))
    return lowest, highest, float(lam[:, 1].max())


def violations(certificate, found) -> list[str]:
    """What the search found outside the certificate (empty: consistent with it)."""
    lowest, highest, scale = found
    slack = REFERENCE_ROUNDOFF * scale
    out = []
    if lowest < certificate.d1_lower - slack:
        out.append(f"lambda_min {lowest:.9g} found below d1_lower {certificate.d1_lower:.9g}")
    if highest > certificate.d2_upper + slack:
        out.append(f"lambda_max {highest:.9g} found above d2_upper {certificate.d2_upper:.9g}")
    return out


# --- the enclosure contains Pinocchio's M ---------------------------------------------------------

def worst_excess(robot, radii=(0.0, 0.01, 0.3), shrink: float = 1.0, curvature: float = 1.0) -> float:
    """The largest amount, relative to |M|, by which Pinocchio's M leaves the enclosure (its
    remainder multiplied by ``shrink``, its quadratic part by ``curvature``) at random points of
    random boxes, vertices included."""
    enclosure = InertiaEnclosure(robot)
    inertia = pinocchio_inertia(robot)
    G = robot.mimic.reduction().G if robot.mimic is not None else None
    rng = np.random.default_rng(5)
    d = len(enclosure.coordinates)
    lo, hi = enclosure.lo, enclosure.hi
    worst = -np.inf
    for radius in radii:
        centres = lo + (hi - lo) * rng.random((6, d))
        R = np.full((6, d), radius)
        M = enclosure.enclose(centres, R)
        for b in range(6):
            for k in range(12):
                delta = R[b] * (rng.choice([-1.0, 1.0], d) if k < 4 else rng.uniform(-1, 1, d))
                ref = inertia(enclosure.configuration(centres[b] + delta))
                if G is not None:
                    ref = G.T @ ref @ G
                taylor = (M.c[b] + np.einsum("kij,k->ij", M.g[b], delta)
                          + curvature * np.einsum("klij,k,l->ij", M.h[b], delta, delta))
                worst = max(worst, float(np.max(np.abs(ref - taylor) - shrink * M.e[b]) / np.abs(ref).max()))
    return worst


@pytest.mark.parametrize("source", [CERT / "arm2_vehicle.urdf", CERT / "dip_arm.urdf", DATA / "good" / "rov_arm3.urdf",
                                    DATA / "models" / "urdf_mimic_elbow.urdf", "bluerov2_heavy_arm4",
                                    CERT / "wet_arm3.urdf"])
def test_the_enclosure_contains_pinocchios_M_over_boxes(source):
    assert worst_excess(vmpin.load(source)) <= REFERENCE_ROUNDOFF, source


@pytest.mark.parametrize("source", [DATA / "models" / "urdf_gantry_arm.urdf", DATA / "soundness" / "mjcf_hip_limited.xml"])
def test_the_enclosure_contains_pinocchios_M_on_gantries_and_split_hinges(source):
    assert worst_excess(vmpin.load(source)) <= REFERENCE_ROUNDOFF, source


def test_the_enclosure_adds_the_armature():
    robot = vmpin.load(CERT / "arm2_vehicle.urdf")
    robot.model.armature[6:] = [0.02, 0.005]           # rotor inertias on M's diagonal (crba adds them too)
    assert worst_excess(robot) <= REFERENCE_ROUNDOFF


def test_a_shrunk_remainder_is_caught_by_the_enclosure_test():
    # mutation: the remainder is within a factor ~2 of what M does over a box (rov_arm3's worst
    # |M - affine| / e was 0.73), so a quarter of it must be caught
    assert worst_excess(vmpin.load(DATA / "good" / "rov_arm3.urdf"), radii=(0.3,), shrink=0.25) > REFERENCE_ROUNDOFF


def test_a_wrong_curvature_is_caught_by_the_enclosure_test():
    # mutation of the second-order part: the quadratic terms are M's exact second derivatives, and
    # the remainder (degree three) is much smaller than they are on boxes of 0.1 rad, so halving them
    # must leave Pinocchio's M outside
    robot = vmpin.load(DATA / "good" / "rov_arm3.urdf")
    assert worst_excess(robot, radii=(0.1,)) <= REFERENCE_ROUNDOFF
    assert worst_excess(robot, radii=(0.1,), curvature=0.5) > REFERENCE_ROUNDOFF


def test_a_symmetric_leaf_is_left_out_of_the_box_and_M_does_not_depend_on_it():
    # bluerov2_heavy_arm4's wrist roll: a leaf link (and its added mass) exactly symmetric about its
    # axis. Pinocchio's M, at random configurations of the other joints, must not move with it
    robot = vmpin.load("bluerov2_heavy_arm4")
    enclosure = InertiaEnclosure(robot)
    assert enclosure.invariant == ["arm_wrist_roll"]
    assert "arm_wrist_roll" not in [c.name for c in enclosure.coordinates]
    inertia = pinocchio_inertia(robot)
    model = robot.model
    jm = model.joints[model.getJointId("arm_wrist_roll")]
    rng = np.random.default_rng(2)
    for _ in range(20):
        q = enclosure.configuration(enclosure.lo + (enclosure.hi - enclosure.lo) * rng.random(len(enclosure.lo)))
        M0 = inertia(q)
        t = rng.uniform(-np.pi, np.pi)
        q[jm.idx_q] = t
        assert np.max(np.abs(inertia(q) - M0)) <= REFERENCE_ROUNDOFF * np.abs(M0).max()
    # the test is exact: an inertia symmetric to one part in 1e9 only keeps its coordinate (and M
    # does move with it, a little)
    j = model.getJointId("arm_wrist_roll")
    I = model.inertias[j]
    inertia_matrix = I.inertia.copy()
    inertia_matrix[1, 1] *= 1 + 1e-9
    model.inertias[j] = type(I)(I.mass, I.lever, inertia_matrix)
    assert InertiaEnclosure(robot).invariant == []


def box_bound_excess(robot, radius: float, spread: float = 1.0, projected: float = 1.0, boxes: int = 24,
                     points: int = 24, seed: int = 11) -> float:
    """The largest amount, relative to lambda_max, by which Pinocchio's M has an eigenvalue outside a
    box's bounds (``eigen_bounds.box_bounds``, its elementwise quadratic spread ``T`` multiplied by
    ``spread``, the spread projected on the vertex eigenvectors, ``basis_spread``, by ``projected``; an
    infinite factor leaves only the other one) at vertices and random points of random boxes."""
    from vmpin.certification import eigen_bounds

    enclosure = InertiaEnclosure(robot)
    eig = _reference(robot, enclosure)
    rng = np.random.default_rng(seed)
    d = len(enclosure.coordinates)
    lo, hi = enclosure.lo, enclosure.hi
    centres = lo + (hi - lo) * rng.random((boxes, d))
    R = np.full((boxes, d), radius)
    M = enclosure.enclose(centres, R)
    original, original_basis = eigen_bounds.quadratic_spread, eigen_bounds.basis_spread

    def scaled(x, factor):
        return np.full_like(x, np.inf) if factor == np.inf else factor * x

    try:
        eigen_bounds.quadratic_spread = lambda form: (lambda c, t, e: (c, scaled(t, spread), e))(*original(form))
        eigen_bounds.basis_spread = lambda form, W: scaled(original_basis(form, W), projected)
        b = eigen_bounds.box_bounds(M)
    finally:
        eigen_bounds.quadratic_spread, eigen_bounds.basis_spread = original, original_basis
    worst = -np.inf
    for i in range(boxes):
        for k in range(points):
            delta = R[i] * (rng.choice([-1.0, 1.0], d) if k < 8 else rng.uniform(-1, 1, d))
            lam = eig(centres[i] + delta)
            worst = max(worst, (b.lower_min[i] - lam[0]) / lam[-1], (lam[-1] - b.upper_max[i]) / lam[-1])
    return worst


def test_the_box_bounds_hold_and_need_the_quadratic_spread():
    # the eigenvalue bounds of single boxes against Pinocchio's M at points inside them; mutation:
    # without the interval of the quadratic part (only its midpoint kept), or with half of it, they
    # must fail on small boxes, where it dominates the degree-three remainder (on wide ones that
    # remainder's slack hides it: measured, wet_arm3 at 0.1 rad). The interval is bounded two ways
    # (elementwise T carried through |W|, and projected on W): each is tested alone, and shrinking
    # both, or the projected one alone, must be caught
    robot = vmpin.load(CERT / "wet_arm3.urdf")
    for radius in (0.02, 0.05, 0.2):
        assert box_bound_excess(robot, radius) <= REFERENCE_ROUNDOFF, radius
        assert box_bound_excess(robot, radius, spread=np.inf) <= REFERENCE_ROUNDOFF, radius
        assert box_bound_excess(robot, radius, projected=np.inf) <= REFERENCE_ROUNDOFF, radius
    assert box_bound_excess(robot, 0.05, spread=0.0, projected=0.0) > REFERENCE_ROUNDOFF
    assert box_bound_excess(robot, 0.02, spread=0.5, projected=0.5) > REFERENCE_ROUNDOFF
    assert box_bound_excess(robot, 0.02, spread=np.inf, projected=0.5) > REFERENCE_ROUNDOFF


def test_the_projected_spread_holds_on_a_heavy_vehicle_with_a_four_joint_arm():
    # chain_10 (a 120 kg vehicle, four revolute joints, lambda_min / lambda_max ~ 1e-4): where the
    # projection on the vertex eigenvectors is what gains (the light modes' share of the vehicle rows'
    # curvature cancels), its bound alone must hold at vertices and inside boxes of 0.05 and 0.2 rad
    from vmpin.bench.robot_set import chain

    robot = chain(10)
    for radius in (0.05, 0.2):
        assert box_bound_excess(robot, radius, spread=np.inf, boxes=12, points=16) <= REFERENCE_ROUNDOFF, radius


def test_a_nearly_symmetric_wrist_stays_in_the_box_and_the_certificate_holds_over_it():
    # the wrist roll's I_yy moved by 1e-9: all four coordinates are in the box; the axial part carries
    # the symmetric 1 - 1e-9 of the link without the angle, so the certificate is reached, and the
    # sampling over all four (the wrist's full turn included) finds nothing outside it
    robot = vmpin.load("bluerov2_heavy_arm4")
    model = robot.model
    j = model.getJointId("arm_wrist_roll")
    I = model.inertias[j]
    inertia_matrix = I.inertia.copy()
    inertia_matrix[1, 1] *= 1 + 1e-9
    model.inertias[j] = type(I)(I.mass, I.lever, inertia_matrix)
    c = certify(robot, gap=0.1, time_limit=60)
    assert [x["joint"] for x in c.coordinates][-1] == "arm_wrist_roll" and c.invariant == []
    assert c.certified, c.reason
    assert violations(c, search_extremes(robot)) == []


def test_numpy_sine_and_cosine_are_within_the_assumed_error():
    # the one assumption of the floating-point account: measured against the 64-bit-mantissa
    # long double sin/cos (error ~1e-19, far below the 2^-50 assumed) on the arguments the
    # certifier uses (angles within one turn, or a mimic multiple of one: |t| < 100)
    if np.finfo(np.longdouble).eps > 1e-18:
        pytest.skip("no extended-precision long double on this platform to measure against")
    t = np.random.default_rng(0).uniform(-100, 100, 200_000)
    exact = t.astype(np.longdouble)
    assert np.max(np.abs(np.sin(t) - np.sin(exact))) <= SINCOS_ERROR
    assert np.max(np.abs(np.cos(t) - np.cos(exact))) <= SINCOS_ERROR


# --- soundness against dense sampling and polishing -------------------------------------------------

@pytest.mark.parametrize("source, gap, limit", [
    (CERT / "arm2_vehicle.urdf", 0.01, 30),
    (CERT / "dip_arm.urdf", 0.1, 8),             # the dip: ~0.04 rad wide in the elbow, a 0.01 rad tool joint
    (DATA / "good" / "rov_arm3.urdf", 0.1, 8),    # revolute, prismatic, continuous
    (DATA / "models" / "urdf_mimic_elbow.urdf", 0.1, 5),
    ("bluerov2_heavy_arm4", 0.1, 5),             # added mass; the wrist roll left out (symmetric leaf)
    (CERT / "wet_arm3.urdf", 0.01, 20),          # added mass on the links too, an unaligned axis, a 0.02 rad tool
    (DATA / "soundness" / "rov_arm4.urdf", 0.1, 3),   # the time limit ends first: bounds still valid
])
def test_no_sampled_state_lies_outside_the_certificate(source, gap, limit):
    robot = vmpin.load(source)
    c = certify(robot, gap=gap, time_limit=limit)
    assert c.d1_lower <= c.d1_upper and c.d2_lower <= c.d2_upper
    found = search_extremes(robot)
    assert violations(c, found) == [], source
    # the certificate's inner ends are values at configurations: the reference agrees there
    enclosure = InertiaEnclosure(robot)
    eig = _reference(robot, enclosure)
    q_pin = robot.formulation("body").to_pinocchio(np.asarray(c.argmin_q), np.zeros(robot.nv))[0]
    assert eig(enclosure.coordinates_of(np.asarray(q_pin)))[0] <= c.d1_upper + REFERENCE_ROUNDOFF * found[2]
    if c.certified:
        assert c.d1_gap <= gap and c.d2_gap <= gap


def test_the_narrow_dip_is_inside_the_certificate():
    # lambda_min falls by a factor 4 only where the elbow is within ~0.04 rad of straight (of a
    # 0.9 rad range; the tool joint's range is 0.01 rad): the certified interval must hold the
    # dip's minimum, found by the reference search
    robot = vmpin.load(CERT / "dip_arm.urdf")
    c = certify(robot, gap=0.1, time_limit=8)
    lowest, _, scale = search_extremes(robot)
    typical = np.median([_reference(robot, InertiaEnclosure(robot))(x)[0]
                         for x in np.array([[0.3, 0.3, 0.705], [-0.5, 0.45, 0.70], [1.0, -0.35, 0.71]])])
    assert lowest < 0.3 * typical                               # the search did find the dip
    assert c.d1_lower <= lowest + REFERENCE_ROUNDOFF * scale


def test_a_four_joint_arm_on_a_flat_landscape_is_certified_without_a_sampled_state_outside():
    # rov_arm4: lambda_min is flat over the whole 4-D box (0.0014 to 0.0016), so a positive d1_lower
    # close to the infimum needs every box bounded tightly (tens of thousands of boxes): the case where
    # a too-optimistic bound would show, checked against the reference search (dense samples and
    # polishing by Pinocchio's M); the time limit ends the search on a slow machine (its bounds still
    # valid, and tested the same way), never the verdict of the test. What it can catch: a d1_lower
    # above the infimum. A box bound inflated by less than the gap is not (the search then stops a
    # little sooner, d1_lower still within 10 % below the infimum: tried with the bounds times 1.2
    # and 1.5 at gap 0.3); the enclosure and box-bound tests above catch those.
    robot = vmpin.load(DATA / "soundness" / "rov_arm4.urdf")
    c = certify(robot, gap=0.1, time_limit=150, workers=2)
    found = search_extremes(robot, samples=4000, polish=12)
    assert violations(c, found) == []
    assert c.d1_lower <= c.d1_upper and c.d2_lower <= c.d2_upper
    if c.certified:
        assert 0.0 < c.d1_lower and c.d1_gap <= 0.1 and c.d2_gap <= 0.1


@pytest.mark.parametrize("name, factor", [("arm2_vehicle.urdf", 1.05), ("arm2_vehicle.urdf", 1.5),
                                          ("wet_arm3.urdf", 1.05)])
def test_a_shrunk_certificate_is_caught_by_the_sampling_test(name, factor):
    # mutation: the same test must fail on bounds moved inwards by a factor (a 1 % certificate:
    # d1_lower * 1.05 is above d1_upper, a value M takes)
    robot = vmpin.load(CERT / name)
    c = certify(robot, gap=0.01, time_limit=30)
    assert c.certified
    found = search_extremes(robot)
    assert violations(c, found) == []
    assert violations(replace(c, d1_lower=c.d1_lower * factor), found)
    assert violations(replace(c, d2_upper=c.d2_upper / factor), found)


# --- singular models --------------------------------------------------------------------------

@pytest.mark.filterwarnings("ignore::UserWarning")       # the loader's singular-inertia warning
def test_singular_somewhere_never_gets_a_positive_d1_lower():
    robot = vmpin.load(CERT / "singular_straight_arm.urdf")
    c = certify(robot, gap=0.1, time_limit=5)
    assert c.d1_lower is not None and not c.d1_lower > 0
    assert not c.certified
    assert "singular" in c.reason


@pytest.mark.filterwarnings("ignore::UserWarning")
@pytest.mark.parametrize("name", ["point_mass_hip.urdf", "massless_fingers.urdf"])
def test_rank_loss_models_never_get_a_positive_d1_lower(name):
    # point masses on aligned axes (the hip at roll -pi/2) and massless leaves (singular everywhere)
    robot = vmpin.load(DATA / "soundness" / name)
    c = certify(robot, gap=0.1, time_limit=5)
    assert c.d1_lower is not None and not c.d1_lower > 0
    assert not c.certified


# --- units ----------------------------------------------------------------------------------

def test_metres_and_millimetres_give_the_same_scaled_constants():
    si = certify(vmpin.load(CERT / "arm2_vehicle.urdf"), gap=0.01, time_limit=30, scaled=True)
    mm = certify(vmpin.load(CERT / "arm2_vehicle_mm.urdf"), gap=0.01, time_limit=30, scaled=True)
    assert si.certified and mm.certified
    # each interval holds the same unit-free constant (S M S / m is the same matrix up to the
    # rounding of its unit conversions, ~1e-16): the intervals meet, and are each within 1 %
    assert max(si.d1_lower, mm.d1_lower) <= min(si.d1_upper, mm.d1_upper) * (1 + 1e-12)
    assert max(si.d2_lower, mm.d2_lower) <= min(si.d2_upper, mm.d2_upper) * (1 + 1e-12)
    # in model units they differ (kg m^2 against kg mm^2 on the angles): the scaling is doing work
    a = certify(vmpin.load(CERT / "arm2_vehicle.urdf"), gap=0.1, time_limit=10)
    b = certify(vmpin.load(CERT / "arm2_vehicle_mm.urdf"), gap=0.1, time_limit=10)
    assert b.d2_upper > 1e3 * a.d2_upper


# --- refusals and bad input -------------------------------------------------------------------

@pytest.mark.parametrize("formulation, words", [("euler-zyx", "singular"), ("inertial", "unbounded")])
def test_formulations_without_finite_constants_certify_nothing(formulation, words):
    c = certify(vmpin.load(CERT / "arm2_vehicle.urdf"), formulation)
    assert c.d1_lower is None and not c.certified and words in c.reason


def test_formulations_sharing_the_body_M_get_its_certificate():
    robot = vmpin.load(CERT / "arm2_vehicle.urdf")
    body = certify(robot, "body", gap=0.05, time_limit=20)
    mixed = certify(robot, "mixed", gap=0.05, time_limit=20)
    assert mixed.certified and (mixed.d1_lower, mixed.d2_upper) == (body.d1_lower, body.d2_upper)


@pytest.mark.parametrize("name, words", [("planar_wrist.urdf", "JointModelPlanar"),
                                         ("limitless_slide.urdf", "no finite d2")])
def test_unsupported_joints_and_limitless_slides_are_refused_with_a_reason(name, words):
    c = certify(vmpin.load(CERT / name), time_limit=5)
    assert c.d1_lower is None and c.d2_upper is None and not c.certified and words in c.reason, c.reason


def test_bad_options_are_one_line_errors():
    robot = vmpin.load(CERT / "arm2_vehicle.urdf")
    for kwargs in ({"gap": 0.0}, {"gap": 1.5}, {"gap": float("nan")}, {"time_limit": -1}, {"workers": 0},
                   {"workers": 1.5}, {"workers": True}):
        with pytest.raises(InvalidOption):
            certify(robot, **kwargs)
    with pytest.raises(vmpin.UnknownFormulation):
        certify(robot, "no-such-formulation")


def test_the_cli_prints_json_and_exits_by_the_verdict():
    run = [sys.executable, "-m", "vmpin", "certify", str(CERT / "arm2_vehicle.urdf")]
    done = subprocess.run(run + ["--gap", "0.05", "--json"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    doc = json.loads(done.stdout)
    assert doc["certified"] and doc["d1_lower"] <= doc["d1_upper"] and doc["boxes"] > 0
    refused = subprocess.run(run + ["--formulation", "euler-zyx"], capture_output=True, text=True, timeout=300)
    assert refused.returncode == 1 and "nothing certified" in refused.stdout
    bad = subprocess.run(run + ["--gap", "3"], capture_output=True, text=True, timeout=300)
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1


def test_check_with_certify_puts_the_certificate_beside_the_estimates():
    # the check's d1 (an estimate from above of the infimum, by its own search) and d2 (from below
    # of the supremum) must lie inside the certified intervals' outer ends: two independent routes
    from vmpin.checks import check

    report = check(vmpin.load(CERT / "arm2_vehicle.urdf"), ["body", "mixed", "euler-zyx"], samples=16,
                   certify={"gap": 0.05, "time_limit": 20})
    body = report.formulations["body"].bounded
    c = body.certificate
    assert c["certified"] and c["d1_lower"] <= body.d1 and body.d2 <= c["d2_upper"]
    assert report.formulations["mixed"].bounded.certificate["shared_with"] == "body"
    assert report.formulations["euler-zyx"].bounded.certificate["d1_lower"] is None
    doc = json.loads(json.dumps(report.to_dict(), allow_nan=False))
    assert doc["formulations"]["body"]["bounded"]["certificate"]["boxes"] == c["boxes"]
    assert "certificate (certified" in str(report)


def test_a_vehicle_alone_is_certified_to_its_round_off_margin():
    # closed form: M = diag(m, m, m, Ixx, Iyy, Izz) = diag(40, 40, 40, 1.2, 2.1, 2.5), constant
    c = certify(vmpin.load(CERT / "hull_only.urdf"), gap=0.01)
    assert c.certified and c.coordinates == []
    assert c.d1_lower <= 1.2 <= c.d1_upper and c.d2_lower <= 40.0 <= c.d2_upper
    # the floating-point margin: outward rounding of a few thousand ulps, no more
    assert 0 < c.d1_upper - c.d1_lower < 1e-9 * 40 and 0 < c.d2_upper - c.d2_lower < 1e-9 * 40


# --- the search: its split order and its worker processes ------------------------------------------

def test_two_processes_give_the_same_certificate():
    # every box's bounds depend on that box alone, so sharing each round's batch with a forked process
    # changes nothing of the search: the same boxes, the same bounds (a search that finishes, so that
    # the time limit does not cut it anywhere)
    robot = vmpin.load(CERT / "arm2_vehicle.urdf")
    one = certify(robot, gap=0.01, time_limit=300)
    two = certify(robot, gap=0.01, time_limit=300, workers=2)
    assert one.certified and two.certified
    assert two.boxes == one.boxes
    for key in ("d1_lower", "d1_upper", "d2_lower", "d2_upper"):
        assert getattr(two, key) == pytest.approx(getattr(one, key), rel=1e-12), key


def test_splitting_where_the_taylor_terms_are_largest_takes_fewer_boxes_than_the_widest():
    # the split order (branch_and_bound._scores): once a box is narrower than WIDE, the coordinates whose
    # Taylor terms are largest relative to M's diagonal are halved, not the widest. On
    # bluerov2_heavy_arm4 to 10 % it must take fewer boxes than widest-first (WIDE = -1: every box
    # "wide"), the rule it replaced (measured 1,861 against 1,973; not everywhere: chain_9 took 4,377
    # against 3,953, docs/verdicts.md); the certificate holds either way
    from vmpin.certification import branch_and_bound as bb

    robot = vmpin.load("bluerov2_heavy_arm4")
    sized = certify(robot, gap=0.1, time_limit=600)
    wide = bb.WIDE
    try:
        bb.WIDE = -1.0
        widest = certify(robot, gap=0.1, time_limit=600)
    finally:
        bb.WIDE = wide
    assert sized.certified and widest.certified
    assert sized.boxes < widest.boxes, (sized.boxes, widest.boxes)
    assert violations(sized, search_extremes(robot)) == []
