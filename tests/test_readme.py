"""The README's Python example runs as written and prints M and C."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

README = Path(__file__).resolve().parent.parent / "README.md"


def test_readme_python_example_runs():
    code = re.search(r"```python\n(.*?)```", README.read_text(), flags=re.S).group(1)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert out.stdout.count("M =") == 2 and out.stdout.count("C =") == 2
    assert out.stdout.strip().endswith("True")                    # report.ok


def test_readme_check_table_matches_a_fresh_check():
    """Verdicts and d1, d2 of the README table; the round-off columns differ between
    the numba and numpy routes in the last digits and are left out, as is d1 where M
    is singular (its value is round-off there)."""
    import vmpin

    report = vmpin.check("falcon_bravo7_no_ee")          # the defaults `make demo` uses
    rows = {line.split()[0]: line for line in README.read_text().splitlines()
            if line.split() and line.split()[0] in report.formulations and "(exp" in line}
    assert set(rows) == set(report.formulations)
    for name, fr in report.formulations.items():
        cells = rows[name].split()
        assert f"{fr.bounded.d2:.2e}" in cells, name
        if fr.bounded.singular_set is None:    # at pitch +-pi/2 d1 is round-off (1e-16 .. 1e-18)
            assert f"{fr.bounded.d1:.2e}" in cells, name
        assert cells[-2:] == ["as", "predicted"] and fr.ok
        marks = [c for c in cells if c in ("yes", "NO")]
        measured = [fr.measured.consistent, fr.measured.bounded, fr.measured.skew]
        assert marks == ["yes" if m else "NO" for m in measured], name   # "(exp yes)" cells end in ")"
