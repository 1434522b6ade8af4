"""The checks' stacked route (checks/state_stack.py) against the one-state-at-a-time route.

The stacked route evaluates M, C and the maps of all sampled states of a built-in formulation in
batches; its verdicts and figures must be those of the loop the checks keep for users' objects
(itself tested against RNEA, MuJoCo and closed forms), to round-off. The batched pieces are tested
against the per-state calls and against Pinocchio's own functions.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from vmpin.checks import run as check_run
from vmpin.checks.search.sampling import SearchBox, sample_stack
from vmpin.spatial import quaternion_rotations, rotation_rpy, rpy_rotations

from conftest import rel

ROBOTS = ["falcon_bravo7_no_ee", "bluerov2_heavy_arm4", "ur5", "planar_floating"]


@pytest.fixture(scope="module", params=ROBOTS)
def pair(request):
    """The same check with the stacked route and with the loop (the stack withheld)."""
    robot = vmpin.load(request.param)
    stacked = vmpin.check(robot, samples=24, refine=False)
    original = check_run.sample_stack
    try:
        check_run.sample_stack = lambda *args: original(*args)[:3] + (None,)
        looped = vmpin.check(robot, samples=24, refine=False)
    finally:
        check_run.sample_stack = original
    return stacked, looped


def test_the_stacked_route_gives_the_loops_verdicts_and_figures(pair):
    stacked, looped = pair
    assert list(stacked.formulations) == list(looped.formulations)
    for name, a in stacked.formulations.items():
        b = looped.formulations[name]
        for check in ("consistency", "skew", "bounded"):
            assert a.checks[check].holds == b.checks[check].holds, (name, check)
        # residuals are round-off or a property's failure: equal to a few ulps of their terms
        ca, cb = a.consistency.max_rel_error, b.consistency.max_rel_error
        assert abs(ca - cb) <= 1e-12 + 1e-9 * abs(cb), name
        # skew: the stack moves q along v with numpy's exponential maps (state.integrate_stack), the
        # loop with pin.integrate: q +- h v differ by round-off, which the difference quotient turns
        # into ~1e-10 of its terms; the property's verdict stands 100 times above that (SKEW_TOL 1e-6)
        sa, sb = a.skew.max_rel_residual, b.skew.max_rel_residual
        assert abs(sa - sb) <= 1e-8 + 1e-6 * abs(sb), name
        if sb > 1e-3:       # a property that fails: the same worst state (at round-off either may be)
            assert a.skew.worst_state["q"] == pytest.approx(b.skew.worst_state["q"], abs=1e-12)
        assert a.bounded.d1 == pytest.approx(b.bounded.d1, rel=1e-9, abs=1e-13 * max(1.0, a.bounded.d2))


@pytest.mark.parametrize("name", ["falcon_bravo7_no_ee", "bluerov2_heavy_arm4"])
def test_stacks_of_m_c_and_mdot_equal_the_per_state_calls(name):
    robot = vmpin.load(name)
    rng = np.random.default_rng(3)
    for fname in robot.formulations():
        f = robot.formulation(fname)
        states = [f.random_state(rng) for _ in range(5)]
        qs, vs = np.array([q for q, _ in states]), np.array([v for _, v in states])
        for k, (q, v) in enumerate(states):
            assert rel(f.coriolis_stack(qs, vs)[k], f.coriolis(q, v)) < 1e-13, fname
            assert rel(f.inertia_dot_stack(qs, vs)[k], f.inertia_dot(q, v)) < 1e-12, fname
            assert rel(f.inertia_stack(qs)[k], f.inertia(q)) < 1e-13, fname


@pytest.mark.parametrize("fname", ["mixed", "inertial", "euler-zyx"])
def test_base_transform_stacks_equal_the_per_state_maps(fname):
    f = vmpin.load("falcon_bravo7_no_ee").formulation(fname)
    rng = np.random.default_rng(4)
    states = [f.random_state(rng) for _ in range(20)]
    qs, vs = np.array([q for q, _ in states]), np.array([v for _, v in states])
    Tb, Td = f.base_transform_stack(qs), f.base_transform_dot_stack(qs, vs)
    for k, (q, v) in enumerate(states):
        assert np.abs(Tb[k] - f.base_transform(q)).max() < 1e-14 * max(1.0, np.abs(q[:3]).max())
        assert np.abs(Td[k] - f.base_transform_dot(q, v)).max() < 1e-13 * max(1.0, np.abs(q[:3]).max())
    # Tdot is the time derivative of T: central differences along the motion
    h = 1e-6
    moved = np.array([f.integrate(q, v, h) for q, v in states])
    back = np.array([f.integrate(q, v, -h) for q, v in states])
    fd = (f.base_transform_stack(moved) - f.base_transform_stack(back)) / (2 * h)
    assert np.abs(fd - Td).max() < 1e-6 * max(1.0, np.abs(Td).max())


def test_euler_zyx_maps_stacks_of_pinocchio_configurations():
    robot = vmpin.load("falcon_bravo7_no_ee")
    f = robot.formulation("euler-zyx")
    rng = np.random.default_rng(5)
    q_pins = np.array([pin.randomConfiguration(robot.model, -np.ones(robot.model.nq), np.ones(robot.model.nq))
                       for _ in range(30)])
    q_pins[:, 3:7] /= np.linalg.norm(q_pins[:, 3:7], axis=1)[:, None]
    mine = f.configurations_from_pinocchio(q_pins)
    for k, q_pin in enumerate(q_pins):
        ref = f.from_pinocchio(q_pin, None)[0]
        assert np.abs(mine[k] - ref).max() < 1e-12
        # and back: the same rotation (a quaternion's sign is free)
        q_back = f.pinocchio_configuration_stack(mine[k:k + 1])[0]
        assert np.abs(pin.Quaternion(q_back[6], *q_back[3:6]).matrix()
                      - pin.Quaternion(q_pin[6], *q_pin[3:6]).matrix()).max() < 1e-12
    assert rng is not None


def test_rotation_helpers_equal_pinocchios():
    rng = np.random.default_rng(6)
    quats = rng.normal(size=(200, 4))
    quats /= np.linalg.norm(quats, axis=1)[:, None]
    R = quaternion_rotations(quats)
    for k, x in enumerate(quats):
        assert np.abs(R[k] - pin.Quaternion(x[3], x[0], x[1], x[2]).toRotationMatrix()).max() < 1e-15
        assert np.abs(rotation_rpy(R[k:k + 1])[0] - pin.rpy.matrixToRpy(R[k])).max() < 1e-12
    rpy = rng.uniform(-3, 3, size=(200, 3))
    rpy[:5, 1] = [np.pi / 2, -np.pi / 2, np.pi / 2 - 1e-5, 1.0, 0.0]      # the singular branch too
    Rs = rpy_rotations(rpy)
    for k, a in enumerate(rpy):
        assert np.abs(Rs[k] - pin.rpy.rpyToMatrix(*a)).max() < 1e-15
        assert np.abs(rotation_rpy(Rs[k:k + 1])[0] - pin.rpy.matrixToRpy(Rs[k])).max() < 1e-9


def test_sampled_states_are_the_same_with_and_without_the_stack(monkeypatch):
    from vmpin.checks import state_stack

    robot = vmpin.load("falcon_bravo7_no_ee")
    box = SearchBox.for_robot(robot)
    for fname in ("body", "euler-zyx", "inertial"):
        f = robot.formulation(fname)
        states, accelerations, _, stack = sample_stack(f, robot, box, 12, np.random.default_rng(7))
        assert stack is not None and stack.n == 12
        with monkeypatch.context() as m:      # the loop: physical_rates state by state, Pinocchio's CRBA
            m.setattr(state_stack, "stacks_states", lambda f, robot: False)
            loop_states, loop_acc, _, none = sample_stack(f, robot, box, 12, np.random.default_rng(7))
        assert none is None
        for (q, v), (q2, v2), a, a2 in zip(states, loop_states, accelerations, loop_acc):
            assert np.abs(q - q2).max() < 1e-12 and rel(v, v2) < 1e-12 and rel(a, a2) < 1e-12, fname


def test_states_in_parts_give_the_same_figures(monkeypatch):
    """Big robots take their states in parts (memory): the figures do not depend on the part size."""
    from vmpin.checks import state_stack

    robot = vmpin.load("bluerov2_heavy_arm4")
    whole = vmpin.check(robot, samples=23, refine=False)
    monkeypatch.setattr(state_stack, "PART_BYTES", 8 * robot.nv ** 2 * 5)     # five states a part
    assert state_stack.part_length(robot.nv) == 5
    parts = vmpin.check(robot, samples=23, refine=False)
    for name, a in whole.formulations.items():
        b = parts.formulations[name]
        assert a.consistency.max_rel_error == pytest.approx(b.consistency.max_rel_error, rel=1e-9, abs=1e-15)
        assert a.skew.max_rel_residual == pytest.approx(b.skew.max_rel_residual, rel=1e-6, abs=1e-8)
        assert a.bounded.d1 == pytest.approx(b.bounded.d1, rel=1e-9) and a.bounded.holds == b.bounded.holds


@pytest.mark.parametrize("fname", ["euler-zyx", "body", "mixed"])
def test_integrate_stack_equals_integrate(fname):
    f = vmpin.load("falcon_bravo7_no_ee").formulation(fname)
    rng = np.random.default_rng(8)
    states = [f.random_state(rng) for _ in range(6)]
    qs, vs = np.array([q for q, _ in states]), np.array([v for _, v in states])
    dt = rng.uniform(-1e-3, 1e-3, size=6)
    moved = f.integrate_stack(qs, vs, dt)
    for k, (q, v) in enumerate(states):
        assert np.abs(moved[k] - f.integrate(q, v, dt[k])).max() < 1e-14
