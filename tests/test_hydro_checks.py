"""vmpin.check with a fluid: the verdicts on the underwater models, the dissipativity and
restoring checks (each failing where it must, with a state verified here), and other people's
added-mass Coriolis matrices caught (a flipped Munk moment, an asymmetric added mass)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from kirchhoff import m2c

HYDRO = Path(__file__).resolve().parent / "data" / "hydro"
SAMPLES = 8 if os.environ.get("VMPIN_FAST") else 30
WATER = {"uvms_rov_arm6": "uvms_rov_arm6", "bluerov2_heavy_arm4": "bluerov2_heavy_arm4",
         "rov_arm2_uuv": HYDRO / "rov_arm2_uuv.urdf", "gz_rov_arm": HYDRO / "gz_rov_arm.urdf",
         "rexrov_verbatim": HYDRO / "rexrov_verbatim.urdf"}


@pytest.mark.parametrize("name", sorted(WATER))
def test_underwater_models_check_as_predicted(name):
    """Property 1 and 2 of the full M and C as the paper predicts (newton-euler's C_A is not skew
    either), the damping dissipates, and g = dU/dq, in every formulation."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", vmpin.errors.HydrodynamicsWarning)     # rexrov's asymmetry: tested elsewhere
        robot = vmpin.load(WATER[name])
    report = vmpin.check(robot, samples=SAMPLES, seed=1)
    assert report.ok, {n: {c: r.holds for c, r in fr.checks.items()} for n, fr in report.formulations.items()}
    structural = name not in ("rov_arm2_uuv", "gz_rov_arm")    # a forward-speed term, a cross term xRabsQ
    for fr in report.formulations.values():
        reason = fr.checks["dissipative"].reason
        assert ("positive semidefinite" in reason) == structural and ("sampled directions" in reason)
        # issue 25: only the structure proves it; a search that finds nothing says "not proven"
        assert fr.checks["dissipative"].status == ("proven" if structural else "not proven")
        assert fr.checks["restoring"].max_rel_error < 1e-7
    assert report.formulations["newton-euler"].skew.max_rel_residual > 0.1


def test_dissipativity_fails_with_a_state_that_creates_energy():
    """bad_forward_speed: the check's worst state, recomputed here from the file's numbers
    (D = 5 + 10|nu| + 60 u on surge, uuv signs reversed) and Pinocchio's Jacobian, takes energy in."""
    with pytest.warns(vmpin.errors.HydrodynamicsWarning):
        robot = vmpin.load(HYDRO / "bad_forward_speed.urdf")
    report = vmpin.check(robot, ["body", "mixed"], samples=SAMPLES, seed=0)
    assert not report.ok
    for name, fr in report.formulations.items():
        result = fr.checks["dissipative"]
        assert not result.holds and "energy created" in result.reason
        f = robot.formulation(name)
        q, v_r = np.array(result.worst_state["q"]), np.array(result.worst_state["v_r"])
        q_pin, v_pin = f.to_pinocchio(q, v_r)                  # no current: v_r is the velocity
        data = robot.model.createData()
        pin.computeJointJacobians(robot.model, data, q_pin)
        nu = pin.getJointJacobian(robot.model, data, 1, pin.LOCAL) @ v_pin
        D = np.diag([5.0, 5, 5, 1, 1, 1]) + np.diag([10.0, 10, 10, 1, 1, 1] * np.abs(nu))
        D[0, 0] += 60.0 * nu[0]
        assert nu @ D @ nu < 0 and nu @ D @ nu == pytest.approx(result.worst_state["power"], rel=1e-9)


def wet_user_formulation(robot, name, coriolis_of_link=m2c, added_mass_of=None):
    """Someone else's M and C of ``robot`` in Pinocchio's coordinates: Pinocchio's rigid body plus,
    per link, ``P^T A P`` and ``P^T (A Pdot + C_A(A, P v) P)`` with their own ``C_A`` and ``A``."""
    model = robot.model
    data = model.createData()
    links = []
    for link, r in robot.hydrodynamics.links.items():
        joint = model.frames[model.getFrameId(link, pin.FrameType.BODY)].parentJoint
        links.append((joint, r.added_mass if added_mass_of is None else added_mass_of(link, r.added_mass)))

    def jacobians(q, v):
        pin.computeJointJacobiansTimeVariation(model, data, q, v)
        return [(pin.getJointJacobian(model, data, j, pin.LOCAL), pin.getJointJacobianTimeVariation(
            model, data, j, pin.LOCAL), A) for j, A in links]

    def inertia(q):
        M = pin.crba(model, data, q).copy()
        return M + sum(P.T @ A @ P for P, _, A in jacobians(q, np.zeros(model.nv)))

    def coriolis(q, v):
        C = pin.computeCoriolisMatrix(model, data, q, v).copy()
        return C + sum(P.T @ (A @ Pd + coriolis_of_link(A, P @ v) @ P) for P, Pd, A in jacobians(q, v))

    return vmpin.UserFormulation(robot, inertia=inertia, coriolis=coriolis, name=name)


def munk_flipped(A, nu):
    """A C_A whose Munk-moment block (moments from the linear added momentum) has the wrong sign."""
    C = m2c(A, nu)
    C[3:, :3] *= -1
    return C


def fossen_without_symmetrizing(A, nu):
    """Fossen's eq. 6.43 on A as given (uuv_simulator's way), no (A + A^T)/2 first."""
    S = lambda x: np.array([[0, -x[2], x[1]], [x[2], 0, -x[0]], [-x[1], x[0], 0]])
    a, b = A[:3, :3] @ nu[:3] + A[:3, 3:] @ nu[3:], A[3:, :3] @ nu[:3] + A[3:, 3:] @ nu[3:]
    return np.block([[np.zeros((3, 3)), -S(a)], [-S(a), -S(b)]])


def test_other_peoples_added_mass_coriolis_is_judged():
    """Correct (Fossen's m2c per link) holds everything; a flipped Munk moment fails consistency
    (C v is wrong) and skew (C_A is no longer skew); RexROV's added mass transcribed from its upper
    triangle only (an asymmetric M_A) fails consistency, while its Mdot - 2C stays skew (the
    vehicle's M_A is constant): only the independent reference catches that one."""
    bluerov = vmpin.load("bluerov2_heavy_arm4")
    good = wet_user_formulation(bluerov, "fossen m2c")
    munk = wet_user_formulation(bluerov, "munk flipped", munk_flipped)
    uvms = vmpin.load("uvms_rov_arm6")
    upper = wet_user_formulation(uvms, "upper triangle", fossen_without_symmetrizing,
                                 lambda link, A: np.triu(A) if link == "rov_body" else A)
    r = vmpin.check(bluerov, [good, munk], samples=SAMPLES, seed=2).formulations
    assert r["fossen m2c"].ok, {c: x.holds for c, x in r["fossen m2c"].checks.items()}
    assert not r["munk flipped"].consistency.holds and not r["munk flipped"].skew.holds
    assert r["munk flipped"].consistency.max_rel_error > 1e-3
    r = vmpin.check(uvms, [upper], samples=SAMPLES, seed=2).formulations["upper triangle"]
    assert not r.consistency.holds and r.consistency.max_rel_error > 1e-2
    assert r.skew.holds


def test_restoring_check_catches_a_centre_of_buoyancy_in_the_wrong_frame():
    """A restoring vector computed with the CoB's z flipped (a Fossen-frame CoB put into a URDF
    frame unconverted) is not the gradient of the robot's potential."""
    robot = vmpin.load("uvms_rov_arm6")
    flipped = vmpin.load("uvms_rov_arm6")
    r = flipped.hydrodynamics["rov_body"]
    flipped.hydrodynamics.update("rov_body", center_of_buoyancy=r.center_of_buoyancy * [1, 1, -1])
    wrong = vmpin.UserFormulation(robot, inertia=robot.formulation("body").inertia,
                                  coriolis=robot.formulation("body").coriolis, name="wrong cob",
                                  restoring=lambda q: flipped.environment.restoring(q))
    right = vmpin.UserFormulation(robot, inertia=robot.formulation("body").inertia,
                                  coriolis=robot.formulation("body").coriolis, name="right")
    report = vmpin.check(robot, [wrong, right], samples=4, seed=0, refine=False)
    assert not report.formulations["wrong cob"].checks["restoring"].holds
    assert report.formulations["wrong cob"].checks["restoring"].max_rel_error > 1e-2
    assert report.formulations["right"].checks["restoring"].holds


def cli(*args):
    env = dict(os.environ, PYTHONPATH=str(Path(__file__).resolve().parents[1] / "src"))
    return subprocess.run([sys.executable, "-m", "vmpin", *args], capture_output=True, text=True, env=env, timeout=600)


def test_cli_json_has_the_new_checks_and_what_was_read():
    out = cli("check", "bluerov2_heavy_arm4", "--formulation", "body", "--samples", "3", "--json", "--no-refine")
    assert out.returncode == 0, out.stderr
    doc = json.loads(out.stdout)
    body = doc["formulations"]["body"]
    assert body["dissipative"]["holds"] and body["restoring"]["holds"]
    assert {"min_rel_power", "tolerance", "reason", "worst_state"} <= set(body["dissipative"])
    assert {"max_rel_error", "tolerance", "reason", "worst_state"} <= set(body["restoring"])
    hydro = doc["model"]["hydrodynamics"]
    assert hydro["fluid_density"] == 1000.0 and set(hydro["links"]["base_link"]) >= {"added mass", "buoyancy"}
    out = cli("check", "bluerov2_heavy_arm4", "--formulation", "body", "--samples", "3", "--json", "--no-refine",
              "--no-hydrodynamics")
    assert out.returncode == 0 and json.loads(out.stdout)["model"]["hydrodynamics"] is None


@pytest.mark.parametrize("name", ["bad_non_psd", "bad_missing_link", "bad_positive_damping"])
def test_cli_refuses_bad_blocks_in_one_line(name):
    out = cli("check", str(HYDRO / f"{name}.urdf"), "--samples", "2")
    errors = [line for line in out.stderr.splitlines() if "error" in line]
    assert out.returncode == 2 and len(errors) == 1 and "Traceback" not in out.stderr
    assert cli("check", str(HYDRO / f"{name}.urdf"), "--samples", "2", "--formulation", "body", "--no-refine",
               "--no-hydrodynamics").returncode == 0


def test_cli_exit_1_when_damping_creates_energy():
    out = cli("check", str(HYDRO / "bad_forward_speed.urdf"), "--samples", "3", "--formulation", "body", "--no-refine")
    assert out.returncode == 1 and "dissipative FAILS: energy created" in out.stdout


def test_verdicts_are_the_same_in_metres_and_millimetres():
    """rov_arm2_uuv and its millimetre twin: the same consistency, skew, dissipativity and restoring
    verdicts, and the same dissipation figure (a ratio of powers: unit-free, to round-off)."""
    si, mm = vmpin.load(HYDRO / "rov_arm2_uuv.urdf"), vmpin.load(HYDRO / "rov_arm2_uuv_mm.urdf")
    mm.model.gravity.linear = np.array([0.0, 0.0, -9810.0])
    names = ["body", "pinocchio", "newton-euler", "mixed"]
    a = vmpin.check(si, names, samples=SAMPLES, seed=3, refine=False).formulations
    b = vmpin.check(mm, names, samples=SAMPLES, seed=3, refine=False).formulations
    for name in names:
        for check in ("consistency", "skew", "dissipative", "restoring"):
            assert a[name].checks[check].holds == b[name].checks[check].holds, (name, check)
        assert a[name].checks["dissipative"].status == "not proven"      # a forward-speed term: searched only
        assert a[name].checks["restoring"].holds
    assert not a["newton-euler"].skew.holds and not b["newton-euler"].skew.holds
