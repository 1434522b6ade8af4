"""The compiled stepping loop (``simulation/compiled_stepping.py``, ``compiled_run.py``) against the
Python loop it is the twin of, and its parts against Pinocchio and numpy:

- its exponential steps against ``pin.integrate`` / ``pin.normalize`` (and euler-zyx's own
  ``integrate``) on every joint type of the simulation test models;
- whole runs, compiled and Python, with gravity and without, equal to round-off in every
  recorded series (the potential energy too);
- its guard: the Cholesky-based bound of the Jacobi-scaled condition is never below the exact one
  (``eigvalsh``), a near-singular M that the pivots miss is still refused, and a run that stops
  stops at the same step with the same error and rows on both loops;
- the per-run spectra (``forward.stack_numbers``) against the per-state ``eigvalsh`` numbers.

Skipped without numba (``VMPIN_NO_NUMBA=1``), where only the Python loop runs, except the last.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import robot, weightless
from test_simulate import LOOP_ROV, SIM_ROBOTS, start
from vmpin import kernels
from vmpin.errors import SingularConfiguration, StepTooLarge
from vmpin.simulation import compiled_run, simulate
from vmpin.simulation.forward import ForwardDynamics, absent_terms, stack_numbers

compiled = pytest.mark.skipif(not kernels.ENABLED, reason="numba is off: only the Python loop runs")
FORMULATIONS = ["body", "newton-euler", "euler-zyx"]
SERIES = ("t", "q", "v", "q_pinocchio", "v_pinocchio", "tau", "kinetic_energy", "potential_energy", "sigma_min",
          "cond", "scaled_cond", "step_error")


def python_loop(monkeypatch):
    """Every run in the block takes the Python loop."""
    monkeypatch.setattr(compiled_run, "plan", lambda *args: None)


def assert_same(a, b, tol: float = 1e-11) -> None:
    """Every series equal to ``tol`` of its largest entry; the step-error estimate (a relative
    number, a difference of two stages' accelerations) to 1e-14 absolute: its round-off floor."""
    for name in SERIES:
        x, y = getattr(a, name), getattr(b, name)
        assert x.shape == y.shape, name
        scale = 1e-3 if name == "step_error" else max(float(np.max(np.abs(y))), 1e-300)
        assert float(np.max(np.abs(x - y))) <= tol * scale, (name, float(np.max(np.abs(x - y))), scale)
    assert a.stopped == b.stopped


@compiled
@pytest.mark.parametrize("source", SIM_ROBOTS)
def test_steps_are_pinocchio_integrate(source):
    from vmpin.simulation.compiled_stepping import integrate, normalize

    r = weightless(source)
    f = r.formulation("body")
    p = compiled_run.plan(r, f, "rk4", None, absent_terms(f))
    assert p is not None
    rng = np.random.default_rng(3)
    for _ in range(20):
        q = r.state_space.random_configuration(rng)
        xi = rng.normal(size=r.nv) * rng.choice([1e-9, 1e-3, 1.0, 3.0])
        h = float(rng.uniform(0.001, 0.5))
        out = np.empty(r.model.nq)
        integrate(q, xi, h, p.joints, False, out)
        assert np.allclose(out, pin.integrate(r.model, q, h * xi), rtol=0, atol=1e-13)
        drifted = out * (1 + 1e-9 * rng.normal(size=out.size))
        expect = pin.normalize(r.model, drifted)
        normalize(drifted, p.joints, False)
        assert np.allclose(drifted, expect, rtol=0, atol=1e-15)


@compiled
@pytest.mark.parametrize("source", ["falcon_bravo7_no_ee", "ball_wrist_rov", LOOP_ROV])
def test_euler_zyx_steps_are_its_integrate(source):
    from vmpin.simulation.compiled_stepping import integrate

    r = weightless(source)
    f = r.formulation("euler-zyx")
    p = compiled_run.plan(r, f, "rk4", None, absent_terms(f))
    assert p is not None and p.euler
    rng = np.random.default_rng(4)
    for _ in range(20):
        q, v = f.random_state(rng)
        out = np.empty(f.nq)
        integrate(q, v, 0.01, p.joints, True, out)
        assert np.allclose(out, f.integrate(q, v, 0.01), rtol=0, atol=1e-13)


@compiled
@pytest.mark.parametrize("source", SIM_ROBOTS)
@pytest.mark.parametrize("name", FORMULATIONS)
@pytest.mark.parametrize("gravity", [False, True])
def test_compiled_run_equals_python_run(source, name, gravity, monkeypatch):
    r = robot(source) if gravity else weightless(source)
    if name not in r.formulations():
        pytest.skip(f"{name} needs a free-flyer")
    f = r.formulation(name)
    assert compiled_run.plan(r, f, "rk4", None, absent_terms(f)) is not None
    q0, v0 = start(r, 1)
    q, v = f.from_pinocchio(q0, v0)
    tau = 0.01 * np.random.default_rng(2).normal(size=f.nv)
    fast = simulate(r, f, q, v, 0.2, 0.004, tau=tau)
    with monkeypatch.context() as m:
        python_loop(m)
        slow = simulate(r, f, q, v, 0.2, 0.004, tau=tau)
    assert_same(fast, slow)


@compiled
def test_runs_in_water_or_with_forces_take_the_python_loop():
    wet = vmpin.load("uvms_rov_arm6")
    f = wet.formulation("body")
    assert compiled_run.plan(wet, f, "rk4", None, absent_terms(f)) is None             # a fluid
    wet.model.gravity.setZero()
    assert compiled_run.plan(wet, f, "rk4", None, absent_terms(f)) is None             # its damping
    light = weightless("falcon_bravo7_no_ee")
    g = light.formulation("body")
    assert compiled_run.plan(light, g, "rk4", lambda t, q, v: np.zeros(g.nv), absent_terms(g)) is None
    assert compiled_run.plan(light, g, "semi-implicit-euler", None, absent_terms(g)) is None
    assert compiled_run.plan(light, light.formulation("pinocchio"), "rk4", None, absent_terms(g)) is None
    assert compiled_run.plan(light, light.formulation("mixed"), "rk4", None, absent_terms(g)) is None


@compiled
def test_condition_bound_is_never_below_the_exact_condition():
    from vmpin.simulation.compiled_stepping import condition_bound, guarded_solve

    rng = np.random.default_rng(5)
    for n in (2, 6, 12, 20):
        for exponent in range(0, 9):
            U, _ = np.linalg.qr(rng.normal(size=(n, n)))
            D = rng.uniform(0.1, 10.0, n) * np.logspace(0, -exponent, n)
            M = (U * D) @ U.T
            M = 0.5 * (M + M.T)
            S, w, x = np.zeros((n, n)), np.empty(n), np.empty(n)
            if not guarded_solve(M, np.ones(n), 1e300, S, w, x):
                continue
            bound = condition_bound(M, w, S, np.empty(n))
            exact = ForwardDynamics(None).scaled_condition(M)
            assert exact * (1 - 1e-6) <= bound <= n * n * exact * (1 + 1e-6)


@compiled
def test_a_near_singular_M_that_the_pivots_miss_is_caught():
    """``S = [[1, c], [c, 1]]``, ``c = 1 - 1e-8``: condition 2e8, pivots' ratio squared 5e7. The
    per-stage pivot test accepts it under a limit of 1e8; the per-step bound refuses it (and the
    Python loop's exact eigenvalues would)."""
    from vmpin.simulation.compiled_stepping import condition_bound, guarded_solve

    c = 1.0 - 1e-8
    M = np.diag([4.0, 9.0]) ** 0.5 @ np.array([[1.0, c], [c, 1.0]]) @ np.diag([4.0, 9.0]) ** 0.5
    S, w, x = np.zeros((2, 2)), np.empty(2), np.empty(2)
    assert guarded_solve(M, np.ones(2), 1e8, S, w, x)                     # the pivots miss it
    assert np.allclose(M @ x, np.ones(2), rtol=1e-6)
    assert condition_bound(M, w, S, np.empty(2)) > 1e8                     # the step guard does not
    assert ForwardDynamics(None).scaled_condition(M) > 1e8


@compiled
@pytest.mark.parametrize("limits", [{"max_condition": None}, {"step_tolerance": 1e-12}])
def test_a_stopped_run_stops_alike_on_both_loops(limits, monkeypatch):
    """A limit that the run crosses midway (the condition, set between the run's smallest and
    largest; or a step tolerance) stops both loops at the same step, with the same error and rows:
    the compiled loop hands the step over to the Python loop, which decides."""
    r = weightless("ball_wrist_rov")
    f = r.formulation("body")
    q0, v0 = start(r, 0, speed=2.0)
    free = simulate(r, f, q0, v0, 0.3, 0.002)
    if limits.get("max_condition", 0) is None:
        limits = {"max_condition": float(np.median(free.scaled_cond))}
        error = SingularConfiguration
    else:
        error = StepTooLarge
    with pytest.raises(error) as fast:
        simulate(r, f, q0, v0, 0.3, 0.002, **limits)
    with monkeypatch.context() as m:
        python_loop(m)
        with pytest.raises(error) as slow:
            simulate(r, f, q0, v0, 0.3, 0.002, **limits)
    assert fast.value.time == slow.value.time and str(fast.value) == str(slow.value)
    if slow.value.trajectory is None:
        assert fast.value.trajectory is None
    else:
        assert_same(fast.value.trajectory, slow.value.trajectory)


@pytest.mark.parametrize("source", ["falcon_bravo7_no_ee", "ball_wrist_rov"])
def test_stack_numbers_are_the_per_state_numbers(source):
    r = weightless(source)
    rng = np.random.default_rng(6)
    for name in ("body", "euler-zyx"):
        f = r.formulation(name)
        Ms = np.array([f.inertia(f.random_state(rng)[0]) for _ in range(12)])
        sigma_min, cond, scaled = stack_numbers(Ms)
        dynamics = ForwardDynamics(f)
        for k, M in enumerate(Ms):
            n = dynamics.numbers(M)
            assert abs(sigma_min[k] - n.sigma_min) <= 1e-12 * abs(n.sigma_min) * n.cond
            assert abs(cond[k] - n.cond) <= 1e-12 * n.cond * n.cond
            assert abs(scaled[k] - n.scaled_cond) <= 1e-12 * n.scaled_cond ** 2
