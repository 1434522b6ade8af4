"""vmpin.check: measured verdicts equal the predicted ones on real robots, and the
check says "fails" where the paper says a property fails (counter-examples are tests)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import robot
from vmpin.checks import check
from vmpin.linksums import LinkKinematics
from vmpin.spatial import momentum_skew

SAMPLES = 12 if os.environ.get("VMPIN_FAST") else 60
MUST_HOLD = ["falcon_bravo7_no_ee", "bluevolta_bravo7_no_ee", "borinot", "hextilt", "anymal_kinova", "talos",
             "uvms_rov_arm6", "space_robot_arm7", "aerial_arm3", "planar_floating", "ball_wrist_rov"]


@pytest.mark.parametrize("seed", range(5))
@pytest.mark.parametrize("name", MUST_HOLD)
def test_measured_verdicts_equal_predicted(name, seed):
    report = check(robot(name), samples=SAMPLES, seed=seed)
    wrong = {n: (vars(fr.expected), vars(fr.measured)) for n, fr in report.formulations.items() if not fr.ok}
    assert report.ok, wrong


def test_the_paper_table_on_falcon():
    """The numbers behind the verdicts, not only the booleans."""
    report = check(robot("falcon_bravo7_no_ee"), samples=SAMPLES, seed=0)
    f = report.formulations
    assert f["body"].skew.max_rel_residual < 1e-8
    assert f["newton-euler"].skew.max_rel_residual > 0.1           # counter-example to Property 2
    assert f["newton-euler"].consistency.max_rel_error < 1e-12     # ... with the right C v
    eu = f["euler-zyx"].bounded
    assert not eu.holds and eu.d1 < 1e-10 * eu.d2
    assert abs(abs(eu.argmin_q[4]) - np.pi / 2) < 1e-6             # the worst state is at pitch +-pi/2
    assert "pitch" in eu.reason and eu.singular_set["cond"] > 1e12
    ine = f["inertial"].bounded
    assert not ine.holds and 1.8 < ine.growth["vehicle x"]["sigma_max_exponent"] < 2.2   # sigma_max ~ |p|^2
    body = f["body"].bounded
    assert body.holds and body.pose_dependence["max_rel_change_M"] < 1e-12 and body.d1 > 1e-6
    assert f["mixed"].bounded.holds and f["mixed"].bounded.pose_dependence["max_rel_change_M"] > 1e-3
    assert f["body"].skew.analytic_mdot_error < 1e-6


def test_report_json_schema_and_text():
    report = check(robot("borinot"), ["body", "euler-zyx"], samples=5, seed=3)
    d = json.loads(json.dumps(report.to_dict()))
    assert set(d["model"]) == {"name", "source", "nq", "nv", "links", "mass", "notes", "hydrodynamics",
                               "massless_joints", "locked_joints"}
    assert set(d["how"]) == {"consistency", "skew", "bounded", "dissipative", "restoring", "states"}
    assert d["seed"] == 3 and d["samples"] == 5
    body = d["formulations"]["body"]
    assert set(body["expected"]) >= {"consistent", "bounded", "skew"}
    assert set(body["consistency"]) >= {"holds", "max_rel_error", "tolerance"}
    assert set(body["skew"]) >= {"holds", "max_rel_residual", "tolerance", "worst_state"}
    assert set(body["bounded"]) >= {"holds", "d1", "d2", "d1_scaled", "argmin_q", "argmax_q", "reason", "argument",
                                    "found_by", "structure"}
    assert body["bounded"]["argument"] == "proof" and body["consistency"]["coverage"]["states"] == 5
    assert len(body["skew"]["worst_state"]["q"]) == robot("borinot").nq
    text = str(report)
    assert "body" in text and "euler-zyx" in text and "as predicted" in text


def test_json_has_no_infinity_for_a_singular_M():
    """cond(M) is inf where sigma_min is exactly 0; JSON has no infinity, so it becomes null."""
    from vmpin.checks.report import _finite

    assert _finite({"cond": float("inf"), "x": [np.nan, np.float64(2.0), np.int64(3)], "ok": np.bool_(True)}) \
        == {"cond": None, "x": [None, 2.0, 3], "ok": True}
    doc = check(robot("planar_floating"), ["euler-zyx"], samples=3, seed=0).to_dict()
    json.dumps(doc, allow_nan=False)                 # raises on NaN or inf


def test_same_seed_same_numbers():
    a = check(robot("borinot"), ["euler-zyx"], samples=5, seed=1).to_dict()
    b = check(robot("borinot"), ["euler-zyx"], samples=5, seed=1).to_dict()
    a.pop("formulations")["euler-zyx"].pop("seconds"), b.pop("formulations")["euler-zyx"].pop("seconds")
    assert a == b


# --- user formulations -------------------------------------------------------------------
def composite_user_formulation(r: vmpin.Robot) -> vmpin.UserFormulation:
    """Pinocchio's own M and C of a Composite(Translation, SphericalZYX) root (issue #2053)."""
    root = pin.JointModelComposite()
    root.addJoint(pin.JointModelTranslation())
    root.addJoint(pin.JointModelSphericalZYX())
    model = pin.buildModelFromUrdf(str(r.path), root)
    data = model.createData()
    euler = r.formulation("euler-zyx")
    perm = np.arange(r.nv)
    perm[3:6] = [5, 4, 3]            # composite (yaw, pitch, roll) <-> euler (roll, pitch, yaw)
    qperm = np.arange(euler.nq)
    qperm[3:6] = [5, 4, 3]
    return vmpin.UserFormulation(
        r, name="composite-zyx", nq=euler.nq, nv=r.nv,
        inertia=lambda q: pin.crba(model, data, q),
        coriolis=lambda q, v: pin.computeCoriolisMatrix(model, data, q, v).copy(),
        to_pinocchio=lambda q, v: euler.to_pinocchio(q[qperm], v[perm]),
        integrate=lambda q, v, dt: euler.integrate(q[qperm], v[perm], dt)[qperm],
        random_state=lambda rng: tuple(x[p] for x, p in zip(euler.random_state(rng), (qperm, perm))),
        unbounded=(0, 1, 2),
        singular_configurations=lambda q: [(label, qs[qperm]) for label, qs in euler.singular_configurations(q[qperm])])


def test_pinocchio_composite_joint_trap_is_caught():
    r = robot("falcon_bravo7_no_ee")
    report = check(r, [composite_user_formulation(r), "body"], samples=SAMPLES, seed=0)
    comp = report.formulations["composite-zyx"]
    assert not comp.consistency.holds and comp.consistency.max_rel_error > 1e-2   # per equation, in [0, 1]
    assert not comp.skew.holds
    assert not comp.bounded.holds and "pitch = " in comp.bounded.reason      # its declared singular set
    assert not comp.ok and not report.ok
    assert report.formulations["body"].ok


def swapped_eq7_formulation(r: vmpin.Robot) -> vmpin.UserFormulation:
    """The paper's eq. (7) as printed: Pdot^T I P instead of P^T I Pdot."""
    kin = LinkKinematics(r.model)
    I = kin.inertias

    def coriolis(q, v):
        s = kin.compute_reference(q, v)
        h = np.einsum("nab,nb->na", I, s.twist)
        return np.einsum("nai,nab,nbj->ij", s.Pdot, I, s.P) - np.einsum("nai,nab,nbj->ij", s.P, momentum_skew(h), s.P)

    return vmpin.UserFormulation(r, name="eq7-as-printed", inertia=lambda q: pin.crba(r.model, r.model.createData(), q),
                                 coriolis=coriolis)


def test_swapped_eq7_is_skew_yet_inconsistent():
    r = robot("falcon_bravo7_no_ee")
    res = check(r, [swapped_eq7_formulation(r)], samples=SAMPLES, seed=0).formulations["eq7-as-printed"]
    assert res.skew.holds                         # a skew test alone cannot catch the typo ...
    assert not res.consistency.holds              # ... the RNEA comparison does
    assert res.consistency.max_rel_error > 1e-2


PLANAR_URDF = """<robot name="planar_uvms">
  <link name="hull"><inertial><origin xyz="0.1 0.05 0"/><mass value="40"/>
    <inertia ixx="2" ixy="0" ixz="0" iyy="3" iyz="0" izz="4"/></inertial></link>
  <link name="upper"><inertial><origin xyz="0.3 0 0"/><mass value="4"/>
    <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.15" iyz="0" izz="0.15"/></inertial></link>
  <link name="fore"><inertial><origin xyz="0.25 0 0"/><mass value="2.5"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.06"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="hull"/><child link="upper"/>
    <origin xyz="0.6 0 0"/><axis xyz="0 0 1"/><limit lower="-10" upper="10" effort="1" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="0.6 0 0"/><axis xyz="0 0 1"/><limit lower="-10" upper="10" effort="1" velocity="1"/></joint>
</robot>"""

# Hand-derived: planar vehicle (x, y, psi) + two links, Lagrange in coordinates (x, y, psi, q1, q2).
BODIES = [  # (mass, izz, CoM in own frame, joint offset in parent frame)
    (40.0, 4.0, np.array([0.1, 0.05]), None),
    (4.0, 0.15, np.array([0.3, 0.0]), np.array([0.6, 0.0])),
    (2.5, 0.06, np.array([0.25, 0.0]), np.array([0.6, 0.0])),
]


def _rot(a):
    return np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])


def planar_inertia(q):
    """M = sum_k m_k Jc_k^T Jc_k + Izz_k Jth_k^T Jth_k, Jacobians of CoM positions and angles."""
    S = np.array([[0.0, -1.0], [1.0, 0.0]])
    M = np.zeros((5, 5))
    origin, angle, origins = q[:2].copy(), q[2], [q[:2].copy()]
    for k, (m, izz, com, offset) in enumerate(BODIES):
        if offset is not None:
            origin = origin + _rot(angle) @ offset
            angle = angle + q[2 + k]
            origins.append(origin)
        c = origin + _rot(angle) @ com
        Jc = np.zeros((2, 5))
        Jc[:, :2] = np.eye(2)
        for j in range(k + 1):                      # rotation about each joint up the chain
            Jc[:, 2 + j] = S @ (c - origins[j])
        Jt = np.zeros(5)
        Jt[2:3 + k] = 1.0
        M += m * Jc.T @ Jc + izz * np.outer(Jt, Jt)
    return M


def planar_coriolis(q, v, h=1e-6):
    """Christoffel symbols of the first kind; dM/dq by central differences."""
    dM = np.array([(planar_inertia(q + h * e) - planar_inertia(q - h * e)) / (2 * h) for e in np.eye(5)])
    # C_ij = sum_k 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) v_k
    return 0.5 * (np.einsum("kij,k->ij", dM, v) + np.einsum("jik,k->ij", dM, v) - np.einsum("ijk,k->ij", dM, v))


def test_hand_derived_planar_vehicle_with_two_link_arm_holds(tmp_path):
    path = tmp_path / "planar_uvms.urdf"
    path.write_text(PLANAR_URDF)
    r = vmpin.load(path)

    def to_pinocchio(q, v):
        R = pin.rpy.rpyToMatrix(0.0, 0.0, q[2])
        q_pin = np.concatenate([[q[0], q[1], 0.0], pin.Quaternion(R).coeffs(), q[3:]])
        lin = R.T @ np.array([v[0], v[1], 0.0])
        return q_pin, np.concatenate([lin, [0.0, 0.0, v[2]], v[3:]])

    user = vmpin.UserFormulation(r, name="planar-hand", nq=5, nv=5, inertia=planar_inertia,
                                 coriolis=planar_coriolis, to_pinocchio=to_pinocchio,
                                 random_state=lambda rng: (rng.uniform(-3, 3, 5), rng.normal(size=5)),
                                 unbounded=(0, 1))
    res = check(r, [user], samples=SAMPLES, seed=0).formulations["planar-hand"]
    assert res.consistency.holds, res.consistency.max_rel_error
    assert res.skew.holds and res.bounded.holds and res.ok
    # and a deliberate error in the hand model is caught
    broken = vmpin.UserFormulation(r, name="planar-broken", nq=5, nv=5, inertia=planar_inertia,
                                   coriolis=lambda q, v: planar_coriolis(q, v) * 1.01, to_pinocchio=to_pinocchio,
                                   random_state=lambda rng: (rng.uniform(-3, 3, 5), rng.normal(size=5)),
                                   unbounded=(0, 1))
    bad = check(r, [broken], samples=SAMPLES, seed=0).formulations["planar-broken"]
    assert not bad.consistency.holds and not bad.skew.holds


def test_user_formulation_bad_input():
    r = robot("borinot")
    with pytest.raises(vmpin.InvalidFormulation, match="inertia must be callable"):
        vmpin.UserFormulation(r, inertia=3, coriolis=lambda q, v: q)
    with pytest.raises(vmpin.InvalidFormulation, match="give to_pinocchio"):
        vmpin.UserFormulation(r, nq=5, nv=5, inertia=lambda q: q, coriolis=lambda q, v: q)
    bad_shape = vmpin.UserFormulation(r, inertia=lambda q: np.eye(3), coriolis=lambda q, v: np.eye(3))
    with pytest.raises(vmpin.InvalidFormulation, match=r"shape \(8, 8\), got \(3, 3\)"):
        check(r, [bad_shape], samples=2)
    with pytest.raises(vmpin.InvalidFormulation, match="lacks"):
        check(r, [object()], samples=2)


# --- CLI ------------------------------------------------------------------------------------
def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "vmpin", *args], capture_output=True, text=True, timeout=300)


def test_cli_check_json_and_exit_code(tmp_path):
    out = run_cli("check", "borinot", "--samples", "5", "--json", "--formulation", "body",
                  "--formulation", "euler-zyx", "--plot", str(tmp_path / "p.png"))
    assert out.returncode == 0, out.stderr
    doc = json.loads(out.stdout)
    assert list(doc["formulations"]) == ["body", "euler-zyx"]
    assert (tmp_path / "p.png").stat().st_size > 10_000


@pytest.mark.parametrize("args, fragment", [
    (["check", "no_such_robot"], "'no_such_robot' is not a file"),
    (["check", "borinot", "--formulation", "lagrange"], "unknown formulation 'lagrange'"),
    (["check", "borinot", "--samples", "0"], "--samples must be positive"),
])
def test_cli_bad_input_is_one_line_exit_2(args, fragment):
    out = run_cli(*args)
    assert out.returncode == 2
    assert fragment in out.stderr and len(out.stderr.strip().splitlines()) == 1
    assert "Traceback" not in out.stderr


def test_a_user_formulation_answers_inertia_and_coriolis_with_its_own_callables():
    r = robot("falcon_bravo7_no_ee")
    user = composite_user_formulation(r)
    q, v = user.random_state(np.random.default_rng(1))
    M, C = user.inertia_and_coriolis(q, v)
    np.testing.assert_array_equal(M, user.inertia(q))
    np.testing.assert_array_equal(C, user.coriolis(q, v))


@pytest.mark.parametrize("fname", ["body", "newton-euler"])
def test_a_formulation_made_with_other_link_inertias_is_judged_on_its_own_m(fname):
    """``robot.formulation("body", inertias=...)`` is not the robot's body: its M differs, so neither the
    body class's shared search nor the sampler's M of the robot may stand for it (both did: its d1 and
    d2 were the robot's). The extremes it reports are its own M's at the states it reports."""
    r = robot("falcon_bravo7_no_ee")
    inertias = r.formulation("body").link_inertias.copy()
    inertias[-1] *= 50.0                                   # the last link 50 times heavier
    f = r.formulation(fname, inertias=inertias)
    b = check(r, [f], samples=40, seed=0, refine=False).formulations[fname].bounded
    assert b.shared_with is None
    # d1, d2: eigenvalues of its own M at argmin_q, argmax_q (round-off of eigvalsh, relative)
    assert np.linalg.eigvalsh(f.inertia(np.array(b.argmax_q))).max() == pytest.approx(b.d2, rel=1e-9)
    assert np.linalg.eigvalsh(f.inertia(np.array(b.argmin_q))).min() == pytest.approx(b.d1, rel=1e-6)
    default = check(r, [fname], samples=40, seed=0, refine=False).formulations[fname].bounded
    assert default.d2 != pytest.approx(b.d2, rel=1e-6)


def test_a_body_made_with_other_link_inertias_gets_no_certificate_of_the_robots_m():
    """The certifier encloses the robot model's M: a body made with its own link inertias is refused,
    with the reason, not given the robot's bounds."""
    r = robot("falcon_bravo7_no_ee")
    inertias = r.formulation("body").link_inertias.copy()
    inertias[-1] *= 50.0
    c = vmpin.certification.certificate.certify_formulation(r.formulation("body", inertias=inertias), r, 0.5, 5.0)
    assert not c.certified and c.d1_lower is None and "options" in c.reason
