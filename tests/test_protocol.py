"""What the checks derive from the published protocol (issue 10): integrate and
velocity_transform from to_pinocchio/from_pinocchio, and the unbounded coordinates of a
user's formulation from the model, as for the built-in ones."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import robot
from vmpin.checks import check
from vmpin.checks.protocol import Derived, adapt

DATA = Path(__file__).parent / "data" / "soundness"
SAMPLES = 16


class Wrapped:
    """A built-in formulation behind exactly the published protocol (nothing else)."""

    def __init__(self, f) -> None:
        self._f = f
        self.name, self.nq, self.nv = f"plain-{f.name}", f.nq, f.nv
        for attr in ("inertia", "coriolis", "inertia_dot", "bias", "random_state", "to_pinocchio", "from_pinocchio"):
            setattr(self, attr, getattr(f, attr))


def test_derived_maps_equal_the_built_in_ones():
    r = robot("falcon_bravo7_no_ee")
    for name in ("euler-zyx", "inertial", "body"):
        f = r.formulation(name)
        d = adapt(Wrapped(f), r)
        assert isinstance(d, Derived)
        rng = np.random.default_rng(2)
        for _ in range(5):
            q, v = f.random_state(rng)
            assert np.abs(d.velocity_transform(q) - f.velocity_transform(q)).max() <= 1e-12
            # along the motion: the same configuration to first order in dt (pin.integrate of T v)
            for dt in (1e-3, 1e-4):
                a = f.to_pinocchio(d.integrate(q, v, dt), np.zeros(f.nv))[0]
                b = f.to_pinocchio(f.integrate(q, v, dt), np.zeros(f.nv))[0]
                assert np.linalg.norm(pin.difference(r.model, a, b)) <= 10 * dt ** 2 * max(1.0, np.abs(v).max()) ** 2


def test_a_plain_euler_zyx_gets_the_built_in_verdicts():
    r = robot("falcon_bravo7_no_ee")
    res = check(r, [Wrapped(r.formulation("euler-zyx"))], samples=SAMPLES).formulations["plain-euler-zyx"]
    assert res.consistency.holds and res.skew.holds
    assert not res.bounded.holds and res.bounded.d1_scaled < 1e-10          # found pitch = +-pi/2 by search
    f = r.formulation("euler-zyx")
    assert abs(abs(res.bounded.argmin_q[4]) - np.pi / 2) < 1e-4 and f.nq == len(res.bounded.argmin_q)


def test_wrapping_the_inertial_M_as_a_user_formulation_is_not_bounded():
    r = robot("falcon_bravo7_no_ee")
    inertial = r.formulation("inertial")
    user = vmpin.UserFormulation(r, name="user-inertial", inertia=inertial.inertia, coriolis=inertial.coriolis,
                                 to_pinocchio=inertial.to_pinocchio, from_pinocchio=inertial.from_pinocchio,
                                 nq=inertial.nq, nv=inertial.nv)
    assert sorted(user.unbounded_coordinates()) == [0, 1, 2]            # inferred, not "none"
    res = check(r, [user], samples=SAMPLES, refine=False).formulations["user-inertial"]
    assert res.consistency.holds and res.skew.holds
    assert not res.bounded.holds and res.bounded.argument == "unbounded"
    assert all(g["sigma_max_exponent"] == pytest.approx(2.0, abs=0.05) for g in res.bounded.growth.values())


def test_user_unbounded_coordinates_include_limitless_prismatic_joints():
    r = vmpin.load(DATA / "heavy_rov_slider.urdf")
    data = r.model.createData()
    user = vmpin.UserFormulation(r, name="user-slider", inertia=lambda q: pin.crba(r.model, data, q),
                                 coriolis=lambda q, v: pin.computeCoriolisMatrix(r.model, data, q, v).copy())
    slide = r.model.joints[r.model.getJointId("slide")].idx_v
    assert sorted(user.unbounded_coordinates()) == [0, 1, 2, slide]
    res = check(r, [user], samples=SAMPLES, refine=False).formulations["user-slider"]
    assert not res.bounded.holds and res.consistency.holds and res.skew.holds
    # the same with a map of its own: Euler angles for the vehicle
    euler = r.formulation("euler-zyx")
    mapped = vmpin.UserFormulation(r, name="user-euler", nq=euler.nq, inertia=euler.inertia,
                                   coriolis=euler.coriolis, to_pinocchio=euler.to_pinocchio,
                                   from_pinocchio=euler.from_pinocchio)
    assert sorted(mapped.unbounded_coordinates()) == [0, 1, 2, slide]


def test_explicit_unbounded_still_wins():
    r = robot("borinot")
    data = r.model.createData()
    user = vmpin.UserFormulation(r, inertia=lambda q: pin.crba(r.model, data, q),
                                 coriolis=lambda q, v: pin.computeCoriolisMatrix(r.model, data, q, v).copy(),
                                 unbounded=[0, 1])
    assert user.unbounded == (0, 1)


def test_a_plain_object_missing_part_of_the_protocol_is_refused_by_name():
    r = robot("borinot")
    w = Wrapped(r.formulation("body"))
    del w.from_pinocchio
    with pytest.raises(vmpin.InvalidFormulation, match="lacks from_pinocchio"):
        check(r, [w], samples=2)


class ArraysOnly(Wrapped):
    """The published protocol as the README describes it: ``from_pinocchio(q, v)`` takes arrays
    and uses v (a None would fail in ``np.asarray(v, float)`` with a TypeError)."""

    def __init__(self, f) -> None:
        super().__init__(f)
        self.calls_with_none = 0

        def from_pinocchio(q, v):
            if v is None:
                self.calls_with_none += 1
            v = np.asarray(v, dtype=float)
            assert v.shape == (len(v),)
            return f.from_pinocchio(q, v)

        self.from_pinocchio = from_pinocchio


def test_a_users_from_pinocchio_never_gets_none():
    """The checks' derived integrate, the pose-dependence test and the sampling ask for q only:
    the user's method still gets an array v (zeros), and the verdicts equal the built-in ones."""
    r = robot("falcon_bravo7_no_ee")
    plain = ArraysOnly(r.formulation("euler-zyx"))
    report = check(r, formulations=[plain], samples=SAMPLES, seed=3)
    assert plain.calls_with_none == 0
    built_in = check(r, formulations=["euler-zyx"], samples=SAMPLES, seed=3)
    mine, theirs = report.formulations[plain.name], built_in.formulations["euler-zyx"]
    assert mine.skew.holds == theirs.skew.holds and mine.bounded.holds == theirs.bounded.holds
    user = vmpin.UserFormulation(r, name="user-zyx", nq=plain.nq, nv=plain.nv, inertia=plain.inertia,
                                 coriolis=plain.coriolis, to_pinocchio=plain.to_pinocchio,
                                 from_pinocchio=plain.from_pinocchio)
    q, v = plain.random_state(np.random.default_rng(0))
    user.integrate(q, v, 1e-3)
    user.random_state(np.random.default_rng(1))
    assert plain.calls_with_none == 0
