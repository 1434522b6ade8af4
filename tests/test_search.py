"""The search behind d1 and d2 (issue 10): one search for the M that body, pinocchio,
newton-euler and mixed share, refined by the gradient of sigma_min, inside the joint
limits; checked against an exhaustive reference written here."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from vmpin.checks import check
from vmpin.search.sampling import SearchBox
from vmpin.search.space import SearchSpace

DATA = Path(__file__).parent / "data" / "soundness"
MODELS = Path(__file__).parent / "data" / "models"
#: d1 is an estimate from above of inf sigma_min; on this ROV vmpin's default search lands within
#: 1e-5 of the reference (measured over seeds 0-5); 1e-3 leaves room for other local minima of
#: sigma_min (the two best basins of falcon_bravo7_no_ee differ by 1.6e-4).
D1_ACCURACY = 1e-3


def _joint_box(model: pin.Model) -> tuple[list, np.ndarray, np.ndarray]:
    """(q index, is a (cos, sin) pair) of every joint after the free-flyer, and its angle limits."""
    joints, lo, hi = [], [], []
    for j in range(2, model.njoints):
        jm = model.joints[j]
        circle = jm.nq == 2
        joints.append((jm.idx_q, circle))
        lo.append(-np.pi if circle else model.lowerPositionLimit[jm.idx_q])
        hi.append(np.pi if circle else model.upperPositionLimit[jm.idx_q])
    return joints, np.array(lo), np.array(hi)


def reference_infimum(model: pin.Model, samples: int = 20_000, seed: int = 12345) -> float:
    """An exhaustive reference for inf sigma_min(M) over the joint angles (M does not depend on the
    vehicle pose): uniform samples within the limits, then SciPy's bounded Powell method (Brent
    line searches along conjugate directions: not the code under test, which uses compass steps
    and golden sections) from the 20 best."""
    from scipy.optimize import minimize

    data = model.createData()
    joints, lo, hi = _joint_box(model)

    def sigma_min(theta):
        q = pin.neutral(model)
        for (iq, circle), t in zip(joints, theta):
            q[iq:iq + 2 if circle else iq + 1] = [np.cos(t), np.sin(t)] if circle else [t]
        return np.linalg.eigvalsh(pin.crba(model, data, q))[0]

    rng = np.random.default_rng(seed)
    thetas = lo + (hi - lo) * rng.random((samples, len(joints)))
    values = np.array([sigma_min(t) for t in thetas])
    best = values.min()
    for i in np.argsort(values)[:20]:
        result = minimize(sigma_min, thetas[i], method="Powell", bounds=list(zip(lo, hi)),
                          options={"xtol": 1e-10, "ftol": 1e-14, "maxfev": 20_000})
        best = min(best, float(result.fun))
    return float(best)


@pytest.fixture(scope="module")
def rov():
    return vmpin.load(DATA / "rov_arm4.urdf")


@pytest.fixture(scope="module")
def rov_report(rov):
    return check(rov, samples=vmpin.checks.DEFAULT_SAMPLES, seed=0)


def test_d1_against_an_exhaustive_reference(rov, rov_report):
    ref = reference_infimum(rov.model)
    body = rov_report.formulations["body"].bounded
    assert body.d1 <= ref * (1 + D1_ACCURACY), (body.d1, ref)
    # and it is attained where it says: sigma_min of Pinocchio's M at argmin_q
    s = np.linalg.eigvalsh(pin.crba(rov.model, rov.model.createData(), np.array(body.argmin_q)))
    assert s[0] == pytest.approx(body.d1, rel=1e-9)
    assert "estimate from above" in body.reason and "gradient" in body.found_by["d1"]


def test_one_M_one_search(rov_report):
    """body, pinocchio, newton-euler and mixed: the same d1, d2 and states, from one search."""
    rows = [rov_report.formulations[n].bounded for n in ("body", "pinocchio", "newton-euler", "mixed")]
    assert len({(b.d1, b.d2, tuple(b.argmin_q)) for b in rows}) == 1
    assert [b.shared_with for b in rows] == [None, "body", "body", "body"]
    for b in rows[1:]:
        assert b.pose_dependence["shared_spectrum"]["holds"]
        assert b.pose_dependence["shared_spectrum"]["max_rel_difference"] < 1e-12   # round-off of a congruence
    assert rov_report.formulations["mixed"].bounded.pose_dependence["max_rel_change_M"] > 1e-3   # M does move


@pytest.mark.parametrize("source, hydro", [(DATA / "rov_arm4.urdf", False),
                                           (MODELS / "urdf_mimic_elbow.urdf", False),
                                           ("bluerov2_heavy_arm4", True)], ids=["rov_arm4", "mimic", "fluid"])
def test_gradient_of_sigma_min_against_differences_on_the_manifold(source, hydro):
    """u^T (dM/dq) u from RNEA derivatives (mapped through G with mimic joints; the added mass
    by its own differences) equals central differences of sigma_min and sigma_max of the
    formulation's M along the formulation's own integrate, coordinate by coordinate."""
    r = vmpin.load(source, hydrodynamics=hydro)
    f = r.formulation("body")                       # with mimic joints: MimicReduced, reduced q
    box = SearchBox.for_robot(r)
    space = SearchSpace(f, r, box)
    assert (space.fluid is not None) == hydro and space.nv == f.nv
    q_red, _ = f.random_state(np.random.default_rng(4))
    q = f.to_pinocchio(q_red, np.zeros(f.nv))[0]
    free = np.r_[np.zeros(6, bool), np.ones(f.nv - 6, bool)]
    h = 1e-5
    for column, sign in ((0, 1.0), (-1, -1.0)):
        w, U = np.linalg.eigh(f.inertia(q_red))
        g = space.gradient(q, U[:, column], sign, free)
        assert not g[:6].any()
        for k in range(6, f.nv):
            e = np.zeros(f.nv)
            e[k] = 1.0
            fd = (np.linalg.eigvalsh(f.inertia(f.integrate(q_red, e, h)))[column]
                  - np.linalg.eigvalsh(f.inertia(f.integrate(q_red, e, -h)))[column]) / (2 * h)
            # truncation h^2 ~ 1e-10 of the terms, round-off eps |M| / h ~ 1e-11 |M|
            assert g[k] == pytest.approx(fd, rel=1e-5, abs=1e-8 * abs(w).max()), (k, sign)


def test_searches_stay_inside_the_joint_limits():
    """A revolute limited to [1, 1.3] rad gets its argmin inside; a prismatic rail of [0, 5000] m
    its d2 at the far end (sigma_max grows with the carriage's distance), in every formulation
    that samples configurations."""
    r = vmpin.load(DATA / "limited_joints.urdf")
    report = check(r, samples=40, seed=1)
    hinge = r.model.joints[r.model.getJointId("flap_hinge")].idx_q
    rail = r.model.joints[r.model.getJointId("rail")].idx_q
    for name in ("body", "pinocchio", "mixed", "inertial", "euler-zyx"):
        f, b = r.formulation(name), report.formulations[name].bounded
        assert 1.0 <= f.to_pinocchio(np.array(b.argmin_q), np.zeros(f.nv))[0][hinge] <= 1.3, name
    body = report.formulations["body"].bounded
    assert body.argmax_q[rail] == pytest.approx(5000.0, rel=1e-9)
    # the reference: sigma_max with the carriage at the far end, over the hinge's range
    data = r.model.createData()
    q = pin.neutral(r.model)
    q[rail] = 5000.0
    best = 0.0
    for x in np.linspace(1.0, 1.3, 31):
        q[hinge] = x
        best = max(best, np.linalg.eigvalsh(pin.crba(r.model, data, q))[-1])
    assert body.d2 >= best * (1 - 1e-9)
    for name, fr in report.formulations.items():
        f = r.formulation(name)
        for state in (fr.skew.worst_state, fr.consistency.worst_state, {"q": fr.bounded.argmax_q}):
            q_pin = f.to_pinocchio(np.array(state["q"]), np.zeros(f.nv))[0]
            assert 1.0 <= q_pin[hinge] <= 1.3 and 0.0 <= q_pin[rail] <= 5000.0, name
    assert report.ok


def test_extreme_eigenpairs_by_inverse_iteration():
    """The descents' eigenpairs (the extreme eigenvalue, then inverse iteration): talos's two smallest
    eigenvalues are 2e-6 apart out of a spectrum of width 90, and a repeated one has a whole
    eigenspace. Judged by the residual |M u - lambda u| (round-off: a few eps |M| / gap ~ 1e-12)."""
    from vmpin.search.spectrum import max_eigenpair, min_eigenpair

    r = vmpin.load("talos")
    f = r.formulation("body")
    rng = np.random.default_rng(1)
    Ms = [f.inertia(r.random_state(rng)[0]) for _ in range(10)]
    Ms.append(np.diag([2.0, 2.0, 5.0, 7.0, 7.0]))                    # repeated extremes
    for M in Ms:
        w = np.linalg.eigvalsh(M)
        for pair, lam in ((min_eigenpair, w[0]), (max_eigenpair, w[-1])):
            value, u = pair(M)
            # the compiled route's value is the exact stack route's: a few eps |M| from LAPACK's
            assert abs(value - lam) <= 64 * np.finfo(float).eps * abs(w).max()
            assert np.linalg.norm(u) == pytest.approx(1.0, abs=1e-12)
            assert np.linalg.norm(M @ u - value * u) <= 1e-9 * abs(w).max()


def test_bfgs_update_is_the_textbook_product_form():
    """``descent.bfgs_update`` (O(n^2), expanded) against Nocedal and Wright's eq. 6.17 as written,
    ``(I - rho s y^T) H (I - rho y s^T) + rho s s^T``, on random symmetric positive-definite H with
    ``s^T y > 0``: equal to round-off (1e-12 of |H|: a few dozen products of O(|H|) terms), exactly
    symmetric, and satisfying the secant equation ``H+ y = s``."""
    from vmpin.search.descent import bfgs_update

    rng = np.random.default_rng(7)
    for n in (1, 2, 12, 38):
        A = rng.normal(size=(n, n))
        H = A @ A.T + n * np.eye(n)
        s, y = rng.normal(size=n), rng.normal(size=n)
        if s @ y <= 0:
            y = -y
        rho = 1.0 / (s @ y)
        V = np.eye(n) - rho * np.outer(s, y)
        textbook = V @ H @ V.T + rho * np.outer(s, s)
        got = bfgs_update(H, s, y, rho)
        scale = np.abs(textbook).max()
        assert np.abs(got - textbook).max() <= 1e-12 * scale
        assert np.array_equal(got, got.T)
        np.testing.assert_allclose(got @ y, s, rtol=0, atol=1e-10 * scale * np.abs(y).max())
