"""Predictions that know the model (issue 10): what the loader found (massless joints) and the
structure (rank loss, limitless translations) change the paper's prediction, so a robot
whose M is singular or unbounded checks "as predicted", with the reason and a hint."""

from __future__ import annotations

import json
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

import vmpin
from vmpin.checks import check
from vmpin.cli import ExitCode, main

DATA = Path(__file__).parent / "data" / "soundness"
SAMPLES = 12


def quiet_load(source, **kw) -> vmpin.Robot:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", vmpin.SingularInertiaWarning)
        return vmpin.load(source, **kw)


@pytest.mark.parametrize("name", ["massless_fingers.urdf", "massless_base.urdf"])
def test_singular_M_from_the_loader_is_predicted(name, capsys):
    r = quiet_load(DATA / name)
    assert r.massless_joints and r.locked_joints == []
    report = check(r, samples=SAMPLES, refine=False)
    for fr in report.formulations.values():
        assert not fr.expected.bounded and not fr.measured.bounded and fr.ok, fr.name
    body = report.formulations["body"]
    hint = "give it an <inertial>" if name == "massless_base.urdf" else "--massless lock"   # lock cannot remove a vehicle
    assert "no inertia behind them" in body.expected_reason and hint in body.expected_reason
    assert all(j in body.expected_reason for j in r.massless_joints)
    assert main(["check", str(DATA / name), "--samples", "8", "--no-refine"]) == ExitCode.OK
    out, err = capsys.readouterr()
    assert "as predicted" in out and "SOME VERDICTS" not in out and "warning" in err


def test_massless_lock_says_what_it_removed(capsys):
    with pytest.warns(vmpin.SingularInertiaWarning, match="finger_left_joint', 'finger_right_joint'"):
        r = vmpin.load(DATA / "massless_fingers.urdf", massless="lock")
    assert r.locked_joints == ["finger_left_joint", "finger_right_joint"] and r.massless_joints == []
    assert r.nv == 8
    report = check(r, samples=SAMPLES, refine=False)
    assert report.ok and report.formulations["body"].bounded.holds
    assert report.to_dict()["model"]["locked_joints"] == r.locked_joints
    assert main(["check", str(DATA / "massless_fingers.urdf"), "--massless", "lock", "--samples", "8",
                 "--no-refine"]) == ExitCode.OK
    out, err = capsys.readouterr()
    assert "locked joints 'finger_left_joint', 'finger_right_joint'" in err
    assert "locked (massless, --massless lock): finger_left_joint, finger_right_joint" in out


def test_a_model_without_any_mass_is_refused():
    with pytest.raises(vmpin.SingularInertia, match="no mass at all"):
        vmpin.load(DATA / "no_mass.urdf")
    out = subprocess.run([sys.executable, "-m", "vmpin", "check", str(DATA / "no_mass.urdf")],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == ExitCode.BAD_INPUT and out.stdout == ""
    assert len(out.stderr.strip().splitlines()) == 1 and "no mass at all" in out.stderr
    assert "Traceback" not in out.stderr and "RuntimeWarning" not in out.stderr


def test_limitless_prismatic_on_a_heavy_vehicle_is_unbounded_as_predicted():
    """A 0.1 kg slider on a +-1e9 m rail of a 1e5 kg vehicle: the prediction says unbounded, and
    the growth exponent of sigma_max (walked in robot lengths to 1e8 L) says 2."""
    r = vmpin.load(DATA / "heavy_rov_slider.urdf")
    report = check(r, ["body", "mixed"], samples=SAMPLES, refine=False)
    body = report.formulations["body"]
    assert not body.expected.bounded and "prismatic, no limits" in body.expected_reason
    g = body.bounded.growth["joint 'slide' (prismatic, no limits)"]
    assert g["unbounded"] and g["sigma_max_exponent"] == pytest.approx(2.0, abs=0.05)
    assert body.bounded.argument == "unbounded" and report.ok


def test_falcon_bravo7_gripper_checks_as_predicted():
    """example-robot-data's gripper variant: massless finger links; before issue 10, UNEXPECTED."""
    r = quiet_load("falcon_bravo7_gripper")
    assert set(r.massless_joints) == {"bravo_finger1_joint", "bravo_finger2_joint"}
    report = check(r, samples=SAMPLES, refine=False)
    assert report.ok
    doc = json.loads(json.dumps(report.to_dict()))
    assert doc["model"]["massless_joints"] == r.massless_joints
    assert doc["formulations"]["body"]["bounded"]["d1"] == pytest.approx(0.0, abs=1e-12)
    assert np.isfinite(doc["formulations"]["body"]["bounded"]["d2"])
