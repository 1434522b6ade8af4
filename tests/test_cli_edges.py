"""Edges of the command line and the API: each is exit code 2 with one line on stderr (an
:class:`~vmpin.errors.InvalidOption` in Python), or the behaviour a command-line tool should have."""

from __future__ import annotations

import os
import re
import subprocess
import sys

import pytest

import vmpin
from vmpin.cli import STDOUT_CLOSED, ExitCode, main
from vmpin.commands import arguments
from vmpin.options import keyword_options

MODEL = "aerial_arm3"          # bundled, small: nothing here is about the numbers


def one_error_line(capsys) -> str:
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


def must_not_run(*args, **kwargs):
    raise AssertionError("the command started its work before refusing its arguments")


# --- seeds --------------------------------------------------------------------------------------
@pytest.mark.parametrize("command", ["check", "bench", "view"])
def test_negative_seed_is_exit_2_with_one_line(command, capsys, monkeypatch):
    monkeypatch.setattr("vmpin.commands.check.check", must_not_run)
    monkeypatch.setattr("vmpin.bench.run", must_not_run)
    monkeypatch.setattr("vmpin.viewer.view", must_not_run)
    assert main([command, MODEL, "--seed", "-1"]) == ExitCode.BAD_INPUT
    assert one_error_line(capsys) == f"vmpin {command}: error: --seed must be a non-negative integer, got -1"


@pytest.mark.parametrize("command", ["check", "bench", "view"])
@pytest.mark.parametrize("value", ["abc", "1.5", ""])
def test_non_integer_seed_is_a_one_line_usage_error(command, value, capsys):
    with pytest.raises(SystemExit) as exc:
        main([command, MODEL, "--seed", value])
    assert exc.value.code == ExitCode.BAD_INPUT
    line = one_error_line(capsys)
    assert line.startswith(f"vmpin {command}: error: argument --seed: invalid int value") and "--help" in line


def test_other_usage_errors_are_one_line(capsys):
    for argv in (["frobnicate"], ["check"], ["check", MODEL, "--samples", "many"], ["check", MODEL, "--massless", "x"]):
        with pytest.raises(SystemExit) as exc:
            main(argv)
        assert exc.value.code == ExitCode.BAD_INPUT, argv
        assert one_error_line(capsys).startswith("vmpin"), argv


@pytest.mark.parametrize("seed", [-1, "abc", 1.5, True, None])
def test_check_refuses_a_bad_seed_with_invalid_option(seed):
    with pytest.raises(vmpin.InvalidOption, match=r"^seed must be a non-negative integer, got ") as exc:
        vmpin.check(MODEL, "body", samples=2, seed=seed)
    assert isinstance(exc.value, vmpin.VmpinError) and isinstance(exc.value, ValueError)
    assert exc.value.option == "seed" and exc.value.value == seed


def test_other_seeded_apis_refuse_a_negative_seed():
    from vmpin import bench

    with pytest.raises(vmpin.InvalidOption, match="seed must be a non-negative integer, got -1"):
        bench.run([MODEL], repeat=1, states=1, seed=-1, peers=False)
    with pytest.raises(vmpin.InvalidOption, match="rng must be a non-negative integer, got -1"):
        vmpin.load(MODEL).random_state(-1)
    assert vmpin.load(MODEL).random_state(3)[0].shape == (vmpin.load(MODEL).nq,)   # a valid seed still works


# --- samples and formulation options ---------------------------------------------------------------
@pytest.mark.parametrize("samples", [0, -3, 2.5, True, "10"])
def test_samples_must_be_a_positive_integer_a_usage_error(samples):
    with pytest.raises(vmpin.InvalidOption, match=r"^samples must be a positive integer, got ") as exc:
        vmpin.check(MODEL, samples=samples)
    assert not isinstance(exc.value, vmpin.InvalidFormulation)      # nothing is wrong with a formulation


def test_unknown_formulation_option_is_invalid_option_naming_it():
    robot = vmpin.load(MODEL)
    with pytest.raises(vmpin.InvalidOption, match=r"^formulation 'body' has no option 'frame'; it takes no options$"):
        robot.formulation("body", frame="world")
    with pytest.raises(vmpin.InvalidOption, match="has no option 'a', 'b'"):
        robot.formulation("euler-zyx", b=1, a=2)
    assert robot.formulation("body") is robot.formulation("body")          # no options: as before


def test_keyword_options_lists_what_a_formulation_takes():
    class WithOptions:
        def __init__(self, robot, *, added_mass=None, damping=0.0):
            pass

    class Open:
        def __init__(self, robot, **options):
            pass

    keyword_options(WithOptions, {"added_mass": 1.0}, "formulation 'x'")               # accepted
    keyword_options(Open, {"anything": 1}, "formulation 'y'")                          # **options: accepted
    with pytest.raises(vmpin.InvalidOption, match="has no option 'dampng'; it takes added_mass, damping"):
        keyword_options(WithOptions, {"dampng": 1.0}, "formulation 'x'")


# --- --plot and --static before the run -----------------------------------------------------------
@pytest.mark.parametrize("command", ["check", "bench"])
def test_plot_into_a_missing_folder_is_refused_before_the_run(command, capsys, monkeypatch, tmp_path):
    monkeypatch.setattr("vmpin.commands.check.check", must_not_run)
    monkeypatch.setattr("vmpin.bench.run", must_not_run)
    target = tmp_path / "missing" / "p.png"
    assert main([command, MODEL, "--plot", str(target)]) == ExitCode.BAD_INPUT
    line = one_error_line(capsys)
    assert line == f"vmpin {command}: error: --plot {target}: folder '{target.parent}' does not exist"
    assert main([command, MODEL, "--plot", str(tmp_path)]) == ExitCode.BAD_INPUT       # a folder, not a file
    assert "is a folder, not a file" in one_error_line(capsys)
    assert not target.parent.exists()


def test_plot_without_matplotlib_is_refused_before_the_run(capsys, monkeypatch, tmp_path):
    monkeypatch.setattr("vmpin.commands.check.check", must_not_run)
    real = arguments.importlib.util.find_spec
    monkeypatch.setattr(arguments.importlib.util, "find_spec",
                        lambda name, *a: None if name == "matplotlib" else real(name, *a))
    assert main(["check", MODEL, "--plot", str(tmp_path / "p.png")]) == ExitCode.BAD_INPUT
    assert one_error_line(capsys).endswith("--plot needs matplotlib: pip install 'vmpin[plot]'")


def test_static_into_a_missing_folder_is_refused_before_the_scene(capsys, monkeypatch, tmp_path):
    monkeypatch.setattr("vmpin.viewer.view", must_not_run)
    target = tmp_path / "missing" / "page.html"
    assert main(["view", MODEL, "--static", str(target)]) == ExitCode.BAD_INPUT
    assert one_error_line(capsys) == f"vmpin view: error: --static {target}: folder '{target.parent}' does not exist"


def test_plot_into_an_existing_folder_still_runs(tmp_path):
    pytest.importorskip("matplotlib")
    png = tmp_path / "p.png"
    assert main(["check", MODEL, "--samples", "2", "--formulation", "body", "--plot", str(png)]) == ExitCode.OK
    assert png.stat().st_size > 1000


# --- view --no-wait ---------------------------------------------------------------------------------
def test_view_no_wait_without_static_says_what_it_did(capsys):
    assert main(["view", MODEL, "--no-wait", "--animate", "pitch-sweep", "--frames", "5"]) == ExitCode.OK
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 1, out
    assert out[0].startswith(f"set up {MODEL}: ") and re.search(r"pitch-sweep of \d+ frames", out[0])
    assert "no server kept and nothing written" in out[0] and "--static OUT.html" in out[0]


# --- a closed stdout ----------------------------------------------------------------------------------
@pytest.mark.parametrize("extra", [[], ["--json"]])
def test_closed_stdout_ends_quietly(extra):
    """``vmpin check X | head``: the reader goes away before the table is written. The write fails
    with EPIPE; the command ends with 141 (128 + SIGPIPE, as a shell reports it for C tools) and
    says nothing: no 'internal error', no traceback, no 'Exception ignored' at exit."""
    proc = subprocess.Popen([sys.executable, "-m", "vmpin", "check", MODEL, "--samples", "2", "--formulation",
                             "body", *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=dict(os.environ))
    proc.stdout.close()                                  # before the check can print anything
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=300) == STDOUT_CLOSED == 141, err
    assert err == "", err
