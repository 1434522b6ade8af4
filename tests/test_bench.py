"""The timing harness, ``vmpin bench``, the README table, and the fast paths the benchmarks time.

No test here asserts a wall-clock time: the harness is run with tiny repeats and
checked for its schema; the fast routes of links.py / body.py / velocity_change.py /
state.py are checked against the straightforward per-link route (``compute_reference``,
the paper's P_i / W_i sums), to round-off (1e-12 relative: the sums are a few dozen
6x6 products, round-off ~1e-15).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import rel, robot
from vmpin import bench, kernels
from vmpin.bench import peers as bench_peers
from vmpin.cli import main
from vmpin.formulations.links import LinkKinematics
from vmpin.state import StateSpace
from vmpin.formulations.velocity_change import congruence
from vmpin.kernels import link_sums as link_kernels, velocity_change as velocity_kernels
from vmpin.spatial import force_cross, hat, momentum_skew, motion_cross

ROOT = Path(__file__).resolve().parent.parent
FAST_ROBOTS = ["falcon_bravo7_no_ee", "talos", "ball_wrist_rov", "planar_floating", "space_robot_arm7"]
ROW_KEYS = {"formulation", "quantity", "median_us", "p10_us", "p90_us", "ratio_to_pinocchio"}


# --- harness and schema -----------------------------------------------------------------------
@pytest.fixture(scope="module")
def doc():
    return bench.run(["aerial_arm3"], repeat=1, states=2, seed=3)


def test_harness_produces_the_schema(doc):
    assert {"cpu", "cores", "python", "pin", "numpy", "vmpin_commit"} <= set(doc["machine"])
    (model,) = doc["models"]
    assert model["name"] == "aerial_arm3" and model["nv"] == robot("aerial_arm3").nv
    rows = {(r["formulation"], r["quantity"]): r for r in model["results"]}
    for r in model["results"]:
        assert ROW_KEYS <= set(r)
        if r["status"] == "ok":
            assert 0 < r["p10_us"] <= r["median_us"] <= r["p90_us"]
            assert r["ratio_to_pinocchio"] > 0
    for name in robot("aerial_arm3").formulations():
        for quantity in bench.QUANTITIES:
            assert rows[(name, quantity)]["status"] == "ok", (name, quantity)
    assert all(rows[("pin", q)]["ratio_to_pinocchio"] == 1.0 for q in ("inertia", "coriolis", "both"))
    json.dumps(doc)                                   # serializable as is


def test_every_peer_has_a_row_even_when_missing(doc, monkeypatch):
    rows = {(r["formulation"], r["quantity"]) for r in doc["models"][0]["results"]}
    assert {(p, q) for p in bench_peers.PEERS for q in ("inertia", "coriolis")} <= rows
    monkeypatch.setattr(bench_peers, "available", lambda peer: False)
    r = robot("aerial_arm3")
    out = bench_peers.bench_peers(r, bench.pinocchio_states(r, 2, 0), 1, {"crba": 1.0, "coriolis": 1.0})
    assert {row.status for row in out} == {"missing"}
    assert all("pip install" in row.note and row.median_us is None for row in out)


def test_summaries_and_exponent_fit():
    med, p10, p90 = bench.summarize(np.arange(1, 102) * 1e3)
    assert (p10, med, p90) == (11.0, 51.0, 91.0)
    nv = np.array([6, 12, 24, 48])
    b, a = bench.fit_exponent(nv, 3.0 * nv ** 1.7)
    assert b == pytest.approx(1.7) and a == pytest.approx(3.0)


def test_targets_and_noise_flags():
    m = bench.ModelBench("talos", 38, [bench.Result("body", "both", 10.0, 9.0, 30.0, 5.0),
                                       bench.Result("euler-zyx", "both", 10.0, 9.0, 11.0, 4.0),
                                       bench.Result("body", "bounded", 10.0, 9.0, 11.0, 2.0)])
    verdicts = {t["target"]: t["met"] for t in bench.evaluate_targets([m])}
    assert verdicts == {"body both <= 4x pinocchio": False, "euler-zyx both <= 5x pinocchio": True,
                        "body bounded <= 3x pinocchio": True}
    assert bench.noisy([m]) == ["talos body both (p90/p10 = 3.3)"]


# --- CLI --------------------------------------------------------------------------------------
def test_cli_bad_model_is_exit_2_with_one_line(capsys):
    assert main(["bench", "no_such_robot_anywhere"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("vmpin bench: error:")


def test_cli_bad_option_is_exit_2(capsys):
    assert main(["bench", "aerial_arm3", "--repeat", "0"]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


def test_cli_json_run_exits_0(capsys, tmp_path):
    png = tmp_path / "b.png"
    code = main(["bench", "aerial_arm3", "planar_floating", "--repeat", "1", "--states", "2", "--no-peers",
                 "--no-targets", "--json", "--plot", str(png)])
    assert code == 0
    out = json.loads(capsys.readouterr().out)
    assert [m["name"] for m in out["models"]] == ["aerial_arm3", "planar_floating"]
    assert "exponent" in out["scaling"] and png.stat().st_size > 1000


# --- the committed results and the README table ----------------------------------------------------
def test_committed_results_have_the_schema():
    doc = json.loads((ROOT / "benchmarks" / "results" / "bench.json").read_text())
    assert len(doc["models"]) >= 6
    nvs = sorted(m["nv"] for m in doc["models"])
    assert nvs[0] <= 8 and nvs[-1] >= 38
    assert "exponent" in doc["scaling"]
    assert all(ROW_KEYS <= set(r) for m in doc["models"] for r in m["results"])


def test_readme_table_is_not_stale():
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "make_table.py"), "--check"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr


# --- fast paths equal the straightforward ones ------------------------------------------------------
@pytest.fixture(params=FAST_ROBOTS)
def fast_robot(request):
    return robot(request.param)


def _states(f, n=2, seed=11):
    rng = np.random.default_rng(seed)
    return [f.random_state(rng) for _ in range(n)]


def test_body_and_newton_euler_C_and_Mdot_equal_the_per_link_sums(fast_robot):
    """World-frame composite sums (links.link_sum) == eq. (7) and Mdot from P_i, Pdot_i, W_i."""
    for name in ("body", "newton-euler"):
        f = fast_robot.formulation(name)
        for q, v in _states(f):
            s = f.kinematics.compute_reference(q, v)
            assert rel(f.coriolis(q, v), f._coriolis(s)) <= 1e-12
            A = np.einsum("nai,naj->ij", s.P, f.link_inertias @ s.Pdot)
            assert rel(f.inertia_dot(q, v), A + A.T) <= 1e-12


def test_velocity_changes_equal_the_congruence_of_the_reference(fast_robot):
    """C' from J' = J T equals T^T (C T + M Tdot) built from the reference body C (docs/conventions.md)."""
    for name in ("euler-zyx", "mixed", "inertial"):
        f = fast_robot.formulation(name)
        for q, v in _states(f):
            q_pin, v_pin = f.to_pinocchio(q, v)
            T, Td = f.velocity_transform(q), f.velocity_transform_dot(q, v)
            C = f.body._coriolis(f.body.kinematics.compute_reference(q_pin, v_pin))
            M = pin.crba(f.model, f.model.createData(), q_pin)
            assert rel(f.coriolis(q, v), T.T @ (C @ T + M @ Td)) <= 1e-12
            s = f.body.kinematics.compute_reference(q_pin, v_pin)
            A = np.einsum("nai,naj->ij", s.P, f.body.link_inertias @ s.Pdot)
            Md = T.T @ (A + A.T) @ T + Td.T @ M @ T + T.T @ M @ Td
            assert rel(f.inertia_dot(q, v), Md) <= 1e-12
            assert rel(f.inertia(q), congruence(M, T[:6, :6])) <= 1e-14


def test_repeated_calls_on_other_states_do_not_reuse_stale_results(fast_robot):
    """The per-state caches (links.world, StateSpace.check_q, VelocityChange._prepare) key on bytes."""
    for name in ("body", "euler-zyx"):
        f = fast_robot.formulation(name)
        (q1, v1), (q2, v2) = _states(f, seed=5)
        C1, C2 = f.coriolis(q1, v1), f.coriolis(q2, v2)
        C21 = f.coriolis(q2, v1)
        q1b = q1.copy()
        assert np.array_equal(f.coriolis(q1b, v1), C1)
        q1b[:] = q2                                     # same array object, new content
        assert np.array_equal(f.coriolis(q1b, v1), C21) and not np.array_equal(C21, C1)
        assert np.array_equal(f.coriolis(q2, v2), C2)
        assert np.array_equal(f.coriolis(q1, 2 * v1), 2 * C1)   # C is linear in v, exactly in floats


def test_fast_check_q_equals_the_group_by_group_check(fast_robot):
    space = fast_robot.state_space
    rng = np.random.default_rng(0)
    for _ in range(3):
        q = space.random_configuration(rng)
        q[3:7] *= 1 + 1e-8                               # within tolerance: renormalized
        fast = space.check_q(q)
        assert np.abs(fast - space._check_q_slow(q, "q")).max() <= 1e-15
        fast[0] = 99.0                                   # callers own their copy
        assert space.check_q(q)[0] == q[0]


def test_spatial_maps_equal_the_explicit_matrices():
    rng = np.random.default_rng(1)
    x, nu = rng.normal(size=(4, 3)), rng.normal(size=(4, 6))
    for k in range(4):
        np.testing.assert_array_equal(hat(x[k]), pin.skew(x[k]))
        m = pin.Motion(nu[k])
        np.testing.assert_allclose(motion_cross(nu[k]), _motion(m), rtol=0, atol=1e-15)
        np.testing.assert_allclose(force_cross(nu[k]), -_motion(m).T, rtol=0, atol=1e-15)
        W = momentum_skew(nu[k])
        np.testing.assert_allclose(-W @ nu[(k + 1) % 4], pin.Motion(nu[(k + 1) % 4]).cross(pin.Force(nu[k])).vector,
                                   rtol=1e-14, atol=1e-14)
    np.testing.assert_array_equal(motion_cross(nu), np.array([motion_cross(n) for n in nu]))


def _motion(m: pin.Motion) -> np.ndarray:
    """(nu x) from Pinocchio: columns m.cross(e_j)."""
    return np.array([m.cross(pin.Motion(e)).vector for e in np.eye(6)]).T


def test_coriolis_identities_relating_pinocchio_and_the_paper(fast_robot):
    """Measured, not trusted (issue 4's brief suggests them):

    C_pin = (C_body + C_opt1)/2 with option 1 in the *world* frame, i.e.
    ``sum P^T (I Pdot + I (nu x) P + (nu x*) I P)`` in body terms; hence
    ``C_body - C_pin = 1/2 sum P^T D P`` with the skew ``D = -W(I nu) - (nu x*) I - I (nu x)``.
    The body-frame Newton-Euler C (vmpin's counter-example) does *not* average with C_body to C_pin,
    and without the ``- I (nu x)`` term the correction is wrong.
    """
    b, p, ne = (fast_robot.formulation(n) for n in ("body", "pinocchio", "newton-euler"))
    for q, v in _states(b, seed=2):
        s = b.kinematics.compute_reference(q, v)
        I, nu = b.link_inertias, s.twist
        opt1 = np.einsum("nai,naj->ij", s.P, I @ s.Pdot + (I @ motion_cross(nu) + force_cross(nu) @ I) @ s.P)
        Cb, Cp = b._coriolis(s), p.coriolis(q, v)
        assert rel((Cb + opt1) / 2, Cp) <= 1e-9
        D = -momentum_skew(np.einsum("nab,nb->na", I, nu)) - force_cross(nu) @ I - I @ motion_cross(nu)
        assert np.abs(D + D.transpose(0, 2, 1)).max() <= 1e-12 * np.abs(D).max()
        assert rel(Cp + 0.5 * np.einsum("nai,nab,nbj->ij", s.P, D, s.P), Cb) <= 1e-9
        if np.abs(Cb - ne.coriolis(q, v)).max() > 1e-6 * np.abs(Cb).max():
            assert rel((Cb + ne.coriolis(q, v)) / 2, Cp) > 1e-3


# --- compiled kernels (numba, optional) against the numpy route ------------------------------------
needs_numba = pytest.mark.skipif(not kernels.ENABLED, reason="numba not installed: the numpy route is in use")


@needs_numba
def test_compiled_link_sums_equal_the_numpy_route(fast_robot):
    fast = LinkKinematics(fast_robot.model)
    slow = LinkKinematics(fast_robot.model)
    slow._compiled = None
    mixed = fast_robot.formulation("mixed")
    for q, v in _states(fast_robot.formulation("body")):
        Tb = mixed.base_transform(q)
        Td = mixed.base_transform_dot(q, mixed.from_pinocchio(q, v)[1])
        for kind in (link_kernels.BODY, link_kernels.NEWTON_EULER, link_kernels.MDOT_HALF):
            assert rel(fast.sums(q, v, kind), slow.sums(q, v, kind)) <= 1e-12
            assert rel(fast.sums(q, v, kind, Tb, Td), slow.sums(q, v, kind, Tb, Td)) <= 1e-12


@needs_numba
def test_compiled_state_and_base_kernels_equal_the_python_ones(fast_robot):
    space = StateSpace(fast_robot.model)
    plain = StateSpace(fast_robot.model)
    plain._normalize = None
    f = fast_robot.formulation("euler-zyx")
    rng = np.random.default_rng(4)
    for _ in range(3):
        q_pin = space.random_configuration(rng)
        q_pin[3:7] *= 1 + 1e-9
        assert np.abs(space.check_q(q_pin) - plain.check_q(q_pin)).max() <= 1e-15
        q, v = f.random_state(rng)
        np.testing.assert_allclose(f._base_transform(q), f.base_transform(q), rtol=0, atol=1e-15)
        np.testing.assert_allclose(f._base_transform_dot(q, v), f.base_transform_dot(q, v), rtol=0,
                                   atol=1e-14 * (1 + np.abs(v).max()))
        np.testing.assert_allclose(f._checked(q)[1], f.pinocchio_configuration(q), rtol=0, atol=1e-15)
        M = pin.crba(f.model, f.model.createData(), f.pinocchio_configuration(q))
        Tb = f.base_transform(q)
        expected = congruence(M.copy(), Tb)
        np.testing.assert_allclose(velocity_kernels.congruence_symmetric(M, Tb), 0.5 * (expected + expected.T),
                                   rtol=1e-14, atol=1e-14 * np.abs(M).max())
        # Six products summed in another order (numpy may call BLAS, whose kernel depends on the CPU):
        # a few ulps of the largest term, |Tb| |v|.
        np.testing.assert_allclose(velocity_kernels.body_velocity(Tb, v), np.r_[Tb @ v[:6], v[6:]], rtol=0,
                                   atol=1e-14 * (1 + np.abs(v).max()))

    bad, v = f.random_state(rng)
    bad[0] = np.nan
    with pytest.raises(vmpin.InvalidState):
        f.inertia(bad)
    q, v = f.random_state(rng)
    v_bad = v.copy()
    v_bad[-1] = np.inf
    with pytest.raises(vmpin.InvalidState, match="must be finite"):
        f.coriolis(q, v_bad)
    if fast_robot.state_space._circles:                # a (cos, sin) pair of norm 2 is refused, by name
        name, i = fast_robot.state_space._circles[0]
        q2 = q.copy()
        q2[i - 1:i + 1] *= 2.0                         # euler-zyx q has one entry less than Pinocchio's
        with pytest.raises(vmpin.InvalidState, match=name):
            f.inertia(q2)
