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
