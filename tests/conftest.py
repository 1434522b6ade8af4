"""Shared fixtures: robots are loaded once per session."""

from __future__ import annotations

import functools

import numpy as np
import pinocchio as pin
import pytest

import vmpin

#: The robots every formulation is checked on (issue 2): example-robot-data and bundled.
ROBOTS = ["falcon_bravo7_no_ee", "borinot", "anymal_kinova", "talos",
          "uvms_rov_arm6", "space_robot_arm7", "aerial_arm3", "planar_floating", "ball_wrist_rov"]
FORMULATIONS = list(vmpin.FORMULATIONS)
SEEDS = [0, 1, 2]


@pytest.fixture(scope="session", autouse=True)
def _kernels_compiled_once():
    """What the first ``vmpin`` command of an installation does (``commands/first_run.py``), done
    before the tests, so no command test sees its one-time progress line."""
    from vmpin.commands.first_run import ensure_compiled

    ensure_compiled("check")


@functools.lru_cache(maxsize=None)
def robot(name: str) -> vmpin.Robot:
    """The rigid body in vacuum: the references here (RNEA, CRBA, MuJoCo) know no fluid. The
    underwater models' hydrodynamics are tested against their own references in test_hydro_*.py."""
    return vmpin.load(name, hydrodynamics=False)


@functools.lru_cache(maxsize=None)
def weightless(source, root: str = "free-flyer") -> vmpin.Robot:
    """The rigid body in vacuum with gravity off (``model.gravity.setZero()``, Pinocchio's switch,
    which vmpin's environment reads at every call): a separate load, so ``robot(name)`` keeps its
    gravity. For the tests of a free system (energy kept, order of accuracy)."""
    r = vmpin.load(source, root=root, hydrodynamics=False)
    r.model.gravity.setZero()
    return r


@functools.lru_cache(maxsize=None)
def gravity_free(name: str) -> tuple[pin.Model, pin.Data]:
    """An independent Pinocchio model of the same robot with gravity off, for RNEA references."""
    model = robot(name).model.copy()
    model.gravity.setZero()
    return model, model.createData()


def rel(a: np.ndarray, b: np.ndarray) -> float:
    """|a - b| / |b| in the Frobenius norm (|b| floored at 1e-300)."""
    return float(np.linalg.norm(np.asarray(a) - np.asarray(b)) / max(np.linalg.norm(b), 1e-300))


@pytest.fixture(params=ROBOTS)
def robot_name(request) -> str:
    return request.param
