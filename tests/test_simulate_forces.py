"""The gravity and damped paths of the forward dynamics on robots without hydrodynamics: every
built-in formulation's ``restoring(q)`` (the model's gravity, on the left-hand side) and a
formulation object written for the tests that adds a constant positive-definite ``damping``
(``formulation_doubles.py``: ``D v`` the force on the left). Robots in water:
``test_simulate_water.py``.

References: the energy balance ``dE/dt = v^T tau - v^T D v`` with ``E = 1/2 v^T M v + U``
(``U`` Pinocchio's ``computePotentialEnergy``), and Pinocchio's ``aba`` with the model's gravity
and ``tau - D v`` as its torque.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from conftest import robot, weightless
from formulation_doubles import Damped, damping_matrix, energy
from vmpin.simulation import reference_run, simulate
from vmpin.simulation.compare import deviation
from vmpin.state import with_base_rpy


def joint_torque(r, q0):
    """A joint torque doing work: ``2 M_jj(q0) sin(3 t)`` on joint j (about 2 rad/s^2 each, light
    wrists included)."""
    scale = 2.0 * np.diag(r.formulation("body").inertia(q0))[6:]

    def tau(t, q, v):
        out = np.zeros(r.nv)
        out[6:] = scale * np.sin(3.0 * t)
        return out
    return tau


def simpson(y: np.ndarray, h: float) -> float:
    """Composite Simpson over an even number of intervals (error of order h^4)."""
    assert (len(y) - 1) % 2 == 0
    return float(h / 3 * (y[0] + y[-1] + 4 * y[1:-1:2].sum() + 2 * y[2:-1:2].sum()))


def start(r):
    rng = np.random.default_rng(7)
    q = with_base_rpy(r.state_space.random_configuration(rng), 0.2, 0.1, -0.3)
    return q, rng.normal(size=r.nv)


@pytest.mark.parametrize("name", ["falcon_bravo7_no_ee", "uvms_rov_arm6"])
def test_energy_balance_of_a_damped_forced_run(name):
    r = robot(name)
    q0, v0 = start(r)
    f = Damped(r, damping_matrix(r, q0))
    tau = joint_torque(r, q0)
    h, duration = 0.005, 2.0
    tr = simulate(r, f, q0, v0, duration, h, tau)
    E = np.array([f.energy(q, v) for q, v in zip(tr.q, tr.v)])
    power = np.einsum("ki,ki->k", tr.v, tr.tau) - np.einsum("ki,ij,kj->k", tr.v, f.D, tr.v)
    dissipated = simpson(np.einsum("ki,ij,kj->k", tr.v, f.D, tr.v), h)
    residual = (E[-1] - E[0]) - simpson(power, h)
    kinetic0 = tr.kinetic_energy[0]
    # The balance is about macroscopic numbers: the damping removes a large part of the
    # kinetic energy and the torque does work, so round-off (1e-13 of them) cannot decide it.
    assert dissipated > 0.3 * kinetic0
    assert abs(simpson(np.einsum("ki,ki->k", tr.v, tr.tau), h)) > 1e-3 * kinetic0
    # Measured |residual| / dissipated: 1.9e-9 (falcon), 1.8e-9 (uvms) at h = 5 ms, 16 times less
    # at 2.5 ms: the integrator's and Simpson's error (order h^4), far below any modelling error.
    # (Gravity turns potential into kinetic energy: the dissipated energy is 20-25 E_kin(0).)
    assert abs(residual) < 1e-6 * dissipated, (residual, dissipated)


@pytest.mark.parametrize("damped", [True, False])
def test_restoring_and_damping_follow_aba_with_gravity(damped):
    """The built-in formulation (gravity through its ``restoring``), or with a damping D, against
    ``aba`` under the model's gravity with ``tau - D v``."""
    r = robot("falcon_bravo7_no_ee")
    q0, v0 = start(r)
    D = damping_matrix(r, q0) if damped else None
    f = Damped(r, D) if damped else r.formulation("body")
    tau = joint_torque(r, q0)
    force = (lambda t, q, v: tau(t, q, v) - D @ v) if damped else tau
    h, duration = 0.005, 1.0
    tr = simulate(r, f, q0, v0, duration, h, tau)
    half = simulate(r, f, q0, v0, duration, h / 2, tau)
    ref = reference_run(r, q0, v0, duration, h, force)
    ref_half = reference_run(r, q0, v0, duration, h / 2, force)
    estimate = (deviation(r.model, tr.q_pinocchio, tr.v_pinocchio, half.q_pinocchio[::2], half.v_pinocchio[::2])
                + deviation(r.model, ref.q, ref.v, ref_half.q[::2], ref_half.v[::2])) * 16 / 15
    found = deviation(r.model, tr.q_pinocchio, tr.v_pinocchio, ref.q, ref.v)
    assert estimate < 1e-4                                        # far below the motion
    assert found <= 2 * estimate + 1e-12, (found, estimate)       # 2: see test_simulate.py
    # and gravity did act: the same run with gravity off (model.gravity.setZero()) is elsewhere
    w = weightless("falcon_bravo7_no_ee")
    free = simulate(w, Damped(w, D) if damped else w.formulation("body"), q0, v0, duration, h, tau)
    assert deviation(r.model, free.q_pinocchio, free.v_pinocchio, ref.q, ref.v) > 1e3 * estimate


@pytest.mark.parametrize("formulation", ["body", "euler-zyx", "mixed"])
def test_energy_with_gravity_is_kept_to_the_integrators_order(formulation):
    """``E = 1/2 v^T M v + U`` with ``U`` Pinocchio's ``computePotentialEnergy`` (independent of
    vmpin's potential, which the trajectory records: equal to it). Measured drift ratios for
    h = 0.02 -> 0.01 s: 15.1 (body), 16.1 (euler-zyx), 16.0 (mixed); U varies by 17 times
    the initial kinetic energy."""
    r = robot("falcon_bravo7_no_ee")
    data = r.model.createData()
    f = r.formulation(formulation)
    q0, v0 = start(r)
    drifts = []
    for h in (0.02, 0.01):
        tr = simulate(r, f, *f.from_pinocchio(q0, v0), 1.0, h)
        U = np.array([pin.computePotentialEnergy(r.model, data, q) for q in tr.q_pinocchio])
        np.testing.assert_allclose(tr.potential_energy, U, rtol=1e-12, atol=1e-12 * np.abs(U).max())
        E = tr.kinetic_energy + U
        assert np.ptp(U) > tr.kinetic_energy[0]         # gravity does work: a sizeable exchange
        drifts.append(np.max(np.abs(E - E[0])) / tr.kinetic_energy[0])
    assert drifts[1] > 1e-12 and 10 < drifts[0] / drifts[1] < 22, drifts


def test_gravity_off_the_pinocchio_way_is_read_at_call_time():
    """``robot.model.gravity.setZero()`` after the formulation was built: its restoring is zero
    from then on and the run keeps the kinetic energy; ``energy`` in Pinocchio's own terms."""
    import vmpin

    r = vmpin.load("falcon_bravo7_no_ee", hydrodynamics=False)
    f = r.formulation("body")
    q0, v0 = start(r)
    assert np.linalg.norm(f.restoring(q0)) > 1e3
    r.model.gravity.setZero()
    assert not np.any(f.restoring(q0)) and f.potential(q0) == 0.0
    tr = simulate(r, f, q0, v0, 0.5, 0.01)
    data = r.model.createData()
    E = np.array([energy(f, r.model, data, q, v) for q, v in zip(tr.q, tr.v)])
    assert np.max(np.abs(E - E[0])) < 1e-6 * E[0]                 # rk4 at 10 ms: measured 3.3e-10
