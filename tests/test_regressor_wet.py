"""Property 3 in water: ``Y theta = M a_r + C(q, v) v_r + D(q, v) v_r + g(q)`` with the fluid's
parameters (added mass, damping, buoyancy) in ``theta``, in every built-in formulation.

References: the formulations' own M (with M_A), C (with C_A), D and g (verified in
test_hydro_dynamics.py against a textbook Kirchhoff Newton-Euler recursion) at random states with
``v_r != v``; that recursion itself (``kirchhoff.py``, which uses none of vmpin's fluid code) for
the equations relative to the water with a current; a robot with other added mass, damping and
volumes (the same Y, its own terms); fresh states for the base parameters; the loaded values
for identification.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

import vmpin
from kirchhoff import inverse_dynamics
from test_hydro_dynamics import MODELS as HYDRO_MODELS
from test_hydro_dynamics import water_links
from vmpin.identification.identify import simulated_samples
from vmpin.identification.link_regressor import layout_of, numpy_regressor, pinocchio_regressor, water_regressor
from vmpin.kernels import ENABLED

FORMULATIONS = ("body", "pinocchio", "newton-euler", "euler-zyx", "mixed", "inertial")
CURRENT = np.array([0.3, -0.2, 0.1])


def _terms(f, q, v, v_r, a_r):
    return [f.inertia(q) @ a_r, f.coriolis(q, v) @ v_r, f.damping(q, v) @ v_r, f.restoring(q)]


def rich_fluid():
    """uvms_rov_arm6 plus every kind of term the parameterization knows: a record on arm_mount (a link
    merged into rov_body by a fixed joint, its own frame), off-diagonal and signed damping, cross
    quadratic terms, an off-centre buoyancy."""
    robot = vmpin.load("uvms_rov_arm6")
    L = np.diag([3.0, 3, 3, 0.2, 0.2, 0.2])
    L[0, 4] = L[4, 0] = 0.4
    Q = np.zeros((6, 6, 6))
    Q[0, 0, 0], Q[1, 1, 1], Q[0, 1, 5], Q[5, 5, 5] = 8.0, 9.0, 0.5, 0.3
    S = np.zeros((6, 6, 6))
    S[1, 1, 0], S[2, 2, 0] = 1.5, 1.2           # forward-speed terms (dissipative at these sizes)
    A = np.diag([4.0, 5.0, 6.0, 0.1, 0.2, 0.3])
    A[1, 5] = A[5, 1] = 0.3
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        robot.hydrodynamics.update("arm_mount", added_mass=A, linear_damping=L, quadratic_damping=Q,
                                   signed_damping=S, volume=0.02, center_of_buoyancy=[0.05, 0.0, 0.02])
    return robot


MODELS = {**HYDRO_MODELS, "rich_fluid": rich_fluid}   # test_hydro_dynamics' models and every kind of term


@pytest.fixture(scope="module")
def rov():
    return vmpin.load("bluerov2_heavy_arm4")


def test_the_fluids_parameters_are_named_and_counted(rov):
    params = rov.parameters()
    names = params.names
    bodies = 5
    assert sum(n.endswith(".m") for n in names) == bodies
    assert sum(".Ma_" in n for n in names) == 21 * bodies                  # every body has added mass
    assert sum(n.endswith(".rhoV") for n in names) == bodies and sum("rhoV_cb_" in n for n in names) == 3 * bodies
    env = rov.environment
    damping = sum(np.count_nonzero(b.record.linear_damping) + np.count_nonzero(b.record.quadratic_damping)
                  for b in env.damped)
    assert sum(".D_" in n for n in names) == damping and len(set(names)) == len(names)
    base = rov.hydrodynamics["base_link"]
    assert params.of("base_link.Ma_11") == base.added_mass[0, 0]
    assert params.of("base_link.Ma_15") == base.added_mass[0, 4]
    assert params.of("base_link.D_quad_111") == base.quadratic_damping[0, 0, 0]
    rho = rov.hydrodynamics.fluid_density
    assert params.of("base_link.rhoV") == pytest.approx(rho * base.volume, rel=1e-15)
    np.testing.assert_allclose([params.of(f"base_link.rhoV_cb_{a}") for a in "xyz"],
                               rho * base.volume * base.center_of_buoyancy, rtol=1e-15, atol=1e-18)
    dry = vmpin.load("bluerov2_heavy_arm4", hydrodynamics=False).parameters()
    assert names[:len(dry)] == dry.names and np.array_equal(params.values[:len(dry)], dry.values)


@pytest.mark.parametrize("current", [False, True], ids=["still", "current"])
@pytest.mark.parametrize("model", sorted(MODELS))
def test_regressor_times_parameters_is_the_formulations_terms(model, current):
    """Sums of a few hundred products of terms up to ~1e3: round-off ~1e-15 of the largest term
    (measured 2.5e-15); 1e-12 leaves room and still catches any missing or wrong parameter (a
    damping entry of a light wrist is ~1e-6 of the largest term)."""
    robot = MODELS[model]()
    robot.hydrodynamics.current = CURRENT if current else np.zeros(3)
    theta = robot.parameters().values
    rng = np.random.default_rng(11)
    for name in FORMULATIONS:
        f = robot.formulation(name)
        for _ in range(3):
            q, v = f.random_state(rng)
            v_r, a_r = rng.normal(size=f.nv), rng.normal(size=f.nv)
            terms = _terms(f, q, v, v_r, a_r)
            gross = max(np.abs(t).max() for t in terms)
            np.testing.assert_allclose(f.regressor(q, v, v_r, a_r) @ theta, sum(terms), rtol=0, atol=1e-12 * gross,
                                       err_msg=f"{model} {name}")


def test_each_fluid_term_is_seen(rov):
    """Each group of the fluid's columns alone equals its own term (not only the sum)."""
    f = rov.formulation("body")
    params = rov.parameters()
    theta = params.values
    rng = np.random.default_rng(3)
    q, v = f.random_state(rng)
    v_r, a_r = rng.normal(size=f.nv), rng.normal(size=f.nv)
    Y = f.regressor(q, v, v_r, a_r)
    dry = vmpin.load("bluerov2_heavy_arm4", hydrodynamics=False).formulation("body")
    groups = {kind: np.array([kind in n for n in params.names]) for kind in (".Ma_", ".D_", ".rhoV")}
    M_A = f.inertia(q) - dry.inertia(q)
    C_A = f.coriolis(q, v) - dry.coriolis(q, v)
    buoyancy = f.restoring(q) - dry.restoring(q)
    for kind, ref in ((".Ma_", M_A @ a_r + C_A @ v_r), (".D_", f.damping(q, v) @ v_r), (".rhoV", buoyancy)):
        cols = groups[kind]
        np.testing.assert_allclose(Y[:, cols] @ theta[cols], ref, rtol=0, atol=1e-12 * np.abs(ref).max(),
                                   err_msg=kind)
        assert np.abs(ref).max() > 1e-3


def test_y_depends_on_the_geometry_only():
    """Other added mass, damping (same pattern), volumes and centres of buoyancy: the same Y, and
    Y times the other parameters is the other robot's own terms."""
    robot, other = rich_fluid(), rich_fluid()
    rng = np.random.default_rng(7)
    for name, record in list(other.hydrodynamics.links.items()):
        A = record.added_mass
        B = rng.normal(size=(6, 6)) * 0.1 * np.abs(A).max()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            other.hydrodynamics.update(name, added_mass=A * rng.uniform(0.5, 1.5) + B @ B.T * (A != 0),
                                       linear_damping=record.linear_damping * rng.uniform(0.5, 2.0),
                                       quadratic_damping=record.quadratic_damping * rng.uniform(0.5, 2.0),
                                       volume=record.volume * rng.uniform(0.5, 2.0),
                                       center_of_buoyancy=record.center_of_buoyancy + rng.uniform(-0.01, 0.01, 3))
    other.hydrodynamics.fluid_density = 1100.0
    mine, theirs = robot.parameters(), other.parameters()
    assert mine.names == theirs.names
    fluid = np.array([("." in n) and n.split(".", 1)[1][:2] in ("Ma", "D_", "rh") for n in mine.names])
    assert np.abs(mine.values[fluid] - theirs.values[fluid]).max() > 1e-2
    for name in ("body", "euler-zyx", "newton-euler"):
        f, g = robot.formulation(name), other.formulation(name)
        q, v = f.random_state(rng)
        v_r, a_r = rng.normal(size=f.nv), rng.normal(size=f.nv)
        Y = f.regressor(q, v, v_r, a_r)
        np.testing.assert_allclose(g.regressor(q, v, v_r, a_r), Y, rtol=0, atol=1e-14 * np.abs(Y).max())
        terms = _terms(g, q, v, v_r, a_r)
        np.testing.assert_allclose(Y @ theirs.values, sum(terms), rtol=0,
                                   atol=1e-12 * max(np.abs(t).max() for t in terms))


@pytest.mark.parametrize("model", ["bluerov2_heavy_arm4", "rich_fluid"])
def test_water_regressor_is_the_kirchhoff_recursion_in_a_current(model):
    """With a current, ``Y_w(q, v, v, a) theta`` (the equations relative to the water) equals the
    textbook recursion's torque at ``(q, v, a)``: 1e-9 of the gross size, as in
    test_hydro_dynamics (round-off of a few hundred 6 x 6 products); body, euler-zyx, mixed
    (inertial's relative form is not exact, and is refused by the simulation)."""
    robot = MODELS[model]()
    robot.hydrodynamics.current = CURRENT
    theta = robot.parameters().values
    links = water_links(robot)
    rng = np.random.default_rng(5)
    for name in ("body", "pinocchio", "newton-euler", "euler-zyx", "mixed"):
        f = robot.formulation(name)
        for _ in range(3):
            q, v = f.random_state(rng)
            a = rng.normal(size=f.nv)
            q_pin, v_pin = f.to_pinocchio(q, v)
            T, Td = f.velocity_transform(q), f.velocity_transform_dot(q, v)
            ref = T.T @ inverse_dynamics(robot.model, links, q_pin, v_pin, T @ a + Td @ v,
                                         gravity=robot.model.gravity.linear,
                                         rho=robot.hydrodynamics.fluid_density, current=robot.hydrodynamics.current)
            got = water_regressor(f, q, v, v, a) @ theta
            assert np.linalg.norm(got - ref) <= 1e-9 * (np.linalg.norm(ref) + np.abs(got).max()), name


@pytest.mark.parametrize("current", [False, True], ids=["still", "current"])
def test_identification_recovers_the_wet_base_parameters(current):
    robot = vmpin.load("bluerov2_heavy_arm4")
    if current:
        robot.hydrodynamics.current = CURRENT
    base = robot.base_parameters("body")
    truth = base.of(robot.parameters().values)
    result = vmpin.identify(robot, simulated_samples(robot, "body", 120, seed=1))
    assert np.abs(result.beta - truth).max() <= 1e-8 * np.abs(truth).max()
    assert result.consistent and result.residual < 1e-10


@pytest.mark.skipif(not ENABLED, reason="numba off: the numpy route is the only one")
@pytest.mark.parametrize("model", ["rich_fluid", "falcon_bravo7_no_ee dry", "talos dry"])
def test_compiled_regressor_is_its_numpy_twin(model):
    """The kernel (WORLD Jacobians mapped to LOCAL, one call) against the numpy route (Pinocchio's LOCAL
    P_j and Pdot_j, joint by joint) in the three factorizations, at ``w != v``: the same sums in
    another order, 1e-13 of the largest entry."""
    if model == "rich_fluid":
        robot = rich_fluid()
    else:
        robot = vmpin.load(model.split()[0], hydrodynamics=False)
    fluid = layout_of(robot)
    rng = np.random.default_rng(4)
    for form in ("body", "newton-euler", "pinocchio"):
        for _ in range(2):
            q, v = robot.random_state(rng)
            v_r, a_r, w = (rng.normal(size=robot.model.nv) for _ in range(3))
            mine = pinocchio_regressor(robot, q, v, v_r, a_r, form, w)
            twin = numpy_regressor(robot.model, robot.model.createData(), q, v, v_r, a_r, form, fluid, w)
            np.testing.assert_allclose(mine, twin, rtol=0, atol=1e-13 * np.abs(twin).max(), err_msg=form)


@pytest.mark.parametrize("current", [False, True], ids=["still", "current"])
def test_mimic_joints_in_water(current):
    """Mimic joints (``G^T Y G``) with the fluid on a mimicking finger, the vehicle and the wrist."""
    spec = {"fluid_density": 1000.0, "current": list(CURRENT) if current else [0, 0, 0], "links": {
        "hull": {"added_mass": [8.0, 9, 10, 0.4, 0.5, 0.6], "linear_damping": [5.0, 5, 6, 0.3, 0.3, 0.3],
                 "quadratic_damping": [20.0, 25, 30, 1, 1, 1], "volume": 0.01, "center_of_buoyancy": [0, 0, 0.02]},
        "wrist": {"added_mass": [0.2, 0.2, 0.3, 0.01, 0.01, 0.01], "quadratic_damping": [2.0, 2, 2, 0, 0, 0],
                  "volume": 0.0004},
        "finger_right": {"added_mass": [0.05, 0.05, 0.05, 0, 0, 0], "volume": 0.0001,
                         "center_of_buoyancy": [0.01, 0, 0]}}}
    robot = vmpin.load(Path(__file__).parent / "data" / "models" / "urdf_mimic_elbow.urdf", hydrodynamics=spec)
    assert robot.mimic
    theta = robot.parameters().values
    rng = np.random.default_rng(8)
    for name in ("body", "newton-euler", "euler-zyx"):
        f = robot.formulation(name)
        q, v = f.random_state(rng)
        v_r, a_r = rng.normal(size=f.nv), rng.normal(size=f.nv)
        terms = _terms(f, q, v, v_r, a_r)
        np.testing.assert_allclose(f.regressor(q, v, v_r, a_r) @ theta, sum(terms), rtol=0,
                                   atol=1e-12 * max(np.abs(t).max() for t in terms), err_msg=name)
