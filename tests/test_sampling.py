"""The states the checks sample (issue 10): stratified so that a narrow fault is found for every
seed, physical so that metres and millimetres sample the same states."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from vmpin.checks import DEFAULT_SAMPLES, check
from vmpin.search.sampling import SearchBox, latin_hypercube, sample_states

DATA = Path(__file__).parent / "data" / "soundness"


@pytest.mark.parametrize("n", [7, 100, DEFAULT_SAMPLES])
def test_every_stratum_of_every_coordinate_holds_a_sample(n):
    for seed in range(20):
        u = latin_hypercube(np.random.default_rng(seed), n, 5)
        assert u.shape == (n, 5) and np.all((0 <= u) & (u < 1))
        for k in range(5):
            assert sorted(np.floor(u[:, k] * n).astype(int)) == list(range(n))


def test_configurations_are_stratified_inside_the_limits():
    r = vmpin.load(DATA / "limited_joints.urdf")
    box = SearchBox.of(r.model)
    qs = box.configurations(latin_hypercube(np.random.default_rng(0), 50, r.nv))
    hinge = r.model.joints[r.model.getJointId("flap_hinge")].idx_q
    rail = r.model.joints[r.model.getJointId("rail")].idx_q
    hinge_values = np.array([q[hinge] for q in qs])
    assert np.all((1.0 <= hinge_values) & (hinge_values <= 1.3))
    assert sorted(np.floor((hinge_values - 1.0) / 0.3 * 50).astype(int)) == list(range(50))
    rail_values = np.array([q[rail] for q in qs])
    assert rail_values.min() < 100 and rail_values.max() > 4900           # the whole rail is covered
    for q in qs:                                                          # and every quaternion is a unit one
        assert np.linalg.norm(q[3:7]) == pytest.approx(1.0, abs=1e-12)


def narrow_fault(r: vmpin.Robot, centre: float = 1.0, half_width: float = 0.05) -> vmpin.UserFormulation:
    """Pinocchio's M and C, with C 50 % too large only while wrist_roll is within 0.05 rad of 1.0
    (1.6 % of its turn)."""
    model, data = r.model, r.model.createData()
    iq = model.joints[model.getJointId("wrist_roll")].idx_q

    def coriolis(q, v):
        C = pin.computeCoriolisMatrix(model, data, q, v).copy()
        angle = np.arctan2(q[iq + 1], q[iq])
        return 1.5 * C if abs(angle - centre) < half_width else C

    return vmpin.UserFormulation(r, name="narrow-fault", inertia=lambda q: pin.crba(model, data, q).copy(),
                                 coriolis=coriolis)


def test_a_fault_within_0_05_rad_of_one_angle_is_found_for_every_seed():
    r = vmpin.load(DATA / "rov_arm4.urdf")
    user = narrow_fault(r)
    for seed in range(10):
        res = check(r, [user], seed=seed, refine=False).formulations["narrow-fault"]
        assert not res.consistency.holds and not res.skew.holds, seed
        assert res.consistency.coverage["states"] == DEFAULT_SAMPLES
        assert res.consistency.coverage["widest_gap_rad"] < 0.1                 # the fault's window
    # and without the fault the same formulation holds
    clean = narrow_fault(r, half_width=0.0)
    assert check(r, [clean], seed=0, refine=False).formulations["narrow-fault"].ok


def test_metres_and_millimetres_sample_the_same_physical_states():
    si, mm = vmpin.load(DATA / "rov_arm4.urdf"), vmpin.load(DATA / "rov_arm4_mm.urdf")
    U = np.r_[np.full(3, 1000.0), np.ones(si.nv - 3)]     # velocity units: mm/s for the vehicle's translation
    for name in ("body", "euler-zyx"):
        a, b = si.formulation(name), mm.formulation(name)
        sa = sample_states(a, si, SearchBox.of(si.model), 30, np.random.default_rng(5))
        sb = sample_states(b, mm, SearchBox.of(mm.model), 30, np.random.default_rng(5))
        for (qa, va), (qb, vb), aa, ab in zip(sa[0], sb[0], sa[1], sb[1]):
            assert qb[:3] == pytest.approx(1000 * qa[:3], rel=1e-12)
            assert qb[3:] == pytest.approx(qa[3:], abs=1e-12)
            for x, y in ((va, vb), (aa, ab)):
                ratio = y / (U * x)                   # one global factor: the same direction in state space
                assert np.ptp(ratio) <= 1e-9 * np.abs(ratio).max()
