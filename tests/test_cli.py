"""The command line on bad input: exit code 2, one line naming file, element and value,
no traceback, nothing written (issue 7); and the exit-code contract."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from vmpin.cli import ExitCode, main

BAD = Path(__file__).parent / "data" / "bad"
MANIFEST = json.loads((BAD / "manifest.json").read_text())["models"]
REFUSED = [m for m in MANIFEST if m.get("stage") != "check_model" and not m.get("strict")]
SINGULAR = [m for m in MANIFEST if m.get("stage") == "check_model"]


@pytest.mark.parametrize("entry", REFUSED, ids=[m["file"] for m in REFUSED])
def test_bad_model_gives_exit_2_and_one_line(entry, capsys, tmp_path):
    plot = tmp_path / "out.png"
    code = main(["check", str(BAD / entry["file"]), "--samples", "2", "--json", "--plot", str(plot)])
    out, err = capsys.readouterr()
    assert code == ExitCode.BAD_INPUT
    lines = [line for line in err.splitlines() if not line.startswith("vmpin: warning:")]
    assert len(lines) == 1, err
    assert entry["file"] in lines[0] and entry["fragment"] in lines[0]
    assert "Traceback" not in err
    assert out == "" and not plot.exists()            # nothing is written


@pytest.mark.parametrize("entry", SINGULAR, ids=[m["file"] for m in SINGULAR])
def test_singular_inertia_warns_and_is_predicted_or_refuses(entry, capsys):
    code = main(["check", str(BAD / entry["file"]), "--samples", "3", "--formulation", "body"])
    out, err = capsys.readouterr()
    if entry["file"] == "massless_robot.urdf":        # no mass at all: nothing to check (issue 10)
        assert code == ExitCode.BAD_INPUT and "no mass at all" in err and len(err.strip().splitlines()) == 1
        return
    # it ran; the loader's finding is the prediction: Property 1 does not hold, as predicted (issue 10)
    assert code == ExitCode.OK, out
    assert entry["fragment"] in err and "NO (exp NO)" in out and "as predicted" in out
    code = main(["check", str(BAD / entry["file"]), "--massless", "error"])
    _, err = capsys.readouterr()
    assert code == ExitCode.BAD_INPUT and entry["fragment"] in err and len(err.strip().splitlines()) == 1


def test_debug_shows_the_traceback(capsys):
    code = main(["check", str(BAD / "negative_mass.urdf"), "--debug"])
    _, err = capsys.readouterr()
    assert code == ExitCode.BAD_INPUT and "Traceback" in err


def test_python_dash_m_and_usage_errors():
    out = subprocess.run([sys.executable, "-m", "vmpin", "check", str(BAD / "cycle.urdf")],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and "cycle" in out.stderr and "Traceback" not in out.stderr
    out = subprocess.run([sys.executable, "-m", "vmpin", "frobnicate"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 2                        # argparse usage error
    out = subprocess.run([sys.executable, "-m", "vmpin", "--version"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and out.stdout.strip()


def test_models_lists_bundled_and_example_robot_data(capsys):
    assert main(["models", "--json"]) == ExitCode.OK
    doc = json.loads(capsys.readouterr().out)
    assert "uvms_rov_arm6" in doc["bundled"] and "falcon_bravo7_no_ee" in doc["example-robot-data"]
