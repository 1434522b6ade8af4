"""The fluid's terms in every formulation against textbook references (``kirchhoff.py``):

- the full equations ``M v_r_dot + C(q, v_r) v_r + D(q, v) v_r + g(q) = tau`` against a recursive
  Newton-Euler with 6x6 link inertias (Kirchhoff), weight, buoyancy, damping and a current;
- one body: ``C`` is Fossen's ``m2c(I + A, nu)``; gz-sim's published ``C_A`` test vectors;
- buoyancy: Fossen's ``g(eta)`` for every roll and pitch;
- ``M_A`` positive semidefinite moves both Property 1 bounds up (Weyl);
- m and mm give the same equations (unit invariance).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from kirchhoff import adjoint, gvect, inverse_dynamics, m2c, rigid_inertia

HYDRO = Path(__file__).resolve().parent / "data" / "hydro"
T6 = np.diag([1.0, -1, -1, 1, -1, -1])
F3 = np.diag([1.0, -1, -1])
CURRENT = np.array([0.3, -0.2, 0.1])


def water_links(robot):
    """The test reference's bodies from the robot's records (placements from Pinocchio's frames)."""
    out = {}
    for name, r in robot.hydrodynamics.links.items():
        frame = robot.model.frames[robot.model.getFrameId(name, pin.FrameType.BODY)]

        def damping(nu, r=r):
            return (r.linear_damping + np.tensordot(r.quadratic_damping, np.abs(nu), axes=([2], [0]))
                    + np.tensordot(r.signed_damping, nu, axes=([2], [0])))

        out.setdefault(frame.parentJoint, []).append((adjoint(frame.placement), r.added_mass, damping, r.volume,
                                                      r.center_of_buoyancy))
    return out


def with_merged_link():
    """uvms_rov_arm6 plus parameters on arm_mount, a link merged into rov_body by a fixed joint."""
    robot = vmpin.load("uvms_rov_arm6")
    robot.hydrodynamics.update("arm_mount", added_mass=np.diag([4.0, 5.0, 6.0, 0.1, 0.2, 0.3]),
                               linear_damping=np.diag([3.0, 3, 3, 0.2, 0.2, 0.2]), volume=0.02,
                               center_of_buoyancy=[0.05, 0.0, 0.02])
    return robot


MODELS = {
    "uvms_rov_arm6": lambda: vmpin.load("uvms_rov_arm6"),
    "bluerov2_heavy_arm4": lambda: vmpin.load("bluerov2_heavy_arm4"),
    "rov_arm2_uuv": lambda: vmpin.load(HYDRO / "rov_arm2_uuv.urdf"),
    "gz_rov_arm": lambda: vmpin.load(HYDRO / "gz_rov_arm.urdf"),
    "uvms_merged_link": with_merged_link,
}


@pytest.mark.parametrize("current", [False, True], ids=["still water", "current"])
@pytest.mark.parametrize("name", sorted(MODELS))
def test_full_equations_equal_kirchhoff_newton_euler(name, current):
    """Every formulation, mapped: ``T^T tau_ref = M a_r + C(q, v_r) v_r + D v_r + g``. Tolerance 1e-9 of
    the gross size: round-off of a few hundred 6x6 products (~1e-14) and the central difference of
    the current's coordinates along the motion (step 1e-6: ~1e-12)."""
    robot = MODELS[name]()
    if current and not np.any(robot.hydrodynamics.current):
        robot.hydrodynamics.current = CURRENT
    if not current:
        robot.hydrodynamics.current = np.zeros(3)
    links = water_links(robot)
    rng = np.random.default_rng(15)
    for fname in robot.formulations():
        f = robot.formulation(fname)
        gaps = []
        for _ in range(4):
            q, v = f.random_state(rng)
            a = rng.normal(size=f.nv)
            q_pin, v_pin = f.to_pinocchio(q, v)
            T, Td = f.velocity_transform(q), f.velocity_transform_dot(q, v)
            tau_ref = T.T @ inverse_dynamics(robot.model, links, q_pin, v_pin, T @ a + Td @ v,
                                             gravity=robot.model.gravity.linear,
                                             rho=robot.hydrodynamics.fluid_density, current=robot.hydrodynamics.current)
            h = 1e-6
            dvc = (f.current_velocity(f.integrate(q, v, h)) - f.current_velocity(f.integrate(q, v, -h))) / (2 * h)
            v_r, a_r = f.relative_velocity(q, v), a - dvc
            M, C = f.inertia_and_coriolis(q, v_r)            # one call, wet: the fluid's terms too
            np.testing.assert_array_equal(M, f.inertia(q))
            np.testing.assert_array_equal(C, f.coriolis(q, v_r))
            terms = [M @ a_r, C @ v_r, f.damping(q, v) @ v_r, f.restoring(q)]
            gross = sum(np.linalg.norm(t) for t in terms) + np.linalg.norm(tau_ref)
            gaps.append(np.linalg.norm(sum(terms) - tau_ref) / gross)
        if f.exact_with_current or not current:
            assert max(gaps) <= 1e-9, (fname, max(gaps))
        else:                 # inertial: M depends on the vehicle's position, the form is not exact (it says so)
            assert max(gaps) > 1e-6, (fname, max(gaps))


def single_body(added_mass, *, rho=1000.0, volume=0.0, cob=(0.0, 0.0, 0.0), inertia=None):
    """A free-floating single body (the vehicle alone) with hydrodynamics from a dict."""
    model = pin.Model()
    joint = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "root_joint")
    model.appendBodyToJoint(joint, inertia or pin.Inertia(20.0, np.array([0.01, -0.02, -0.05]),
                                                          np.array([[1.0, 0.1, 0.0], [0.1, 2.0, 0.2], [0.0, 0.2, 1.5]])),
                            pin.SE3.Identity())
    model.addBodyFrame("hull", joint, pin.SE3.Identity(), 0)
    spec = {"fluid_density": rho, "links": {"hull": {"added_mass": added_mass, "volume": volume,
                                                      "center_of_buoyancy": list(cob)}}}
    return vmpin.Robot(model, name="hull", source="test", hydrodynamics=spec)


def test_single_body_coriolis_is_fossen_m2c():
    """For one body, the paper's C with I + A is Fossen's m2c(I + A, nu) (both exact skew forms; 1e-12:
    round-off); Pinocchio's C (another factorization) has the same C nu."""
    A = np.array([[30, 0, 1, 0, 2, 0], [0, 40, 0, -3, 0, 1], [1, 0, 50, 0, 0.5, 0],
                  [0, -3, 0, 4, 0, 0.1], [2, 0, 0.5, 0, 5, 0], [0, 1, 0, 0.1, 0, 6.0]])
    robot = single_body(A)
    I = rigid_inertia(robot.model.inertias[1])
    rng = np.random.default_rng(2)
    for _ in range(5):
        q, v = robot.formulation("body").random_state(rng)
        C = robot.formulation("body").coriolis(q, v)
        assert np.abs(C - m2c(I + A, v)).max() <= 1e-12 * np.abs(C).max()
        assert np.allclose(robot.formulation("pinocchio").coriolis(q, v) @ v, m2c(I + A, v) @ v, rtol=0, atol=1e-11)
        assert np.allclose(robot.formulation("body").inertia(q), I + A, rtol=0, atol=1e-12)


GZ_DIAG_ROWS = np.array([[0, 0, 0, 0, 9, -4], [0, 0, 0, -9, 0, 1], [0, 0, 0, 4, -1, 0],
                         [0, 9, -4, 0, 36, -25], [-9, 0, 1, -36, 0, 16], [4, -1, 0, 25, -16, 0]], dtype=float)


def added_coriolis(robot, nu):
    """C with the fluid minus C without, on a single body (P = I): C_A(nu)."""
    q = pin.neutral(robot.model)
    rigid = vmpin.Robot(robot.model, name="rigid", source="test")
    return robot.formulation("body").coriolis(q, nu) - rigid.formulation("body").coriolis(q, nu)


def test_gz_sim_published_coriolis_vectors():
    """gz-sim's Hydrodynamics_TEST vectors (Fossen's C_A with positive M_A), exact numbers."""
    C = added_coriolis(single_body(np.diag([1.0, 2, 3, 4, 5, 6])), np.arange(1.0, 7.0))
    assert np.abs(C - GZ_DIAG_ROWS).max() <= 1e-12
    C = added_coriolis(single_body(np.diag([3.0, 7, 13, 2, 5, 11])), np.array([0.5, 0.8, 1.2, 0.3, 0.6, 0.9]))
    assert C[0, 5] == pytest.approx(-5.6, abs=1e-12) and C[5, 0] == pytest.approx(5.6, abs=1e-12)


def test_gz_sim_reader_signs_give_the_same_vectors(tmp_path):
    """xDotU = -1 ... nDotR = -6 (gz-sim's negative convention) read from a block: the same C_A."""
    names = ["xDotU", "yDotV", "zDotW", "kDotP", "mDotQ", "nDotR"]
    tags = "".join(f"<{n}>{-(k + 1)}</{n}>" for k, n in enumerate(names))
    path = tmp_path / "gz_body.urdf"
    path.write_text(f'''<?xml version="1.0"?>
<robot name="gz_body"><link name="hull"><inertial><mass value="20"/>
<inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="1.5"/></inertial></link>
<gazebo><plugin filename="gz-sim-hydrodynamics-system" name="gz::sim::systems::Hydrodynamics">
<link_name>hull</link_name>{tags}</plugin></gazebo></robot>''')
    robot = vmpin.load(path)
    assert np.abs(added_coriolis(robot, np.arange(1.0, 7.0)) - GZ_DIAG_ROWS).max() <= 1e-12


@pytest.mark.parametrize("W_over_B", [1.0, 1.05])
def test_buoyancy_is_fossen_gvect_for_any_roll_and_pitch(W_over_B):
    """A body with its centre of buoyancy above its centre of gravity: ``restoring(q)`` of the body
    formulation is Fossen's g(eta) turned into the URDF frames (world z up, body x fwd, y left, z up:
    ``R = F R_NED F``, ``g = T g_NED``, ``r = F r_NED``, ``F = diag(1, -1, -1)``). 1e-12: round-off."""
    m, rho, g = 20.0, 1000.0, 9.81
    r_g, r_b = np.array([0.01, -0.02, -0.05]), np.array([0.0, 0.01, 0.04])
    robot = single_body(np.eye(6), rho=rho, volume=m / rho / W_over_B, cob=r_b,
                        inertia=pin.Inertia(m, r_g, np.diag([1.0, 2.0, 1.5])))
    f = robot.formulation("body")
    W, B = m * g, m * g / W_over_B
    for phi in np.linspace(-np.pi, np.pi, 9):
        for theta in np.concatenate([np.linspace(-np.pi / 2, np.pi / 2, 7), [2.5, -2.8]]):
            R_ned = pin.rpy.rpyToMatrix(phi, theta, 0.3)
            q = pin.neutral(robot.model)
            q[:3] = [1.0, -2.0, -30.0]
            q[3:7] = pin.Quaternion(F3 @ R_ned @ F3).coeffs()
            expected = T6 @ gvect(W, B, theta, phi, F3 @ r_g, F3 @ r_b)
            assert np.abs(f.restoring(q) - expected).max() <= 1e-12 * W


@pytest.mark.parametrize("name", ["uvms_rov_arm6", "bluerov2_heavy_arm4"])
def test_added_mass_moves_both_property_1_bounds_up(name):
    """M_A is positive semidefinite, so every eigenvalue of M + M_A is at least M's (Weyl): d1 and d2
    can only rise. Tolerance: 1e-12 of the largest eigenvalue (round-off of eigvalsh)."""
    wet, dry = vmpin.load(name), vmpin.load(name, hydrodynamics=False)
    rng = np.random.default_rng(4)
    for fname in wet.formulations():
        fw, fd = wet.formulation(fname), dry.formulation(fname)
        for _ in range(5):
            q, _ = fw.random_state(rng)
            lw, ld = np.linalg.eigvalsh(fw.inertia(q)), np.linalg.eigvalsh(fd.inertia(q))
            assert np.all(lw >= ld - 1e-12 * lw.max()), fname


def test_metres_and_millimetres_give_the_same_equations():
    """The millimetre twin of rov_arm2_uuv: with ``v_mm = S v``, ``tau_mm = F tau`` (S, F the unit
    factors of each coordinate and equation), M, C, D, g all map as ``F X S^-1`` (1e-12: round-off)."""
    si, mm = vmpin.load(HYDRO / "rov_arm2_uuv.urdf"), vmpin.load(HYDRO / "rov_arm2_uuv_mm.urdf")
    mm.model.gravity.linear = np.array([0.0, 0.0, -9810.0])
    for robot in (si, mm):
        robot.hydrodynamics.current = np.array([0.2, 0.1, 0.0]) * (1000.0 if robot is mm else 1.0)
    S = np.diag([1e3, 1e3, 1e3, 1, 1, 1, 1, 1])
    F = np.diag([1e3, 1e3, 1e3, 1e6, 1e6, 1e6, 1e6, 1e6])
    rng = np.random.default_rng(8)
    for name in ("body", "pinocchio", "newton-euler"):
        fs, fm = si.formulation(name), mm.formulation(name)
        for _ in range(4):
            q, v = fs.random_state(rng)
            q_mm = q.copy()
            q_mm[:3] *= 1e3
            v_mm = S @ v
            for X_si, X_mm in ((fs.inertia(q), fm.inertia(q_mm)), (fs.coriolis(q, v), fm.coriolis(q_mm, v_mm)),
                               (fs.damping(q, v), fm.damping(q_mm, v_mm))):
                expected = F @ X_si @ np.linalg.inv(S)
                assert np.abs(X_mm - expected).max() <= 1e-12 * np.abs(expected).max(), name
            assert np.abs(fm.restoring(q_mm) - F @ fs.restoring(q)).max() <= 1e-12 * np.abs(F @ fs.restoring(q)).max()


@pytest.mark.parametrize("name, root", [("falcon_bravo7_no_ee", "free-flyer"), ("ur5", "fixed")])
def test_without_a_fluid_restoring_is_pinocchio_gravity_and_damping_is_zero(name, root):
    """The protocol's new methods on a robot in vacuum: Pinocchio's computeGeneralizedGravity (mapped
    by T^T: compared through the Pinocchio-coordinate formulations; the others equal it mapped)."""
    robot = vmpin.load(name, root=root)
    assert robot.hydrodynamics is None
    data = robot.model.createData()
    rng = np.random.default_rng(6)
    for fname in robot.formulations():
        f = robot.formulation(fname)
        assert isinstance(f, vmpin.FormulationProtocol)
        q, v = f.random_state(rng)
        q_pin, _ = f.to_pinocchio(q, v)
        g = f.velocity_transform(q).T @ pin.computeGeneralizedGravity(robot.model, data, q_pin)
        assert np.allclose(f.restoring(q), g, rtol=0, atol=1e-12 * max(1.0, np.abs(g).max()))
        assert not np.any(f.damping(q, v)) and not np.any(f.current_velocity(q))
    user = vmpin.UserFormulation(robot, inertia=robot.formulation("body").inertia,
                                 coriolis=robot.formulation("body").coriolis)
    assert isinstance(user, vmpin.FormulationProtocol)


def test_the_link_sums_follow_edits_of_the_fluid():
    """The formulations hold a second set of link sums with I_i + A_i (body.link_sums): assigning
    other hydrodynamics, or none, after they were built must reach M and C at once. References:
    Pinocchio's CRBA in vacuum, and CRBA plus the fluid's own per-link sum in water."""
    robot = vmpin.load("uvms_rov_arm6")
    fs = [robot.formulation(name) for name in ("body", "newton-euler", "mixed", "euler-zyx")]
    states = [f.random_state(np.random.default_rng(3)) for f in fs]
    spec = robot.hydrodynamics
    for _ in range(2):
        robot.hydrodynamics = None
        for f, (q, v) in zip(fs, states):
            q_pin, _ = f.to_pinocchio(q, v)
            T = f.velocity_transform(q)
            M_rigid = T.T @ pin.crba(robot.model, robot.model.createData(), q_pin) @ T
            assert np.abs(f.inertia(q) - M_rigid).max() <= 1e-12 * np.abs(M_rigid).max()
        robot.hydrodynamics = spec
        for f, (q, v) in zip(fs, states):
            q_pin, _ = f.to_pinocchio(q, v)
            T = f.velocity_transform(q)
            links = robot.formulation("body").kinematics.compute(robot.state_space.check_q(q_pin))
            M_rigid = T.T @ pin.crba(robot.model, robot.model.createData(), q_pin) @ T
            M_ref = M_rigid + T.T @ robot.environment.added_inertia(links) @ T
            assert np.abs(f.inertia(q) - M_ref).max() <= 1e-12 * np.abs(M_ref).max()
            assert np.abs(f.inertia(q) - M_rigid).max() > 1e-3 * np.abs(M_rigid).max()   # the fluid is there
