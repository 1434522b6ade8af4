"""``vmpin check`` on every model of tests/data/models (the kinds users bring from elsewhere):
exit 0 or 1 with the verdicts the model has, 2 with one line for what Pinocchio cannot read, never 3."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from vmpin.cli import ExitCode, main

MODELS = Path(__file__).parent / "data" / "models"
#: (file, root) -> exit code, and why.
EXPECTED = {
    ("mjcf_arm_no_freejoint.xml", "free-flyer"): ExitCode.OK,
    ("mjcf_arm_no_freejoint.xml", "fixed"): ExitCode.OK,
    ("mjcf_humanoid_hinges.xml", "free-flyer"): ExitCode.OK,       # composite joints split: all as predicted
    ("mjcf_planar_root.xml", "free-flyer"): ExitCode.OK,            # massless world vehicle: M singular, and
    ("mjcf_planar_root.xml", "fixed"): ExitCode.OK,                 # its root slides are predicted unbounded
    ("mjcf_height_field.xml", "free-flyer"): ExitCode.OK,           # MuJoCo compiles the terrain; a free box
    ("urdf_mimic_elbow.urdf", "free-flyer"): ExitCode.OK,
    ("urdf_mimic_elbow.urdf", "fixed"): ExitCode.OK,
    ("urdf_rov_base_link.urdf", "free-flyer"): ExitCode.OK,
    ("urdf_arm_shared_names.urdf", "free-flyer"): ExitCode.OK,
    # massless 'world' vehicle: d1 = 0, measured, and predicted from the loader's finding (issue 10)
    ("urdf_gantry_arm.urdf", "free-flyer"): ExitCode.OK,
    ("urdf_gantry_arm.urdf", "fixed"): ExitCode.OK,
}


def test_every_model_file_has_an_expectation():
    assert {f for f, _ in EXPECTED} == {p.name for p in MODELS.iterdir() if p.is_file()}


@pytest.mark.parametrize("name, root", sorted(EXPECTED), ids=[f"{f}-{r}" for f, r in sorted(EXPECTED)])
def test_check_exits_with_the_models_verdict(name, root, capsys):
    code = main(["check", str(MODELS / name), "--root", root, "--samples", "4", "--no-refine", "--json"])
    out, err = capsys.readouterr()
    assert code == EXPECTED[(name, root)], err
    if code == ExitCode.BAD_INPUT:
        lines = [line for line in err.splitlines() if not line.startswith("vmpin: warning:")]
        assert len(lines) == 1 and name in lines[0] and "Traceback" not in err
        return
    doc = json.loads(out)
    for fr in doc["formulations"].values():
        assert fr["consistency"]["holds"], fr                        # every C v is right, on every kind
    if code == ExitCode.FAILED:                                      # the one failure is the singular M
        assert all(not fr["bounded"]["holds"] and fr["bounded"]["d1"] < 1e-10 * fr["bounded"]["d2"]
                   for name_, fr in doc["formulations"].items() if not fr["ok"])


def test_a_directory_is_bad_input(capsys):
    assert main(["check", str(MODELS)]) == ExitCode.BAD_INPUT
    assert "is a directory" in capsys.readouterr().err
