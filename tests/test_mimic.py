"""Mimic joints (URDF <mimic>): the system of the independent coordinates, never the unconstrained one.

Reference: a hand-reduced one, built here from the URDF text: Pinocchio's RNEA of the unconstrained
model (``pin.buildModelFromUrdf``, mimic joints independent) at ``v = G v_red``, ``a = G a_red``,
mapped back by ``G^T``, with ``G`` written from the <mimic> tags.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import FORMULATIONS, rel
from vmpin.models.mimic import MimicJoint, MimicMap

MODELS = Path(__file__).parent / "data" / "models"
ELBOW = MODELS / "urdf_mimic_elbow.urdf"
#: Relative residual of exact dynamics against RNEA: round-off of a few hundred products.
RNEA_TOL = 1e-9


@pytest.fixture(scope="module")
def elbow() -> vmpin.Robot:
    return vmpin.load(ELBOW)


def hand_reduction(path: Path, model: pin.Model) -> tuple[np.ndarray, list[tuple[int, int, int, int, float, float]]]:
    """``G`` (model.nv x nv_red) and (iq_mimic, iq_mimicked, iv_mimic, iv_mimicked, k, c) per <mimic>
    tag of the URDF text (one level: the test files have no mimic of a mimic)."""
    tags = []
    for joint in ET.parse(path).getroot().iter("joint"):
        mimic = joint.find("mimic")
        if mimic is not None:
            tags.append((joint.get("name"), mimic.get("joint"), float(mimic.get("multiplier", 1)),
                         float(mimic.get("offset", 0))))
    idx = {name: model.joints[model.getJointId(name)] for name in model.names[1:]}
    kept = [i for i in range(model.nv) if i not in {idx[m].idx_v for m, _, _, _ in tags}]
    G = np.zeros((model.nv, len(kept)))
    for col, i in enumerate(kept):
        G[i, col] = 1.0
    for m, a, k, _ in tags:
        G[idx[m].idx_v, kept.index(idx[a].idx_v)] = k
    return G, [(idx[m].idx_q, idx[a].idx_q, idx[m].idx_v, idx[a].idx_v, k, c) for m, a, k, c in tags]


def test_the_system_has_the_independent_degrees_of_freedom(elbow):
    unconstrained = pin.buildModelFromUrdf(str(ELBOW), pin.JointModelFreeFlyer())
    assert unconstrained.nv == 12 and elbow.nv == 10 and elbow.model.nv == 12
    assert {m.joint: (m.mimicked, m.multiplier, m.offset) for m in elbow.mimic.mimics} == {
        "elbow": ("shoulder", 2.0, 0.1), "finger_right_joint": ("finger_left_joint", -1.0, 0.0)}
    assert any("mimic" in note for note in elbow.notes)
    for name in FORMULATIONS:
        f = elbow.formulation(name)
        assert f.nv == 10 and f.inertia(f.random_state(np.random.default_rng(0))[0]).shape == (10, 10)


@pytest.mark.parametrize("name", FORMULATIONS)
def test_reduced_dynamics_match_the_hand_reduced_rnea(elbow, name):
    """tau_red = G^T T^T rnea(q, T G v, T G a + Tdot G v) with the hand-written G and the unconstrained
    formulation's own T (tested on its own against Pinocchio)."""
    model = pin.buildModelFromUrdf(str(ELBOW), pin.JointModelFreeFlyer())
    model.gravity.setZero()
    data = model.createData()
    G, pairs = hand_reduction(ELBOW, model)
    f = elbow.formulation(name)
    rng = np.random.default_rng(1)
    for _ in range(5):
        q, v = f.random_state(rng)
        a = rng.normal(size=f.nv)
        q_pin, v_pin = f.to_pinocchio(q, v)
        for iq_m, iq_a, iv_m, iv_a, k, c in pairs:                   # the state keeps the constraint
            assert q_pin[iq_m] == pytest.approx(k * q_pin[iq_a] + c, abs=1e-12)
            assert v_pin[iv_m] == pytest.approx(k * v_pin[iv_a], abs=1e-12)
        q_full = f.full_q(q)
        T = f.inner.velocity_transform(q_full) @ G
        Tdot_v = f.inner.velocity_transform_dot(q_full, G @ v) @ G @ v
        tau = T.T @ pin.rnea(model, data, q_pin, T @ v, T @ a + Tdot_v)
        np.testing.assert_allclose(T @ v, v_pin, rtol=0, atol=1e-12)
        assert rel(f.inertia(q) @ a + f.coriolis(q, v) @ v, tau) <= RNEA_TOL
    if name == "body":                                               # Pinocchio coordinates: T = G exactly
        np.testing.assert_array_equal(f.velocity_transform(q), G)
        assert rel(f.inertia(q), G.T @ pin.crba(model, data, q_pin) @ G) <= 1e-12


def test_check_verdicts_on_the_reduced_system(elbow):
    report = vmpin.check(elbow, samples=10, seed=0, refine=False)
    assert report.ok, str(report)
    assert report.to_dict()["model"]["nv"] == 10
    body = report.formulations["body"]
    assert body.skew.max_rel_residual <= 1e-6 and body.consistency.max_rel_error <= RNEA_TOL


def test_a_state_that_breaks_the_constraint_is_refused(elbow):
    q, v = elbow.random_state(0)
    f = elbow.formulation("mixed")
    f.from_pinocchio(q, v)                                            # keeps it: fine
    q[elbow.model.joints[elbow.model.getJointId("elbow")].idx_q] += 0.3
    with pytest.raises(vmpin.InvalidState, match="joint 'elbow' must equal 2 \\* 'shoulder' \\+ 0.1"):
        f.from_pinocchio(q, v)


def test_panda_fingers_are_one_degree_of_freedom():
    panda = vmpin.load("panda")
    assert panda.model.nv == 6 + 9 and panda.nv == 6 + 8
    assert panda.mimic.mimics == [MimicJoint("panda_finger_joint2", "panda_finger_joint1", 1.0, 0.0)]


def write(tmp_path, name: str, joints: str) -> Path:
    """A URDF of links l0..ln and ``joints`` (n of them)."""
    link = '<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>'
    links = "".join(f'<link name="l{k}">{link}</link>' for k in range(joints.count("<joint ") + 1))
    path = tmp_path / f"{name}.urdf"
    path.write_text(f'<?xml version="1.0"?><robot name="{name}">{links}{joints}</robot>')
    return path


def joint(name, parent, child, kind="revolute", mimic="", massless=False):
    limit = '<limit lower="-1" upper="1" effort="1" velocity="1"/>' if kind != "continuous" else ""
    return (f'<joint name="{name}" type="{kind}"><parent link="l{parent}"/><child link="l{child}"/>'
            f'<origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>{limit}{mimic}</joint>')


def test_a_mimic_of_a_mimic_follows_to_the_independent_joint(tmp_path):
    path = write(tmp_path, "chain", joint("a", 0, 1) + joint("b", 1, 2, mimic='<mimic joint="a" multiplier="2" offset="0.5"/>')
                 + joint("c", 2, 3, mimic='<mimic joint="b" multiplier="3" offset="1"/>'))
    r = vmpin.load(path)
    c = next(m for m in r.mimic.mimics if m.joint == "c")
    assert (c.mimicked, c.multiplier, c.offset) == ("a", 6.0, 2.5)     # c = 3 (2 a + 0.5) + 1
    assert r.nv == 6 + 1


@pytest.mark.parametrize("joints, match", [
    (joint("a", 0, 1, mimic='<mimic joint="b"/>') + joint("b", 1, 2, mimic='<mimic joint="a"/>'), "cycle"),
    (joint("a", 0, 1, kind="continuous") + joint("b", 1, 2, mimic='<mimic joint="a"/>'), "only revolute and prismatic"),
    (joint("a", 0, 1) + joint("b", 1, 2, mimic='<mimic joint="a" multiplier="0"/>'), "non-zero"),
])
def test_mimics_that_cannot_be_modelled_are_refused(tmp_path, joints, match):
    with pytest.raises(vmpin.InvalidModel, match=match):
        vmpin.load(write(tmp_path, "bad", joints))


def test_a_massless_link_on_a_mimic_joint_is_no_singularity(tmp_path):
    """The mimic joint's own column of M is zero, but it moves with the joint it mimics: the
    reduced M is regular, so no SingularInertiaWarning."""
    import warnings

    path = write(tmp_path, "massless_mimic", joint("a", 0, 1) + joint("b", 1, 2, mimic='<mimic joint="a"/>'))
    text = path.read_text().replace('<link name="l2"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" '
                                    'iyy="0.01" iyz="0" izz="0.01"/></inertial></link>', '<link name="l2"/>')
    path.write_text(text)
    with warnings.catch_warnings():
        warnings.simplefilter("error", vmpin.SingularInertiaWarning)
        r = vmpin.load(path)
    M = r.formulation("body").inertia(r.formulation("body").random_state(np.random.default_rng(0))[0])
    assert np.linalg.eigvalsh(M).min() > 1e-6 * np.linalg.eigvalsh(M).max()


def test_mimic_map_reduction_in_euler_coordinates(elbow):
    """The map shifts with a formulation whose base has one coordinate less (euler-zyx)."""
    red = MimicMap(elbow.model, elbow.mimic.mimics).reduction(elbow.model.nq - 1, elbow.model.nv)
    assert red.nq == elbow.model.nq - 1 - 2 and red.nv == elbow.nv
    q = np.arange(red.nq, dtype=float)
    full = red.expand_q(q)
    np.testing.assert_array_equal(red.reduce_q(full), q)


def test_a_user_formulation_in_the_independent_coordinates(elbow):
    """Hand-reduced Pinocchio M and C (G^T crba G, G^T computeCoriolisMatrix G) as the user's own:
    the default maps are the mimic ones, and the verdicts hold."""
    model = elbow.model
    data = model.createData()
    G, _ = hand_reduction(ELBOW, pin.buildModelFromUrdf(str(ELBOW), pin.JointModelFreeFlyer()))
    red = elbow.mimic.reduction()
    user = vmpin.UserFormulation(
        elbow, name="hand-reduced",
        inertia=lambda q: G.T @ pin.crba(model, data, red.expand_q(q)) @ G,
        coriolis=lambda q, v: G.T @ pin.computeCoriolisMatrix(model, data, red.expand_q(q), G @ v) @ G)
    assert (user.nq, user.nv) == (elbow.nq, elbow.nv)
    report = vmpin.check(elbow, [user], samples=6, seed=0, refine=False)
    assert report.ok, str(report)


def test_massless_fingers_that_mimic_each_other_are_locked_together(tmp_path):
    """Both fingers without inertia: M is singular even coupled; massless="lock" removes both
    joints and the constraint between them."""
    path = write(tmp_path, "massless_fingers", joint("arm", 0, 1) + joint("f1", 1, 2)
                 + joint("f2", 1, 3, mimic='<mimic joint="f1" multiplier="-1"/>'))
    text = path.read_text()
    for k in (2, 3):
        text = text.replace(f'<link name="l{k}"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" '
                            'iyy="0.01" iyz="0" izz="0.01"/></inertial></link>', f'<link name="l{k}"/>')
    path.write_text(text)
    with pytest.warns(vmpin.SingularInertiaWarning, match="f1"):
        assert vmpin.load(path).nv == 6 + 2
    locked = vmpin.load(path, massless="lock")
    assert locked.nv == locked.model.nv == 6 + 1 and locked.mimic is None


def test_pinocchio_mimic_rnea_agrees_but_its_crba_and_coriolis_do_not(elbow):
    """A second, independent reference: Pinocchio's own mimic model (``mimic=True``, same q layout
    as the independent coordinates here). Its RNEA equals vmpin's reduced M a + C v; its crba and
    computeCoriolisMatrix do not (pin 4.1, measured: 0.3 % and 6 %), which is why vmpin does not use them."""
    model = pin.buildModelFromUrdf(str(ELBOW), pin.JointModelFreeFlyer(), mimic=True)
    model.gravity.setZero()
    data = model.createData()
    f = elbow.formulation("body")
    rng = np.random.default_rng(0)
    worst_rnea = worst_crba = 0.0
    for _ in range(5):
        q, v = f.random_state(rng)
        a = rng.normal(size=f.nv)
        worst_rnea = max(worst_rnea, rel(f.inertia(q) @ a + f.coriolis(q, v) @ v, pin.rnea(model, data, q, v, a)))
        Ma = pin.rnea(model, data, q, v, a) - pin.rnea(model, data, q, v, np.zeros(f.nv))
        worst_crba = max(worst_crba, rel(pin.crba(model, data, q) @ a, Ma))
    assert worst_rnea <= RNEA_TOL
    assert worst_crba > 1e-4
