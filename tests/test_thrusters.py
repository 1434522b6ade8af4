"""Thrusters (uuv_simulator and gz-sim plugin blocks, dicts), their matrices, allocation.

References written here, not vmpin's code: the thrust configuration matrix from the URDF's own
joint origins and axes (ElementTree, a rotation from roll-pitch-yaw written out); the
generalized force from Pinocchio's RNEA with the thrust as an external force, and from the
virtual power along each formulation's own ``integrate`` (central differences of the frame
placements); allocation optimality from the bounded least-squares KKT conditions.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from vmpin.allocation import allocate

DATA = Path(__file__).parent / "data" / "thrusters"
UUV8, GZ6 = DATA / "rov8_uuv.urdf", DATA / "rov6_gz_arm.urdf"


def rpy_matrix(r: float, p: float, y: float) -> np.ndarray:
    """URDF's fixed-axis roll-pitch-yaw: R = Rz(y) Ry(p) Rx(r)."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def matrix_from_file(path: Path, along_axis: bool, parent: str = "base_link") -> np.ndarray:
    """Columns [d; p x d] of the file's thruster joints on ``parent``, d along the joint axis
    (gz-sim) or the child link's x axis (uuv_simulator)."""
    cols = []
    for joint in ET.parse(path).getroot().findall("joint"):
        if not joint.get("name").startswith("thruster_") or joint.find("parent").get("link") != parent:
            continue
        origin = joint.find("origin")
        p = np.array([float(x) for x in origin.get("xyz").split()])
        R = rpy_matrix(*[float(x) for x in origin.get("rpy").split()])
        axis = np.array([float(x) for x in joint.find("axis").get("xyz").split()]) if along_axis else np.eye(3)[0]
        d = R @ axis / np.linalg.norm(axis)
        cols.append(np.concatenate([d, np.cross(p, d)]))
    return np.column_stack(cols)


@pytest.fixture(scope="module")
def uuv8():
    return vmpin.load(UUV8)


@pytest.fixture(scope="module")
def gz6():
    return vmpin.load(GZ6)


def test_thruster_joints_are_actuators_not_degrees_of_freedom(uuv8, gz6):
    assert (uuv8.nv, len(uuv8.thrusters)) == (6, 8)
    assert (gz6.nv, len(gz6.thrusters)) == (8, 7)                       # 6 + shoulder, elbow
    assert any("locked" in note and "thruster_0_joint" in note for note in uuv8.notes)
    assert [t.link for t in gz6.thrusters] == ["base_link"] * 6 + ["arm_2"]
    plain = vmpin.load(UUV8, thrusters=False)
    assert plain.nv == 14 and plain.thrusters == []


def test_limits_as_the_plugins_state_them(uuv8, gz6):
    # uuv_simulator Basic conversion: thrust = rotorConstant w |w| at the clamped command (+-100)
    assert all(t.thrust_min == pytest.approx(-0.004 * 100 ** 2) and t.thrust_max == pytest.approx(40.0)
               for t in uuv8.thrusters)
    assert all((t.thrust_min, t.thrust_max) == (-40.0, 50.0) for t in gz6.thrusters[:6])
    wrist = gz6.thrusters[6]                    # speed command: C_t rho D^4 w |w|, w = +-100 rad/s
    k = 0.004 * 1000 * 0.1 ** 4
    assert (wrist.thrust_min, wrist.thrust_max) == pytest.approx((-k * 100 ** 2, k * 100 ** 2), rel=1e-12)


@pytest.mark.parametrize("path, along_axis", [(UUV8, False), (GZ6, True)], ids=["uuv_simulator", "gz-sim"])
def test_vehicle_matrix_from_the_files_origins_and_axes(path, along_axis):
    robot = vmpin.load(path)
    expected = matrix_from_file(path, along_axis)
    B = robot.thruster_matrix()[:, :expected.shape[1]]
    np.testing.assert_allclose(B, expected, rtol=0, atol=1e-14)          # unit thrust, lengths < 1 m


def test_generalized_force_equals_rnea_with_the_thrust_as_external_force(gz6):
    """tau = B u against Pinocchio's RNEA: rnea(q, 0, 0, fext) - rnea(q, 0, 0) = -sum J^T f."""
    model = gz6.model
    data = model.createData()
    f = gz6.formulation("pinocchio")
    rng = np.random.default_rng(4)
    for _ in range(5):
        q, _ = gz6.random_state(rng)
        u = rng.uniform(-5, 5, len(gz6.thrusters))
        pin.framesForwardKinematics(model, data, q)
        fext = [pin.Force.Zero() for _ in range(model.njoints)]
        for t, uk in zip(gz6.thrusters, u):
            frame = model.frames[t.frame_id]
            w = np.concatenate([t.direction, np.cross(t.position, t.direction)]) * uk
            fext[frame.parentJoint] += frame.placement.act(pin.Force(w))
        zero = np.zeros(model.nv)
        tau = -(pin.rnea(model, data, q, zero, zero, fext) - pin.rnea(model, data, q, zero, zero))
        np.testing.assert_allclose(f.thruster_matrix(q) @ u, tau, rtol=1e-12, atol=1e-12 * np.abs(tau).max())


@pytest.mark.parametrize("name", ["body", "euler-zyx", "inertial", "mixed", "newton-euler", "pinocchio"])
def test_formulation_matrix_by_virtual_power(gz6, name):
    """B_f[:, k] . e_i = the power of unit thrust k along the velocity e_i of the formulation:
    the thruster frame's LOCAL twist from central differences of its placement along the
    formulation's own integrate."""
    f = gz6.formulation(name)
    model, data = gz6.model, gz6.model.createData()
    q, _ = f.random_state(np.random.default_rng(7))
    h = 1e-6
    B = f.thruster_matrix(q)
    reference = np.zeros_like(B)
    for i in range(f.nv):
        e = np.zeros(f.nv)
        e[i] = 1.0
        placements = []
        for step in (h, -h):
            q_pin, _ = f.to_pinocchio(f.integrate(q, e, step), np.zeros(f.nv))
            pin.framesForwardKinematics(model, data, q_pin)
            placements.append([data.oMf[t.frame_id].copy() for t in gz6.thrusters])
        for k, t in enumerate(gz6.thrusters):
            twist = pin.log6(placements[1][k].actInv(placements[0][k])).vector / (2 * h)
            reference[i, k] = np.concatenate([t.direction, np.cross(t.position, t.direction)]) @ twist
    # central differences: O(h^2) truncation and 1e-16 / h round-off, on entries of size ~1
    np.testing.assert_allclose(B, reference, rtol=0, atol=1e-7)


def test_feasible_wrenches_are_met_with_the_minimum_norm(uuv8):
    rng = np.random.default_rng(0)
    B = uuv8.thruster_matrix()
    for _ in range(20):
        w = B @ rng.uniform(-15, 15, 8)                                  # inside the limits (40 N)
        a = allocate(uuv8, w)
        assert a.residual <= 1e-9 * np.linalg.norm(w) and a.exact and not a.saturated.any()
        np.testing.assert_allclose(a.thrust, np.linalg.pinv(B) @ w, rtol=1e-9, atol=1e-9)


def test_infeasible_wrenches_respect_the_limits_and_are_optimal(uuv8, gz6):
    """KKT of min |B u - w|^2 on the box: the gradient B^T (B u - w) vanishes on free thrusters,
    is >= 0 at a lower limit and <= 0 at an upper one."""
    rng = np.random.default_rng(1)
    for robot in (uuv8, gz6):
        lo = np.array([t.thrust_min for t in robot.thrusters])
        hi = np.array([t.thrust_max for t in robot.thrusters])
        B = robot.thruster_matrix()
        for _ in range(10):
            w = rng.normal(size=6) * np.array([400, 400, 400, 40, 40, 40])
            a = allocate(robot, w)
            assert np.all(a.thrust >= lo) and np.all(a.thrust <= hi)
            assert a.saturated.any() and not a.exact
            g = B.T @ (B @ a.thrust - w)
            tol = 1e-7 * np.abs(B).max() * np.linalg.norm(w)
            at_lo, at_hi = np.isclose(a.thrust, lo), np.isclose(a.thrust, hi)
            free = ~(at_lo | at_hi)
            assert np.all(np.abs(g[free]) <= tol) and np.all(g[at_lo] >= -tol) and np.all(g[at_hi] <= tol)
            assert a.residual == pytest.approx(np.linalg.norm(B @ a.thrust - w), rel=1e-12)


def test_thrusters_from_dicts():
    robot = vmpin.load(UUV8, thrusters=[
        {"name": "aft", "link": "base_link", "position": [-0.2, 0, 0], "direction": [2, 0, 0], "max": 30},
        {"joint": "thruster_4_joint", "min": -10, "max": 10}])
    assert [t.name for t in robot.thrusters] == ["aft", "t2"] and robot.nv == 6 + 7
    np.testing.assert_allclose(robot.thruster_matrix()[:, 0], [1, 0, 0, 0, 0, 0], atol=1e-15)
    # thrust along joint 4's axis (x, rotated by its rpy (0, -pi/2, 0): straight up), at its origin
    np.testing.assert_allclose(robot.thruster_matrix()[:, 1], [0, 0, 1, 0.218, -0.12, 0], atol=1e-12)


@pytest.mark.parametrize("given, message", [
    ([{"joint": "nowhere"}], "no joint 'nowhere'"),
    ([{"link": "base_link"}], "'position' and 'direction'"),
    ([{"link": "base_link", "position": [0, 0, 0], "direction": [0, 0, 0]}], "not a direction"),
    ([{"joint": "thruster_0_joint", "min": 5, "max": -5}], "empty"),
    ([{"joint": "thruster_0_joint", "speed": 3}], "unknown key 'speed'"),
    ("all", "list of dicts"),
])
def test_bad_thrusters_are_refused_by_name(given, message):
    with pytest.raises(vmpin.VmpinError, match=message):
        vmpin.load(UUV8, thrusters=given)


def test_allocation_without_thrusters_says_so():
    with pytest.raises(vmpin.InvalidOption, match="no thrusters"):
        allocate(vmpin.load("bluerov2_heavy_arm4"), np.zeros(6))


def _slotine_li(robot, gravity: bool):
    from vmpin.control import SlotineLi, screw_motion

    if not gravity:
        robot.model.gravity.setZero()
    f = robot.formulation("body")
    rng = np.random.default_rng(0)
    q_pin = robot.state_space.random_configuration(rng)
    q_pin[:3] = 0.0
    q0, v0 = f.from_pinocchio(q_pin, robot.state_space.random_velocity(rng, 0.5))
    return f, q0, v0, SlotineLi(robot, f, screw_motion(robot, q_pin, omega=1.0, joint_omega=1.5, seed=0), rate=5.0)


def test_simulation_through_unsaturated_thrusters_is_the_asked_force():
    from vmpin.control import ThrusterActuation

    robot = vmpin.load(UUV8)
    f, q0, v0, controller = _slotine_li(robot, gravity=False)
    direct = vmpin.simulate(robot, f, q0, v0, 0.4, 0.004, controller)
    through = vmpin.simulate(robot, f, q0, v0, 0.4, 0.004, ThrusterActuation(robot, controller))
    assert max(through.records["thrusters_saturated"]) == 0
    np.testing.assert_allclose(through.q, direct.q, rtol=0, atol=1e-10)   # allocation exact to ~1e-13 per stage
    np.testing.assert_allclose(through.V, direct.V, rtol=1e-9)


def test_saturated_thrusters_report_v_with_the_applied_force():
    """With gravity and no buoyancy the 40 N thrusters cannot hold the vehicle: V rises, and the
    reported V_dot (with the applied force) matches the recorded V's rate, the asked one does not."""
    from vmpin.control import ThrusterActuation

    robot = vmpin.load(UUV8)
    f, q0, v0, controller = _slotine_li(robot, gravity=True)
    dt = 0.002
    run = vmpin.simulate(robot, f, q0, v0, 0.3, dt, ThrusterActuation(robot, controller))
    thrusts = np.array([run.records[f"thrust.{t.name}"] for t in robot.thrusters])
    assert np.all(np.abs(thrusts) <= 40.0 + 1e-9) and max(run.records["thrusters_saturated"]) > 0
    V, t = np.asarray(run.V), np.asarray(run.t)
    rate = (V[2:] - V[:-2]) / (2 * dt)                         # central differences: O(dt^2)
    applied, asked = np.asarray(run.records["V_dot"])[1:-1], np.asarray(run.records["V_dot_asked"])[1:-1]
    scale = np.abs(rate).max()
    assert np.abs(rate - applied).max() <= 1e-2 * scale        # the allocation switches bounds: kinks
    assert np.abs(rate - asked).max() > 0.2 * scale
    assert V[-1] > V[0]


@pytest.mark.parametrize("argv, message", [
    ([str(UUV8), "--thrusters"], "give --controller"),
    (["bluerov2_heavy_arm4", "--controller", "slotine-li", "--thrusters"], "no thrusters"),
])
def test_cli_thrusters_refusals(argv, message, capsys):
    from vmpin.cli import ExitCode, main

    assert main(["simulate", *argv, "--duration", "0.01"]) == ExitCode.BAD_INPUT
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_cli_reports_the_thrusters(capsys):
    import json

    from vmpin.cli import main

    main(["simulate", str(UUV8), "--controller", "slotine-li", "--thrusters", "--no-gravity", "--duration", "0.02",
          "--json"])
    doc = json.loads(capsys.readouterr().out)
    assert doc["thrusters"] and doc["summary"]["thrusters"]["count"] == 8
    assert doc["summary"]["thrusters"]["max_allocation_residual"] < 1e-9


def test_thrusters_of_an_sdf_model():
    """gz-sim Thruster systems inside an SDF <model>: the joint frames are the child links' (posed
    in the model frame), the axes in the joint frames; limits as the blocks state them."""
    robot = vmpin.load(DATA / "rov_thrusters.sdf")
    assert robot.nv == 6 and [t.name for t in robot.thrusters] == ["prop_left_joint", "prop_up_joint"]
    assert (robot.thrusters[0].thrust_min, robot.thrusters[0].thrust_max) == (-25.0, 30.0)
    assert (robot.thrusters[1].thrust_min, robot.thrusters[1].thrust_max) == (-1000.0, 1000.0)
    columns = []
    for xyz, rpy, axis in (((-0.2, 0.15, 0.02), (0, 0, 0.3), (1, 0, 0)),
                           ((0.1, 0, 0.1), (0, -math.pi / 2, 0), (0.6, 0.8, 0))):
        d = rpy_matrix(*rpy) @ np.array(axis, dtype=float)      # SDF's pose: the same fixed-axis rpy
        columns.append(np.concatenate([d, np.cross(xyz, d)]))
    np.testing.assert_allclose(robot.thruster_matrix(), np.column_stack(columns), atol=1e-14)


def test_mount_keeps_the_vehicles_thrusters(uuv8, gz6):
    """An arm mounted on a thruster-driven vehicle: the vehicle's thrusters push the same links
    at the same points (the matrix is unchanged), the arm's ride along."""
    with pytest.warns(vmpin.NameConflictWarning):          # both files name their hull base_link
        robot = vmpin.mount(GZ6, UUV8, pin.SE3(np.eye(3), np.array([0.0, 0.0, -0.2])))
    assert len(robot.thrusters) == 8 + 7
    B = robot.thruster_matrix()
    np.testing.assert_allclose(B[:, :8], uuv8.thruster_matrix(), atol=1e-14)
    # the arm's own thrusters, moved by the mount placement (a translation): forces unchanged
    np.testing.assert_allclose(B[:3, 8:], gz6.thruster_matrix()[:3], atol=1e-14)
