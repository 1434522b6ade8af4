"""vmpin.structure: which links are positive definite, where a null vector of M can live, and
the one threshold of singularity, judged without units (issue 10). Models: tests/data/soundness/."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from vmpin import structure
from vmpin.checks import tolerances
from vmpin.models.validate import limits

DATA = Path(__file__).parent / "data" / "soundness"


def load(name: str, **kw) -> vmpin.Robot:
    return vmpin.load(DATA / name, **kw)


def test_one_threshold_for_the_loader_and_the_checker():
    assert limits.SINGULAR_REL_TOL is structure.SINGULAR_TOL is tolerances.SINGULAR_TOL


@pytest.mark.parametrize("name", ["talos", "anymal_kinova", "mimic_gimbal.urdf", "mimic_gimbal_geared_down.urdf",
                                  "gimbal_wrist.urdf", "mjcf_hip_limited.xml", "heavy_rov_slider.urdf", "composite"])
def test_neutral_placements_are_pinocchio_forward_kinematics(name):
    """structure.neutral_placements composes each joint's own transform (no pin.Data): the
    placements of pin.forwardKinematics at the neutral configuration, to round-off of the same
    products (mimic and composite joints included)."""
    if name == "composite":                         # a composite joint (two revolutes) and a spherical ZYX
        model = pin.Model()
        composite = pin.JointModelComposite(pin.JointModelRX())
        composite.addJoint(pin.JointModelRY(), pin.SE3(np.eye(3), np.array([0.1, 0.2, 0.3])))
        j = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Random(), "base")
        j = model.addJoint(j, composite, pin.SE3.Random(), "wrist")
        model.addJoint(j, pin.JointModelSphericalZYX(), pin.SE3.Random(), "ball")
    elif name.endswith((".urdf", ".xml")):
        model = load(name).model
    else:
        model = vmpin.load(name, hydrodynamics=False).model
    data = model.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))
    for mine, theirs in zip(structure.neutral_placements(model), data.oMi):
        scale = 1.0 + np.abs(theirs.translation).max()
        assert np.abs(mine.homogeneous - theirs.homogeneous).max() <= 1e-14 * scale


def test_length_scale_is_a_length_of_the_robot():
    """In metres and millimetres the same robot: L scales by exactly 1000 (the mm file is
    the SI file with every length x1000 and inertia x1e6)."""
    si, mm = load("rov_arm4.urdf"), load("rov_arm4_mm.urdf")
    assert structure.length_scale(mm.model) == pytest.approx(1000 * structure.length_scale(si.model), rel=1e-12)
    # a single rigid body with its centre of mass at the origin: its radius of gyration
    body = pin.Model()
    j = body.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "root_joint")
    body.appendBodyToJoint(j, pin.Inertia(2.0, np.zeros(3), np.diag([0.02, 0.08, 0.5])), pin.SE3.Identity())
    assert structure.length_scale(body) == pytest.approx(0.5, rel=1e-12)      # sqrt(0.5 / 2)


def test_mm_file_is_the_si_robot_scaled():
    """The two files really are one robot: M_mm = S M_si S with S = diag(1 for lengths, 1000
    for angles) at the same physical configuration (positions x1000)."""
    si, mm = load("rov_arm4.urdf"), load("rov_arm4_mm.urdf")
    rng = np.random.default_rng(3)
    S = np.diag([1.0] * 3 + [1000.0] * 3 + [1000.0] * (si.nv - 6))
    for _ in range(5):
        q = si.state_space.random_configuration(rng)
        q_mm = q.copy()
        q_mm[:3] *= 1000.0
        M, M_mm = pin.crba(si.model, si.data, q), pin.crba(mm.model, mm.data, q_mm)
        assert np.abs(M_mm - S @ M @ S).max() <= 1e-12 * np.abs(S @ M @ S).max()   # round-off of the products


@pytest.mark.parametrize("name, expected", [
    ("point_mass_hip.urdf", {"hip_pitch": "point mass", "hip_roll": "point mass", "hip_yaw": "point mass"}),
    ("gimbal_wrist.urdf", {"wrist_z": "massless", "wrist_x": "massless"}),
    ("massless_fingers.urdf", {"finger_left_joint": "massless", "finger_right_joint": "massless"}),
    ("massless_base.urdf", {"root_joint": "massless"}),
    ("feather_link.urdf", {}),            # 1e-9 kg is light, not massless: its inertia is a body's
    ("drone_disc.urdf", {}),
    ("heavy_rov_light_arm.urdf", {}),
])
def test_links_that_are_not_positive_definite(name, expected):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", vmpin.SingularInertiaWarning)
        r = load(name)
    found = {d.name: d.kind for d in structure.deficient_links(r.model)}
    assert found == expected


def test_joint_groups_of_a_gimbal_and_of_a_point_mass_hip():
    g = load("gimbal_wrist.urdf")
    (group,) = structure.joint_groups(g.model, structure.deficient_links(g.model))
    names = g.model.names
    assert [names[j] for j in group.links] == ["wrist_z", "wrist_x"]
    assert [names[j] for j in group.terminals] == ["wrist_y"]
    assert [names[j] for j in group.internal] == ["wrist_x"]        # only the middle angle decides
    hip = load("point_mass_hip.urdf")
    (group,) = structure.joint_groups(hip.model, structure.deficient_links(hip.model))
    assert [hip.model.names[j] for j in group.internal] == ["hip_roll", "hip_yaw"]
    assert [hip.model.names[j] for j in group.terminals] == ["knee"]


def test_a_group_loses_rank_exactly_when_M_does():
    """The reduction the rank-loss search rests on: M(q) is singular iff the group's principal
    block is. Checked on the gimbal against numpy's SVD of the whole M along wrist_x."""
    g = load("gimbal_wrist.urdf")
    (group,) = structure.joint_groups(g.model, structure.deficient_links(g.model))
    dofs = list(group.dofs)
    iq = g.model.joints[g.model.getJointId("wrist_x")].idx_q
    q = g.state_space.random_configuration(np.random.default_rng(0))
    for x in np.linspace(-2.0, 2.0, 41).tolist() + [np.pi / 2, -np.pi / 2]:
        q[iq] = x
        M = pin.crba(g.model, g.data, q)
        s = np.linalg.svd(M, compute_uv=False)
        whole = s[-1] / s[0] < 1e-12
        block = structure.scaled_min_eigenvalue(M[np.ix_(dofs, dofs)]) < structure.SINGULAR_TOL
        assert whole == block == (abs(abs(x) - np.pi / 2) < 1e-9), x


def test_scaled_measure_is_invariant_to_units_and_mass():
    """D^-1/2 M D^-1/2 is unchanged by any diagonal change of units and any overall mass scale."""
    r = load("heavy_rov_light_arm.urdf")
    M = pin.crba(r.model, r.data, r.state_space.random_configuration(np.random.default_rng(1)))
    S = np.diag(np.random.default_rng(2).uniform(1e-3, 1e3, r.nv))
    a, b = structure.scaled_min_eigenvalue(M), structure.scaled_min_eigenvalue(7.5e4 * S @ M @ S)
    assert b == pytest.approx(a, rel=1e-9)                  # round-off of the scaling, cond(M) ~ 1e10
    assert a > 1e-3                                         # and the 1e-6 mass ratio does not make it singular


def test_light_link_and_units_do_not_make_the_loader_warn():
    """The loader's warning uses the same invariant test: a 1e-9 kg link, a 1e-4 kg rotor disc
    on a 1 kg drone in SI and in mm, and a 1e5 kg vehicle with 0.1 kg links load silently;
    massless fingers still warn."""
    for name in ("feather_link.urdf", "drone_disc.urdf", "drone_disc_mm.urdf", "heavy_rov_light_arm.urdf",
                 "rov_arm4_mm.urdf"):
        with warnings.catch_warnings():
            warnings.simplefilter("error", vmpin.SingularInertiaWarning)
            load(name)
    with pytest.warns(vmpin.SingularInertiaWarning, match="finger_left_joint"):
        load("massless_fingers.urdf")


def test_diagonal_floor_is_relative_to_the_subtree():
    """A DoF's zero is the round-off of what it moves: the 1e-9 kg link's own diagonal entry is
    far above its floor, a massless finger's exactly zero entry is not."""
    r = load("feather_link.urdf")
    floors = structure.diagonal_floors(r.model)
    M = pin.crba(r.model, r.data, pin.neutral(r.model))
    tip = r.model.joints[r.model.getJointId("tip")].idx_v
    assert M[tip, tip] > 1e6 * floors[tip] > 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", vmpin.SingularInertiaWarning)
        f = load("massless_fingers.urdf")
    _, zero = structure.jacobi_scaled(pin.crba(f.model, f.data, pin.neutral(f.model)), structure.diagonal_floors(f.model))
    assert [f.model.names[j] for j in range(1, f.model.njoints) if zero[f.model.joints[j].idx_v]] == \
        ["finger_left_joint", "finger_right_joint"]
