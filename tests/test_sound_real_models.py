"""Issue 10's verdicts on what loading and the fluid brought (issues 11, 15): mimic joints (the
reduced M = G^T M G), composite joints split with massless bodies between, armature, links whose
inertia is the fluid's added mass. Each verdict is checked against M computed here from
Pinocchio's crba (and, in water, Jacobians and A by hand), never through vmpin's search."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from vmpin.search.sampling import SearchBox, sample_states

DATA = Path(__file__).parent / "data" / "soundness"
MODELS = Path(__file__).parent / "data" / "models"
#: Singular: smallest eigenvalue of D^-1/2 M D^-1/2 at most this (vmpin's SINGULAR_TOL, docs/verdicts.md).
SINGULAR = 1e-10


def scaled_min(M: np.ndarray) -> float:
    """Smallest eigenvalue of the Jacobi-scaled M; 0 when a diagonal entry is round-off of zero."""
    d = np.diagonal(M)
    if d.min() <= 1e-14 * d.max():
        return 0.0
    s = 1.0 / np.sqrt(d)
    return float(np.linalg.eigvalsh(M * s[:, None] * s[None, :])[0])


def joint_q(model: pin.Model, name: str) -> int:
    return model.joints[model.getJointId(name)].idx_q


def hand_G(model: pin.Model, mimics: dict[str, tuple[str, float]]) -> np.ndarray:
    """G of ``v = G v_red`` written from the URDF: mimic joint -> (mimicked, multiplier)."""
    keep = [k for k in range(model.nv)
            if k not in {model.joints[model.getJointId(m)].idx_v for m in mimics}]
    G = np.zeros((model.nv, len(keep)))
    G[keep, range(len(keep))] = 1.0
    for m, (a, k) in mimics.items():
        G[model.joints[model.getJointId(m)].idx_v, keep.index(model.joints[model.getJointId(a)].idx_v)] = k
    return G


def check(robot, samples: int = 24):
    report = vmpin.check(robot, samples=samples, seed=0)
    assert report.ok, str(report)
    return report


@pytest.fixture(scope="module")
def gimbal():
    return vmpin.load(DATA / "mimic_gimbal.urdf")


def test_a_gimbal_lock_reached_through_a_mimic_joint_is_found_where_it_is(gimbal):
    """wrist_x = 1.2 shoulder: the search runs over the shoulder (outside the group) and finds the
    lock at shoulder = +-pi/2.4, where G^T crba G computed here is singular."""
    body = check(gimbal).formulations["body"].bounded
    assert not body.holds and body.argument == "singular"
    (group,) = body.structure["groups"]
    assert group["rank_loss"] and set(group["at"]) == {"shoulder"}
    assert abs(abs(group["at"]["shoulder"]) - np.pi / 2.4) < 1e-3
    model = gimbal.model
    q = np.asarray(group["q"])
    assert q[joint_q(model, "wrist_x")] == pytest.approx(1.2 * q[joint_q(model, "shoulder")], abs=1e-12)
    G = hand_G(model, {"wrist_x": ("shoulder", 1.2)})
    assert scaled_min(G.T @ pin.crba(model, model.createData(), q) @ G) < SINGULAR


def test_a_gimbal_geared_short_of_the_lock_is_regular_and_says_what_was_searched():
    r = vmpin.load(DATA / "mimic_gimbal_geared_down.urdf")
    body = check(r).formulations["body"].bounded
    assert body.holds and body.argument == "search"
    assert "no rank loss found" in body.reason and "grid points" in body.reason
    # The reference: the lock needs wrist_x = +-pi/2, and 0.9 * 1.5 < pi/2; a sweep of the shoulder
    # over its limits (other joints generic) stays well away from singular.
    model, data = r.model, r.model.createData()
    G = hand_G(model, {"wrist_x": ("shoulder", 0.9)})
    q = r.random_configuration(np.random.default_rng(1))
    worst = np.inf
    for s in np.linspace(-1.5, 1.5, 301):
        q[joint_q(model, "shoulder")], q[joint_q(model, "wrist_x")] = s, 0.9 * s
        worst = min(worst, scaled_min(G.T @ pin.crba(model, data, q) @ G))
    assert worst > 1e-4
    (group,) = body.structure["groups"]
    assert abs(group["at"]["shoulder"]) == pytest.approx(1.5, abs=1e-6)       # closest to the lock: the limit


def test_a_massless_link_that_mimics_a_massive_one_leaves_m_regular_by_structure():
    with warnings.catch_warnings():
        warnings.simplefilter("error", vmpin.SingularInertiaWarning)      # the coupled M is regular
        r = vmpin.load(DATA / "mimic_massless_follower.urdf")
    body = check(r).formulations["body"].bounded
    assert body.holds and body.argument == "proof"
    assert "through a mimic joint" in body.reason
    model, data = r.model, r.model.createData()
    G = hand_G(model, {"paddle": ("elbow", -0.5)})
    rng = np.random.default_rng(2)
    for _ in range(20):
        q = r.random_configuration(rng)
        M = pin.crba(model, data, q)
        assert scaled_min(M) < SINGULAR < scaled_min(G.T @ M @ G)        # singular before the coupling only


def test_sampled_states_keep_the_mimic_constraints_and_every_limit():
    """urdf_mimic_elbow: elbow = 2 shoulder + 0.1 within +-2.5 narrows the shoulder to [-1.2, 1.2]
    (its own limits) and [-1.3, 1.2] (the elbow's); every sampled state keeps both."""
    r = vmpin.load(MODELS / "urdf_mimic_elbow.urdf")
    f = r.formulation("mixed")
    box = SearchBox.for_robot(r)
    states, _, coverage = sample_states(f, r, box, 40, np.random.default_rng(0))
    assert "Latin hypercube" in coverage["sampler"]
    model = r.model
    shoulders = []
    for q, v in states:
        q_pin, v_pin = f.to_pinocchio(q, v)
        r.mimic.check_state(q_pin, v_pin)
        s, e = q_pin[joint_q(model, "shoulder")], q_pin[joint_q(model, "elbow")]
        assert -1.2 <= s <= 1.2 and -2.5 <= e <= 2.5 and e == pytest.approx(2 * s + 0.1, abs=1e-12)
        shoulders.append(s)
    strata = np.floor((np.array(shoulders) + 1.2) / 2.4 * 40).astype(int)
    assert sorted(strata) == list(range(40))             # one state in each 1/40 of the shoulder's range


@pytest.mark.parametrize("model, lock", [("mjcf_hip_no_armature.xml", True), ("mjcf_hip_limited.xml", False)])
def test_split_hip_hinges_lose_rank_at_the_gimbal_lock_only_when_it_is_reachable(model, lock):
    r = vmpin.load(DATA / model)
    assert [s.components for s in r.split_joints] == [("hip_x", "hip_z", "hip_y")]
    body = check(r).formulations["body"].bounded
    (group,) = body.structure["groups"]
    m, data = r.model, r.model.createData()
    q = r.random_configuration(np.random.default_rng(3))
    q[joint_q(m, "hip_z")] = np.pi / 2
    if lock:
        assert not body.holds and group["rank_loss"]
        assert abs(abs(group["at"]["hip_z"]) - np.pi / 2) < 1e-3
        assert scaled_min(pin.crba(m, data, q)) < SINGULAR                # the reference: crba at the lock
    else:
        assert body.holds and not group["rank_loss"] and body.argument == "search"
        assert abs(group["at"]["hip_z"]) == pytest.approx(1.2, abs=1e-6)  # closest to the lock: the limit


def test_armature_on_every_split_hinge_is_a_proof():
    """mjcf_humanoid_hinges: massless bodies between the hip and shoulder hinges, armature 0.02 on
    every hinge: M is positive definite by structure; without the armature it is singular at the
    hips' gimbal lock (the reference, crba on a copy)."""
    r = vmpin.load(MODELS / "mjcf_humanoid_hinges.xml")
    body = check(r).formulations["body"].bounded
    assert body.holds and body.argument == "proof"
    assert body.reason.count("every joint of the group has armature") == 4        # two hips, two shoulders
    bare = r.model.copy()
    bare.armature = np.zeros(bare.nv)
    q = r.random_configuration(np.random.default_rng(4))
    q[joint_q(bare, "left_hip_z")] = np.pi / 2
    assert scaled_min(pin.crba(bare, bare.createData(), q)) < SINGULAR < scaled_min(pin.crba(r.model, r.data, q))


def added_inertia_by_hand(r, q: np.ndarray, link: str, A: np.ndarray) -> np.ndarray:
    """crba plus P^T A P of one link, P its joint's LOCAL Jacobian (the link frame is the joint's here)."""
    m, data = r.model, r.model.createData()
    M = pin.crba(m, data, q)
    pin.computeJointJacobians(m, data, q)
    P = pin.getJointJacobian(m, data, m.getJointId(f"{link}_joint"), pin.LOCAL)
    return M + P.T @ A @ P


@pytest.mark.parametrize("A, regular", [([3, 3, 3, 0.02, 0.02, 0.02], True), ([3, 3, 3, 0, 0, 0], False)],
                         ids=["added-inertia", "translation-only"])
def test_a_link_whose_inertia_is_all_added_mass(A, regular):
    """No mass of its own (the loader finds 'float_joint' massless in vacuum); in water its added
    mass decides: a full one makes M regular (proof on I_i + A_i), a translational one at the
    joint axis leaves the float's rotation without inertia (singular everywhere)."""
    with pytest.warns(vmpin.SingularInertiaWarning, match="float_joint"):
        r = vmpin.load(DATA / "massless_float_arm.urdf", hydrodynamics={"links": {"float": {"added_mass": A}}})
    body = check(r).formulations["body"].bounded
    q = r.random_configuration(np.random.default_rng(5))
    M = added_inertia_by_hand(r, q, "float", np.diag(A))
    np.testing.assert_allclose(r.formulation("body").inertia(q), M, rtol=1e-12, atol=1e-12 * np.abs(M).max())
    if regular:
        assert body.holds and body.argument == "proof" and "I_i + A_i" in body.reason
        assert scaled_min(M) > 1e-3
    else:
        assert not body.holds and "'float_joint' lose rank" in body.reason
        assert scaled_min(M) < SINGULAR


@pytest.mark.parametrize("name", ["uvms_rov_arm6", "bluerov2_heavy_arm4"])
def test_bundled_underwater_robots_with_their_hydrodynamics(name):
    """Property 1 proved on I_i + A_i, consistency against the fluid-aware RNEA, and the
    dissipativity and restoring checks reported for every formulation."""
    r = vmpin.load(name)
    assert r.environment.has_added_mass
    report = check(r)
    doc = report.to_dict()
    assert doc["model"]["hydrodynamics"] is not None
    for fname, fr in report.formulations.items():
        assert fr.checks["dissipative"].holds and fr.checks["restoring"].holds, fname
        assert fr.consistency.holds and fr.consistency.max_rel_error < 1e-10, fname
    body = report.formulations["body"].bounded
    assert body.argument == "proof" and "I_i + A_i" in body.reason
    assert "dissipative, restoring: hold for every formulation" in str(report)
