"""Marine conventions (NED/FRD, SNAME) against Fossen's textbook matrices written here.

Fossen, *Handbook of Marine Craft Hydrodynamics and Motion Control* (2021): the rigid-body
inertia about the body origin (eq. 3.44), ``M_RB = [[m I, -m S(r_g)], [m S(r_g), I_g - m S(r_g)^2]]``,
and its Coriolis matrix from the inertia alone (``m2c``, eq. 3.46 / 6.43:
``C = [[0, -S(M11 nu1 + M12 nu2)], [-S(M11 nu1 + M12 nu2), -S(M21 nu1 + M22 nu2)]]``), all in
FRD (x forward, y right, z down).
"""

from __future__ import annotations

import numpy as np
import pytest

import vmpin
from vmpin import conventions

FLIP = np.diag([1.0, -1.0, -1.0])


def skew(a: np.ndarray) -> np.ndarray:
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def fossen_m_rb(m: float, r_g: np.ndarray, I_g: np.ndarray) -> np.ndarray:
    S = skew(r_g)
    return np.block([[m * np.eye(3), -m * S], [m * S, I_g - m * S @ S]])


def fossen_m2c(M: np.ndarray, nu: np.ndarray) -> np.ndarray:
    M = 0.5 * (M + M.T)
    a = M[:3, :3] @ nu[:3] + M[:3, 3:] @ nu[3:]
    b = M[3:, :3] @ nu[:3] + M[3:, 3:] @ nu[3:]
    return np.block([[np.zeros((3, 3)), -skew(a)], [-skew(a), -skew(b)]])


#: A vessel given the marine way: mass, centre of gravity and inertia about it, in FRD.
MASS, R_G = 13.5, np.array([0.02, -0.01, 0.03])
I_G = np.array([[0.26, 0.01, -0.02], [0.01, 0.23, 0.005], [-0.02, 0.005, 0.37]])


@pytest.fixture(scope="module")
def vessel(tmp_path_factory):
    """The same body written in URDF (FLU): r_g and I_g turned by diag(1, -1, -1)."""
    c, I = FLIP @ R_G, FLIP @ I_G @ FLIP
    path = tmp_path_factory.mktemp("vessel") / "vessel.urdf"
    path.write_text(f"""<robot name="vessel"><link name="hull"><inertial>
      <origin xyz="{c[0]} {c[1]} {c[2]}"/><mass value="{MASS}"/>
      <inertia ixx="{I[0, 0]}" ixy="{I[0, 1]}" ixz="{I[0, 2]}" iyy="{I[1, 1]}" iyz="{I[1, 2]}" izz="{I[2, 2]}"/>
    </inertial></link></robot>""")
    return vmpin.load(path)


def test_rigid_body_inertia_is_fossens(vessel):
    np.testing.assert_allclose(conventions.vehicle_matrices(vessel)["M_RB"], fossen_m_rb(MASS, R_G, I_G),
                               rtol=0, atol=1e-13)


def test_coriolis_forces_are_fossens(vessel):
    """T (C(nu) nu) of vmpin's body formulation equals Fossen's C_RB(nu_FRD) nu_FRD (C itself is
    not unique; the force is)."""
    f = vessel.formulation("body")
    rng = np.random.default_rng(3)
    M_frd = fossen_m_rb(MASS, R_G, I_G)
    for _ in range(5):
        q, v = f.random_state(rng)
        nu = conventions.vector_to_marine(v)
        np.testing.assert_allclose(conventions.vector_to_marine(f.coriolis(q, v) @ v),
                                   fossen_m2c(M_frd, nu) @ nu, rtol=1e-12, atol=1e-12 * np.linalg.norm(nu) ** 2)
        np.testing.assert_allclose(conventions.matrix_to_marine(f.inertia(q)), M_frd, atol=1e-13)


def test_round_trips_are_the_identity(vessel):
    arm = vmpin.load("bluerov2_heavy_arm4")
    rng = np.random.default_rng(5)
    for robot in (vessel, arm):
        q, v = robot.random_state(rng)
        eta, nu, joints = conventions.state_to_marine(robot, q, v)
        q2, v2 = conventions.state_from_marine(robot, eta, nu, joints)
        assert np.allclose(q2[3:7], q[3:7], atol=1e-12) or np.allclose(q2[3:7], -q[3:7], atol=1e-12)
        np.testing.assert_allclose(q2[:3], q[:3], atol=1e-12)
        np.testing.assert_allclose(q2[7:], q[7:], atol=0)
        np.testing.assert_allclose(v2[:6], v[:6], atol=0)
        M = robot.formulation("body").inertia(q)
        np.testing.assert_allclose(conventions.matrix_from_marine(conventions.matrix_to_marine(M)), M, atol=0)


def test_ned_position_and_attitude():
    """1 m up in vmpin's world is d = -1 in NED; a yaw of +0.3 (z up) is a yaw of -0.3 about z down."""
    robot = vmpin.load("bluerov2_heavy_arm4")
    q = robot.neutral()
    q[2] = 1.0
    q[3:7] = [0, 0, np.sin(0.15), np.cos(0.15)]
    eta, _, _ = conventions.state_to_marine(robot, q, np.zeros(robot.nv))
    np.testing.assert_allclose(eta, [0, 0, -1, 0, 0, -0.3], atol=1e-12)


def test_sname_names_and_signs():
    """A positive added mass in surge is X_udot < 0; a sway term flips sign with y."""
    A = np.diag([6.36, 7.12, 18.69, 0.186, 0.135, 0.222])
    A[1, 5] = A[5, 1] = 0.5                                        # a sway-yaw coupling, FLU
    names = conventions.sname(conventions.matrix_to_marine(A), "added mass")
    assert names["X_udot"] == -6.36 and names["N_rdot"] == -0.222
    assert names["Y_rdot"] == pytest.approx(-0.5)                 # (-1)(-1) in T A T, then the SNAME sign
    robot = vmpin.load("bluerov2_heavy_arm4")
    text = conventions.sname_text(robot)
    assert "X_udot" in text and "M_RB" in text


def test_bad_inputs_are_refused():
    with pytest.raises(vmpin.InvalidState):
        conventions.matrix_to_marine(np.zeros((6, 5)))
    with pytest.raises(vmpin.InvalidOption):
        conventions.sname(np.zeros((6, 6)), "weird")
