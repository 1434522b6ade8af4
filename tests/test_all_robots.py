"""Every example-robot-data robot with a free-flyer and every bundled model checks "as
predicted" (issue 10): the verdicts vmpin gives on robots nobody here wrote. Slow (~50 robots);
``VMPIN_ROBOT_SAMPLES`` sets the samples (default 8; the issue's acceptance run used the
default count, 160)."""

from __future__ import annotations

import os
import warnings

import pytest

import vmpin
from vmpin.models.sources import bundled_models, example_robot_data_models

SAMPLES = int(os.environ.get("VMPIN_ROBOT_SAMPLES", "8"))
FREE_FLYERS = sorted(name for name, loader in example_robot_data_models().items() if getattr(loader, "free_flyer", False))
BUNDLED = sorted(bundled_models())


@pytest.mark.slow
@pytest.mark.parametrize("name", FREE_FLYERS + BUNDLED)
def test_checks_as_predicted(name):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")             # massless links and odd inertias warn by design
        robot = vmpin.load(name)
    report = vmpin.check(robot, samples=SAMPLES, seed=0)
    wrong = {n: (vars(fr.expected), vars(fr.measured), fr.expected_reason, fr.bounded.reason[:300])
             for n, fr in report.formulations.items() if not fr.ok}
    assert report.ok, wrong
