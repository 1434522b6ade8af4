"""Extreme singular values of stacks of symmetric matrices (``checks/spectrum.py``, kernel
``kernels/spectrum.py``) against ``numpy.linalg.eigvalsh`` (LAPACK), and the certified route
against the exact one.

Tolerance: both are backward stable, each eigenvalue within ~n eps ||M||_2 of the exact one
(Wilkinson; Householder tridiagonalization and bisection here, LAPACK's divide and conquer
there), so they agree to 50 n eps ||M||_2 absolute (the constant covers both methods'
factors; measured differences are below 4 n eps ||M||).
"""

from __future__ import annotations

import numpy as np
import pytest

from conftest import robot
from vmpin import kernels
from vmpin.bench.robot_set import chain, tree
from vmpin.search import spectrum

EPS = np.finfo(float).eps


def _reference(Ms):
    sigma = np.abs(np.linalg.eigvalsh(Ms))
    return np.stack([sigma.min(axis=1), sigma.max(axis=1)], axis=1)


def _compiled(Ms, certified):
    from vmpin.kernels.spectrum import stack_extremes as compiled

    out = np.empty((len(Ms), 2))
    compiled(np.ascontiguousarray(Ms), certified, out)
    return out


def _tolerance(Ms):
    n = Ms.shape[1]
    return 50 * n * EPS * np.abs(np.linalg.eigvalsh(Ms)).max(axis=1)


def _spd(rng, k, n, cond):
    """Symmetric positive definite matrices with eigenvalues spread log-uniformly over ``cond``."""
    Q = np.linalg.qr(rng.normal(size=(k, n, n)))[0]
    lam = np.exp(rng.uniform(0, np.log(cond), size=(k, n))) * rng.uniform(0.5, 50.0, size=(k, 1))
    return Q @ (lam[:, :, None] * Q.transpose(0, 2, 1))


def stacks():
    rng = np.random.default_rng(0)
    sym = rng.normal(size=(20, 9, 9))
    yield "spd", _spd(rng, 30, 12, 1e3)
    yield "ill-conditioned", _spd(rng, 20, 38, 1e12)
    yield "indefinite", sym + sym.transpose(0, 2, 1)
    yield "negative definite", -_spd(rng, 10, 7, 1e2)
    yield "1x1 and 2x2", _spd(rng, 5, 1, 1.0)
    yield "2x2", _spd(rng, 5, 2, 10.0)
    yield "diagonal with repeats", np.stack([np.diag([3.0, 1.0, 1.0, 3.0, 2.0])] * 3)
    yield "zero", np.zeros((2, 4, 4))
    yield "rank deficient", np.stack([np.outer(x, x) for x in rng.normal(size=(4, 6))])
    for name in ("falcon_bravo7_no_ee", "talos"):
        r = robot(name)
        f = r.formulation("body")
        qs = [f.random_state(np.random.default_rng(s))[0] for s in range(25)]
        yield name, np.array([f.inertia(q) for q in qs])
    e = robot("falcon_bravo7_no_ee").formulation("euler-zyx")   # singular at pitch = pi/2 (cond ~1e16)
    q = e.random_state(np.random.default_rng(1))[0]
    q[4] = np.pi / 2
    yield "euler-zyx singular", np.array([e.inertia(q)])


STACKS = dict(stacks())


@pytest.mark.skipif(not kernels.ENABLED, reason="numba is off: eigvalsh is the only route")
@pytest.mark.parametrize("name", list(STACKS))
def test_compiled_exact_extremes_equal_eigvalsh(name):
    Ms = STACKS[name]
    got = _compiled(Ms, False)
    tol = _tolerance(Ms) + 1e-300
    assert np.all(np.abs(got - _reference(Ms)) <= tol[:, None]), np.abs(got - _reference(Ms)).max(axis=0)


@pytest.mark.parametrize("name", list(STACKS))
def test_certified_extremes_locate_and_value_the_extremes_exactly(name):
    """argmin of sigma_min and argmax of sigma_max, and their values, are the exact route's;
    every other row's numbers bound its own exact values on the side that rules it out."""
    Ms = STACKS[name]
    got = spectrum.stack_extremes(Ms, exact=False)[:, :2]
    # the values at the extremes are the compiled exact route's, bit for bit; LAPACK's to its accuracy
    exact = _compiled(Ms, False) if kernels.ENABLED else _reference(Ms)
    i, j = int(np.argmin(got[:, 0])), int(np.argmax(got[:, 1]))
    assert got[i, 0] == exact[:, 0].min() and got[j, 1] == exact[:, 1].max()
    assert exact[i, 0] == exact[:, 0].min() and exact[j, 1] == exact[:, 1].max()
    assert np.all(got[:, 0] <= exact[:, 0]) and np.all(got[:, 0] >= got[i, 0])
    assert np.all(got[:, 1] >= exact[:, 1]) and np.all(got[:, 1] <= got[j, 1])
    tol = _tolerance(Ms).max() + 1e-300
    lapack = spectrum.stack_extremes(Ms, exact=True)[:, :2]
    assert abs(got[i, 0] - lapack[:, 0].min()) <= tol and abs(got[j, 1] - lapack[:, 1].max()) <= tol


@pytest.mark.skipif(not kernels.ENABLED, reason="numba is off: eigvalsh is the route")
def test_certificates_skip_most_exact_evaluations_and_none_when_adversarial():
    from vmpin.kernels.spectrum import stack_extremes as compiled

    rng = np.random.default_rng(3)
    Ms = _spd(rng, 200, 12, 1e2)
    out = np.empty((200, 2))
    exact_count = compiled(Ms, True, out)
    assert exact_count < 60                      # records of a random order: ~2 ln 200 ~ 11, plus near-ties
    shrinking = np.stack([np.diag(np.linspace(1.0, 2.0, 5)) * 0.9 ** k for k in range(10)])
    assert compiled(shrinking, True, np.empty((10, 2))) == 10   # every sample a new minimum: all exact
    np.testing.assert_allclose(spectrum.stack_extremes(shrinking, exact=False)[:, 0], 0.9 ** np.arange(10),
                               rtol=1e-14)


@pytest.mark.parametrize("name", list(STACKS))
def test_scaled_column_is_the_jacobi_scaled_minimum_without_a_scaled_stack(name):
    """The third column (``kernels/spectrum.scaled_minima``, scaling each M as it goes) against the
    route that forms ``jacobi_scaled``'s stack: the same numbers bit for bit (the same roundings and
    the same certified kernel logic), exact at the smallest, a lower bound of each row's own scaled
    minimum elsewhere; 0 where a diagonal entry is at or below its floor. LAPACK on the scaled
    stack is the independent reference (to its accuracy, 50 n eps: the module docstring)."""
    from vmpin.structure import jacobi_scaled

    Ms = STACKS[name]
    floors = np.full(Ms.shape[1], 1e-3 * np.abs(Ms).max()) if name == "rank deficient" else None
    got = spectrum.stack_extremes(Ms, floors)[:, 2]
    S, zero = jacobi_scaled(Ms, floors)
    regular = ~zero.any(axis=1)
    formed = np.zeros(len(Ms))
    if regular.any():
        formed[regular] = spectrum._scaled_minima(S[regular])
    assert np.array_equal(got, formed)
    lapack = np.where(regular, np.linalg.eigvalsh(S)[:, 0], 0.0)
    tol = 50 * Ms.shape[1] * EPS * np.abs(np.linalg.eigvalsh(S)).max() + 1e-300
    k = int(np.argmin(lapack))
    assert abs(got.min() - lapack[k]) <= tol
    assert np.all(got <= lapack + tol)


def test_non_finite_matrices_give_nan_rows_never_skipped():
    Ms = np.stack([np.eye(4)] * 3)
    Ms[1, 2, 0] = Ms[1, 0, 2] = np.nan
    Ms[2, 3, 3] = np.inf
    for exact in (True, False):
        got = spectrum.stack_extremes(Ms, exact=exact)
        assert np.all(np.isnan(got[1:])) and np.array_equal(got[0], [1.0, 1.0, 1.0])


def test_bad_stacks_are_refused():
    for bad in (np.zeros((3, 3)), np.zeros((2, 3, 4)), np.zeros((2, 0, 0))):
        with pytest.raises(ValueError, match="stack of square matrices"):
            spectrum.stack_extremes(bad)


@pytest.mark.parametrize("formulation", ["body", "pinocchio", "euler-zyx", "mixed", "inertial"])
@pytest.mark.parametrize("name", ["falcon_bravo7_no_ee", "ball_wrist_rov", "planar_floating"])
def test_sample_extremes_and_inertia_stacks_of_the_formulations(name, formulation):
    f = robot(name).formulation(formulation)
    rng = np.random.default_rng(6)
    qs = [f.random_state(rng)[0] for _ in range(12)]
    Ms = np.array([f.inertia(q) for q in qs])
    stacked = f.inertia_stack(qs)
    assert stacked.shape == Ms.shape and np.abs(stacked - Ms).max() <= 1e-14 * np.abs(Ms).max()
    got = spectrum.sample_extremes(f, qs)
    exact = _reference(Ms)
    tol = _tolerance(Ms)
    assert abs(got[:, 0].min() - exact[:, 0].min()) <= tol.max() and abs(got[:, 1].max() - exact[:, 1].max()) <= tol.max()
    assert np.argmin(got[:, 0]) == np.argmin(exact[:, 0]) or abs(exact[np.argmin(got[:, 0]), 0]
                                                                  - exact[:, 0].min()) <= tol.max()


def test_inertia_stacks_of_programmatic_trees_and_bad_rows():
    for r in (chain(30), tree(3)):
        f = r.formulation("mixed")
        qs = [f.random_state(np.random.default_rng(s))[0] for s in range(4)]
        np.testing.assert_array_equal(f.inertia_stack(qs), np.array([f.inertia(q) for q in qs]))
    f = robot("falcon_bravo7_no_ee").formulation("body")
    qs = [f.random_state(np.random.default_rng(s))[0] for s in range(3)]
    qs[1] = qs[1].copy()
    qs[1][5] = np.nan
    import vmpin

    with pytest.raises(vmpin.InvalidState, match=r"q\[5\] is nan"):
        f.inertia_stack(qs)


def test_sample_extremes_give_nan_for_a_non_finite_inertia_never_skip_it():
    class Broken:
        nv = 3

        def inertia(self, q):
            return np.full((3, 3), np.nan) if q[0] > 0 else np.eye(3)

    got = spectrum.sample_extremes(Broken(), [np.array([-1.0]), np.array([1.0]), np.array([-2.0])])
    assert np.all(np.isnan(got[1])) and np.array_equal(got[[0, 2]], np.ones((2, 2)))
