"""The trajectory object and its JSON, and what ``vmpin.simulate`` refuses (one-line errors)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import vmpin
from conftest import robot
from vmpin.errors import InvalidState, VmpinError
from vmpin.simulation import Trajectory, simulate


@pytest.fixture(scope="module")
def euler_run() -> Trajectory:
    r = robot("falcon_bravo7_no_ee")
    f = r.formulation("euler-zyx")
    q, v = f.from_pinocchio(*r.random_state(3))
    return simulate(r, f, q, v, 0.05, 0.01)


def test_json_object_has_the_documented_keys(euler_run, tmp_path):
    path = tmp_path / "run.json"
    euler_run.save(path)
    doc = json.loads(path.read_text())
    r = robot("falcon_bravo7_no_ee")
    n = len(euler_run)
    assert n == 6 and doc["t"] == pytest.approx(np.arange(n) * 0.01, abs=1e-15)
    assert doc["formulation"] == "euler-zyx" and doc["model"] == "falcon_bravo7_no_ee"
    assert np.shape(doc["q"]) == (n, r.nq) and np.shape(doc["v"]) == (n, r.nv)          # Pinocchio's
    assert np.shape(doc["q_formulation"]) == (n, r.nq - 1) and np.shape(doc["v_formulation"]) == (n, r.nv)
    assert doc["controller"] is None and doc["stopped"] is None
    for key in ("sigma_min", "cond", "scaled_cond", "kinetic_energy", "step_error"):
        assert len(doc[key]) == n
    # q and v are Pinocchio's: the map from the formulation's coordinates, state by state
    f = r.formulation("euler-zyx")
    for k in range(n):
        q_pin, v_pin = f.to_pinocchio(np.array(doc["q_formulation"][k]), np.array(doc["v_formulation"][k]))
        np.testing.assert_allclose(doc["q"][k], q_pin, rtol=0, atol=1e-15)
        np.testing.assert_allclose(doc["v"][k], v_pin, rtol=0, atol=1e-13)


def test_round_trip_and_strict_json(euler_run, tmp_path):
    euler_run.records["V"] = np.full(len(euler_run), np.nan)     # non-finite values become null
    try:
        path = tmp_path / "run.json"
        euler_run.save(path)
        text = path.read_text()
        assert "NaN" not in text and "Infinity" not in text
        back = Trajectory.load(path)
    finally:
        del euler_run.records["V"]
    np.testing.assert_array_equal(back.q_pinocchio, euler_run.q_pinocchio)
    np.testing.assert_array_equal(back.v, euler_run.v)
    np.testing.assert_array_equal(back.sigma_min, euler_run.sigma_min)
    assert back.formulation == "euler-zyx" and back.integrator == "rk4" and back.dt == 0.01
    assert np.all(np.isnan(back.records["V"]))


@pytest.mark.parametrize("content,match", [
    ([1, 2, 3], "expected a JSON object"),
    ({"t": [0], "q": [[0]]}, "needs the key"),
    ({"t": [0, 1], "q": [[0.0] * 16], "v": [[0.0] * 12] * 2, "formulation": "body", "model": "m"},
     "'q' must be a list of lists of vectors with 2 entries"),
    ({"t": "now", "q": [], "v": [], "formulation": "body", "model": "m"}, "'t' must be a list"),
])
def test_bad_trajectory_objects_are_one_line_errors(tmp_path, content, match):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(content))
    with pytest.raises(InvalidState, match=match) as caught:
        Trajectory.load(path)
    assert "\n" not in str(caught.value) and str(path) in str(caught.value)


def test_unreadable_and_non_json_files(tmp_path):
    with pytest.raises(InvalidState, match="cannot read"):
        Trajectory.load(tmp_path / "missing.json")
    (tmp_path / "x.json").write_text("{not json")
    with pytest.raises(InvalidState, match="not JSON"):
        Trajectory.load(tmp_path / "x.json")


# --- bad input to simulate -----------------------------------------------------------------
@pytest.mark.parametrize("kwargs,error,match", [
    ({"duration": 0.0}, VmpinError, "duration must be a positive number"),
    ({"dt": -0.1}, VmpinError, "dt must be a positive number"),
    ({"dt": float("nan")}, VmpinError, "dt must be a positive number"),
    ({"duration": 0.015, "dt": 0.01}, VmpinError, "whole number of steps"),
    ({"integrator": "leapfrog"}, VmpinError, "unknown integrator 'leapfrog'; known: rk4, semi-implicit-euler"),
    ({"tau": np.zeros(3)}, InvalidState, r"tau must have shape \(12,\)"),
    ({"tau": lambda t, q, v: np.full(12, np.nan)}, InvalidState, "at the initial state: tau.*not finite"),
    ({"tau": lambda t, q, v: "push"}, InvalidState, "tau\\(t, q, v\\) at t = 0 s must be a vector"),
    ({"v0": np.zeros(11)}, InvalidState, r"v0 must have shape \(12,\)"),
    ({"step_tolerance": 0.0}, VmpinError, "step_tolerance must be positive"),
])
def test_bad_input_is_a_vmpin_error_with_one_line(kwargs, error, match):
    r = robot("falcon_bravo7_no_ee")
    args = {"q0": pin.neutral(r.model), "v0": np.zeros(12), "duration": 0.02, "dt": 0.01}
    args.update(kwargs)
    with pytest.raises(error, match=match) as caught:
        simulate(r, "body", **args)
    assert "\n" not in str(caught.value)


def test_an_unnormalized_quaternion_is_refused_and_round_off_is_renormalized():
    r = robot("falcon_bravo7_no_ee")
    q = pin.neutral(r.model)
    q[6] = 1.1
    with pytest.raises(InvalidState, match="quaternion"):
        simulate(r, "body", q, np.zeros(12), 0.02, 0.01)
    q[6] = 1 + 1e-9
    tr = simulate(r, "body", q, np.zeros(12), 0.02, 0.01)
    assert abs(np.linalg.norm(tr.q[0, 3:7]) - 1) < 1e-15


def test_a_controller_of_another_formulation_is_refused():
    from vmpin.control import PDGravity

    r = robot("falcon_bravo7_no_ee")
    controller = PDGravity(r, "body", pin.neutral(r.model))
    q, v = r.formulation("mixed").from_pinocchio(pin.neutral(r.model), np.zeros(12))
    with pytest.raises(VmpinError, match="built on formulation 'body', the simulation runs 'mixed'"):
        simulate(r, "mixed", q, v, 0.02, 0.01, controller)


def test_top_level_exports():
    assert vmpin.simulate is simulate and vmpin.Trajectory is Trajectory
    assert issubclass(vmpin.StepTooLarge, vmpin.VmpinError)
    import vmpin.simulation.run as run_module                  # the package is not shadowed
    assert run_module.simulate is simulate


class NaNAfter:
    """A plain formulation object (the protocol, no vmpin base class) whose M turns NaN once
    the vehicle has moved 5 cm: a user's M that breaks mid-run."""

    def __init__(self, r):
        self.body = r.formulation("body")
        self.name = "breaks"

    def __getattr__(self, name):
        return getattr(self.body, name)

    def inertia(self, q):
        M = self.body.inertia(q)
        return M * np.nan if q[0] > 0.05 else M


def test_a_nan_in_m_mid_run_stops_the_run_with_the_state():
    r = robot("falcon_bravo7_no_ee")
    v = np.zeros(12)
    v[0] = 1.0                                                   # surge at 1 m/s
    with pytest.raises(vmpin.SingularConfiguration, match="breaks: M is not finite at t = 0.0.*non-finite") as caught:
        simulate(r, NaNAfter(r), pin.neutral(r.model), v, 0.2, 0.01)
    exc = caught.value                                           # at the stage that met it
    assert 0.05 < exc.time < 0.07 and exc.q[0] > 0.05
    assert len(exc.trajectory) == 6 and np.all(np.isfinite(exc.trajectory.sigma_min))


def test_a_singular_m_at_the_start_is_refused():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")                          # the loader warns about it too
        r = vmpin.load(str(Path(__file__).parent / "data" / "bad" / "massless_arm.urdf"))
    with pytest.raises(vmpin.SingularConfiguration, match="at t = 0 s") as caught:
        simulate(r, "body", pin.neutral(r.model), np.zeros(r.nv), 0.02, 0.01)
    assert caught.value.time == 0.0 and caught.value.trajectory is None
