"""``vmpin simulate``: exit codes as for ``check`` (0 ran and holds, 1 ran and something checked
does not, 2 bad input with one line on stderr), the JSON document, the trajectory file."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from test_simulate_singularity import LOOP_ROV, crossing_time, loop_start
from vmpin.cli import ExitCode, main
from vmpin.models.loading import load
from vmpin.simulation import Trajectory

FALCON = "falcon_bravo7_no_ee"


def run_json(capsys, *args) -> tuple[int, dict]:
    code = main(["simulate", *args, "--json"])
    return code, json.loads(capsys.readouterr().out)


def test_torque_free_run_against_the_aba_reference(capsys):
    code, doc = run_json(capsys, FALCON, "--duration", "0.2", "--dt", "0.01", "--reference", "aba")
    assert code == ExitCode.OK
    assert doc["steps"] == 20 and doc["reached"] == pytest.approx(0.2)
    ref = doc["checks"]["reference"]
    assert ref["holds"] and ref["deviation"] < ref["tolerance"] < 1e-5
    assert doc["checks"]["completed"] == {"holds": True, "reason": None}


def test_no_gravity_and_the_energy(capsys):
    """The model's gravity by default (the reference follows it: both runs above fall); ``--no-gravity``
    zeroes it, and the energy (kinetic plus potential) is kept either way (rk4 at 10 ms: measured change
    over 0.5 s 4e-10 of the kinetic energy with gravity, 7e-14 without; 1e-6 asserted)."""
    for flags, g in (([], [0.0, 0.0, -9.81]), (["--no-gravity"], [0.0, 0.0, 0.0])):
        code, doc = run_json(capsys, FALCON, "--duration", "0.5", "--dt", "0.01", "--reference", "aba", *flags)
        assert code == ExitCode.OK and doc["gravity"] == pytest.approx(g) and doc["hydrodynamics"] == []
        E, kinetic = doc["summary"]["energy"], doc["summary"]["kinetic_energy"]
        assert abs(E[1] - E[0]) < 1e-6 * kinetic[0]
        assert (abs(kinetic[1] - kinetic[0]) > 0.5 * kinetic[0]) == bool(g[2])      # falling: measured 22 times


def test_reference_aba_in_water_is_bad_input_unless_dry(capsys):
    code = main(["simulate", "bluerov2_heavy_arm4", "--duration", "0.1", "--dt", "0.01", "--reference", "aba"])
    err = capsys.readouterr().err.strip()
    assert code == ExitCode.BAD_INPUT and len(err.splitlines()) == 1
    assert "added mass" in err and "--no-hydrodynamics" in err and "Traceback" not in err
    code, doc = run_json(capsys, "bluerov2_heavy_arm4", "--duration", "0.1", "--dt", "0.01", "--reference", "aba",
                         "--no-hydrodynamics")
    assert code == ExitCode.OK and doc["hydrodynamics"] == [] and doc["checks"]["reference"]["holds"]
    code, doc = run_json(capsys, "bluerov2_heavy_arm4", "--duration", "0.1", "--dt", "0.01")     # in water, no check
    assert code == ExitCode.OK and doc["hydrodynamics"] == ["added mass", "damping", "buoyancy"]


def test_euler_zyx_loop_stops_at_the_singularity_with_exit_1(capsys, tmp_path):
    q0, v0 = loop_start(load(LOOP_ROV), 0.0, 1.0)
    dt = crossing_time(load(LOOP_ROV), q0, v0) / 150          # step 150 lands on pitch = pi/2
    out = tmp_path / "loop.json"
    code, doc = run_json(capsys, LOOP_ROV, "--formulation", "euler-zyx", "--initial", "rest", "--pitch-rate", "1",
                         "--dt", repr(dt), "--duration", repr(300 * dt), "--trajectory", str(out))
    assert code == ExitCode.FAILED
    assert not doc["checks"]["completed"]["holds"] and "SingularConfiguration" in doc["stopped"]
    partial = Trajectory.load(out)
    assert len(partial) == 150 and partial.stopped and partial.formulation == "euler-zyx"
    code, doc = run_json(capsys, LOOP_ROV, "--initial", "rest", "--pitch-rate", "1", "--dt", repr(dt),
                         "--duration", repr(300 * dt))
    assert code == ExitCode.OK and doc["formulation"] == "body"            # body passes the loop


@pytest.mark.parametrize("formulation,expected", [("body", ExitCode.OK), ("newton-euler", ExitCode.FAILED)])
def test_slotine_li_exit_code_says_whether_v_never_increases(capsys, tmp_path, formulation, expected):
    # measured: body max |skew| 3e-9, V decreasing at every step; newton-euler skew up to 10,
    # V increasing at 160 of 1250 steps, tracking error 0.76 rad at 5 s (body 0.11)
    out = tmp_path / "run.json"
    code, doc = run_json(capsys, FALCON, "--controller", "slotine-li", "--formulation", formulation, "--rate", "2",
                         "--omega", "3", "--duration", "5", "--dt", "0.004", "--initial", "rest",
                         "--trajectory", str(out))
    assert code == expected
    assert doc["checks"]["lyapunov"]["holds"] == (expected == ExitCode.OK)
    saved = json.loads(out.read_text())
    for key in ("V", "V_dot", "skew_term", "tracking_error"):
        assert len(saved[key]) == len(saved["t"]) == 1251
    assert saved["controller"] == "slotine-li"


def test_pd_text_output_and_plot(capsys, tmp_path):
    plot = tmp_path / "pd.png"
    code = main(["simulate", FALCON, "--controller", "pd", "--duration", "0.4", "--dt", "0.004", "--plot", str(plot)])
    text = capsys.readouterr().out
    assert code == ExitCode.OK
    assert "controller pd" in text and "completed: holds" in text and "lyapunov: holds" in text
    assert plot.stat().st_size > 10_000


def test_initial_state_from_a_file(capsys, tmp_path):
    robot = load(FALCON)
    q, v = robot.random_state(5)
    path = tmp_path / "state.json"
    path.write_text(json.dumps({"q": q.tolist(), "v": (0.1 * v).tolist()}))
    out = tmp_path / "run.json"
    code, doc = run_json(capsys, FALCON, "--initial", str(path), "--duration", "0.02", "--dt", "0.01",
                         "--trajectory", str(out))
    assert code == ExitCode.OK
    np.testing.assert_allclose(Trajectory.load(out).q_pinocchio[0], q, rtol=0, atol=1e-15)


@pytest.mark.parametrize("args,match", [
    (["--dt", "-1"], "dt must be a positive number"),
    (["--duration", "0.015", "--dt", "0.01"], "whole number of steps"),
    (["--formulation", "quaternion"], "unknown formulation 'quaternion'"),
    (["--initial", "nowhere.json"], "cannot read"),
    (["--controller", "pd", "--rate", "-2"], "--rate must be positive"),
])
def test_bad_input_is_exit_2_with_one_line(capsys, args, match):
    code = main(["simulate", FALCON, *args])
    err = capsys.readouterr().err.strip()
    assert code == ExitCode.BAD_INPUT
    assert len(err.splitlines()) == 1 and match in err and "Traceback" not in err


def test_bad_state_file_is_exit_2(capsys, tmp_path):
    path = tmp_path / "state.json"
    path.write_text(json.dumps({"q": [0.0] * 16}))                 # a zero quaternion
    assert main(["simulate", FALCON, "--initial", str(path)]) == ExitCode.BAD_INPUT
    assert "quaternion" in capsys.readouterr().err


def test_readme_simulation_example_runs(tmp_path):
    readme = (Path(__file__).resolve().parent.parent / "README.md").read_text()
    section = readme[readme.index("## Simulation and control"):]
    code = re.search(r"```python\n(.*?)```", section, flags=re.S).group(1)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    lines = dict(line.split(": ", 1) for line in out.stdout.strip().splitlines())
    body_skew = float(lines["body"].split()[3].rstrip(","))
    ne_skew = float(lines["newton-euler"].split()[3].rstrip(","))
    assert body_skew < 1e-6 < 1e-2 < ne_skew
    assert Trajectory.load(tmp_path / "run.json").formulation == "newton-euler"
