"""The README's Python example runs as written, and its check table is what a fresh check prints.

The table holds estimates, not exact values: they are compared within the accuracy each one
has (see :func:`accuracy`), never by their printed digits, so the test passes on any machine
(OpenBLAS picks its kernels by CPU, and the last bits of every eigenvalue move with them).
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

README = Path(__file__).resolve().parent.parent / "README.md"
EPS = np.finfo(float).eps
#: A printed figure of the table (the columns are printed with an exponent: 7.50e-04, 2.2e-11).
NUMBER = re.compile(r"[-+]?\d+(?:\.(\d+))?e([-+]\d+)\Z")
#: The numeric columns of the table, in order, and what each one is.
COLUMNS = ("|Ma+Cv-tau|", "|N+N^T|", "d1", "d2", "scaled d1")
#: Relative accuracy of d1 and d2 as estimates of an infimum and a supremum (samples, then
#: descents or line searches). With the same seed another machine draws the same samples, and a
#: descent can only take another path where two values are equal up to round-off; how much the
#: path matters shows across seeds: on falcon_bravo7_no_ee (seeds 0-7, measured) body's d1 and d2
#: agree to six digits and euler-zyx's d2 within 0.5 %, and the test below keeps that claim true
#: for seeds 0-2 (inertial's d1 is a sample minimum, no descent: only the seed's own samples).
#: 2 % covers both.
ESTIMATE_RTOL = 0.02
#: The scaled d1 (smallest Jacobi-scaled eigenvalue met by the search, not itself minimized):
#: 0.0322 .. 0.0333 for body over seeds 0-7 (3.4 %); 10 %.
SCALED_RTOL = 0.1


def test_readme_python_example_runs():
    code = re.search(r"```python\n(.*?)```", README.read_text(), flags=re.S).group(1)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert out.stdout.count("M =") == 2 and out.stdout.count("C =") == 2
    assert out.stdout.strip().endswith("True")                    # report.ok


def table(text: str) -> tuple[str, dict[str, list[str]]]:
    """The header and the rows (name -> tokens) of the check table in ``text``."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("formulation ") and "verdict" in line)
    rows = {}
    for line in lines[start + 2:]:
        if not line.strip() or line.startswith("```"):
            break
        rows[line.split()[0]] = line.split()
    return lines[start], rows


def half_unit(token: str) -> float:
    """Half a unit in the last printed digit of ``token`` (printing rounds to nearest)."""
    m = NUMBER.match(token)
    return 0.5 * 10.0 ** (int(m.group(2)) - len(m.group(1) or ""))


def accuracy(column: str, fr, nv: int) -> float:
    """How far a fresh value of ``column`` may honestly lie from the README's (besides printing).

    - ``|Ma+Cv-tau|`` and ``|N+N^T|``: residuals. Below the check's tolerance a residual is
      round-off (the reason of each tolerance, checks/tolerances.py), so only its side of the
      tolerance is a fact; above it (newton-euler's skew residual 1.4) it is a function of the
      seeded states whose error (finite differences, ~1e-10) is far below the printed digits.
    - ``d1``, ``d2``: estimates, :data:`ESTIMATE_RTOL`; plus the round-off of a computed
      eigenvalue, n eps sigma_max (a backward-stable symmetric eigensolver), which is all there
      is of d1 where M is singular (euler-zyx at pitch +-pi/2).
    - ``scaled d1``: :data:`SCALED_RTOL`, plus n eps (the scaled matrix has unit diagonal), all
      there is of it where M is singular.
    """
    if column == "|Ma+Cv-tau|":
        return fr.consistency.tolerance
    if column == "|N+N^T|":
        return fr.skew.tolerance
    if column == "scaled d1":
        return SCALED_RTOL * abs(fr.bounded.d1_scaled) + nv * EPS
    value = fr.bounded.d1 if column == "d1" else fr.bounded.d2
    return ESTIMATE_RTOL * abs(value) + nv * EPS * fr.bounded.d2


@pytest.fixture(scope="module")
def report():
    """A fresh `vmpin check falcon_bravo7_no_ee` with the defaults `make demo` uses."""
    import vmpin

    return vmpin.check("falcon_bravo7_no_ee")


def test_readme_check_table_matches_a_fresh_check(report):
    """The same header, rows and verdicts as a fresh check; each figure within the accuracy it has."""
    fresh_header, fresh = table(str(report))
    readme_header, readme = table(README.read_text())
    assert readme_header == fresh_header
    assert [c for c in COLUMNS if c in fresh_header] == list(COLUMNS)
    assert list(readme) == list(fresh) == list(report.formulations)
    nv = report.robot.nv
    for name, fr in report.formulations.items():
        words = [t for t in readme[name] if not NUMBER.match(t)]
        assert words == [t for t in fresh[name] if not NUMBER.match(t)], name     # verdicts, marks
        printed = [t for t in readme[name] if NUMBER.match(t)]
        values = [fr.consistency.max_rel_error, fr.skew.max_rel_residual, fr.bounded.d1, fr.bounded.d2,
                  fr.bounded.d1_scaled]
        assert len(printed) == len(COLUMNS), readme[name]
        for column, token, value in zip(COLUMNS, printed, values):
            allowed = half_unit(token) + accuracy(column, fr, nv)
            assert abs(float(token) - value) <= allowed, (name, column, token, value, allowed)
        assert fr.ok


def test_d1_d2_estimates_agree_within_the_stated_accuracy(report):
    """The claim behind :data:`ESTIMATE_RTOL` and :data:`SCALED_RTOL`: other seeds (other samples,
    other descents) give d1, d2 and the scaled d1 within them."""
    import vmpin

    for seed in (1, 2):
        other = vmpin.check(report.robot, ["body", "euler-zyx"], seed=seed).formulations
        for name in ("body", "euler-zyx"):
            a, b = report.formulations[name].bounded, other[name].bounded
            assert abs(b.d2 / a.d2 - 1) <= ESTIMATE_RTOL, (name, seed, a.d2, b.d2)
            if name == "body":                  # euler-zyx's d1 and scaled d1 are round-off (singular)
                assert abs(b.d1 / a.d1 - 1) <= ESTIMATE_RTOL, (seed, a.d1, b.d1)
                assert abs(b.d1_scaled / a.d1_scaled - 1) <= SCALED_RTOL, (seed, a.d1_scaled, b.d1_scaled)
