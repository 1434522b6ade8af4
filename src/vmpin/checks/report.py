"""The result of ``vmpin.check``: a :class:`Report` of one :class:`FormulationReport` per
formulation (the predicted verdicts beside the measured ones), and its JSON document.

The table (``str(report)``) is written by ``text.py``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..formulations.base import Expected
from ..models.robot import Robot
from .text import format_report

#: The checks whose verdicts the paper's table predicts (:attr:`FormulationReport.measured`).
PAPER_CHECKS = ("consistency", "bounded", "skew")
#: How each verdict is reached (the JSON's ``how``; docs/verdicts.md says it at length).
HOW = {
    "consistency": "per equation k: |M a + C v - tau_ref|_k / (sum_j |M_kj a_j| + sum_j |C_kj v_j| + |tau_k|), "
                   "tau_ref from Pinocchio's RNEA (gravity off; in water with each link's added-mass wrench) mapped "
                   "by T; max over equations and states",
    "skew": "per row of the Jacobi-scaled matrices: |N + N^T|_k / (|Mdot|_k + 2|C|_k + 2|C^T|_k), N = Mdot - 2C, "
            "Mdot by central differences of M along the motion; max over rows and states",
    "bounded": "argument 'proof' (every link's inertia, in water I_i + A_i, positive definite, or no joint group "
               "able to lose rank, and M a function of compact coordinates), 'search' (joint groups, with mimic "
               "joints blocks of G^T M G, searched for rank loss, or samples and line searches, with "
               "the coverage), 'singular' (a configuration where M loses rank) or 'unbounded' (the fitted growth "
               "exponent along a translation); d1, d2 in model units, judged on the unit-free scaled d1",
    "dissipative": "v_r^T D(q, v_r) v_r >= 0 along each sampled direction at every speed (the power is "
                   "s^2 a + s^3 b), relative to the gross power; structural where every link's damping terms are "
                   "positive semidefinite",
    "restoring": "g(q) = dU/dq per coordinate, central differences of the potential on the manifold, relative to "
                 "each equation's gross term",
    "states": "Latin hypercube over the joint limits (every interval of width 2*range/N of each joint coordinate "
              "holds a state), velocities and accelerations D^-1/2 z in the physical M's Jacobi scaling",
}


def state_record(q: np.ndarray, v: np.ndarray | None = None) -> dict[str, list[float]]:
    """A state as a report keeps it (the worst state of a check)."""
    out = {"q": np.asarray(q, dtype=float).tolist()}
    if v is not None:
        out["v"] = np.asarray(v, dtype=float).tolist()
    return out


@dataclass
class FormulationReport:
    """One formulation's results: ``checks`` maps each check's name (``run.CHECKS``) to its
    result (``holds``, ``to_dict()``); the paper's three are also attributes."""

    name: str
    section: str
    summary: str
    expected: Expected
    checks: dict[str, Any]
    user: bool
    seconds: float
    expected_reason: str = ""

    @property
    def consistency(self) -> Any:
        return self.checks["consistency"]

    @property
    def skew(self) -> Any:
        return self.checks["skew"]

    @property
    def bounded(self) -> Any:
        return self.checks["bounded"]

    @property
    def measured(self) -> Expected:
        return Expected(self.consistency.holds, self.bounded.holds, self.skew.holds)

    @property
    def ok(self) -> bool:
        """Built-in: measured verdicts equal the predicted ones. User: everything holds.
        A check the paper does not predict must not fail in both cases (``not proven`` is said in
        the report, with its coverage, but is no failure: ``refuted``)."""
        others = all(not getattr(r, "refuted", not r.holds) for name, r in self.checks.items()
                     if name not in PAPER_CHECKS)
        return others and self.measured == (Expected(True, True, True) if self.user else self.expected)

    def to_dict(self) -> dict[str, Any]:
        return {"section": self.section, "summary": self.summary, "user": self.user,
                "expected": vars(self.expected) | ({"reason": self.expected_reason} if self.expected_reason else {}),
                "measured": vars(self.measured), "ok": self.ok,
                **{name: result.to_dict() for name, result in self.checks.items()}, "seconds": self.seconds}


@dataclass
class Report:
    robot: Robot
    seed: int
    samples: int
    formulations: dict[str, FormulationReport]

    @property
    def ok(self) -> bool:
        return all(r.ok for r in self.formulations.values())

    def to_dict(self) -> dict[str, Any]:
        """The JSON document of ``vmpin check --json``; non-finite numbers (cond(M) of a
        singular M) become ``None``, since JSON has no infinity."""
        return _finite(self._dict())

    def _dict(self) -> dict[str, Any]:
        r = self.robot
        return {"model": {"name": r.name, "source": r.source, "nq": r.nq, "nv": r.nv, "links": r.links,
                          "mass": r.mass, "notes": list(getattr(r, "notes", ())),
                          "massless_joints": list(getattr(r, "massless_joints", [])),
                          "locked_joints": list(getattr(r, "locked_joints", [])),
                          "hydrodynamics": r.hydrodynamics.describe() if r.hydrodynamics is not None else None},
                "seed": self.seed, "samples": self.samples, "ok": self.ok,
                "how": HOW,
                "formulations": {name: fr.to_dict() for name, fr in self.formulations.items()}}

    def __str__(self) -> str:
        return format_report(self)


def _finite(obj: Any) -> Any:
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_finite(v) for v in obj]
    if isinstance(obj, (float, np.floating)):
        return float(obj) if np.isfinite(obj) else None
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.bool_):
        return bool(obj)
    return obj
