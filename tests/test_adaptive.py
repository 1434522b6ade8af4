"""Adaptive Slotine-Li on Property 3's regressor: V never rises in the body formulation, and with
newton-euler's C (not skew) the same law lets it rise.

References: the recorded V (the motion's 1/2 s^T M s from the formulation's M, plus the
parameter error's 1/2 theta~^T Gamma^-1 theta~ from the model's true parameters), its central
differences against the formula's V_dot, and the parameters the robot was loaded with.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

import vmpin
from vmpin.control import AdaptiveSlotineLi, screw_motion, wrong_parameters
from vmpin.control.lyapunov import decrease


@pytest.fixture(scope="module")
def falcon():
    return vmpin.load("falcon_bravo7_no_ee", hydrodynamics=False)


def adaptive_run(robot, name, rate, omega=3.0, duration=2.0, dt=0.004):
    desired = screw_motion(robot, omega=omega, joint_omega=1.5 * omega)
    q0, v0, _ = desired(0.0)
    theta0 = wrong_parameters(robot.parameters().values, 0.3, seed=0)
    controller = AdaptiveSlotineLi(robot, name, desired, theta0=theta0, rate=rate)
    f = robot.formulation(name)
    q, v = f.from_pinocchio(q0, v0 + 0.1)
    return vmpin.simulate(robot, f, q, v, duration, dt, controller)


def test_starts_from_the_wrong_parameters(falcon):
    theta = falcon.parameters().values
    wrong = wrong_parameters(theta, 0.3, seed=0)
    np.testing.assert_allclose(np.abs(wrong - theta), 0.3 * np.abs(theta), rtol=1e-12)
    with pytest.raises(vmpin.InvalidOption):
        wrong_parameters(theta, 1.5)


def test_body_v_never_rises_and_its_rate_is_the_formulas(falcon):
    dt = 0.004
    run = adaptive_run(falcon, "body", rate=0.5, dt=dt)
    V = np.asarray(run.V)
    assert decrease(run).holds and np.all(np.diff(V) < 0)
    # the recorded V (with the integrated theta_hat) moves at the formula's rate, to O(dt^2)
    rate = (V[2:] - V[:-2]) / (2 * dt)
    formula = np.asarray(run.records["V_dot"])[1:-1]
    assert np.abs(rate - formula).max() <= 1e-2 * np.abs(formula).max()
    errors = run.records["parameter_error"]
    assert errors[0] == pytest.approx(0.3) and errors[-1] < errors[0]
    assert run.records["V_parameters"][0] > 0 and run.records["V_motion"][0] > 0


def test_newton_euler_lets_v_rise(falcon):
    """The same law, M and Y in the same coordinates, but C whose Mdot - 2C is not skew."""
    run = adaptive_run(falcon, "newton-euler", rate=0.5)
    verdict = decrease(run)
    assert not verdict.holds and np.count_nonzero(np.diff(run.V) > 0) > 10
    assert verdict.max_skew_term > 1.0


def test_cli_adaptive(capsys):
    from vmpin.cli import ExitCode, main

    code = main(["simulate", "falcon_bravo7_no_ee", "--no-hydrodynamics", "--controller", "adaptive-slotine-li",
                 "--parameter-error", "0.3", "--rate", "2", "--duration", "0.1", "--json"])
    doc = json.loads(capsys.readouterr().out)
    assert code == ExitCode.OK and doc["checks"]["lyapunov"]["holds"]
    assert doc["summary"]["parameter_error"][0] == pytest.approx(0.3) and "tracking_error" in doc["summary"]
    # a wet robot: the fluid's parameters are in theta (added mass, damping, buoyancy)
    assert main(["simulate", "bluerov2_heavy_arm4", "--controller", "adaptive-slotine-li", "--parameter-error", "0.3",
                 "--rate", "2", "--duration", "0.1", "--json"]) == ExitCode.OK
    doc = json.loads(capsys.readouterr().out)
    assert doc["checks"]["lyapunov"]["holds"] and doc["summary"]["parameter_error"][0] == pytest.approx(0.3)
    assert main(["simulate", "falcon_bravo7_no_ee", "--controller", "slotine-li", "--parameter-error", "0.3",
                 "--duration", "0.01"]) == ExitCode.BAD_INPUT


@pytest.mark.parametrize("current", [False, True], ids=["still", "current"])
def test_wet_rov_v_never_rises(current):
    """bluerov2_heavy_arm4 with its added mass, damping and buoyancy in theta, 30 % off: the recorded
    V (with the fluid's parameters' part) falls at every step, at the formula's rate; the
    fixed-parameter law with the same start tracks worse. In a current the
    regressor is that of the equations relative to the water."""
    robot = vmpin.load("bluerov2_heavy_arm4")
    if current:
        robot.hydrodynamics.current = [0.3, -0.2, 0.1]
    names = robot.parameters().names
    assert any(".Ma_" in n for n in names) and any(".D_" in n for n in names) and any(".rhoV" in n for n in names)
    desired = screw_motion(robot, omega=1.0, joint_omega=1.5)
    q0, v0, _ = desired(0.0)
    theta0 = wrong_parameters(robot.parameters().values, 0.3, seed=0)
    f = robot.formulation("body")
    dt, runs = 0.004, {}
    for label, adaptation in (("adaptive", 0.5), ("fixed", 0.0)):
        controller = AdaptiveSlotineLi(robot, f, desired, theta0=theta0, rate=2.0, adaptation=adaptation)
        runs[label] = vmpin.simulate(robot, f, *f.from_pinocchio(q0, v0 + 0.1), 1.0, dt, controller)
    V = np.asarray(runs["adaptive"].V)
    assert decrease(runs["adaptive"]).holds and np.all(np.diff(V) < 0)
    rate = (V[2:] - V[:-2]) / (2 * dt)
    formula = np.asarray(runs["adaptive"].records["V_dot"])[1:-1]
    assert np.abs(rate - formula).max() <= 1e-2 * np.abs(formula).max()
    # measured at 1 s: 0.064 against 1.45 (still), 0.079 against 1.56 (current)
    assert runs["adaptive"].tracking_error[-1] < 0.2 * runs["fixed"].tracking_error[-1]
