"""Property 1 where links are not positive definite: the joint groups are searched for rank
loss, and the verdict names the joints and the configuration (issue 10). Every rank loss
reported is confirmed here by numpy's SVD of Pinocchio's CRBA at the reported state."""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import robot
from vmpin.checks import check
from vmpin.search.rank_loss import analyse
from vmpin.cli import ExitCode, main

DATA = Path(__file__).parent / "data" / "soundness"
SAMPLES = 12


def cond_inverse(r: vmpin.Robot, q) -> float:
    """sigma_min / sigma_max of Pinocchio's M at q (the independent reference)."""
    s = np.linalg.svd(pin.crba(r.model, r.model.createData(), np.asarray(q)), compute_uv=False)
    return s[-1] / s[0]


def test_point_mass_hip_loses_rank_at_roll_minus_half_pi():
    r = vmpin.load(DATA / "point_mass_hip.urdf")
    (group,) = analyse(r).groups
    assert group.rank_loss and group.joints[:3] == ["hip_pitch", "hip_roll", "hip_yaw"]
    assert group.at["hip_roll"] == pytest.approx(-np.pi / 2, abs=1e-6)     # where pitch and yaw align
    assert cond_inverse(r, group.q) < 1e-12                                 # round-off of an exact zero
    report = check(r, samples=SAMPLES)
    body = report.formulations["body"]
    assert not body.bounded.holds and body.bounded.argument == "singular"
    assert "hip_roll = -1.571" in body.bounded.reason
    assert not body.expected.bounded and "hip_roll" in body.expected_reason
    assert report.ok                                                         # as predicted, every row


def test_gimbal_wrist_from_three_revolutes_loses_rank_at_middle_half_pi():
    r = vmpin.load(DATA / "gimbal_wrist.urdf")
    (group,) = analyse(r).groups
    assert group.rank_loss and group.internal == ["wrist_x"]
    assert abs(group.at["wrist_x"]) == pytest.approx(np.pi / 2, abs=1e-6)
    assert cond_inverse(r, group.q) < 1e-12
    report = check(r, ["body", "mixed"], samples=SAMPLES)
    assert report.ok and not report.formulations["mixed"].bounded.holds


def test_gimbal_wrist_out_of_reach_is_no_rank_loss_with_its_coverage():
    """wrist_x limited to [-1, 1]: the alignment at +-pi/2 is outside. The verdict holds by a
    search whose coverage it states; a reference written here (5001 values of wrist_x, the
    other joints random) agrees that M stays regular."""
    r = vmpin.load(DATA / "gimbal_wrist_limited.urdf")
    (group,) = analyse(r).groups
    assert not group.rank_loss and group.coverage["grid_points"] >= 721
    assert -1.0 <= group.at["wrist_x"] <= 1.0
    body = check(r, ["body"], samples=SAMPLES).formulations["body"]
    assert body.bounded.holds and body.bounded.argument == "search" and body.ok
    assert "no rank loss found" in body.bounded.reason and "721 grid points" in body.bounded.reason
    rng = np.random.default_rng(0)
    iq = r.model.joints[r.model.getJointId("wrist_x")].idx_q
    worst = 1.0
    for x in np.linspace(-1.0, 1.0, 5001):
        q = r.state_space.random_configuration(rng)
        q[iq] = x
        worst = min(worst, cond_inverse(r, q))
    assert worst > 1e-6                       # far from singular: cos(1) keeps the axes apart


def test_massless_leaves_are_singular_everywhere_without_a_search():
    with pytest.warns(vmpin.SingularInertiaWarning):
        r = vmpin.load(DATA / "massless_fingers.urdf")
    groups = analyse(r).groups
    assert all(g.everywhere and g.rank_loss for g in groups)
    assert sorted(g.joints[0] for g in groups) == ["finger_left_joint", "finger_right_joint"]


def test_structural_proof_when_every_link_is_positive_definite():
    r = vmpin.load(DATA / "rov_arm4.urdf")
    assert analyse(r).all_links_positive_definite
    body = check(r, ["body"], samples=SAMPLES).formulations["body"].bounded
    assert body.holds and body.argument == "proof" and body.reason.startswith("proof: every link's spatial inertia")


def test_icub_reduced_right_hip():
    """The example-robot-data robot of the issue: point-mass hip links, r_hip_roll = -pi/2 inside
    its limits. Found by the structural search, confirmed by the SVD, predicted and measured."""
    r = robot("icub_reduced")
    found = analyse(r).found
    hip = next(g for g in found if "r_hip_roll" in g.at)
    assert hip.at["r_hip_roll"] == pytest.approx(-np.pi / 2, abs=1e-5)
    assert cond_inverse(r, hip.q) < 1e-12
    report = check(r, ["body", "pinocchio"], samples=SAMPLES, refine=False)   # the structure decides
    for fr in report.formulations.values():
        assert not fr.bounded.holds and not fr.expected.bounded and fr.ok
        assert "r_hip_roll" in fr.bounded.reason
    assert report.formulations["body"].bounded.d1 == report.formulations["pinocchio"].bounded.d1


def test_human_spherical_joints_from_three_revolutes():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r = robot("human")
    found = analyse(r).found
    names = {name for g in found for name in g.at}
    assert {"left_shoulder_X", "right_shoulder_X", "middle_cervical_X"} <= names
    for g in found:
        assert cond_inverse(r, g.q) < 1e-10        # each reported configuration really loses rank
    report = check(r, ["body"], samples=SAMPLES, refine=False)                # the structure decides
    assert report.ok and "left_shoulder_X = 1.571" in report.formulations["body"].bounded.reason


def test_json_says_how_the_verdict_was_reached(capsys):
    assert main(["check", str(DATA / "point_mass_hip.urdf"), "--json", "--samples", "8",
                 "--formulation", "body", "--formulation", "euler-zyx"]) == ExitCode.OK
    doc = json.loads(capsys.readouterr().out)
    body = doc["formulations"]["body"]["bounded"]
    assert body["argument"] == "singular" and body["d1"] < 1e-12 * body["d2"]
    (group,) = body["structure"]["groups"]
    assert group["rank_loss"] and group["internal"] == ["hip_roll", "hip_yaw"] and group["coverage"]["grid_points"] == 4096
    assert {"d1", "d2"} <= set(body["found_by"]) and body["structure"]["length_scale"] > 0
    assert doc["formulations"]["body"]["consistency"]["coverage"]["sampler"].startswith("Latin hypercube")
    assert doc["formulations"]["euler-zyx"]["bounded"]["argument"] == "singular"
    assert set(doc["how"]) == {"consistency", "skew", "bounded", "dissipative", "restoring", "states"}
