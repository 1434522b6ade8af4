"""The checks' stacked route (search/state_stack.py) against the one-state-at-a-time route.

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
from vmpin.search.sampling import SearchBox, sample_stack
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
        check_run.sample_stack = lambda *args, **options: original(*args, **options)[:3] + (None,)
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
        assert a.skew.analytic_mdot_states == b.skew.analytic_mdot_states, name
        if b.skew.analytic_mdot_error is not None:      # round-off of the difference quotient on both routes
            assert a.skew.analytic_mdot_error < 1e-6 and b.skew.analytic_mdot_error < 1e-6, name


@pytest.mark.parametrize("name", ["falcon_bravo7_no_ee", "bluerov2_heavy_arm4"])
def test_stacks_of_m_c_and_mdot_equal_the_per_state_calls(name):
    """Each stack against the per-state calls; the difference of two M stacks in one call
    (``inertia_difference_stack``) is the two stacks subtracted, bit for bit on the link sums; a refused
    state gives the per-state route's error, not a number."""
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
        behind, steps = qs[::-1].copy(), rng.uniform(1e-6, 1e-3, size=len(qs))
        ahead = f.inertia_stack(qs)
        difference = (ahead - f.inertia_stack(behind)) / steps[:, None, None]
        got = f.inertia_difference_stack(qs, behind, steps)
        if fname == "pinocchio":    # pin.crba's last bits depend on what its Data held before: round-off of M over h
            assert np.all(np.abs(got - difference) <= 1e-14 * np.abs(ahead).max() / steps[:, None, None]), fname
        else:                       # the link sums: the same numbers as the two stacks subtracted
            assert np.array_equal(got, difference), fname
        vs[3, 2] = np.nan
        with pytest.raises(vmpin.InvalidState):
            f.coriolis_stack(qs, vs)
        behind[2, -1] = np.nan
        with pytest.raises(vmpin.InvalidState):
            f.inertia_difference_stack(qs, behind, steps)


def test_the_skew_check_forms_the_analytic_mdot_only_at_the_compared_states(monkeypatch):
    """The sampled stack's C comes alone; the skew check asks the formulation's own Mdot at the first
    ``MDOT_COMPARED`` states only (the figure it reports, over that many), and the stacked route's
    figure is the one-state route's."""
    from vmpin.checks import skew as skew_module

    robot = vmpin.load("falcon_bravo7_no_ee")
    f = robot.formulation("mixed")
    sizes = []
    original = type(f).inertia_dot_stack
    monkeypatch.setattr(type(f), "inertia_dot_stack", lambda self, qs, vs: sizes.append(len(qs)) or original(self, qs, vs))
    monkeypatch.setattr(skew_module, "MDOT_COMPARED", 5)
    report = vmpin.check(robot, ["mixed"], samples=12, refine=False)
    assert sizes == [5]
    stacked = report.formulations["mixed"].checks["skew"]
    assert stacked.analytic_mdot_states == 5 and 0 <= stacked.analytic_mdot_error < 1e-6
    box = SearchBox.for_robot(robot)
    states = sample_stack(f, robot, box, 12, np.random.default_rng([0, 0]))[0]
    worst = max(np.linalg.norm(f.inertia_dot(q, v) - fd) / np.linalg.norm(fd)
                for q, v in states[:5]
                for fd in [skew_module.inertia_dot_fd(f, q, v, skew_module.FD_STEP / box.speed(f.velocity_transform(q) @ v))])
    # both are the difference quotient's round-off (~1e-8 here: q +- h v moved by numpy's maps in the
    # stack, by pin.integrate here), so they agree to its size, not to the last bits
    assert abs(stacked.analytic_mdot_error - worst) < 1e-7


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
    from vmpin.search import state_stack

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
    from vmpin.search import state_stack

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


# --- the compiled pieces of the stacked route (kernels/residuals.py, kernels/spectrum.py) --------

def _random_stacks(rng, n=7, nv=9):
    A = rng.normal(size=(n, nv, nv))
    M = A @ A.transpose(0, 2, 1) + 0.1 * np.eye(nv)
    M[:, 0] *= 1e5                             # a heavy coordinate beside light ones
    M[:, :, 0] *= 1e5
    return M, rng.normal(size=(n, nv, nv)), rng.normal(size=(n, nv, nv))


@pytest.mark.skipif(not vmpin.kernels.ENABLED, reason="numba off: the numpy route is the only one")
def test_compiled_residual_rows_equal_numpys(monkeypatch):
    from vmpin import kernels
    from vmpin.checks import consistency, skew

    rng = np.random.default_rng(9)
    M, C, Md = _random_stacks(rng)
    h, floors = rng.uniform(1e-7, 1e-5, size=len(M)), np.zeros(M.shape[1])
    A, V, tau = (rng.normal(size=M.shape[:2]) for _ in range(3))
    compiled = (skew.row_residuals(M, C, Md, h, floors), consistency.residual_rows(M, C, A, V, tau),
                skew.relative_differences(C, Md))
    monkeypatch.setattr(kernels, "ENABLED", False)
    twin = (skew.row_residuals(M, C, Md, h, floors), consistency.residual_rows(M, C, A, V, tau),
            skew.relative_differences(C, Md))
    assert rel(compiled[0], twin[0]) < 1e-14
    assert np.abs(compiled[1][0] - twin[1][0]).max() < 1e-14 * twin[1][1].max() and rel(compiled[1][1], twin[1][1]) < 1e-14
    assert rel(compiled[2], twin[2]) < 1e-14


@pytest.mark.parametrize("compiled", [True, False], ids=["compiled", "numpy"])
def test_a_non_finite_input_shows_in_the_residual_rows(monkeypatch, compiled):
    """``finite_inputs`` reads the residual rows to skip reading their input stacks: NaN, +inf or
    -inf at any entry of M, C, Mdot (skew) or of M, C, tau (consistency) must make some output
    entry non-finite, on both routes; the entry's column of the acceleration and velocity is zero
    (where a product with zero could hide it), and the other inputs stay finite."""
    from vmpin import kernels
    from vmpin.checks import consistency, skew
    from vmpin.search.state_stack import finite_inputs

    if compiled and not kernels.ENABLED:
        pytest.skip("numba off: the numpy route is the only one")
    monkeypatch.setattr(kernels, "ENABLED", compiled)
    rng = np.random.default_rng(11)
    n, nv = 7, 9
    h, floors = rng.uniform(1e-7, 1e-5, size=n), np.zeros(nv)
    tried = 0
    for bad in (np.nan, np.inf, -np.inf):
        for which in range(3):
            for _ in range(12):
                M, C, Md = _random_stacks(rng, n, nv)
                A, V, tau = (rng.normal(size=(n, nv)) for _ in range(3))
                k, i, j = rng.integers(n), rng.integers(nv), rng.integers(nv)
                A[k, j] = V[k, j] = 0.0
                skewed = [M, C, Md]
                skewed[which] = skewed[which].copy()
                skewed[which][k, i, j] = bad
                assert not finite_inputs(skew.row_sums(*skewed, h, floors)[:2], tuple(skewed))
                assert not np.isfinite(np.concatenate(skew.row_sums(*skewed, h, floors)[:2])).all()
                given = [M, C, tau]
                given[which] = given[which].copy()
                given[which][(k, i, j) if which < 2 else (k, i)] = bad
                outputs = consistency.residual_rows(given[0], given[1], A, V, given[2])
                assert not np.isfinite(np.concatenate(outputs)).all()
                tried += 1
    M, C, Md = _random_stacks(rng, n, nv)
    assert finite_inputs(skew.row_sums(M, C, Md, h, floors)[:2], (M, C, Md))     # and finite ones pass
    assert tried == 108


@pytest.mark.skipif(not vmpin.kernels.ENABLED, reason="numba off: the exact route only")
@pytest.mark.parametrize("keep", [1, 3, 32])
def test_certified_extremes_keep_the_exact_routes_best_samples(keep):
    """The shared search ranks its samples: with ``keep`` the ``keep`` best of each side are the exact
    route's rows with its values, in its order (a stable sort), and every other row holds a bound."""
    from vmpin.search import spectrum

    robot = vmpin.load("talos")
    box = SearchBox.for_robot(robot)
    rng = np.random.default_rng(10)
    Ms = robot.formulation("body").inertia_stack(np.array(box.configurations(rng.random((120, robot.nv)))))
    exact = spectrum.stack_extremes(Ms, exact=True, scaled=False)[:, :2]
    got = spectrum.stack_extremes(Ms, exact=False, scaled=False, keep=keep)[:, :2]
    for column, sign in ((0, 1.0), (1, -1.0)):
        mine = np.argsort(sign * got[:, column], kind="stable")[:keep]
        theirs = np.argsort(sign * exact[:, column], kind="stable")[:keep]
        assert list(mine) == list(theirs) and np.array_equal(got[mine, column], exact[theirs, column])
    assert np.all(got[:, 0] <= exact[:, 0]) and np.all(got[:, 1] >= exact[:, 1])      # bounds elsewhere
    if keep > 1:
        assert (got != exact).any()            # some rows were ruled out, not computed


def test_retries_only_where_they_change_the_figures(monkeypatch):
    """The longer step is taken from the largest residual down while it can change the reported one:
    the figures are those of measuring every state above RETRY_ABOVE again (a failing C, newton-euler's,
    and issue 25's round-off on a light link beside a huge added mass)."""
    from vmpin.checks import skew

    def every_state(part, M, C, h, res, floors, worst):
        again = np.flatnonzero(res.max(axis=1) > skew.RETRY_ABOVE)
        if len(again):
            longer = skew._difference_quotient(part.subset(again), skew.RETRY_FACTOR * h[again])
            if longer is not None and np.isfinite(longer).all():
                res_longer = skew.row_residuals(M[again], C[again], longer, skew.RETRY_FACTOR * h[again], floors)
                better = res_longer.max(axis=1) < res[again].max(axis=1)
                res[again[better]] = res_longer[better]

    from pathlib import Path
    heavy = vmpin.load(Path(__file__).parent / "data" / "soundness" / "heavy_rov_light_arm.urdf")
    for robot, names in ((vmpin.load("falcon_bravo7_no_ee"), ["newton-euler", "body"]), (heavy, ["euler-zyx", "body"])):
        pruned = vmpin.check(robot, names, samples=40, refine=False)
        with monkeypatch.context() as m:
            m.setattr(skew, "_retry", every_state)
            full = vmpin.check(robot, names, samples=40, refine=False)
        for name in names:
            a, b = pruned.formulations[name].skew, full.formulations[name].skew
            assert (a.holds, a.max_rel_residual, a.worst_row, a.worst_state) == \
                (b.holds, b.max_rel_residual, b.worst_row, b.worst_state), name
