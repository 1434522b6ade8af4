"""Consistency and Property 2 cannot be fooled (issue 10): residuals judged per equation, so a
1e5 kg vehicle does not hide its 0.1 kg arm; NaN or inf is a failure with its state; a plain
object with exactly the published protocol is checked like a built-in one."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from vmpin.checks import check
from vmpin.checks.protocol import PROTOCOL

DATA = Path(__file__).parent / "data" / "soundness"
SAMPLES = 40


@pytest.fixture(scope="module")
def heavy():
    return vmpin.load(DATA / "heavy_rov_light_arm.urdf")


class Plain:
    """A formulation with exactly the published protocol (no integrate, no velocity_transform):
    Pinocchio's coordinates, Pinocchio's M and C, each changed by ``edit``."""

    def __init__(self, robot: vmpin.Robot, name: str, edit_M=None, edit_C=None) -> None:
        self._robot, self._data = robot, robot.model.createData()
        self.name, self.nq, self.nv = name, robot.nq, robot.nv
        self._edit_M, self._edit_C = edit_M or (lambda q, M: M), edit_C or (lambda q, v, C: C)

    def inertia(self, q):
        return self._edit_M(q, pin.crba(self._robot.model, self._data, q).copy())

    def coriolis(self, q, v):
        return self._edit_C(q, v, pin.computeCoriolisMatrix(self._robot.model, self._data, q, v).copy())

    def inertia_dot(self, q, v):
        raise NotImplementedError

    def bias(self, q, v):
        return self.coriolis(q, v) @ v

    def random_state(self, rng):
        return self._robot.random_state(rng)

    def to_pinocchio(self, q, v):
        return q, v

    def from_pinocchio(self, q, v):
        return q, v


def old_global_error(r: vmpin.Robot, f, samples: int = 20) -> float:
    """The residual as it was judged before issue 10, written out here: one norm over all
    equations, |M a + C v - tau| / |tau|. It shows that the faults below hide from it."""
    model = r.model.copy()
    model.gravity.setZero()
    data = model.createData()
    rng, worst = np.random.default_rng(0), 0.0
    for _ in range(samples):
        q, v = r.random_state(rng)
        a = rng.normal(size=r.nv)
        tau = pin.rnea(model, data, q, v, a)
        worst = max(worst, np.linalg.norm(f.inertia(q) @ a + f.coriolis(q, v) @ v - tau) / np.linalg.norm(tau))
    return worst


def test_exactly_the_published_protocol_is_enough(heavy):
    plain = Plain(heavy, "plain")
    assert not hasattr(plain, "integrate") and not hasattr(plain, "velocity_transform")
    assert all(hasattr(plain, attr) for attr in PROTOCOL)
    res = check(heavy, [plain], samples=SAMPLES).formulations["plain"]
    assert res.consistency.holds and res.skew.holds and res.bounded.holds and res.ok
    assert res.consistency.max_rel_error < 1e-6                 # Tdot v by differences: T = I, Tdot = 0


def test_the_arm_rows_count_on_a_heavy_vehicle(heavy):
    arm = slice(6, heavy.nv)

    def zero_arm_coriolis(q, v, C):
        C[arm, :] = 0.0
        return C

    def double_arm_inertia(q, M):
        M[arm, arm] *= 2.0
        return M

    for name, f in (("zero-arm-C", Plain(heavy, "zero-arm-C", edit_C=zero_arm_coriolis)),
                    ("double-arm-M", Plain(heavy, "double-arm-M", edit_M=double_arm_inertia))):
        assert old_global_error(heavy, f) < 1e-6, name       # the old judgement was fooled ...
        res = check(heavy, [f], samples=SAMPLES).formulations[name]
        assert not res.consistency.holds and res.consistency.max_rel_error > 1e-2, name   # ... this one is not
        assert res.consistency.worst_equation >= 6, name           # and it names an arm equation
        assert not res.skew.holds and res.skew.max_rel_residual > 1e-2, name
        assert not res.ok


def test_built_ins_hold_per_equation_on_the_heavy_vehicle(heavy):
    report = check(heavy, samples=SAMPLES)
    for name, fr in report.formulations.items():
        assert fr.consistency.holds and fr.consistency.max_rel_error < 1e-9, name
    assert report.ok


def test_nan_in_C_is_a_failure_with_its_state(heavy):
    def nan_sometimes(q, v, C):
        if q[7] > 0:                                   # a quaternion component: about half of the states
            C[7, 8] = np.nan
        return C

    res = check(heavy, [Plain(heavy, "nan-C", edit_C=nan_sometimes)], samples=SAMPLES).formulations["nan-C"]
    for result in (res.consistency, res.skew):
        assert not result.holds and "NaN or inf" in result.failure["reason"]
        assert result.worst_state["q"][7] > 0                      # the state that produced it
    assert not res.ok


def test_inf_in_M_is_a_failure_with_its_state(heavy):
    res = check(heavy, [Plain(heavy, "inf-M", edit_M=lambda q, M: M + np.inf)], samples=5).formulations["inf-M"]
    assert not res.bounded.holds and res.bounded.argument == "failure" and len(res.bounded.argmin_q) == heavy.nq
    assert not res.consistency.holds and not res.skew.holds


def test_user_formulation_nan_is_reported_not_raised(heavy):
    data = heavy.model.createData()
    user = vmpin.UserFormulation(heavy, name="user-nan", inertia=lambda q: pin.crba(heavy.model, data, q),
                                 coriolis=lambda q, v: np.full((heavy.nv, heavy.nv), np.nan))
    res = check(heavy, [user], samples=5).formulations["user-nan"]
    assert not res.consistency.holds and "coriolis returned NaN or inf" in res.consistency.failure["reason"]
    assert not res.skew.holds and res.bounded.holds                 # M itself is fine


class Edited:
    """A built-in formulation (all of its protocol) with its M and C changed by ``edit_M``, ``edit_C``."""

    def __init__(self, f, name: str, edit_M=None, edit_C=None) -> None:
        self._f, self.name = f, name
        self._edit_M, self._edit_C = edit_M or (lambda q, M: M), edit_C or (lambda q, v, C: C)

    def __getattr__(self, attr):
        return getattr(self._f, attr)

    def inertia(self, q):
        return self._edit_M(q, self._f.inertia(q).copy())

    def coriolis(self, q, v):
        return self._edit_C(q, v, self._f.coriolis(q, v).copy())

    def bias(self, q, v):
        return self.coriolis(q, v) @ v


def test_round_off_on_a_massless_diagonal_is_not_a_failure_and_a_real_fault_still_is():
    """mass_on_axis: joint j2 moves a link with no inertia about its axis, so M[7, 7] = 0 exactly in
    Pinocchio's local-frame CRBA; sums in another frame leave ~eps times the link's inertia there,
    of either sign (the compiled link sums: ~1e-19). Added here by hand to the body formulation,
    with the sign that divides by its square root, it must not fail Property 2
    (``checks/skew.py``: the diagonal floors); a C wrong by 1 % of the coupled row's largest entry
    in that DoF's column still does."""
    with pytest.warns(vmpin.SingularInertiaWarning):
        r = vmpin.load(Path(__file__).parent / "data" / "bad" / "mass_on_axis.urdf")

    def round_off(q, M):
        M[7, 7] = abs(M[7, 7]) + 1e-19
        return M

    def fault(q, v, C):
        C[6, 7] += 1e-2 * np.abs(C[6]).max()
        return C

    body = r.formulation("body")
    rounded = check(r, [Edited(body, "round-off", edit_M=round_off)], samples=SAMPLES).formulations["round-off"]
    assert rounded.skew.holds, rounded.skew.max_rel_residual
    faulty = check(r, [Edited(body, "fault", edit_C=fault)], samples=SAMPLES).formulations["fault"]
    assert not faulty.skew.holds and faulty.skew.max_rel_residual > 1e-3
