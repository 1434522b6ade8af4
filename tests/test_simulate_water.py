"""``vmpin.simulate`` of robots in water: the bundled underwater models with their own
hydrodynamics (added mass in M and C, damping, weight and buoyancy, and a current).

References, written in the tests from the textbooks: Kirchhoff's equations in a Newton-Euler
recursion with 6 x 6 link inertias and the current (``kirchhoff.py``) for the forward dynamics
of every formulation; the energy balance ``dE/dt = v^T tau - sum_b nu_b^T D_b nu_b`` with the
weights' potential from Pinocchio, the buoyancies' from Pinocchio's frame placements and each
link's dissipation from its own twist. Pinocchio's ``aba`` cannot take an added mass: the aba
reference refuses these robots (``dry=True`` runs the rigid body).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from kirchhoff import inverse_dynamics
from test_hydro_dynamics import CURRENT, water_links
from vmpin.errors import InvalidFormulation, ReferenceUnavailable
from vmpin.simulation import ForwardDynamics, reference_run, simulate
from vmpin.state import with_base_rpy

WET = ["bluerov2_heavy_arm4", "uvms_rov_arm6"]


def wet(name: str, current: bool = False) -> vmpin.Robot:
    """A fresh load with the file's hydrodynamics (and the tests' current)."""
    r = vmpin.load(name)
    assert r.hydrodynamics is not None and r.environment.has_added_mass
    r.hydrodynamics.current = CURRENT if current else np.zeros(3)
    return r


def start(r: vmpin.Robot, seed: int = 7) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    q = with_base_rpy(r.state_space.random_configuration(rng), 0.2, 0.1, -0.3)
    q[:3] = 0.0
    return q, 0.5 * rng.normal(size=r.nv)


@pytest.mark.parametrize("current", [False, True], ids=["still water", "current"])
@pytest.mark.parametrize("name", WET)
def test_forward_dynamics_in_water_equal_kirchhoff_newton_euler(name, current):
    """``v_dot`` that ``simulate`` integrates, in every formulation, mapped to Pinocchio's
    coordinates (``a_pin = T a + Tdot v``), makes the textbook recursion return the applied
    force: ``T^T tau_ref(q, v, a_pin) = tau``. With a current the equations hold relative to the
    water (``M v_r_dot + C(q, v_r) v_r + D v_r + g = tau``). Measured 1e-14 of the gross force
    (1e-9 asserted: a few hundred 6 x 6 products). The earlier forward dynamics, which put the
    absolute velocity in M and C, measured 4 % off at a current of 1 cm/s on bluerov2_heavy_arm4."""
    r = wet(name, current)
    links, rho, g = water_links(r), r.hydrodynamics.fluid_density, r.model.gravity.linear
    rng = np.random.default_rng(3)
    for fname in r.formulations():
        f = r.formulation(fname)
        if current and not f.exact_with_current:
            continue                                   # refused by simulate (next test)
        dynamics = ForwardDynamics(f)
        for _ in range(3):
            q, v = f.random_state(rng)
            tau = f.inertia(q) @ rng.normal(size=f.nv)
            a, _ = dynamics.acceleration(q, v, tau)
            q_pin, v_pin = f.to_pinocchio(q, v)
            T, Td = f.velocity_transform(q), f.velocity_transform_dot(q, v)
            tau_ref = T.T @ inverse_dynamics(r.model, links, q_pin, v_pin, T @ a + Td @ v, gravity=g, rho=rho,
                                             current=r.hydrodynamics.current)
            gross = np.linalg.norm(tau) + np.linalg.norm(tau_ref) + np.linalg.norm(f.restoring(q))
            assert np.linalg.norm(tau_ref - tau) <= 1e-9 * gross, (fname, np.linalg.norm(tau_ref - tau) / gross)
            if current:                                # the current is in the check: without it, far off
                still = T.T @ inverse_dynamics(r.model, links, q_pin, v_pin, T @ a + Td @ v, gravity=g, rho=rho)
                assert np.linalg.norm(still - tau) > 1e-4 * gross


def test_inertial_refuses_a_current_in_one_line():
    """The inertial formulation's M depends on the vehicle's position: its relative-velocity form is
    not exact with a current (docs/hydrodynamics.md), so ``simulate`` refuses instead of integrating
    it; in still water it runs."""
    r = wet("bluerov2_heavy_arm4", current=True)
    f = r.formulation("inertial")
    q, v = f.from_pinocchio(*start(r))
    with pytest.raises(InvalidFormulation, match="inertial: its equations are not exact with a current") as caught:
        simulate(r, f, q, v, 0.02, 0.01)
    assert "\n" not in str(caught.value)
    r.hydrodynamics.current = np.zeros(3)
    assert len(simulate(r, f, q, v, 0.02, 0.01)) == 3
    from test_mimic import ELBOW                    # reduced to a mimic robot's coordinates: the same

    elbow = vmpin.load(ELBOW)
    elbow.hydrodynamics = {"current": list(CURRENT), "links": {elbow.links[0]: {"volume": 0.01}}}
    f = elbow.formulation("inertial")
    assert not f.exact_with_current and elbow.formulation("body").exact_with_current
    with pytest.raises(InvalidFormulation, match="not exact with a current"):
        simulate(elbow, f, *f.from_pinocchio(*elbow.random_state(1)), 0.02, 0.01)


def potential(r: vmpin.Robot, data: pin.Data, q: np.ndarray) -> float:
    """Weights (Pinocchio's ``computePotentialEnergy``) plus buoyancies ``rho V g . p_b``, ``p_b`` each
    record's centre of buoyancy placed by Pinocchio's frame of its link."""
    U = pin.computePotentialEnergy(r.model, data, q)
    pin.framesForwardKinematics(r.model, data, q)
    g, rho = r.model.gravity.linear, r.hydrodynamics.fluid_density
    for name, rec in r.hydrodynamics.links.items():
        frame = r.model.getFrameId(name, pin.FrameType.BODY)
        U += rho * rec.volume * g @ data.oMf[frame].act(rec.center_of_buoyancy)
    return float(U)


def dissipation(r: vmpin.Robot, links: dict, data: pin.Data, q: np.ndarray, v: np.ndarray) -> float:
    """``sum_b nu_b^T D_b(nu_b) nu_b`` over the damped bodies, each at its own twist (still water)."""
    pin.forwardKinematics(r.model, data, q, v)
    return float(sum(nu @ damping(nu) @ nu for j, bodies in links.items()
                     for X, _, damping, _, _ in bodies for nu in [X @ data.v[j].vector]))


@pytest.mark.parametrize("name", WET)
def test_energy_balance_in_still_water(name):
    """``E = 1/2 v^T M v + U`` (M with the added mass: the fluid's kinetic energy) changes by the
    work of a joint torque less the damping's dissipation. The residual of the balance, integrated
    by Simpson's rule over the recorded steps, measured 2.0e-6 (bluerov2_heavy_arm4, its light arm)
    and 3.4e-9 (uvms_rov_arm6) of the dissipated energy at h = 5 ms, falling by 16 and 11 each time h
    halves: integration error. Asserted below 1e-5 of it (the dissipated energy is 1.2 and 0.7 times
    the initial kinetic energy, the weights' and buoyancies' work 0.2 and 0.16 times)."""
    from test_simulate_forces import joint_torque, simpson

    r = wet(name)
    f = r.formulation("body")
    links, data = water_links(r), r.model.createData()
    q0, v0 = start(r)
    tau = joint_torque(r, q0)
    h, duration = 0.005, 2.0
    tr = simulate(r, f, q0, v0, duration, h, tau)
    U = np.array([potential(r, data, q) for q in tr.q_pinocchio])
    np.testing.assert_allclose(tr.potential_energy, U, rtol=0, atol=1e-11 * np.abs(U).max())   # vmpin's U
    E = tr.kinetic_energy + U
    lost = np.array([dissipation(r, links, data, q, v) for q, v in zip(tr.q_pinocchio, tr.v_pinocchio)])
    work = np.einsum("ki,ki->k", tr.v, tr.tau)
    dissipated = simpson(lost, h)
    assert dissipated > 0.3 * tr.kinetic_energy[0] and abs(simpson(work, h)) > 1e-3 * tr.kinetic_energy[0]
    assert np.ptp(U) > 0.05 * tr.kinetic_energy[0]                 # weight and buoyancy do work
    residual = (E[-1] - E[0]) - simpson(work - lost, h)
    assert abs(residual) < 1e-5 * dissipated, (residual, dissipated)


def test_aba_reference_refuses_a_robot_in_water_unless_asked_for_the_dry_body():
    r = wet("bluerov2_heavy_arm4", current=True)
    q0, v0 = start(r)
    with pytest.raises(ReferenceUnavailable, match="added mass") as caught:
        reference_run(r, q0, v0, 0.1, 0.01)
    assert caught.value.terms == ["added mass", "damping", "buoyancy", "a current"]
    assert "\n" not in str(caught.value)
    dry = reference_run(r, q0, v0, 0.1, 0.01, dry=True)
    rigid = reference_run(vmpin.load("bluerov2_heavy_arm4", hydrodynamics=False), q0, v0, 0.1, 0.01)
    np.testing.assert_array_equal(dry.q, rigid.q)
    np.testing.assert_array_equal(dry.v, rigid.v)


def test_current_acceleration_is_the_rate_of_the_current_velocity():
    """``current_acceleration(q, v)`` (exact: ``[(R_b^T v_c) x omega_b; 0]`` mapped by ``T``) against
    central differences of ``current_velocity`` along ``integrate(q, +-h v)`` (h = 1e-6: truncation
    ~1e-12), in every formulation, and reduced to a mimic robot's independent coordinates."""
    from test_mimic import ELBOW

    elbow = vmpin.load(ELBOW)
    elbow.hydrodynamics = {"current": list(CURRENT), "links": {elbow.links[0]: {"volume": 0.01}}}
    rng = np.random.default_rng(5)
    for r in (wet("bluerov2_heavy_arm4", current=True), elbow):
        for fname in r.formulations():
            f = r.formulation(fname)
            for _ in range(3):
                q, v = f.random_state(rng)
                h = 1e-6
                fd = (f.current_velocity(f.integrate(q, v, h)) - f.current_velocity(f.integrate(q, v, -h))) / (2 * h)
                scale = np.linalg.norm(CURRENT) * np.linalg.norm(v)
                assert np.linalg.norm(f.current_acceleration(q, v) - fd) <= 1e-8 * scale, (r.name, fname)


def test_a_user_formulation_in_a_current_simulates_like_the_builtin_it_wraps():
    """A ``UserFormulation`` has ``relative_velocity`` but no ``current_acceleration``: the run takes
    the current's rate by central differences along ``integrate`` (truncation ~1e-12), and follows
    body's run (measured 2e-12 of the largest velocity; 1e-8 asserted)."""
    r = wet("bluerov2_heavy_arm4", current=True)
    body = r.formulation("body")
    user = vmpin.UserFormulation(r, inertia=body.inertia, coriolis=body.coriolis, name="mine")
    assert not hasattr(user, "current_acceleration")
    q0, v0 = start(r)
    a, b = simulate(r, user, q0, v0, 0.5, 0.01), simulate(r, body, q0, v0, 0.5, 0.01)
    np.testing.assert_allclose(a.v, b.v, rtol=0, atol=1e-8 * np.abs(b.v).max())
    assert np.all(np.isnan(a.potential_energy)) and np.all(np.isfinite(b.potential_energy))
