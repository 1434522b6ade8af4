"""Verdicts invariant to units and mass ratios (issue 10): the same robot in metres and in
millimetres, a 1 kg drone with a 1e-4 kg rotor, a 1e-9 kg link, a 1e5 kg vehicle with 0.1 kg
links. Verdicts are judged on unit-free figures (the Jacobi-scaled d1, fitted growth
exponents in robot lengths, per-equation residuals); d1 and d2 themselves are in model units."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import vmpin
from vmpin.checks import check

DATA = Path(__file__).parent / "data" / "soundness"
SAMPLES = 24


def verdicts(report) -> dict[str, tuple[bool, bool, bool, bool]]:
    return {n: (fr.measured.consistent, fr.measured.bounded, fr.measured.skew, fr.ok)
            for n, fr in report.formulations.items()}


@pytest.mark.parametrize("si, mm", [("rov_arm4.urdf", "rov_arm4_mm.urdf"), ("drone_disc.urdf", "drone_disc_mm.urdf")])
def test_metres_and_millimetres_give_the_same_verdicts(si, mm):
    a = check(vmpin.load(DATA / si), samples=SAMPLES, seed=2)
    b = check(vmpin.load(DATA / mm), samples=SAMPLES, seed=2)
    assert verdicts(a) == verdicts(b) and a.ok and b.ok
    for name in a.formulations:
        ga, gb = a.formulations[name].bounded.growth, b.formulations[name].bounded.growth
        for coordinate in ga:                    # the same exponents: distances walked in robot lengths
            assert gb[coordinate]["sigma_max_exponent"] == pytest.approx(ga[coordinate]["sigma_max_exponent"], abs=1e-3)
    inertial = b.formulations["inertial"].bounded
    assert not inertial.holds and inertial.growth["vehicle x"]["sigma_max_exponent"] == pytest.approx(2.0, abs=0.05)
    # d1 and d2 are in model units: the mm figures are not the SI ones
    assert b.formulations["body"].bounded.d2 > 100 * a.formulations["body"].bounded.d2


def test_units_do_not_move_the_scaled_figure_at_the_same_state():
    """At one physical state the Jacobi-scaled smallest eigenvalue is the same in m and mm (the
    search may end elsewhere; the figure at a given state does not depend on units)."""
    from vmpin.search.spectrum import extremes

    si, mm = vmpin.load(DATA / "rov_arm4.urdf"), vmpin.load(DATA / "rov_arm4_mm.urdf")
    rng = np.random.default_rng(9)
    for _ in range(10):
        q = si.state_space.random_configuration(rng)
        q_mm = q.copy()
        q_mm[:3] *= 1000
        a = extremes(si.formulation("body").inertia(q))[2]
        b = extremes(mm.formulation("body").inertia(q_mm))[2]
        assert b == pytest.approx(a, rel=1e-9)             # round-off of the two scalings


@pytest.mark.parametrize("name", ["feather_link.urdf", "drone_disc.urdf", "heavy_rov_light_arm.urdf"])
def test_light_links_do_not_make_M_singular(name):
    report = check(vmpin.load(DATA / name), samples=SAMPLES)
    body = report.formulations["body"].bounded
    assert body.holds and body.argument == "proof" and body.d1_scaled > 1e-3
    assert report.ok
